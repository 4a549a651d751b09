// The solver interface and the record every solve returns (in the spirit of Ceres'
// Solver::Summary).
#pragma once

#include <Eigen/Core>
#include <limits>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "core/opt/counting_problem.h"
#include "core/opt/problem.h"

namespace suspopt {

enum class SolverStatus {
  kConverged,         // the solver's convergence test passed
  kIterationLimit,    // stopped at the iteration or evaluation limit
  kInfeasible,        // no point satisfies the constraints (as far as the solver can tell)
  kNumericalFailure,  // NaN, a failed evaluation or a breakdown of the method
  kUnsupported,       // the solver does not handle this kind of problem; nothing was run
  kFailed,            // any other failure, including an exception or crash inside the solver
};

std::string ToString(SolverStatus status);

// A complete record of one solve.
struct SolverSummary {
  std::string solver;
  std::string problem;
  SolverStatus status = SolverStatus::kFailed;
  std::string message;  // why it stopped, in the solver's words
  Eigen::VectorXd parameters;
  double initial_cost = std::numeric_limits<double>::quiet_NaN();
  double final_cost = std::numeric_limits<double>::quiet_NaN();
  double constraint_violation = 0.0;  // max violation of bounds and constraints at `parameters`
  // First-order (KKT) optimality at `parameters`, with SolveLimits::record_gradient_norm: the
  // largest component of the Lagrangian's gradient with the best-fitting multipliers of the right
  // sign (FirstOrderError, core/opt/first_order_error.h; with bounds only, the projected
  // gradient). NaN without it or without derivatives; JSON null then.
  double gradient_norm = std::numeric_limits<double>::quiet_NaN();
  // The solver's major iterations: Ceres' trust-region steps (successful or not), Ipopt's
  // interior-point iterations, 1 for the linearized least squares. -1 when the method does not
  // report them (NLopt counts evaluations only); JSON null then.
  int iterations = -1;
  // Every call the solver made to the problem, counted by the protocol (CountingProblem), not by
  // the adapter. The protocol's own evaluations (the start's and the result's cost and
  // violation) are not in it.
  EvaluationCounts evaluations;
  // With SolveLimits::record_history: the best feasible cost after each improving evaluation.
  std::vector<HistoryPoint> history;
  double wall_time_s = 0.0;

  bool converged() const { return status == SolverStatus::kConverged; }
  // One line for people: "ceres on fit:lower_arm.front: converged, cost 1.2e-12 → ..., 7
  // iterations".
  std::string BriefReport() const;
};

nlohmann::json ToJson(const SolverSummary& summary);
// The inverse of ToJson (null numbers read as NaN). Throws nlohmann::json exceptions on a
// malformed record.
SolverSummary SolverSummaryFromJson(const nlohmann::json& json);

// A solver adapter. Adapters are immutable after construction and hold their options. Every
// solve goes through one protocol, Solve; an adapter supplies only its own step, Minimize.
class Solver {
 public:
  virtual ~Solver() = default;

  // The solve protocol, the same for every adapter. Returns kUnsupported without running when
  // Unsupported(problem) gives a reason. Otherwise: projects problem.start() into the bounds
  // (every solver starts from the same point); checks a residual_sparsity() and a
  // hessian_sparsity() against the sizes
  // (kFailed with the reason); evaluates the start's cost; runs Minimize on a
  // CountingProblem, which counts every evaluation, enforces limits.max_evaluations and turns a
  // non-finite output into a failed evaluation (the solver then rejects the step where its method
  // can, and otherwise stops with kNumericalFailure); turns an exception inside the solver into
  // kFailed with its message; then evaluates the result's cost and constraint violation (a
  // result that cannot be evaluated is not converged; one that stayed at the start after every
  // step failed to evaluate, where the gradient is not small, is kNumericalFailure) and times
  // the whole. An interrupt request (core/common/interrupt.h) stops it: the evaluations after
  // it fail without calling the problem, the solver stops at its next check, and the summary is
  // kFailed "interrupted ..." without another evaluation. Never throws.
  SolverSummary Solve(const Problem& problem, const SolveLimits& limits = {}) const;

  virtual std::string name() const = 0;
  // Empty when this solver can solve `problem`; otherwise the reason it cannot (for example "the
  // linearized least squares solves chassis-joint fits only").
  virtual std::string Unsupported(const Problem& problem) const = 0;
  // True when the solver enforces general (linear or nonlinear) constraints.
  virtual bool handles_constraints() const = 0;
  // True when the solver evaluates a problem's residual_sparsity() instead of its dense Jacobian
  // (Problem::SparseResiduals): the protocol's refusal of dense derivatives too large to hold then
  // spares the residuals' Jacobian.
  virtual bool uses_residual_sparsity() const { return false; }
  // True when the solver evaluates a problem's hessian_sparsity() instead of its dense Hessian
  // (Problem::SparseLagrangianHessian): the refusal then spares the n² of the Hessian.
  virtual bool uses_hessian_sparsity() const { return false; }
  // The options in force, for reports.
  virtual nlohmann::json options() const = 0;

 protected:
  // The adapter's step: minimise `problem` from problem.start() (already in the bounds) and set
  // summary->status, message, parameters and iterations. It evaluates only through `problem`
  // and stops at its first check after problem.budget_exhausted(). An adapter that delegates to
  // other solvers (a decorator) instead passes problem.inner() and `limits` on to their Solve and
  // adds the evaluations they report to summary->evaluations (in a child process the counting
  // problem sees nothing). May throw; the protocol records it.
  virtual void Minimize(const CountingProblem& problem, const SolveLimits& limits,
                        SolverSummary* summary) const = 0;

 private:
  // Why this solver does not run `problem` (several objectives, dense derivatives too large,
  // Unsupported's reason); empty when it does.
  std::string Refusal(const Problem& problem) const;
  // Minimize, with an exception or a broken contract of the problem turned into kFailed, and the
  // evaluations and history added to *summary.
  void GuardedMinimize(const CountingProblem& counted, const SolveLimits& limits,
                       SolverSummary* summary) const;
};

}  // namespace suspopt
