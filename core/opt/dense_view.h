// A problem seen without its sparsity: what a solver of dense derivatives sees. For comparing a
// sparse solve with the dense solve of the same problem (tests, the `simultaneous` suite).
#pragma once

#include <memory>
#include <string>

#include "core/opt/problem.h"

namespace suspopt {

// Forwards everything but residual_sparsity() and hessian_sparsity() (none) to `inner`, which it
// shares: the solvers then ask Residuals for the dense Jacobian and LagrangianHessian for the
// dense Hessian. Thread safety: `inner`'s.
class DenseView final : public Problem {
 public:
  explicit DenseView(std::shared_ptr<const Problem> inner) : inner_(std::move(inner)) {}
  std::string name() const override { return inner_->name() + "/dense"; }
  int parameter_count() const override { return inner_->parameter_count(); }
  Eigen::VectorXd start() const override { return inner_->start(); }
  int residual_count() const override { return inner_->residual_count(); }
  bool Residuals(const double* x, double* r, double* jacobian) const override {
    return inner_->Residuals(x, r, jacobian);
  }
  bool Objective(const double* x, double* value, double* gradient) const override {
    return inner_->Objective(x, value, gradient);
  }
  bool has_derivatives() const override { return inner_->has_derivatives(); }
  Eigen::VectorXd lower_bounds() const override { return inner_->lower_bounds(); }
  Eigen::VectorXd upper_bounds() const override { return inner_->upper_bounds(); }
  int constraint_count() const override { return inner_->constraint_count(); }
  Eigen::VectorXd constraint_lower() const override { return inner_->constraint_lower(); }
  Eigen::VectorXd constraint_upper() const override { return inner_->constraint_upper(); }
  bool Constraints(const double* x, double* values, double* jacobian) const override {
    return inner_->Constraints(x, values, jacobian);
  }
  bool constraint_is_linear(int i) const override { return inner_->constraint_is_linear(i); }
  bool has_hessian() const override { return inner_->has_hessian(); }
  bool LagrangianHessian(const double* x, double objective_factor, const double* multipliers,
                         double* hessian) const override {
    return inner_->LagrangianHessian(x, objective_factor, multipliers, hessian);
  }
  ThreadSafety thread_safety() const override { return inner_->thread_safety(); }

 private:
  std::shared_ptr<const Problem> inner_;
};

}  // namespace suspopt
