#include "solvers/ceres_solver.h"

#include <ceres/ceres.h>
#include <glog/logging.h>

#include <mutex>
#include <nlohmann/json.hpp>

namespace suspopt {
namespace {

// One residual block holding the whole problem.
class ProblemCostFunction final : public ceres::CostFunction {
 public:
  explicit ProblemCostFunction(const Problem& problem) : problem_(problem) {
    set_num_residuals(problem.residual_count());
    mutable_parameter_block_sizes()->push_back(problem.parameter_count());
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    return problem_.Residuals(parameters[0], residuals,
                              jacobians != nullptr ? jacobians[0] : nullptr);
  }

 private:
  const Problem& problem_;
};

// Ends the solve at the first iteration after the evaluation budget is spent.
class BudgetCallback final : public ceres::IterationCallback {
 public:
  explicit BudgetCallback(const CountingProblem& problem) : problem_(problem) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary&) override {
    return problem_.budget_exhausted() ? ceres::SOLVER_TERMINATE_SUCCESSFULLY
                                       : ceres::SOLVER_CONTINUE;
  }

 private:
  const CountingProblem& problem_;
};

// Ceres logs some terminations through glog (to stderr, whatever Solver::Options::logging_type
// says); the record's message already carries them, so glog keeps to fatal errors.
void QuietenGlog() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (!google::IsGoogleLoggingInitialized()) google::InitGoogleLogging("suspopt");
    FLAGS_minloglevel = google::GLOG_FATAL;
  });
}

SolverStatus StatusOf(ceres::TerminationType type) {
  switch (type) {
    case ceres::CONVERGENCE:
      return SolverStatus::kConverged;
    case ceres::NO_CONVERGENCE:
      return SolverStatus::kIterationLimit;
    case ceres::USER_SUCCESS:  // only the budget callback stops a solve
      return SolverStatus::kIterationLimit;
    case ceres::FAILURE:
      return SolverStatus::kNumericalFailure;
    default:
      return SolverStatus::kFailed;
  }
}

}  // namespace

std::string CeresSolver::Unsupported(const Problem& problem) const {
  if (!problem.is_least_squares())
    return "ceres solves least-squares problems; '" + problem.name() + "' has a scalar objective";
  if (!problem.has_derivatives())
    return "ceres here needs exact derivatives; '" + problem.name() + "' has none";
  if (problem.has_constraints())
    return "ceres handles bounds only; '" + problem.name() + "' has general constraints";
  return {};
}

nlohmann::json CeresSolver::options() const {
  return {{"method", "levenberg_marquardt"},
          {"linear_solver", "dense_qr"},
          {"max_iterations", options_.max_iterations},
          {"function_tolerance", options_.function_tolerance},
          {"gradient_tolerance", options_.gradient_tolerance},
          {"parameter_tolerance", options_.parameter_tolerance},
          {"nonmonotonic_steps", options_.nonmonotonic_steps},
          {"cost_only_line_search", options_.cost_only_line_search}};
}

void CeresSolver::Minimize(const CountingProblem& problem, const SolveLimits&,
                           SolverSummary* summary) const {
  QuietenGlog();
  Eigen::VectorXd x = problem.start();
  const Eigen::VectorXd lower = problem.lower_bounds();
  const Eigen::VectorXd upper = problem.upper_bounds();

  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem ceres_problem(problem_options);
  ProblemCostFunction cost(problem);
  ceres_problem.AddResidualBlock(&cost, nullptr, x.data());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const int index = static_cast<int>(i);
    if (std::isfinite(lower[i])) ceres_problem.SetParameterLowerBound(x.data(), index, lower[i]);
    if (std::isfinite(upper[i])) ceres_problem.SetParameterUpperBound(x.data(), index, upper[i]);
  }
  ceres::Solver::Options options;
  options.minimizer_type = ceres::TRUST_REGION;
  options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = options_.max_iterations;
  options.function_tolerance = options_.function_tolerance;
  options.gradient_tolerance = options_.gradient_tolerance;
  options.parameter_tolerance = options_.parameter_tolerance;
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  options.use_nonmonotonic_steps = options_.nonmonotonic_steps;
  if (options_.cost_only_line_search) options.line_search_interpolation_type = ceres::QUADRATIC;
  BudgetCallback budget(problem);
  if (problem.max_evaluations() > 0) {
    options.callbacks.push_back(&budget);
  }
  ceres::Solver::Summary ceres_summary;
  ceres::Solve(options, &ceres_problem, &ceres_summary);

  summary->status = StatusOf(ceres_summary.termination_type);
  summary->message = ceres_summary.message;
  summary->parameters = x;
  summary->iterations = ceres_summary.num_successful_steps + ceres_summary.num_unsuccessful_steps;
}

}  // namespace suspopt
