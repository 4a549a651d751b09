// A problem seen without its sparsity: what a solver of dense derivatives sees. For comparing a
// sparse solve with the dense solve of the same problem (tests, the `simultaneous` suite).
#pragma once

#include <memory>
#include <string>

#include "core/opt/problem.h"

namespace suspopt {

// Forwards everything but residual_sparsity() (none) to `inner`, which it shares: the solvers then
// ask Residuals for the dense Jacobian. Thread safety: `inner`'s.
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
  bool has_derivatives() const override { return inner_->has_derivatives(); }
  Eigen::VectorXd lower_bounds() const override { return inner_->lower_bounds(); }
  Eigen::VectorXd upper_bounds() const override { return inner_->upper_bounds(); }
  ThreadSafety thread_safety() const override { return inner_->thread_safety(); }

 private:
  std::shared_ptr<const Problem> inner_;
};

}  // namespace suspopt
