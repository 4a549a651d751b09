// Derivatives by central differences for a least-squares problem that has none (an axle design,
// whose rate columns would need the pose's second derivatives): Ceres' numeric differentiation
// (DynamicNumericDiffCostFunction, CENTRAL, its default relative step 1e-6) around the problem's
// own residuals, so that Ceres, Ipopt and SLSQP solve it as they solve any other.
#pragma once

#include <memory>
#include <string>

#include "core/opt/problem.h"

namespace suspopt {

// Wraps `inner`, a least-squares problem without derivatives, bounds and no general constraints.
// Residuals forwards r(x) and fills the Jacobian column by column from r(x ± h e_i), h = max(1e-6 ·
// |x_i|, √ε) (2 n evaluations of `inner` per Jacobian): not exact, accurate to about
// h² ‖r'''‖ plus the residuals' own noise over h (a Newton sweep to 1e-10 mm, over h ≈ 3e-4 mm
// at 300 mm, is 3e-7 of a residual's unit). A Jacobian one of whose differences leaves the
// domain fails (false): the solver rejects the step. Throws std::invalid_argument for an inner
// problem that is not least squares, already has derivatives or has general constraints. Thread
// safety: the inner problem's.
class CentralDifferenceProblem final : public Problem {
 public:
  explicit CentralDifferenceProblem(std::shared_ptr<const Problem> inner);

  std::string name() const override { return inner_->name(); }
  int parameter_count() const override { return inner_->parameter_count(); }
  Eigen::VectorXd start() const override { return inner_->start(); }
  int residual_count() const override { return inner_->residual_count(); }
  bool Residuals(const double* x, double* residuals, double* jacobian) const override;
  bool has_derivatives() const override { return true; }
  Eigen::VectorXd lower_bounds() const override { return inner_->lower_bounds(); }
  Eigen::VectorXd upper_bounds() const override { return inner_->upper_bounds(); }
  ThreadSafety thread_safety() const override { return inner_->thread_safety(); }

  const Problem& inner() const { return *inner_; }

 private:
  std::shared_ptr<const Problem> inner_;
};

}  // namespace suspopt
