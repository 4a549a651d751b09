#include "core/opt/counting_problem.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

namespace suspopt {
namespace {

bool AllFinite(const double* values, long count) {
  for (long i = 0; i < count; ++i) {
    if (!std::isfinite(values[i])) return false;
  }
  return true;
}

}  // namespace

EvaluationCounts& EvaluationCounts::operator+=(const EvaluationCounts& o) {
  residuals += o.residuals;
  jacobians += o.jacobians;
  objectives += o.objectives;
  gradients += o.gradients;
  constraints += o.constraints;
  constraint_jacobians += o.constraint_jacobians;
  hessians += o.hessians;
  failed += o.failed;
  return *this;
}

nlohmann::json ToJson(const EvaluationCounts& c) {
  return {{"residuals", c.residuals},     {"jacobians", c.jacobians},
          {"objectives", c.objectives},   {"gradients", c.gradients},
          {"constraints", c.constraints}, {"constraint_jacobians", c.constraint_jacobians},
          {"hessians", c.hessians},       {"failed", c.failed}};
}

EvaluationCounts EvaluationCountsFromJson(const nlohmann::json& j) {
  EvaluationCounts c;
  c.residuals = j.at("residuals");
  c.jacobians = j.at("jacobians");
  c.objectives = j.at("objectives");
  c.gradients = j.at("gradients");
  c.constraints = j.at("constraints");
  c.constraint_jacobians = j.at("constraint_jacobians");
  c.hessians = j.at("hessians");
  c.failed = j.at("failed");
  return c;
}

Eigen::VectorXd ProjectIntoBounds(const Eigen::VectorXd& x, const Eigen::VectorXd& lower,
                                  const Eigen::VectorXd& upper) {
  return x.cwiseMax(lower).cwiseMin(upper);
}

CountingProblem::CountingProblem(const Problem& inner, Eigen::VectorXd start,
                                 const SolveLimits& limits)
    : inner_(inner),
      start_(std::move(start)),
      limits_(limits),
      residual_rows_(inner.residual_count()),
      constraint_rows_(inner.constraint_count()) {}

bool CountingProblem::Residuals(const double* x, double* residuals, double* jacobian) const {
  ++residuals_;
  if (jacobian != nullptr) ++jacobians_;
  const int m = residual_rows_, n = parameter_count();
  const bool ok = inner_.Residuals(x, residuals, jacobian) && AllFinite(residuals, m) &&
                  (jacobian == nullptr || AllFinite(jacobian, static_cast<long>(m) * n));
  if (!ok) {
    ++failed_;
    return false;
  }
  if (limits_.record_history) {
    double cost = 0.0;
    for (int i = 0; i < m; ++i) cost += residuals[i] * residuals[i];
    Record(x, 0.5 * cost);
  }
  return true;
}

bool CountingProblem::Objective(const double* x, double* value, double* gradient) const {
  ++objectives_;
  if (gradient != nullptr) ++gradients_;
  const bool ok = inner_.Objective(x, value, gradient) && std::isfinite(*value) &&
                  (gradient == nullptr || AllFinite(gradient, parameter_count()));
  if (!ok) {
    ++failed_;
    return false;
  }
  if (limits_.record_history) Record(x, *value);
  return true;
}

bool CountingProblem::Constraints(const double* x, double* values, double* jacobian) const {
  ++constraints_;
  if (jacobian != nullptr) ++constraint_jacobians_;
  const int m = constraint_rows_, n = parameter_count();
  const bool ok = inner_.Constraints(x, values, jacobian) && AllFinite(values, m) &&
                  (jacobian == nullptr || AllFinite(jacobian, static_cast<long>(m) * n));
  if (!ok) ++failed_;
  return ok;
}

bool CountingProblem::LagrangianHessian(const double* x, double objective_factor,
                                        const double* multipliers, double* hessian) const {
  ++hessians_;
  const long n = parameter_count();
  const bool ok = inner_.LagrangianHessian(x, objective_factor, multipliers, hessian) &&
                  AllFinite(hessian, n * n);
  if (!ok) ++failed_;
  return ok;
}

EvaluationCounts CountingProblem::counts() const {
  EvaluationCounts c;
  c.residuals = residuals_;
  c.jacobians = jacobians_;
  c.objectives = objectives_;
  c.gradients = gradients_;
  c.constraints = constraints_;
  c.constraint_jacobians = constraint_jacobians_;
  c.hessians = hessians_;
  c.failed = failed_;
  return c;
}

bool CountingProblem::budget_exhausted() const {
  return limits_.max_evaluations > 0 && residuals_ + objectives_ >= limits_.max_evaluations;
}

std::vector<HistoryPoint> CountingProblem::history() const {
  const std::lock_guard<std::mutex> lock(history_mutex_);
  return history_;
}

void CountingProblem::Record(const double* x, double cost) const {
  const int evaluation = residuals_ + objectives_;
  {
    const std::lock_guard<std::mutex> lock(history_mutex_);
    if (!history_.empty() && cost >= history_.back().best_cost) return;
  }
  // Feasibility through the inner problem: the history's own evaluations are not the solver's.
  const Eigen::VectorXd point = Eigen::Map<const Eigen::VectorXd>(x, parameter_count());
  if (ConstraintViolation(inner_, point) > kFeasibilityTolerance) return;
  const std::lock_guard<std::mutex> lock(history_mutex_);
  if (!history_.empty() && cost >= history_.back().best_cost) return;
  // Thinned: a point within kHistoryResolution of the one before the last replaces the last, so
  // the history stays O(log evaluations) long and any test is passed at most 5 % later than it was.
  const std::size_t size = history_.size();
  if (size >= 2 && evaluation <= (1.0 + kHistoryResolution) * history_[size - 2].evaluation) {
    history_.back() = {evaluation, cost};
  } else {
    history_.push_back({evaluation, cost});
  }
}

}  // namespace suspopt
