// Ceres Levenberg–Marquardt for least-squares problems, with bounds.
#pragma once

#include <limits>

#include "core/opt/solver.h"
#include "solvers/solver_registry.h"

namespace suspopt {

// Tolerances at machine epsilon, as Ceres' own NIST example: stop only when nothing changes.
struct CeresOptions {
  int max_iterations = 1000;
  double function_tolerance = std::numeric_limits<double>::epsilon();
  double gradient_tolerance = std::numeric_limits<double>::epsilon();
  double parameter_tolerance = std::numeric_limits<double>::epsilon();
  // Ceres' non-monotonic steps: a step may raise the cost for a while. Off for the whole-mechanism
  // fits: with hold_active_bounds they reach the same optima, the paper's design solve in 24
  // iterations instead of 20 but the noisy identification fits about four times faster.
  bool nonmonotonic_steps = false;
  // With bounds, Ceres follows each step with a line search along its projection; its default
  // cubic interpolation evaluates the Jacobian at every trial point. True: quadratic
  // interpolation of the costs only (measured on the paper's whole-mechanism solve: the same
  // optimum with 26 Jacobian evaluations instead of 47).
  bool cost_only_line_search = false;
  // Ceres keeps a step inside the bounds by projecting it. At a solution on a bound the projected
  // step falls short of the one its model predicted, the trust region shrinks by a third at every
  // step, and the solve crawls to a stop by parameter tolerance short of the optimum (the paper's
  // whole-mechanism solve: 40 of 85 steps, ending 10 % above the optimum with a projected gradient
  // of 6.75). True: the solve runs in rounds. A round ends once the same parameters have sat on
  // their bounds for kStallSteps successful steps; the next round holds them there and solves for
  // the others. A held parameter whose gradient points into the box is released and the round
  // repeated. After kMaxRounds rounds, one more round with plain bounds ends the solve.
  bool hold_active_bounds = true;
};

// Minimises ½‖r(x)‖² with Ceres' Levenberg–Marquardt (dense QR) using the problem's exact
// Jacobian; finite parameter bounds become Ceres bounds. Declines problems without residuals,
// without exact derivatives or with general constraints.
class CeresSolver final : public Solver {
 public:
  static constexpr int kStallSteps = 3;
  static constexpr int kMaxRounds = 8;

  explicit CeresSolver(CeresOptions options = {}) : options_(options) {}
  std::string name() const override { return "ceres"; }
  std::string Unsupported(const Problem& problem) const override;
  bool handles_constraints() const override { return false; }
  // A problem with a residual_sparsity() is solved sparsely: a parameter block per parameter, a
  // residual block per residual reading the columns of its row, one evaluation of the whole
  // problem per Ceres evaluation (an EvaluationCallback), and sparse normal Cholesky
  // (SuiteSparse) for the steps; the rounds of hold_active_bounds hold a parameter by making its
  // block constant.
  bool uses_residual_sparsity() const override { return true; }
  nlohmann::json options() const override;

 private:
  void Minimize(const CountingProblem& problem, const SolveLimits& limits,
                SolverSummary* summary) const override;

  CeresOptions options_;
};

// Levenberg–Marquardt with bounds, tolerances 1e-10, the bounds' line search on costs only and
// the active bounds held: the preset of the whole-mechanism problems (iterations: 1000 unless
// settings say otherwise).
CeresOptions WholeMechanismCeresOptions(const SolverSettings& settings = {});

// Registers "ceres": general use (tolerances at machine epsilon) and the whole-mechanism preset.
void RegisterCeresSolvers(SolverRegistry& registry);

}  // namespace suspopt
