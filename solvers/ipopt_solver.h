// Ipopt (interior point) for problems with bounds and linear or nonlinear constraints.
#pragma once

#include <memory>

#include "core/opt/solver.h"
#include "solvers/solver_registry.h"

namespace suspopt {

// What Ipopt uses for the Hessian of the Lagrangian.
enum class IpoptHessian {
  // The problem's exact Hessian where it gives one, else Gauss–Newton for least squares with exact
  // Jacobians, else L-BFGS.
  kBest,
  // Gauss–Newton for least squares with exact Jacobians (JᵀJ of ½‖r‖², constraint curvature left
  // out), else the problem's exact Hessian where it gives one, else L-BFGS.
  kGaussNewton,
  kLimitedMemory,  // L-BFGS always
};

// Where one solve's Hessian comes from, as IpoptHessian resolves for a problem.
enum class HessianSource { kExact, kGaussNewton, kLimitedMemory };

std::string ToString(IpoptHessian hessian);
std::string ToString(HessianSource source);  // "exact", "gauss-newton", "limited-memory"

struct IpoptOptions {
  int max_iterations = 500;
  double tolerance = 1e-10;
  double constraint_tolerance = 1e-9;
  IpoptHessian hessian = IpoptHessian::kBest;
};

// Solves with Ipopt 3.11 + MUMPS, exact first derivatives, and the Hessian options.hessian says.
// A least-squares problem's residuals and Jacobian are evaluated once per iterate and shared by
// the objective, its gradient and the Gauss–Newton Hessian.
// MUMPS is not thread-safe: every solve in the process is serialised by a mutex. ipopt.opt files
// are ignored. Exceptions inside Ipopt and its error returns become a failed status. Declines
// problems without exact derivatives.
class IpoptSolver final : public Solver {
 public:
  // `name` names the configuration in records ("ipopt", "ipopt-gn", ...).
  explicit IpoptSolver(IpoptOptions options = {}, std::string name = "ipopt");
  ~IpoptSolver() override;
  std::string name() const override { return name_; }
  // Where the Hessian of a solve of `problem` comes from (Gauss–Newton for sparse least squares
  // unless L-BFGS is asked for).
  HessianSource HessianFor(const Problem& problem) const;
  std::string Unsupported(const Problem& problem) const override;
  bool handles_constraints() const override { return true; }
  // A least-squares problem with a residual_sparsity() is solved sparsely: the gradient Jᵀr from
  // the sparse values and, unless L-BFGS is asked for, the Gauss–Newton Hessian JᵀJ as sparse
  // triplets (its lower triangle: each residual's pairs of columns), for MUMPS.
  bool uses_residual_sparsity() const override { return true; }
  // A problem with an exact Hessian and a hessian_sparsity() gives it as those triplets.
  bool uses_hessian_sparsity() const override { return true; }
  nlohmann::json options() const override;

 private:
  void Minimize(const CountingProblem& problem, const SolveLimits& limits,
                SolverSummary* summary) const override;

  struct Application;  // the configured IpoptApplication, made once: creating one costs ~20 ms
  IpoptOptions options_;
  std::string name_;
  std::unique_ptr<Application> application_;
};

// Registers "ipopt" (the problem's exact Hessian where it gives one, else Gauss–Newton for least
// squares, else L-BFGS; for the whole mechanism Gauss–Newton at tolerance 1e-8), "ipopt-gn"
// (Gauss–Newton) and "ipopt-lbfgs" (L-BFGS), each solve in a child process unless
// SolverSettings::isolate_ipopt is false.
void RegisterIpoptSolvers(SolverRegistry& registry);

}  // namespace suspopt
