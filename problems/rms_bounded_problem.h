// An ε-constraint problem of the whole mechanism: the weighted deviations of some targets as the
// least-squares objective, with the RMS deviation of another target bounded. The Pareto polish
// uses it to keep a single-criterion optimum's criterion within ε of its optimum while the others
// improve (a weighted sum cannot reach such points where the front is not convex, nor where its
// weights would need to be so large that the solve becomes ill-conditioned).
#pragma once

#include <string>

#include "core/common/error.h"
#include "problems/whole_mechanism_problem.h"

namespace suspopt {

class RmsBoundedProblem final : public Problem {
 public:
  // `objective` and `bounded` are problems of one mechanism with the same start and the same
  // bounds flag (so the same parameters); the constraint is RMS² ≤ max_rms², the RMS taken over
  // `bounded`'s residuals (with weight 1: (achieved − target)/tolerance). Keeps copies of both.
  // Throws InputError when their parameters differ, `bounded` has other than one target,
  // or max_rms is not a finite number ≥ 0.
  RmsBoundedProblem(WholeMechanismProblem objective, WholeMechanismProblem bounded, double max_rms);

  std::string name() const override { return objective_.name() + ":rms-bounded"; }
  int parameter_count() const override { return objective_.parameter_count(); }
  Eigen::VectorXd start() const override { return objective_.start(); }
  int residual_count() const override { return objective_.residual_count(); }
  bool Residuals(const double* x, double* residuals, double* jacobian) const override {
    return objective_.Residuals(x, residuals, jacobian);
  }
  bool has_derivatives() const override { return true; }
  Eigen::VectorXd lower_bounds() const override { return objective_.lower_bounds(); }
  Eigen::VectorXd upper_bounds() const override { return objective_.upper_bounds(); }
  // One row: the mean square of `bounded`'s residuals, with its exact gradient (2/N) Jᵀr; false
  // where the design cannot assemble.
  int constraint_count() const override { return 1; }
  Eigen::VectorXd constraint_lower() const override;
  Eigen::VectorXd constraint_upper() const override;
  bool Constraints(const double* x, double* values, double* jacobian) const override;

 private:
  WholeMechanismProblem objective_;
  WholeMechanismProblem bounded_;
  double max_rms_;
};

}  // namespace suspopt
