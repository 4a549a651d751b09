// The fit of one chassis joint to the imposed trajectories of the carrier points it guides
// (paper, eq. 8–22; docs/synthesis.md, step 5).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/common/error.h"
#include "core/kinematics/geometry.h"
#include "core/kinematics/mechanism_description.h"
#include "core/opt/linearized_form.h"
#include "core/opt/problem.h"

namespace suspopt {

struct JointFitSpec {
  std::string joint_id;                        // "link.joint"
  std::vector<std::string> carrier_points;     // the carrier points attached to this joint
  std::vector<Eigen::Matrix3Xd> trajectories;  // their imposed positions, one column per pose
  Vec3 base_joint = Vec3::Zero();              // start point and base of the correction
  Box envelope;                                // where the joint may go
  bool enforce_envelope = false;               // state the envelope as constraints
  // The joint is one of an R pair (RS, RR): its trajectories are circles about the revolute axis,
  // along which a sphere centre is undetermined.
  bool revolute = false;
  // Guarded: the revolute axis direction and any direction whose singular value is below
  // rcond × the largest are frozen at the base joint (the minimum-norm correction). Unguarded: the
  // joint moves freely in all three directions.
  bool guarded = true;
  double rcond = 1e-9;
  // Guarded: each free coordinate of the correction c − c0 is bounded by this (the lls solver
  // bounds its norm). The fit is ill-conditioned along directions the trajectories barely curve
  // in, and an inconsistent imposed trajectory would move the joint metres along them.
  double max_move_mm = 200.0;
};

// The geometric fit: find the joint c and one link length l_j per trajectory minimising
//   ½ Σ_j Σ_k (|M_jk − c| − l_j)².
// The lengths are eliminated (variable projection): for a given c the best l_j is the mean of
// |M_jk − c| over k, so the residuals are r_jk = |M_jk − c| − mean_k |M_jk − c| and the
// parameters are the joint's only, u with c = c0 + Q u, c0 the base joint and Q an orthonormal
// basis of the directions the joint may move in (all three when unguarded). This has the same
// minimiser and removes the near-collinearity of c and l that makes the full problem a curved
// valley. Derivatives are exact, by automatic differentiation of the residual. With
// enforce_envelope, three linear constraints keep c inside the envelope box; guarded, |u_i| ≤
// max_move_mm. Its linear least-squares form is the paper's eq. 11–18: the sphere through each
// trajectory, linear in the unknowns (X, Y, Z) = −2 c once each trajectory's first row is
// subtracted, solved for the minimum-norm correction from the base joint along the free
// directions, that correction bounded by 2 max_move_mm.
class JointFitProblem final : public Problem, public LinearizedForm {
 public:
  // Throws InputError when there are fewer than 4 positions or a trajectory does not move.
  explicit JointFitProblem(JointFitSpec spec);

  std::string name() const override { return "fit:" + spec_.joint_id; }
  int parameter_count() const override { return free_dimensions(); }
  Eigen::VectorXd start() const override;
  int residual_count() const override { return residual_count_; }
  bool Residuals(const double* x, double* residuals, double* jacobian) const override;
  bool has_derivatives() const override { return true; }
  Eigen::VectorXd lower_bounds() const override;
  Eigen::VectorXd upper_bounds() const override;
  int constraint_count() const override;
  Eigen::VectorXd constraint_lower() const override;
  Eigen::VectorXd constraint_upper() const override;
  bool Constraints(const double* x, double* values, double* jacobian) const override;
  bool constraint_is_linear(int /*i*/) const override { return true; }
  // Exact: Σ_k ∇r_k ∇r_kᵀ + Σ_k r_k ∇²|M_k − c| (the mean's Hessian drops out since Σ_k r_k = 0);
  // the constraints are linear.
  bool has_hessian() const override { return true; }
  bool LagrangianHessian(const double* x, double objective_factor, const double* multipliers,
                         double* hessian) const override;
  const LinearizedForm* linearized_form() const override { return this; }
  // M = the rows of eq. 11, d = eq. 12's right-hand side less M (−2 c0), Q = the free basis;
  // the step δ places the joint at c0 − δ/2 (eq. 17–18).
  LinearSystem Linearized() const override;
  Eigen::VectorXd ParametersForStep(const Eigen::VectorXd& step) const override;

  const JointFitSpec& spec() const { return spec_; }
  int trajectory_count() const { return static_cast<int>(spec_.trajectories.size()); }
  int free_dimensions() const { return static_cast<int>(free_basis_.cols()); }
  // The bound on the correction; infinity when unguarded.
  double max_move_mm() const;
  // Q (3 × free) and its orthogonal complement (3 × frozen).
  const Eigen::Matrix3Xd& free_basis() const { return free_basis_; }
  const Eigen::Matrix3Xd& frozen_basis() const { return frozen_basis_; }
  // Singular values of the linearised system of eq. 11, rows (M_k − M_1)ᵀ, largest first: their
  // ratio is the conditioning of the fit.
  const Vec3& singular_values() const { return singular_values_; }
  // The revolute axis (unit) from the plane of the circle, eq. 19–22, for revolute joints.
  const std::optional<Vec3>& revolute_axis() const { return revolute_axis_; }

  Vec3 Joint(const double* x) const;
  // The parameters that place the joint at `joint`, projected on the free directions.
  Eigen::VectorXd ParametersFor(const Vec3& joint) const;
  // The best link length of each trajectory for a joint: the mean distance (eq. 8).
  std::vector<double> LengthsFor(const Vec3& joint) const;

 private:
  JointFitSpec spec_;
  int residual_count_ = 0;
  Eigen::Matrix3Xd free_basis_;
  Eigen::Matrix3Xd frozen_basis_;
  Vec3 singular_values_ = Vec3::Zero();
  std::optional<Vec3> revolute_axis_;
};

// The plane of the circle of eq. 19–22: its unit normal, the revolute axis. Solves eq. 22,
// (X_k − X_1) + r1 (Y_k − Y_1) + r2 (Z_k − Z_1) = 0, in the least-squares sense over all
// trajectories; when the axis is nearly normal to X (cos α ≈ 0, where eq. 20 divides by it) the
// normal comes from the singular vector of the same differences instead.
Vec3 RevoluteAxisOfCircles(const std::vector<Eigen::Matrix3Xd>& trajectories);

// Rows (M_k − M_1)ᵀ of eq. 11 and right-hand sides −(|M_k|² − |M_1|²) for all trajectories stacked
// (the unknowns are (X, Y, Z) = −2 c; each trajectory's R drops out with its first row).
void LinearizedSphereSystem(const std::vector<Eigen::Matrix3Xd>& trajectories,
                            Eigen::MatrixX3d* rows, Eigen::VectorXd* rhs);

}  // namespace suspopt
