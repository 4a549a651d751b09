#include "core/kinematics/pose_sensitivity.h"

#include <Eigen/LU>
#include <variant>

#include "core/kinematics/carrier_frame.h"
#include "core/kinematics/constraint_equations.h"

namespace suspopt {

Eigen::Matrix<double, kUnknowns, Eigen::Dynamic> ConstraintJointDerivatives(
    const Mechanism& mechanism, const CarrierPose& pose, const DriverValues& inputs) {
  const int joints = static_cast<int>(mechanism.chassis_joints().size());
  Eigen::Matrix<double, kUnknowns, Eigen::Dynamic> d_f =
      Eigen::Matrix<double, kUnknowns, Eigen::Dynamic>::Zero(kUnknowns, 3 * joints);
  int row = 3;
  for (const PositionConstraint& c : mechanism.constraints()) {
    // A length defined at design moves with its joint; a strut axis defined at design through
    // its top mount turns with it.
    const JointContext at{
        .point = PointFromTriad(pose, c.triad),
        .design_point =
            mechanism.carrier_points()[static_cast<std::size_t>(c.carrier_point)].position,
        .chassis = c.ChassisAt(inputs),
        .design_chassis = c.chassis,
        .pose = &pose,
        .design_pose = &mechanism.design_pose()};
    const Vec3 derivative =
        std::visit([&](const auto& kind) { return kind.JointDerivative(at); }, c.kind);
    d_f.block<1, 3>(row, 3 * c.chassis_joint) = derivative.transpose();
    ++row;
  }
  return d_f;
}

namespace {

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
                                                            const CarrierPose& pose,
                                                            const DriverValues& inputs,
                                                            Eigen::Index first,
                                                            Eigen::Index count) {
  ConstraintResidual residual;
  ConstraintJacobian jacobian;
  EvaluateConstraintEquations(mechanism, pose, &residual, &jacobian, inputs);
  const Eigen::Matrix<double, kUnknowns, Eigen::Dynamic> d_f =
      ConstraintJointDerivatives(mechanism, pose, inputs);
  const Eigen::PartialPivLU<UnknownJacobian> lu(UnknownColumns(jacobian));
  Eigen::Matrix<double, kUnknowns, Eigen::Dynamic> dx(kUnknowns, count);
  for (Eigen::Index col = 0; col < count; ++col) dx.col(col) = lu.solve(-d_f.col(first + col));
  return SensitivitiesFrom(dx);
}

}  // namespace

Eigen::Matrix<double, 9, 3> PoseSensitivity(const Mechanism& mechanism, const CarrierPose& pose,
                                            int joint, const DriverValues& inputs) {
  return SensitivityColumns(mechanism, pose, inputs, 3 * joint, 3);
}

Eigen::Matrix<double, 9, Eigen::Dynamic> PoseSensitivities(const Mechanism& mechanism,
                                                           const CarrierPose& pose,
                                                           const DriverValues& inputs) {
  return SensitivityColumns(mechanism, pose, inputs, 0,
                            3 * static_cast<Eigen::Index>(mechanism.chassis_joints().size()));
}

Eigen::MatrixXd PoseSensitivityProduct(
    const Mechanism& mechanism, const CarrierPose& pose,
    const Eigen::Ref<const Eigen::Matrix<double, Eigen::Dynamic, 9>>& gradients,
    const DriverValues& inputs) {
  ConstraintResidual residual;
  ConstraintJacobian jacobian;
  EvaluateConstraintEquations(mechanism, pose, &residual, &jacobian, inputs);
  const Eigen::PartialPivLU<UnknownJacobian> lu(UnknownColumns(jacobian));
  const Eigen::Index rows = gradients.rows();
  Eigen::Matrix<double, kUnknowns, Eigen::Dynamic> adjoint(kUnknowns, rows);
  for (Eigen::Index r = 0; r < rows; ++r) {
    UnknownVector g_x;
    g_x << gradients.row(r).leftCols<kDriverColumn>().transpose(),
        gradients.row(r).rightCols<kPoseCoordinates - kDriverColumn - 1>().transpose();
    adjoint.col(r) = lu.transpose().solve(g_x);
  }
  return -adjoint.transpose() * ConstraintJointDerivatives(mechanism, pose, inputs);
}

}  // namespace suspopt
