// Pose sensitivities: how a solved pose moves when a chassis joint moves (the whole-mechanism
// optimisation's derivatives, docs/optimisation.md "Derivatives").
#pragma once

#include <Eigen/Core>

#include "core/kinematics/carrier_pose.h"
#include "core/kinematics/constraint_equations.h"
#include "core/kinematics/mechanism.h"

namespace suspopt {

// ∂F/∂c at `pose` (any pose, solved or not) for every chassis joint: the 8 position equations
// (rows, as EvaluateConstraintEquations orders them) by 3 × joints columns (joint j's x y z at
// 3 j .. 3 j + 2), with the link lengths and a strut's axis defined at design as below. Rows 0-2,
// the carrier's rigid-body distances, are zero; row 3 + k is nonzero only in the columns of the
// chassis joint of Mechanism::constraints()[k].
Eigen::Matrix<double, kUnknowns, Eigen::Dynamic> ConstraintJointDerivatives(
    const Mechanism& mechanism, const CarrierPose& pose, const DriverValues& inputs = {});

// ∂pose/∂c at a solved `pose` (any travel) for chassis joint `joint` (an index into
// Mechanism::chassis_joints()), by the implicit function theorem: −(∂F/∂x)⁻¹ ∂F/∂c, one LU
// factorisation and three back-substitutions. The link lengths are those of the design position,
// so they move with the joint: with d = M − c and l = |M₀ − c| (M₀ the carrier point at design),
// ∂F/∂c = −d/l + (|d|² + l²)/(2 l²) · (M₀ − c)/l, which at a solution (|d| = l) is (M₀ − M)/l.
// Returns the 9 × 3 matrix whose rows are X_G Y_G Z_G X_Gs Y_Gs Z_Gs X_Gd Y_Gd Z_Gd (the Z_Gs row,
// the driver, is zero) and whose columns are the joint's x, y, z. At the design position it is
// zero: the design pose does not depend on the chassis joints. A strut's top mount T: its axis is
// defined at design through T, so ∂F/∂T = n + (∂n/∂T)ᵀ (T − M). `inputs`: the pose's drivers
// position.
Eigen::Matrix<double, 9, 3> PoseSensitivity(const Mechanism& mechanism, const CarrierPose& pose,
                                            int joint, const DriverValues& inputs = {});

// ∂pose/∂c for every chassis joint at once: one factorisation, 3 × joints back-substitutions.
// Column 3 j + k is joint j's coordinate k (the columns of PoseSensitivity(…, j)).
Eigen::Matrix<double, 9, Eigen::Dynamic> PoseSensitivities(const Mechanism& mechanism,
                                                           const CarrierPose& pose,
                                                           const DriverValues& inputs = {});

// gradients · ∂pose/∂c for every chassis joint at once, for `gradients` with respect to the pose at
// a solved `pose` (rows × 9, the columns of ChannelGradients' pose part): the adjoint form
// −(F_xᵀ⁻¹ G_xᵀ)ᵀ ∂F/∂c, G_x the gradients' unknown columns (the driver's sensitivity is zero),
// with one factorisation and `rows` transposed back-substitutions instead of 3 × joints. Equal
// to gradients × PoseSensitivities to rounding. Returns rows × 3 joints (joint j's x y z at
// 3 j .. 3 j + 2).
Eigen::MatrixXd PoseSensitivityProduct(
    const Mechanism& mechanism, const CarrierPose& pose,
    const Eigen::Ref<const Eigen::Matrix<double, Eigen::Dynamic, 9>>& gradients,
    const DriverValues& inputs = {});

}  // namespace suspopt
