#include "problems/joint_fit_problem.h"

#include <cmath>
#include <limits>
#include <unsupported/Eigen/AutoDiff>

#include "core/common/error.h"
#include "core/common/internal/dense_decompositions.h"

namespace suspopt {
namespace {

// The geometric residual |M − c| − l, templated for automatic differentiation.
template <typename T>
T GeometricResidual(const Eigen::Matrix<T, 3, 1>& joint, const T& length, const Vec3& point) {
  return (point.cast<T>() - joint).norm() - length;
}

// An orthonormal basis of the complement of the columns of `frozen` (orthonormal, 3 × f).
Eigen::Matrix3Xd Complement(const Eigen::Matrix3Xd& frozen) {
  if (frozen.cols() == 0) return Mat3::Identity();
  const Mat3 projector = Mat3::Identity() - frozen * frozen.transpose();
  return JacobiSvd(projector, Eigen::ComputeFullU).u.leftCols(3 - frozen.cols());
}

}  // namespace

void LinearizedSphereSystem(const std::vector<Eigen::Matrix3Xd>& trajectories,
                            Eigen::MatrixX3d* rows, Eigen::VectorXd* rhs) {
  Eigen::Index count = 0;
  for (const auto& t : trajectories) count += t.cols() - 1;
  rows->resize(count, 3);
  rhs->resize(count);
  Eigen::Index row = 0;
  for (const auto& t : trajectories) {
    const Vec3 first = t.col(0);
    for (Eigen::Index k = 1; k < t.cols(); ++k, ++row) {
      rows->row(row) = (t.col(k) - first).transpose();
      (*rhs)(row) = -(t.col(k).squaredNorm() - first.squaredNorm());
    }
  }
}

Vec3 RevoluteAxisOfCircles(const std::vector<Eigen::Matrix3Xd>& trajectories) {
  Eigen::MatrixX3d rows;
  Eigen::VectorXd unused;
  LinearizedSphereSystem(trajectories, &rows, &unused);
  const Vec3 normal = JacobiSvd(rows, Eigen::ComputeFullV).v.col(2);
  if (std::abs(normal.x()) < 0.1) return normal;
  // Eq. 22: [ΔY ΔZ] (r1, r2)ᵀ = −ΔX; the normal is (1, r1, r2) (eq. 20–21, director cosines).
  const Eigen::Vector2d r = MinimumNormLeastSquares(rows.rightCols<2>(), -rows.col(0));
  return Vec3(1.0, r.x(), r.y()).normalized();
}

JointFitProblem::JointFitProblem(JointFitSpec spec) : spec_(std::move(spec)) {
  if (!(spec_.max_move_mm > 0.0)) {
    throw InputError("joint " + spec_.joint_id +
                     ": the bound on the joint's move must be positive");
  }
  if (spec_.trajectories.empty()) {
    throw InputError("joint " + spec_.joint_id + ": no carrier point trajectory to fit");
  }
  for (std::size_t j = 0; j < spec_.trajectories.size(); ++j) {
    const Eigen::Matrix3Xd& t = spec_.trajectories[j];
    if (t.cols() < 4) {
      throw InputError("joint " + spec_.joint_id +
                       ": a sphere fit needs at least 4 positions, got " +
                       std::to_string(t.cols()));
    }
    if (!t.allFinite()) throw InputError("joint " + spec_.joint_id + ": non-finite trajectory");
    const Vec3 extent = t.rowwise().maxCoeff() - t.rowwise().minCoeff();
    if (extent.maxCoeff() < 1e-6) {
      throw InputError("joint " + spec_.joint_id + ": the trajectory of carrier point '" +
                       spec_.carrier_points[j] + "' does not move");
    }
    residual_count_ += static_cast<int>(t.cols());
  }
  Eigen::MatrixX3d rows;
  Eigen::VectorXd rhs;
  LinearizedSphereSystem(spec_.trajectories, &rows, &rhs);
  singular_values_ = JacobiSvd(rows).singular_values;

  Eigen::Matrix3Xd frozen(3, 0);
  if (spec_.revolute) revolute_axis_ = RevoluteAxisOfCircles(spec_.trajectories);
  if (spec_.guarded) {
    if (revolute_axis_) frozen = *revolute_axis_;
    // Then any direction still (numerically) undetermined in the remaining ones.
    const Eigen::Matrix3Xd remaining = Complement(frozen);
    const SingularValueDecomposition svd = JacobiSvd(rows * remaining, Eigen::ComputeFullV);
    for (Eigen::Index i = 0; i < svd.singular_values.size(); ++i) {
      if (svd.singular_values(i) < spec_.rcond * singular_values_(0)) {
        const Vec3 direction = remaining * svd.v.col(i);
        frozen.conservativeResize(3, frozen.cols() + 1);
        frozen.col(frozen.cols() - 1) = direction.normalized();
      }
    }
  }
  frozen_basis_ = frozen;
  free_basis_ = Complement(frozen);
}

Vec3 JointFitProblem::Joint(const double* x) const {
  return spec_.base_joint + free_basis_ * Eigen::Map<const Eigen::VectorXd>(x, free_dimensions());
}

Eigen::VectorXd JointFitProblem::ParametersFor(const Vec3& joint) const {
  return free_basis_.transpose() * (joint - spec_.base_joint);
}

std::vector<double> JointFitProblem::LengthsFor(const Vec3& joint) const {
  std::vector<double> lengths;
  for (const Eigen::Matrix3Xd& t : spec_.trajectories) {
    lengths.push_back((t.colwise() - joint).colwise().norm().mean());
  }
  return lengths;
}

Eigen::VectorXd JointFitProblem::start() const { return ParametersFor(spec_.base_joint); }

LinearSystem JointFitProblem::Linearized() const {
  Eigen::MatrixX3d rows;  // a_k, b_k, c_k
  Eigen::VectorXd rhs;    // L_k
  LinearizedSphereSystem(spec_.trajectories, &rows, &rhs);
  const Vec3 base = -2.0 * spec_.base_joint;  // X', Y', Z'
  return {.matrix = rows,
          .rhs = rhs - rows * base,  // eq. 12
          .basis = free_basis_,      // δ = Q η
          .rcond = spec_.rcond,
          .max_step = 2.0 * max_move_mm(),  // δ = −2 (c − c0)
          .description = "linear solve"};
}

Eigen::VectorXd JointFitProblem::ParametersForStep(const Eigen::VectorXd& step) const {
  return ParametersFor(spec_.base_joint - 0.5 * Vec3(step));  // eq. 17–18
}

bool JointFitProblem::Residuals(const double* x, double* residuals, double* jacobian) const {
  using Dual = Eigen::AutoDiffScalar<Vec3>;  // derivatives with respect to c
  const Vec3 joint = Joint(x);
  const int n = parameter_count();
  Eigen::Matrix<Dual, 3, 1> c;
  for (int a = 0; a < 3; ++a) c(a) = Dual(joint(a), 3, a);
  const Dual zero(0.0, Vec3::Zero());
  int row = 0;
  for (const Eigen::Matrix3Xd& t : spec_.trajectories) {
    // The distances |M_k − c| and their gradients; r_k = d_k − mean(d) (the best length).
    Dual mean = zero;
    for (Eigen::Index k = 0; k < t.cols(); ++k) mean += GeometricResidual<Dual>(c, zero, t.col(k));
    mean /= static_cast<double>(t.cols());
    for (Eigen::Index k = 0; k < t.cols(); ++k, ++row) {
      const Dual r = GeometricResidual<Dual>(c, mean, t.col(k));
      residuals[row] = r.value();
      if (!std::isfinite(r.value())) return false;
      if (jacobian != nullptr) {
        Eigen::Map<Eigen::RowVectorXd> out(jacobian + static_cast<std::ptrdiff_t>(row) * n, n);
        out = r.derivatives().transpose() * free_basis_;
      }
    }
  }
  return true;
}

bool JointFitProblem::LagrangianHessian(const double* x, double objective_factor,
                                        const double* /*multipliers*/, double* hessian) const {
  const Vec3 joint = Joint(x);
  Mat3 h = Mat3::Zero();
  for (const Eigen::Matrix3Xd& t : spec_.trajectories) {
    const Eigen::Matrix3Xd offsets = t.colwise() - joint;
    const Eigen::RowVectorXd distances = offsets.colwise().norm();
    if (!(distances.minCoeff() > 0.0)) return false;
    const Eigen::Matrix3Xd gradients = -(offsets.array().rowwise() / distances.array()).matrix();
    const Vec3 mean_gradient = gradients.rowwise().mean();
    const double mean_distance = distances.mean();
    for (Eigen::Index k = 0; k < t.cols(); ++k) {
      const Vec3 g = gradients.col(k) - mean_gradient;
      const Vec3 w = gradients.col(k);  // unit
      h += g * g.transpose() +
           (distances(k) - mean_distance) / distances(k) * (Mat3::Identity() - w * w.transpose());
    }
  }
  const int n = parameter_count();
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      hessian, n, n) = objective_factor * free_basis_.transpose() * h * free_basis_;
  return true;
}

