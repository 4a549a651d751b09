// The eight position equations of the kinematic analysis (paper, eq. 4 and 23) and their exact
// Jacobian. Hot path: fixed-size types, no allocation.
#pragma once

#include <Eigen/Core>

#include "core/kinematics/carrier_pose.h"
#include "core/kinematics/mechanism.h"

namespace suspopt {

inline constexpr int kPoseCoordinates = 9;                     // G, G_s, G_d
inline constexpr int kUnknowns = Mechanism::kCarrierUnknowns;  // all but Z_Gs, the driver

using ConstraintResidual = Eigen::Matrix<double, kUnknowns, 1>;
// Columns: X_G Y_G Z_G X_Gs Y_Gs Z_Gs X_Gd Y_Gd Z_Gd.
using ConstraintJacobian = Eigen::Matrix<double, kUnknowns, kPoseCoordinates>;
inline constexpr int kDriverColumn = 5;  // Z_Gs

// The unknowns x = (X_G Y_G Z_G X_Gs Y_Gs X_Gd Y_Gd Z_Gd): every pose coordinate but the driver.
using UnknownVector = Eigen::Matrix<double, kUnknowns, 1>;
using UnknownJacobian = Eigen::Matrix<double, kUnknowns, kUnknowns>;

// ∂F/∂x: the columns of `full` for the unknowns.
inline UnknownJacobian UnknownColumns(const ConstraintJacobian& full) {
  UnknownJacobian unknown;
  unknown.leftCols<kDriverColumn>() = full.leftCols<kDriverColumn>();
  unknown.rightCols<kUnknowns - kDriverColumn>() =
      full.rightCols<kPoseCoordinates - kDriverColumn - 1>();
  return unknown;
}

// The pose coordinates of unknowns `x`, with `driver` as Z_Gs (0 for a derivative of the pose
// with respect to anything but the travel, 1 for the pose velocity).
inline CarrierPose PoseOfUnknowns(const UnknownVector& x, double driver) {
  return {x.segment<3>(0), Vec3(x(3), x(4), driver), x.segment<3>(5)};
}

// Evaluates at `pose` the residuals F_1..F_3 (rigid-body distances, eq. 4) and F_4..F_8 (link
// constraints, eq. 23), each distance written as (|A − B|² − d²) / (2 d): the paper's equation
// divided by a constant, so the roots and the Newton iterates are the paper's while the residual
// reads as a length error in mm. A strut's two rows are n · (C − M), also in mm. Carrier points
// come from their constant triad coordinates (PointFromTriad); a driven chassis joint is moved by
// its driver's value in `inputs` (a driver without one at 0). `jacobian`, when not null, receives
// ∂F/∂pose exactly.
void EvaluateConstraintEquations(const Mechanism& mechanism, const CarrierPose& pose,
                                 ConstraintResidual* residual, ConstraintJacobian* jacobian,
                                 const DriverValues& inputs = {});

// ∂F/∂(value of driver `driver`) at `pose`: nonzero on the rows of the chassis joints it moves
// (zero for a driver the mechanism does not have).
ConstraintResidual DriverColumn(const Mechanism& mechanism, const CarrierPose& pose,
                                const DriverValues& inputs, int driver);

// D²F[v, v], the second derivative of the residuals along the pose direction `v` (the curvature
// term of the pose acceleration: ∂F/∂pose · a = −D²F[v, v] along a solution curve). Exact.
ConstraintResidual ConstraintCurvature(const Mechanism& mechanism, const CarrierPose& pose,
                                       const CarrierPose& v, const DriverValues& inputs = {});

}  // namespace suspopt
