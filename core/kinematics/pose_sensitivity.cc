#include "core/kinematics/pose_sensitivity.h"

#include <Eigen/LU>
#include <unsupported/Eigen/AutoDiff>

#include "core/kinematics/carrier_frame.h"
#include "core/kinematics/constraint_equations.h"

namespace suspopt {

namespace {

// The unit normals of a strut axis at design as functions of its top mount T (Mechanism's rule:
// n1 = unit(u × e_k), e_k the coordinate axis least aligned with u = unit(T − P), n2 = u × n1),
// and their derivatives with respect to T.
struct StrutNormals {
  Eigen::Matrix3d d_n1;  // ∂n1/∂T
  Eigen::Matrix3d d_n2;
};
StrutNormals StrutNormalDerivatives(const Vec3& top, const Vec3& point) {
  using Scalar = Eigen::AutoDiffScalar<Eigen::Vector3d>;
  using V = Eigen::Matrix<Scalar, 3, 1>;
  V t;
  for (int k = 0; k < 3; ++k) t(k) = Scalar(top(k), 3, k);
  const V d = t - point.cast<Scalar>();
  Eigen::Index least = 0;
  (top - point).cwiseAbs().minCoeff(&least);
  const V u = d / sqrt(d.squaredNorm());
  const V c = u.cross(Vec3::Unit(least).cast<Scalar>());
  const V n1 = c / sqrt(c.squaredNorm());
  const V n2 = u.cross(n1);
  StrutNormals out;
  for (int k = 0; k < 3; ++k) {
    out.d_n1.row(k) = n1(k).derivatives().transpose();
    out.d_n2.row(k) = n2(k).derivatives().transpose();
  }
  return out;
}

}  // namespace

namespace {

// ∂F/∂c of constraint row `c` at `pose`: a length defined at design moves with its joint; a strut
// axis defined at design through its top mount turns with it.
Vec3 RowDerivative(const Mechanism& mechanism, const PositionConstraint& c, const CarrierPose& pose,
                   double rack_mm, bool first_strut_row) {
  const Vec3 m = PointFromTriad(pose, c.triad);
  const Vec3 m0 = mechanism.carrier_points()[static_cast<std::size_t>(c.carrier_point)].position;
  const Vec3 chassis = c.chassis + rack_mm * c.rack_direction;
  if (c.kind == PositionConstraint::Kind::kDistance) {
    const Vec3 d = m - chassis;
    const double l = c.length;
    return -d / l + (d.squaredNorm() + l * l) / (2.0 * l * l) * (m0 - c.chassis) / l;
  }
  // F = n · (T − M) with n = R n₀(T): R maps design directions to the pose (through the triad
  // coordinates).
  const Vec3 n = PointFromTriad(pose, c.normal_triad) - pose.gs;
  const StrutNormals normals = StrutNormalDerivatives(c.chassis, m0);
  const Eigen::Matrix3d& d_n0 = first_strut_row ? normals.d_n1 : normals.d_n2;
  Eigen::Matrix3d d_n;
  for (int k = 0; k < 3; ++k) {
    const Vec3 triad =
        TriadCoordinates(mechanism.design_pose(), mechanism.design_pose().gs + d_n0.col(k));
    d_n.col(k) = PointFromTriad(pose, triad) - pose.gs;
  }
  return n + d_n.transpose() * (chassis - m);
}

// ∂F/∂c for all joints: 8 × 3 joints.
Eigen::Matrix<double, kUnknowns, Eigen::Dynamic> ConstraintJointDerivatives(
    const Mechanism& mechanism, const CarrierPose& pose, double rack_mm) {
  const int joints = static_cast<int>(mechanism.chassis_joints().size());
  Eigen::Matrix<double, kUnknowns, Eigen::Dynamic> d_f =
      Eigen::Matrix<double, kUnknowns, Eigen::Dynamic>::Zero(kUnknowns, 3 * joints);
  int row = 3;
  int previous_joint = -1;
  for (const PositionConstraint& c : mechanism.constraints()) {
    // A strut's two rows are consecutive, the first with the first normal.
    const bool first_strut_row = c.chassis_joint != previous_joint;
    d_f.block<1, 3>(row, 3 * c.chassis_joint) =
        RowDerivative(mechanism, c, pose, rack_mm, first_strut_row).transpose();
    previous_joint = c.kind == PositionConstraint::Kind::kPointOnLine ? c.chassis_joint : -1;
    ++row;
  }
  return d_f;
}

Eigen::Matrix<double, 9, Eigen::Dynamic> SensitivitiesFrom(
    const Eigen::Matrix<double, kUnknowns, Eigen::Dynamic>& dx) {
  Eigen::Matrix<double, 9, Eigen::Dynamic> sensitivity(9, dx.cols());
  for (Eigen::Index col = 0; col < dx.cols(); ++col) {
    const CarrierPose column = PoseOfUnknowns(dx.col(col), 0.0);
    sensitivity.col(col) << column.g, column.gs, column.gd;
  }
  return sensitivity;
}

// −(∂F/∂x)⁻¹ ∂F/∂c for columns [first, first + count) of ∂F/∂c (joint j's are 3 j .. 3 j + 2).
Eigen::Matrix<double, 9, Eigen::Dynamic> SensitivityColumns(const Mechanism& mechanism,
                                                            const CarrierPose& pose, double rack_mm,
                                                            Eigen::Index first,
                                                            Eigen::Index count) {
  ConstraintResidual residual;
  ConstraintJacobian jacobian;
  EvaluateConstraintEquations(mechanism, pose, &residual, &jacobian, rack_mm);
  const Eigen::Matrix<double, kUnknowns, Eigen::Dynamic> d_f =
      ConstraintJointDerivatives(mechanism, pose, rack_mm);
  const Eigen::PartialPivLU<UnknownJacobian> lu(UnknownColumns(jacobian));
  Eigen::Matrix<double, kUnknowns, Eigen::Dynamic> dx(kUnknowns, count);
  for (Eigen::Index col = 0; col < count; ++col) dx.col(col) = lu.solve(-d_f.col(first + col));
  return SensitivitiesFrom(dx);
}

}  // namespace

Eigen::Matrix<double, 9, 3> PoseSensitivity(const Mechanism& mechanism, const CarrierPose& pose,
                                            int joint, double rack_mm) {
  return SensitivityColumns(mechanism, pose, rack_mm, 3 * joint, 3);
}

Eigen::Matrix<double, 9, Eigen::Dynamic> PoseSensitivities(const Mechanism& mechanism,
                                                           const CarrierPose& pose,
                                                           double rack_mm) {
  return SensitivityColumns(mechanism, pose, rack_mm, 0,
                            3 * static_cast<Eigen::Index>(mechanism.chassis_joints().size()));
}

Eigen::MatrixXd PoseSensitivityProduct(
    const Mechanism& mechanism, const CarrierPose& pose,
    const Eigen::Ref<const Eigen::Matrix<double, Eigen::Dynamic, 9>>& gradients, double rack_mm) {
  ConstraintResidual residual;
  ConstraintJacobian jacobian;
  EvaluateConstraintEquations(mechanism, pose, &residual, &jacobian, rack_mm);
  const Eigen::PartialPivLU<UnknownJacobian> lu(UnknownColumns(jacobian));
  const Eigen::Index rows = gradients.rows();
  Eigen::Matrix<double, kUnknowns, Eigen::Dynamic> adjoint(kUnknowns, rows);
  for (Eigen::Index r = 0; r < rows; ++r) {
    UnknownVector g_x;
    g_x << gradients.row(r).leftCols<kDriverColumn>().transpose(),
        gradients.row(r).rightCols<kPoseCoordinates - kDriverColumn - 1>().transpose();
    adjoint.col(r) = lu.transpose().solve(g_x);
  }
  return -adjoint.transpose() * ConstraintJointDerivatives(mechanism, pose, rack_mm);
}

}  // namespace suspopt
