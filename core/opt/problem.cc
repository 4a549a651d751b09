#include "core/opt/problem.h"

#include <algorithm>
#include <limits>

namespace suspopt {

bool Problem::Residuals(const double* /*x*/, double* /*residuals*/, double* /*jacobian*/) const {
  return false;
}

bool Problem::Objective(const double* x, double* value, double* gradient) const {
  const int m = residual_count();
  const int n = parameter_count();
  if (m == 0) return false;
  Eigen::VectorXd r(m);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> jacobian;
  if (gradient != nullptr) jacobian.resize(m, n);
  if (!Residuals(x, r.data(), gradient != nullptr ? jacobian.data() : nullptr)) return false;
  *value = 0.5 * r.squaredNorm();
  if (gradient != nullptr) Eigen::Map<Eigen::VectorXd>(gradient, n) = jacobian.transpose() * r;
  return true;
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
