#include "core/pose_sensitivity.h"

#include <Eigen/LU>
#include <unsupported/Eigen/AutoDiff>

#include "core/carrier_frame.h"
#include "core/constraint_equations.h"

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

Eigen::Matrix<double, 9, 3> PoseSensitivity(const Mechanism& mechanism, const CarrierPose& pose,
                                            int joint, double rack_mm) {
  ConstraintResidual residual;
  ConstraintJacobian jacobian;
  EvaluateConstraintEquations(mechanism, pose, &residual, &jacobian, rack_mm);
  // ∂F/∂c: only the rows of this joint (rows 3.. follow Mechanism::constraints()).
  Eigen::Matrix<double, kUnknowns, 3> d_f = Eigen::Matrix<double, kUnknowns, 3>::Zero();
  int row = 3;
  bool first_strut_row = true;
  for (const PositionConstraint& c : mechanism.constraints()) {
    if (c.chassis_joint == joint) {
      const Vec3 m = PointFromTriad(pose, c.triad);
      const Vec3 m0 =
          mechanism.carrier_points()[static_cast<std::size_t>(c.carrier_point)].position;
      const Vec3 chassis = c.chassis + rack_mm * c.rack_direction;
      if (c.kind == PositionConstraint::Kind::kDistance) {
        const Vec3 d = m - chassis;
        const double l = c.length;
        d_f.row(row) =
            (-d / l + (d.squaredNorm() + l * l) / (2.0 * l * l) * (m0 - c.chassis) / l).transpose();
      } else {
        // F = n · (T − M) with n = R n₀(T): the axis is defined at design through T, so its normals
        // turn with T; R maps design directions to the pose (through the triad coordinates).
        const Vec3 n = PointFromTriad(pose, c.normal_triad) - pose.gs;
        const StrutNormals normals = StrutNormalDerivatives(c.chassis, m0);
        const Eigen::Matrix3d& d_n0 = first_strut_row ? normals.d_n1 : normals.d_n2;
        Eigen::Matrix3d d_n;
        for (int k = 0; k < 3; ++k) {
          const Vec3 triad =
              TriadCoordinates(mechanism.design_pose(), mechanism.design_pose().gs + d_n0.col(k));
          d_n.col(k) = PointFromTriad(pose, triad) - pose.gs;
        }
        d_f.row(row) = (n + d_n.transpose() * (chassis - m)).transpose();
        first_strut_row = !first_strut_row;
      }
    }
    ++row;
  }
  const Eigen::Matrix<double, kUnknowns, 3> dx =
      Eigen::PartialPivLU<UnknownJacobian>(UnknownColumns(jacobian)).solve(-d_f);
  Eigen::Matrix<double, 9, 3> sensitivity;
  for (int axis = 0; axis < 3; ++axis) {
    const CarrierPose column = PoseOfUnknowns(dx.col(axis), 0.0);
    sensitivity.col(axis) << column.g, column.gs, column.gd;
  }
  return sensitivity;
}

}  // namespace suspopt
