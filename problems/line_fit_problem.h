// The fit of a strut's top mount to the imposed motion of its axis (docs/synthesis.md, step 5,
// for type: strut): the chassis point closest, in least squares, to the carrier-fixed axis lines
// of all imposed poses. A linear problem.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/common/error.h"
#include "core/kinematics/geometry.h"
#include "core/kinematics/mechanism_description.h"
#include "core/opt/linearized_form.h"
#include "core/opt/problem.h"

namespace suspopt {

struct LineFitSpec {
  std::string joint_id;  // "strut.top"
  // Per imposed pose: a point of the axis (the carrier point) and the axis' two unit normals.
  std::vector<Vec3> points;
  std::vector<Vec3> normals1;
  std::vector<Vec3> normals2;
  Vec3 base_joint = Vec3::Zero();  // the start
  Box envelope;
  bool enforce_envelope = false;  // the envelope as parameter bounds
};

// Parameters x = T − base (mm), residuals r_2i+k = n_k,i · (T − P_i), the distance components of
// T from line i: linear, so the Jacobian is constant and the Hessian of ½‖r‖² is JᵀJ, and its
// linear least-squares form is the problem itself (M = A, d = b, every direction free).
class LineFitProblem final : public Problem, public LinearizedForm {
 public:
  // Throws InputError when there are fewer than 2 poses or the lines are all parallel (the point
  // along them is undetermined).
  explicit LineFitProblem(LineFitSpec spec);

  std::string name() const override { return "fit:" + spec_.joint_id; }
  int parameter_count() const override { return 3; }
  Eigen::VectorXd start() const override { return Eigen::VectorXd::Zero(3); }
  int residual_count() const override { return static_cast<int>(rows_.rows()); }
  bool Residuals(const double* x, double* residuals, double* jacobian) const override;
  bool has_derivatives() const override { return true; }
  Eigen::VectorXd lower_bounds() const override;
  Eigen::VectorXd upper_bounds() const override;
  bool has_hessian() const override { return true; }
  bool LagrangianHessian(const double* x, double objective_factor, const double* multipliers,
                         double* hessian) const override;
  const LinearizedForm* linearized_form() const override { return this; }
  LinearSystem Linearized() const override;
  Eigen::VectorXd ParametersForStep(const Eigen::VectorXd& step) const override { return step; }

  const LineFitSpec& spec() const { return spec_; }
  Vec3 Joint(const double* x) const { return spec_.base_joint + Vec3(x[0], x[1], x[2]); }
  Eigen::VectorXd ParametersFor(const Vec3& joint) const { return joint - spec_.base_joint; }
  // The linear system r = A x − b.
  const Eigen::MatrixX3d& rows() const { return rows_; }
  const Eigen::VectorXd& rhs() const { return rhs_; }
  // Singular values of A, largest first: their ratio is the conditioning of the fit.
  const Vec3& singular_values() const { return singular_values_; }

 private:
  LineFitSpec spec_;
  Eigen::MatrixX3d rows_;
  Eigen::VectorXd rhs_;
  Vec3 singular_values_ = Vec3::Zero();
};

}  // namespace suspopt
