// NIST StRD nonlinear regressions as least-squares problems.
#pragma once

#include <string>
#include <vector>

#include "core/common/error.h"
#include "core/opt/problem.h"
#include "problems/testsets/nist_dataset.h"

namespace suspopt {

// Residuals r_i = y_i − f(x_i; b) (for Nelson: log y_i − f) of the dataset's model, with exact
// derivatives by automatic differentiation; start 1 (far) or 2 (near).
class NistProblem final : public Problem {
 public:
  // Throws InputError when the dataset's name is not one of the 27 StRD models or its parameter
  // count does not match the model.
  NistProblem(NistDataset dataset, int start);

  std::string name() const override { return "nist:" + dataset_.name; }
  int parameter_count() const override { return dataset_.parameter_count(); }
  Eigen::VectorXd start() const override {
    return dataset_.starts[static_cast<std::size_t>(start_ - 1)];
  }
  int residual_count() const override { return dataset_.observation_count(); }
  bool Residuals(const double* b, double* residuals, double* jacobian) const override;
  bool has_derivatives() const override { return true; }
  // The exact Hessian of ½‖r‖², JᵀJ + Σ_i r_i ∇²r_i, by second-order automatic differentiation
  // (no constraints: `multipliers` is unused).
  bool has_hessian() const override { return true; }
  bool LagrangianHessian(const double* b, double objective_factor, const double* multipliers,
                         double* hessian) const override;

  const NistDataset& dataset() const { return dataset_; }
  int start_index() const { return start_; }

 private:
  NistDataset dataset_;
  int start_;
  int model_;
};

// The 27 dataset names, in the order of problems/data/nist/INDEX.csv.
const std::vector<std::string>& NistDatasetNames();

}  // namespace suspopt
