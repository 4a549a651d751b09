// The problem as one solve sees it: evaluations counted, the start projected into the bounds,
// a failed evaluation meaning the same for every solver, an optional evaluation budget, and the
// Problem contract checked on every evaluation.
#pragma once

#include <Eigen/Core>
#include <atomic>
#include <mutex>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <utility>
#include <vector>

#include "core/opt/problem.h"

namespace suspopt {

// Calls to a problem during one solve. A call counts once whatever it returns; `failed` counts
// the calls among them that failed (false, or a non-finite output).
struct EvaluationCounts {
  int residuals = 0;             // Residuals calls (with or without the Jacobian)
  int jacobians = 0;             // of which with the Jacobian
  int objectives = 0;            // Objective calls (with or without the gradient)
  int gradients = 0;             // of which with the gradient
  int constraints = 0;           // Constraints calls (with or without their Jacobian)
  int constraint_jacobians = 0;  // of which with the Jacobian
  int hessians = 0;              // LagrangianHessian calls
  int failed = 0;

  // Evaluations of the objective: residual vectors and objective values. What an evaluation
  // budget and the data profiles count; one call is one evaluation whether or not it also gives
  // derivatives (FitBenchmarking and Moré–Wild count the same way).
  int function_evaluations() const { return residuals + objectives; }
  // Evaluations with derivatives of the objective: Jacobians and gradients.
  int derivative_evaluations() const { return jacobians + gradients; }
  // Every call to the problem, once whatever derivatives it also asked for (the Jacobians,
  // gradients and constraint Jacobians are among these).
  long long problem_calls() const {
    return static_cast<long long>(residuals) + objectives + constraints;
  }

  EvaluationCounts& operator+=(const EvaluationCounts& other);
  friend bool operator==(const EvaluationCounts&, const EvaluationCounts&) = default;
};

nlohmann::json ToJson(const EvaluationCounts& counts);
// Throws nlohmann::json exceptions on a malformed record.
EvaluationCounts EvaluationCountsFromJson(const nlohmann::json& json);

// What a solve may spend and record.
struct SolveLimits {
  // Function evaluations (EvaluationCounts::function_evaluations) the solve may use; 0: no
  // budget. Every adapter stops at its first check after the budget is spent (a few evaluations
  // of one iteration may pass it), and the record says kIterationLimit.
  int max_evaluations = 0;
  // Record the best feasible objective value after each function evaluation that improved it
  // (for data profiles), thinned to points whose evaluation or derivative counts lie 5 % apart
  // (exact below 20): the first evaluation at which a cost was reached is then known to 5 % in
  // either count and in any positive combination of them. Costs one constraint
  // evaluation per improving function evaluation on constrained problems.
  bool record_history = false;
  // Evaluate the KKT error at the result (SolverSummary::gradient_norm): one more gradient (and
  // constraint Jacobian) evaluation by the protocol, outside the counts, which only a study needs.
  bool record_gradient_norm = false;
};

// A point of a solve's history: after `evaluation` function evaluations (and
// `derivative_evaluations` Jacobian or gradient evaluations), the best objective value among the
// feasible points evaluated so far (bounds and constraints within kFeasibilityTolerance).
struct HistoryPoint {
  int evaluation = 0;
  double best_cost = 0.0;
  int derivative_evaluations = 0;
  friend bool operator==(const HistoryPoint&, const HistoryPoint&) = default;
};

// Decorator over `inner` for one solve (Solver::Solve makes it; adapters see only this). start()
// is `start` (the inner start projected into the bounds); every evaluation is forwarded and
// counted. An evaluation that returns true with a non-finite value or derivative is turned into
// a failed one (false), so NaN means "outside the domain" to every solver. One that returns true
// without writing every entry it was asked for (a problem whose sizes disagree with what it
// writes) fails too, and contract_violation() says which; Solver::Solve reports it as the solve's
// failure; so is an evaluation that throws. Sizes and bounds are the inner problem's, read once.
// Safe to evaluate from several threads at once when the inner problem is (its thread_safety()).
class CountingProblem final : public Problem {
 public:
  static constexpr double kFeasibilityTolerance = 1e-6;
  static constexpr double kHistoryResolution = 0.05;

