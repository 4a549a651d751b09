#include "core/opt/counting_problem.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "core/common/interrupt.h"

namespace suspopt {
namespace {

bool AllFinite(const double* values, long count) {
  for (long i = 0; i < count; ++i) {
    if (!std::isfinite(values[i])) return false;
  }
  return true;
}

// What the outputs hold before each evaluation: a signalling NaN with a payload no arithmetic
// produces, so that an entry still holding it after a successful evaluation was not written.
constexpr std::uint64_t kUnwrittenBits = 0x7ff4'0000'dead'beefULL;

void MarkUnwritten(double* values, long count) {
  std::fill(values, values + count, std::bit_cast<double>(kUnwrittenBits));
}

// The first entry still marked, or -1.
long FirstUnwritten(const double* values, long count) {
  for (long i = 0; i < count; ++i) {
    if (std::bit_cast<std::uint64_t>(values[i]) == kUnwrittenBits) return i;
  }
  return -1;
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
      parameters_(inner.parameter_count()),
      residual_rows_(inner.residual_count()),
      constraint_rows_(inner.constraint_count()),
      sparsity_(inner.residual_sparsity()),
      hessian_sparsity_(inner.hessian_sparsity()),
      lower_(inner.lower_bounds()),
      upper_(inner.upper_bounds()),
      constraint_lower_(inner.constraint_lower()),
      constraint_upper_(inner.constraint_upper()) {}

std::string CountingProblem::contract_violation() const {
  const std::lock_guard<std::mutex> lock(violation_mutex_);
  return violation_;
}

template <class Evaluation>
bool CountingProblem::Guarded(const char* method, const Evaluation& evaluation) const {
  try {
    return evaluation();
  } catch (const std::exception& e) {
    Violation(std::string(method) + " threw: " + e.what());
  } catch (...) {
    Violation(std::string(method) + " threw an exception that is not a std::exception");
  }
  return false;
}

void CountingProblem::Violation(const std::string& what) const {
  const std::lock_guard<std::mutex> lock(violation_mutex_);
  if (violation_.empty()) violation_ = "problem '" + inner_.name() + "': " + what;
}

bool CountingProblem::AllWritten(const char* method, const char* output, const double* values,
                                 long count) const {
  const long first = FirstUnwritten(values, count);
  if (first < 0) return true;
  Violation(std::string(method) + " returned true but left " + output + " entry " +
            std::to_string(first) + " of " + std::to_string(count) + " unwritten");
  return false;
}

bool CountingProblem::Residuals(const double* x, double* residuals, double* jacobian) const {
  ++residuals_;
  if (jacobian != nullptr) ++jacobians_;
  if (Interrupted()) return false;
  const long m = residual_rows_, n = parameters_;
  MarkUnwritten(residuals, m);
  if (jacobian != nullptr) MarkUnwritten(jacobian, m * n);
  const bool ok = Guarded("Residuals", [&] { return inner_.Residuals(x, residuals, jacobian); }) &&
                  AllWritten("Residuals", "residual", residuals, m) &&
                  (jacobian == nullptr || AllWritten("Residuals", "Jacobian", jacobian, m * n)) &&
                  AllFinite(residuals, m) && (jacobian == nullptr || AllFinite(jacobian, m * n));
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

bool CountingProblem::SparseResiduals(const double* x, double* residuals,
                                      double* jacobian_values) const {
  ++residuals_;
  if (jacobian_values != nullptr) ++jacobians_;
  if (Interrupted()) return false;
  if (sparsity_ == nullptr) {
    Violation("SparseResiduals asked of a problem with no sparsity pattern");
    ++failed_;
    return false;
  }
  const long m = residual_rows_, nonzeros = static_cast<long>(sparsity_->nonzeros());
  MarkUnwritten(residuals, m);
  if (jacobian_values != nullptr) MarkUnwritten(jacobian_values, nonzeros);
  const bool ok = Guarded("SparseResiduals",
                          [&] { return inner_.SparseResiduals(x, residuals, jacobian_values); }) &&
                  AllWritten("SparseResiduals", "residual", residuals, m) &&
                  (jacobian_values == nullptr ||
                   AllWritten("SparseResiduals", "Jacobian value", jacobian_values, nonzeros)) &&
                  AllFinite(residuals, m) &&
                  (jacobian_values == nullptr || AllFinite(jacobian_values, nonzeros));
  if (!ok) {
    ++failed_;
    return false;
  }
  if (limits_.record_history)
    Record(x, 0.5 * Eigen::Map<const Eigen::VectorXd>(residuals, m).squaredNorm());
  return true;
}

bool CountingProblem::Objective(const double* x, double* value, double* gradient) const {
  ++objectives_;
  if (gradient != nullptr) ++gradients_;
  if (Interrupted()) return false;
  MarkUnwritten(value, 1);
  if (gradient != nullptr) MarkUnwritten(gradient, parameters_);
  const bool ok =
      Guarded("Objective", [&] { return inner_.Objective(x, value, gradient); }) &&
      AllWritten("Objective", "value", value, 1) &&
      (gradient == nullptr || AllWritten("Objective", "gradient", gradient, parameters_)) &&
      std::isfinite(*value) && (gradient == nullptr || AllFinite(gradient, parameters_));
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
  if (Interrupted()) return false;
  const long m = constraint_rows_, n = parameters_;
  MarkUnwritten(values, m);
  if (jacobian != nullptr) MarkUnwritten(jacobian, m * n);
  const bool ok =
      Guarded("Constraints", [&] { return inner_.Constraints(x, values, jacobian); }) &&
      AllWritten("Constraints", "constraint", values, m) &&
      (jacobian == nullptr || AllWritten("Constraints", "constraint Jacobian", jacobian, m * n)) &&
      AllFinite(values, m) && (jacobian == nullptr || AllFinite(jacobian, m * n));
  if (!ok) ++failed_;
  return ok;
}

bool CountingProblem::LagrangianHessian(const double* x, double objective_factor,
                                        const double* multipliers, double* hessian) const {
  ++hessians_;
  const long n = parameters_;
  MarkUnwritten(hessian, n * n);
  const bool ok =
      Guarded(
          "LagrangianHessian",
          [&] { return inner_.LagrangianHessian(x, objective_factor, multipliers, hessian); }) &&
      AllWritten("LagrangianHessian", "Hessian", hessian, n * n) && AllFinite(hessian, n * n);
  if (!ok) ++failed_;
  return ok;
}

bool CountingProblem::SparseLagrangianHessian(const double* x, double objective_factor,
                                              const double* multipliers, double* values) const {
  ++hessians_;
  if (hessian_sparsity_ == nullptr) {
    Violation("SparseLagrangianHessian asked of a problem with no Hessian sparsity pattern");
    ++failed_;
    return false;
  }
  const long nonzeros = static_cast<long>(hessian_sparsity_->nonzeros());
  MarkUnwritten(values, nonzeros);
  const bool ok =
      Guarded("SparseLagrangianHessian",
              [&] {
                return inner_.SparseLagrangianHessian(x, objective_factor, multipliers, values);
              }) &&
      AllWritten("SparseLagrangianHessian", "Hessian value", values, nonzeros) &&
      AllFinite(values, nonzeros);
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
  return InterruptRequested() ||
         (limits_.max_evaluations > 0 && residuals_ + objectives_ >= limits_.max_evaluations);
}

bool CountingProblem::Interrupted() const {
  if (!InterruptRequested()) return false;
  ++failed_;
  return true;
}

std::vector<HistoryPoint> CountingProblem::history() const {
  const std::lock_guard<std::mutex> lock(history_mutex_);
  return history_;
}

void CountingProblem::Record(const double* x, double cost) const {
  const int evaluation = residuals_ + objectives_;
  const int derivatives = jacobians_ + gradients_;
  {
    const std::lock_guard<std::mutex> lock(history_mutex_);
    if (!history_.empty() && cost >= history_.back().best_cost) return;
  }
  // Feasibility through the inner problem: the history's own evaluations are not the solver's.
  const Eigen::VectorXd point = Eigen::Map<const Eigen::VectorXd>(x, parameters_);
  if (ConstraintViolation(inner_, point) > kFeasibilityTolerance) return;
  const std::lock_guard<std::mutex> lock(history_mutex_);
  if (!history_.empty() && cost >= history_.back().best_cost) return;
  // Thinned: a point within kHistoryResolution of the one before the last replaces the last, so
  // the history stays O(log evaluations) long and any test is passed at most 5 % later than it was.
  const std::size_t size = history_.size();
  const HistoryPoint reached{
      .evaluation = evaluation, .best_cost = cost, .derivative_evaluations = derivatives};
  const auto near = [](int count, int before) {
    return count <= (1.0 + kHistoryResolution) * before;
  };
  if (size >= 2 && near(evaluation, history_[size - 2].evaluation) &&
      near(derivatives, history_[size - 2].derivative_evaluations)) {
    history_.back() = reached;
  } else {
    history_.push_back(reached);
  }
}

}  // namespace suspopt
