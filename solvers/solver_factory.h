// Creates solver adapters by name.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/solver.h"

namespace suspopt {

// Settings common to the adapters; 0 keeps each solver's default.
struct SolverSettings {
  int max_iterations = 0;
  // Run each Ipopt solve in a child process (IsolatedSolver); false runs it in this process, which
  // is about twice as fast here but dies with MUMPS if MUMPS aborts.
  bool isolate_ipopt = true;
};

// "lls", "ceres", "ipopt" or "nlopt-ALGORITHM" (slsqp, cobyla, bobyqa, isres, crs2); throws
// InputError naming the known solvers otherwise. For NLopt max_iterations limits evaluations.
// "A+B+..." makes a PortfolioSolver of those solvers. "ipopt" comes wrapped in an IsolatedSolver,
// so that an abort inside MUMPS is a failed solve rather than a dead process.
std::unique_ptr<Solver> MakeSolver(const std::string& name, const SolverSettings& settings = {});
std::vector<std::string> SolverNames();

}  // namespace suspopt