double JointFitProblem::max_move_mm() const {
  return spec_.guarded ? spec_.max_move_mm : std::numeric_limits<double>::infinity();
}

Eigen::VectorXd JointFitProblem::lower_bounds() const {
  return Eigen::VectorXd::Constant(parameter_count(), -max_move_mm());
}

Eigen::VectorXd JointFitProblem::upper_bounds() const {
  return Eigen::VectorXd::Constant(parameter_count(), max_move_mm());
}

int JointFitProblem::constraint_count() const {
  return spec_.enforce_envelope && spec_.envelope.IsBounded() ? 3 : 0;
}

Eigen::VectorXd JointFitProblem::constraint_lower() const {
  return spec_.envelope.min - spec_.base_joint;
}

Eigen::VectorXd JointFitProblem::constraint_upper() const {
  return spec_.envelope.max - spec_.base_joint;
}

bool JointFitProblem::Constraints(const double* x, double* values, double* jacobian) const {
  if (constraint_count() == 0) return true;
  const Vec3 offset = Joint(x) - spec_.base_joint;  // c − c0 = Q u, linear in x
  Eigen::Map<Vec3> out(values);
  out = offset;
  if (jacobian != nullptr) {
    const int n = parameter_count();
    Eigen::Map<Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor>> out(jacobian, 3, n);
    out = free_basis_;
  }
  return true;
}

}  // namespace suspopt
