// Creates solver adapters by name.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/solver.h"
#include "solvers/ceres_solver.h"

namespace suspopt {

// Settings common to the adapters; 0 keeps each solver's default.
struct SolverSettings {
  int max_iterations = 0;
  // Run each Ipopt solve in a child process (IsolatedSolver); false runs it in this process, which
  // is about twice as fast here but dies with MUMPS if MUMPS aborts.
  bool isolate_ipopt = true;
};

// "lls", "ceres", an Ipopt configuration or "nlopt-ALGORITHM" (slsqp, cobyla, bobyqa, isres,
// crs2); throws InputError naming the known solvers otherwise. The Ipopt configurations differ in
// their Hessian (IpoptHessian): "ipopt" the problem's exact one where it gives one, else
// Gauss–Newton for least squares, else L-BFGS; "ipopt-gn" Gauss–Newton for least squares;
// "ipopt-lbfgs" L-BFGS always. For NLopt max_iterations limits evaluations.
// "A+B+..." makes a PortfolioSolver of those solvers. "ipopt" comes wrapped in an IsolatedSolver,
// so that an abort inside MUMPS is a failed solve rather than a dead process.
std::unique_ptr<Solver> MakeSolver(const std::string& name, const SolverSettings& settings = {});
std::vector<std::string> SolverNames();

// The configurations of the whole-mechanism problems (suspopt optimize), for least squares whose
// residuals are deviations in units of 1 mm / 0.1° (1e-10 relative is far below what changes a
// design): "ceres" (WholeMechanismCeresOptions), "ipopt" (Gauss–Newton Hessian, tolerance 1e-8)
// and "ipopt-lbfgs" (the same with an L-BFGS Hessian), Ipopt isolated as settings ask;
// "nlopt-slsqp" and "nlopt-bobyqa". max_iterations 0 means 1000 (NLopt: 20000 evaluations).
// Throws UsageError for another name. (Measured on the identification fits: Gauss–Newton
// converges where L-BFGS stops at the iteration limit; on the paper's design case, whose
// residuals stay large, L-BFGS takes fewer iterations.)
std::unique_ptr<Solver> MakeWholeMechanismSolver(const std::string& name,
                                                 const SolverSettings& settings = {});
// Levenberg–Marquardt with bounds, tolerances 1e-10, the bounds' line search on costs only and
// the active bounds held (CeresOptions).
CeresOptions WholeMechanismCeresOptions(const SolverSettings& settings = {});
std::vector<std::string> WholeMechanismSolverNames();

}  // namespace suspopt
