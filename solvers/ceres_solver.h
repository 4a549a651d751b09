// Ceres Levenberg–Marquardt for least-squares problems, with bounds.
#pragma once

#include <limits>

#include "core/solver.h"

namespace suspopt {

// Tolerances at machine epsilon, as Ceres' own NIST example: stop only when nothing changes.
struct CeresOptions {
  int max_iterations = 1000;
  double function_tolerance = std::numeric_limits<double>::epsilon();
  double gradient_tolerance = std::numeric_limits<double>::epsilon();
  double parameter_tolerance = std::numeric_limits<double>::epsilon();
  // Ceres' non-monotonic steps: a step may raise the cost for a while. Measured to get the
  // identification fits of the whole-mechanism problems out of the narrow valleys along their
  // bounds, where monotonic LM crawls for hundreds of iterations.
  bool nonmonotonic_steps = false;
  // With bounds, Ceres follows each step with a line search along its projection; its default
  // cubic interpolation evaluates the Jacobian at every trial point. True: quadratic
  // interpolation of the costs only (measured on the paper's whole-mechanism solve: the same 85
  // iterations and final cost with 84 Jacobian evaluations instead of 249).
  bool cost_only_line_search = false;
};

// Minimises ½‖r(x)‖² with Ceres' Levenberg–Marquardt (dense QR) using the problem's exact
// Jacobian; finite parameter bounds become Ceres bounds. Declines problems without residuals,
// without exact derivatives or with general constraints.
class CeresSolver final : public Solver {
 public:
  explicit CeresSolver(CeresOptions options = {}) : options_(options) {}
  std::string name() const override { return "ceres"; }
  std::string Unsupported(const Problem& problem) const override;
  bool handles_constraints() const override { return false; }
  nlohmann::json options() const override;

 private:
  void Minimize(const CountingProblem& problem, const SolveLimits& limits,
                SolverSummary* summary) const override;

  CeresOptions options_;
};

}  // namespace suspopt
