#include "problems/central_difference_problem.h"

#include <ceres/dynamic_numeric_diff_cost_function.h>

#include <stdexcept>
#include <utility>

namespace suspopt {
namespace {

// The inner problem's residuals as Ceres' dynamic cost functor: one parameter block, x.
struct ResidualFunctor {
  const Problem* problem;
  bool operator()(double const* const* parameters, double* residuals) const {
    return problem->Residuals(parameters[0], residuals, nullptr);
  }
};

}  // namespace

CentralDifferenceProblem::CentralDifferenceProblem(std::shared_ptr<const Problem> inner)
    : inner_(std::move(inner)) {
  if (inner_ == nullptr || !inner_->is_least_squares() || inner_->has_derivatives() ||
      inner_->has_constraints()) {
    throw std::invalid_argument(
        "CentralDifferenceProblem wraps a least-squares problem without derivatives or "
        "constraints");
  }
}

bool CentralDifferenceProblem::Residuals(const double* x, double* residuals,
                                         double* jacobian) const {
  if (jacobian == nullptr) return inner_->Residuals(x, residuals, nullptr);
  const ResidualFunctor functor{.problem = inner_.get()};
  ceres::DynamicNumericDiffCostFunction<ResidualFunctor, ceres::CENTRAL> cost(
      &functor, ceres::DO_NOT_TAKE_OWNERSHIP);
  cost.AddParameterBlock(inner_->parameter_count());
  cost.SetNumResiduals(inner_->residual_count());
  const double* parameters[] = {x};
  double* jacobians[] = {jacobian};  // row-major, residuals × parameters: Problem's layout
  return cost.Evaluate(parameters, residuals, jacobians);
}

}  // namespace suspopt
