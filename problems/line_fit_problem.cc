#include "problems/line_fit_problem.h"

#include <limits>

#include "core/common/error.h"
#include "core/common/internal/dense_decompositions.h"

namespace suspopt {

LineFitProblem::LineFitProblem(LineFitSpec spec) : spec_(std::move(spec)) {
  const std::size_t n = spec_.points.size();
  if (n < 2 || spec_.normals1.size() != n || spec_.normals2.size() != n) {
    throw InputError("fit of " + spec_.joint_id + ": needs the axis at 2 or more poses");
  }
  rows_.resize(static_cast<Eigen::Index>(2 * n), 3);
  rhs_.resize(static_cast<Eigen::Index>(2 * n));
  for (std::size_t i = 0; i < n; ++i) {
    const auto r = static_cast<Eigen::Index>(2 * i);
    rows_.row(r) = spec_.normals1[i].transpose();
    rows_.row(r + 1) = spec_.normals2[i].transpose();
    rhs_(r) = spec_.normals1[i].dot(spec_.points[i] - spec_.base_joint);
    rhs_(r + 1) = spec_.normals2[i].dot(spec_.points[i] - spec_.base_joint);
  }
  singular_values_ = JacobiSvd(rows_).singular_values;
  if (!(singular_values_(2) > 1e-9 * singular_values_(0))) {
    throw InputError("fit of " + spec_.joint_id +
                     ": the strut axis does not turn over the travel, so the top mount is "
                     "undetermined along it");
  }
}

bool LineFitProblem::Residuals(const double* x, double* residuals, double* jacobian) const {
  const Eigen::Map<const Eigen::Vector3d> u(x);
  if (!u.allFinite()) return false;
  Eigen::Map<Eigen::VectorXd>(residuals, rows_.rows()) = rows_ * u - rhs_;
  if (jacobian != nullptr) {
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>(jacobian, rows_.rows(),
                                                                          3) = rows_;
  }
  return true;
}

Eigen::VectorXd LineFitProblem::lower_bounds() const {
  if (!spec_.enforce_envelope) {
    return Eigen::VectorXd::Constant(3, -std::numeric_limits<double>::infinity());
  }
  return spec_.envelope.min - spec_.base_joint;
}

Eigen::VectorXd LineFitProblem::upper_bounds() const {
  if (!spec_.enforce_envelope) {
    return Eigen::VectorXd::Constant(3, std::numeric_limits<double>::infinity());
  }
  return spec_.envelope.max - spec_.base_joint;
}

bool LineFitProblem::LagrangianHessian(const double* /*x*/, double objective_factor,
                                       const double* /*multipliers*/, double* hessian) const {
  Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> h(hessian);
  h = objective_factor * (rows_.transpose() * rows_);
  return true;
}

LinearSystem LineFitProblem::Linearized() const {
  return {.matrix = rows_,
          .rhs = rhs_,
          .basis = Eigen::Matrix3d::Identity(),
          .rcond = 3.0 * std::numeric_limits<double>::epsilon(),  // Eigen's JacobiSVD default
          .max_step = std::numeric_limits<double>::infinity(),
          .description = "linear least squares for the point closest to the strut axis lines"};
}

}  // namespace suspopt
