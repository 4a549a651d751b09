#include "core/opt/problem.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace suspopt {

bool Problem::Residuals(const double* /*x*/, double* /*residuals*/, double* /*jacobian*/) const {
  throw std::logic_error("problem '" + name() +
                         "' overrides none of Residuals, Objective and Objectives");
}

bool Problem::Objective(const double* x, double* value, double* gradient) const {
  const int m = residual_count();
  const int n = parameter_count();
  if (m == 0) {
    if (objective_count() != 1) return false;  // a vector objective has no one value
    return Residuals(x, nullptr, nullptr);     // which says what is missing
  }
  // NaN-filled: an entry the residuals leave unwritten makes the value NaN (a failed
  // evaluation), not whatever the memory held.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Eigen::VectorXd r = Eigen::VectorXd::Constant(m, nan);
  if (const SparsityPattern* pattern = residual_sparsity(); pattern != nullptr) {
    std::vector<double> values(gradient != nullptr ? pattern->nonzeros() : 0, nan);
    if (!SparseResiduals(x, r.data(), gradient != nullptr ? values.data() : nullptr)) return false;
    *value = 0.5 * r.squaredNorm();
    if (gradient != nullptr) {
      Eigen::Map<Eigen::VectorXd> g(gradient, n);
      g.setZero();
      pattern->AddTransposeTimes(values.data(), r.data(), gradient);
    }
    return true;
  }
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> jacobian;
  if (gradient != nullptr) jacobian.setConstant(m, n, nan);
  if (!Residuals(x, r.data(), gradient != nullptr ? jacobian.data() : nullptr)) return false;
  *value = 0.5 * r.squaredNorm();
  if (gradient != nullptr) Eigen::Map<Eigen::VectorXd>(gradient, n) = jacobian.transpose() * r;
  return true;
}

bool Problem::SparseResiduals(const double* /*x*/, double* /*residuals*/,
                              double* /*jacobian_values*/) const {
  throw std::logic_error("problem '" + name() +
                         "' states no residual sparsity but was asked for sparse residuals");
}

bool Problem::SparseLagrangianHessian(const double* /*x*/, double /*objective_factor*/,
                                      const double* /*multipliers*/, double* /*values*/) const {
  throw std::logic_error("problem '" + name() +
                         "' states no Hessian sparsity but was asked for a sparse Hessian");
}

bool Problem::Objectives(const double* x, double* values) const {
  if (objective_count() != 1) {
    throw std::logic_error("problem '" + name() + "' has " + std::to_string(objective_count()) +
                           " objectives but does not override Objectives");
  }
  return Objective(x, values, nullptr);
}

Eigen::VectorXd Problem::lower_bounds() const {
  return Eigen::VectorXd::Constant(parameter_count(), -std::numeric_limits<double>::infinity());
}

Eigen::VectorXd Problem::upper_bounds() const {
  return Eigen::VectorXd::Constant(parameter_count(), std::numeric_limits<double>::infinity());
}

bool Problem::Constraints(const double* /*x*/, double* /*values*/, double* /*jacobian*/) const {
  return constraint_count() == 0;
}

bool Problem::has_bounds() const {
  return lower_bounds().array().isFinite().any() || upper_bounds().array().isFinite().any();
}

double ConstraintViolation(const Problem& problem, const Eigen::VectorXd& x) {
  double violation = 0.0;
  const Eigen::VectorXd lower = problem.lower_bounds();
  const Eigen::VectorXd upper = problem.upper_bounds();
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    violation = std::max({violation, lower[i] - x[i], x[i] - upper[i]});
  }
  if (problem.constraint_count() > 0) {
    Eigen::VectorXd c(problem.constraint_count());
    if (!problem.Constraints(x.data(), c.data(), nullptr)) {
      return std::numeric_limits<double>::infinity();
    }
    const Eigen::VectorXd cl = problem.constraint_lower();
    const Eigen::VectorXd cu = problem.constraint_upper();
    for (Eigen::Index i = 0; i < c.size(); ++i) {
      violation = std::max({violation, cl[i] - c[i], c[i] - cu[i]});
    }
  }
  return violation;
}

}  // namespace suspopt
