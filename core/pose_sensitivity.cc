#include "core/pose_sensitivity.h"

#include <Eigen/LU>

#include "core/carrier_frame.h"
#include "core/constraint_equations.h"

namespace suspopt {

Eigen::Matrix<double, 9, 3> PoseSensitivity(const Mechanism& mechanism, const CarrierPose& pose,
                                            int joint) {
  ConstraintResidual residual;
  ConstraintJacobian jacobian;
  EvaluateConstraintEquations(mechanism, pose, &residual, &jacobian);
  // ∂F/∂c: only the distance rows of this joint (rows 3.. follow Mechanism::constraints()).
  Eigen::Matrix<double, kUnknowns, 3> d_f = Eigen::Matrix<double, kUnknowns, 3>::Zero();
  int row = 3;
  for (const DistanceConstraint& c : mechanism.constraints()) {
    if (c.chassis_joint == joint) {
      const Vec3 m = PointFromTriad(pose, c.triad);
      const Vec3 m0 =
          mechanism.carrier_points()[static_cast<std::size_t>(c.carrier_point)].position;
      const Vec3 d = m - c.chassis;
      const double l = c.length;
      d_f.row(row) =
          (-d / l + (d.squaredNorm() + l * l) / (2.0 * l * l) * (m0 - c.chassis) / l).transpose();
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