  CountingProblem(const Problem& inner, Eigen::VectorXd start, const SolveLimits& limits);

  const Problem& inner() const { return inner_; }

  std::string name() const override { return inner_.name(); }
  int parameter_count() const override { return parameters_; }
  Eigen::VectorXd start() const override { return start_; }
  int residual_count() const override { return residual_rows_; }
  bool Residuals(const double* x, double* residuals, double* jacobian) const override;
  const SparsityPattern* residual_sparsity() const override { return sparsity_; }
  // Counted as Residuals (a Jacobian when `jacobian_values` is not null), checked the same way.
  bool SparseResiduals(const double* x, double* residuals, double* jacobian_values) const override;
  bool Objective(const double* x, double* value, double* gradient) const override;
  bool has_derivatives() const override { return inner_.has_derivatives(); }
  Eigen::VectorXd lower_bounds() const override { return lower_; }
  Eigen::VectorXd upper_bounds() const override { return upper_; }
  int constraint_count() const override { return constraint_rows_; }
  Eigen::VectorXd constraint_lower() const override { return constraint_lower_; }
  Eigen::VectorXd constraint_upper() const override { return constraint_upper_; }
  bool Constraints(const double* x, double* values, double* jacobian) const override;
  bool constraint_is_linear(int i) const override { return inner_.constraint_is_linear(i); }
  bool has_hessian() const override { return inner_.has_hessian(); }
  bool LagrangianHessian(const double* x, double objective_factor, const double* multipliers,
                         double* hessian) const override;
  const SparsityPattern* hessian_sparsity() const override { return hessian_sparsity_; }
  // Counted as LagrangianHessian, checked the same way.
  bool SparseLagrangianHessian(const double* x, double objective_factor, const double* multipliers,
                               double* values) const override;
  const LinearizedForm* linearized_form() const override { return inner_.linearized_form(); }
  ThreadSafety thread_safety() const override { return inner_.thread_safety(); }

  // The bounds without a copy.
  const Eigen::VectorXd& lower() const { return lower_; }
  const Eigen::VectorXd& upper() const { return upper_; }

  // Empty, or the first evaluation that returned true without writing all it was asked for.
  std::string contract_violation() const;

  EvaluationCounts counts() const;
  // True once the function evaluations reached limits.max_evaluations (never without a budget),
  // or once an interrupt is requested (core/common/interrupt.h): every solver stops at its first
  // check, and every evaluation after the request fails without calling the problem.
  bool budget_exhausted() const;
  int max_evaluations() const { return limits_.max_evaluations; }
  std::vector<HistoryPoint> history() const;

 private:
  void Record(const double* x, double cost) const;
  // Whether an interrupt is requested; counts the evaluation it refuses as failed.
  bool Interrupted() const;
  // The evaluation's result; false, with the exception recorded as the violation, when it throws
  // (an exception must not cross a solver library's callback).
  template <class Evaluation>
  bool Guarded(const char* method, const Evaluation& evaluation) const;
  void Violation(const std::string& what) const;
  bool AllWritten(const char* method, const char* output, const double* values, long count) const;

  const Problem& inner_;  // the solve's: Solver::Solve holds both for the call
  const Eigen::VectorXd start_;
  const SolveLimits limits_;
  const int parameters_;
  const int residual_rows_;
  const int constraint_rows_;
  // The inner problem's (Solver::Solve checks it against the sizes first); null when it states
  // none.
  const SparsityPattern* const sparsity_;
  const SparsityPattern* const hessian_sparsity_;
  const Eigen::VectorXd lower_, upper_, constraint_lower_, constraint_upper_;
  mutable std::mutex violation_mutex_;
  mutable std::string violation_;
  mutable std::atomic<int> residuals_{0}, jacobians_{0}, objectives_{0}, gradients_{0},
      constraints_{0}, constraint_jacobians_{0}, hessians_{0}, failed_{0};
  mutable std::mutex history_mutex_;
  mutable std::vector<HistoryPoint> history_;
};

// x clipped into [lower, upper] (a bound of ±infinity clips nothing).
Eigen::VectorXd ProjectIntoBounds(const Eigen::VectorXd& x, const Eigen::VectorXd& lower,
                                  const Eigen::VectorXd& upper);

}  // namespace suspopt
