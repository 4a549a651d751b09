#include "solvers/ceres_solver.h"

#include <ceres/ceres.h>
#include <glog/logging.h>

#include <algorithm>
#include <limits>
#include <mutex>
#include <nlohmann/json.hpp>
#include <utility>
#include <vector>

namespace suspopt {
namespace {

using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// One residual block holding the whole problem, with the parameters not in `free` held at their
// values in `x`: Ceres sees the free ones only.
class ProblemCostFunction final : public ceres::CostFunction {
 public:
  ProblemCostFunction(const Problem& problem, const Eigen::VectorXd& x, std::vector<int> free)
      : problem_(problem),
        free_(std::move(free)),
        x_(x),
        full_jacobian_(free_.size() == static_cast<size_t>(x.size()) ? 0 : problem.residual_count(),
                       x.size()) {
    set_num_residuals(problem.residual_count());
    mutable_parameter_block_sizes()->push_back(static_cast<int>(free_.size()));
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    double* jacobian = jacobians != nullptr ? jacobians[0] : nullptr;
    if (full_jacobian_.size() == 0) return problem_.Residuals(parameters[0], residuals, jacobian);
    const auto free_count = static_cast<Eigen::Index>(free_.size());
    x_(free_) = Eigen::Map<const Eigen::VectorXd>(parameters[0], free_count);
    if (jacobian == nullptr) return problem_.Residuals(x_.data(), residuals, nullptr);
    if (!problem_.Residuals(x_.data(), residuals, full_jacobian_.data())) return false;
    Eigen::Map<RowMajorMatrix>(jacobian, full_jacobian_.rows(), free_count) =
        full_jacobian_(Eigen::all, free_);
    return true;
  }

 private:
  const Problem& problem_;
  const std::vector<int> free_;
  // Scratch: Ceres evaluates from one thread here (Solver::Options::num_threads = 1).
  mutable Eigen::VectorXd x_;
  mutable RowMajorMatrix full_jacobian_;
};

// The whole problem evaluated once per Ceres evaluation, at the point the parameter blocks (the
// entries of x) hold: Ceres calls PrepareForEvaluation before it evaluates any residual block,
// and each block then reads its row from here.
class SparseEvaluation final : public ceres::EvaluationCallback {
 public:
  SparseEvaluation(const CountingProblem& problem, const double* x)
      : problem_(problem),
        pattern_(*problem.residual_sparsity()),
        x_(x),
        residuals_(static_cast<std::size_t>(problem.residual_count())),
        values_(pattern_.nonzeros()),
        row_start_(pattern_.RowStarts()) {}

  void PrepareForEvaluation(bool evaluate_jacobians, bool /*new_evaluation_point*/) override {
    ok_ = problem_.SparseResiduals(x_, residuals_.data(),
                                   evaluate_jacobians ? values_.data() : nullptr);
  }

  bool ok() const { return ok_; }
  double residual(int row) const { return residuals_[static_cast<std::size_t>(row)]; }
  // The row's entries: [row_start(row), row_start(row + 1)) into the pattern and the values.
  std::size_t row_start(int row) const { return row_start_[static_cast<std::size_t>(row)]; }
  double value(std::size_t k) const { return values_[k]; }
  int column(std::size_t k) const { return pattern_.cols[k]; }

 private:
  const CountingProblem& problem_;
  const SparsityPattern& pattern_;
  const double* const x_;
  std::vector<double> residuals_;
  std::vector<double> values_;
  std::vector<std::size_t> row_start_;
  bool ok_ = false;
};

// Residual `row` of the problem, on the parameter blocks of its row's columns (one scalar each).
class SparseRowCost final : public ceres::CostFunction {
 public:
  SparseRowCost(const SparseEvaluation& evaluation, int row) : evaluation_(evaluation), row_(row) {
    set_num_residuals(1);
    const std::size_t end = evaluation.row_start(row + 1);
    for (std::size_t k = evaluation.row_start(row); k < end; ++k) {
      mutable_parameter_block_sizes()->push_back(1);
    }
  }

  bool Evaluate(double const* const* /*parameters*/, double* residuals,
                double** jacobians) const override {
    if (!evaluation_.ok()) return false;
    residuals[0] = evaluation_.residual(row_);
    if (jacobians == nullptr) return true;
    const std::size_t first = evaluation_.row_start(row_);
    const std::size_t end = evaluation_.row_start(row_ + 1);
    for (std::size_t k = first; k < end; ++k) {
      if (jacobians[k - first] != nullptr) jacobians[k - first][0] = evaluation_.value(k);
    }
    return true;
  }

 private:
  const SparseEvaluation& evaluation_;
  const int row_;
};

// Ends a round once the same free parameters have sat on their bounds for `steps` successful
// steps in a row. Reads the iterate, so Solver::Options::update_state_every_iteration must be set.
class ActiveBoundsWatch final : public ceres::IterationCallback {
 public:
  ActiveBoundsWatch(const Eigen::VectorXd& x, const Eigen::VectorXd& lower,
                    const Eigen::VectorXd& upper, int steps)
      : x_(x), lower_(lower), upper_(upper), steps_(steps) {}

  ceres::CallbackReturnType operator()(const ceres::IterationSummary& iteration) override {
    if (!iteration.step_is_successful) return ceres::SOLVER_CONTINUE;
    std::vector<int> active;
    for (Eigen::Index i = 0; i < x_.size(); ++i)
      if (x_[i] <= lower_[i] || x_[i] >= upper_[i]) active.push_back(static_cast<int>(i));
    same_steps_ = !active.empty() && active == active_ ? same_steps_ + 1 : 0;
    active_ = std::move(active);
    stalled_ = !active_.empty() && same_steps_ + 1 >= steps_;
    return stalled_ ? ceres::SOLVER_TERMINATE_SUCCESSFULLY : ceres::SOLVER_CONTINUE;
  }

  bool stalled() const { return stalled_; }
  // Indices into the round's free parameters.
  const std::vector<int>& active() const { return active_; }

 private:
  const Eigen::VectorXd& x_;
  const Eigen::VectorXd& lower_;
  const Eigen::VectorXd& upper_;
  const int steps_;
  std::vector<int> active_;
  int same_steps_ = 0;
  bool stalled_ = false;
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
    case ceres::USER_SUCCESS:  // the budget, or a round's watch at the iteration limit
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
          {"sparse_linear_solver", "sparse_normal_cholesky (SuiteSparse)"},
          {"max_iterations", options_.max_iterations},
          {"function_tolerance", options_.function_tolerance},
          {"gradient_tolerance", options_.gradient_tolerance},
          {"parameter_tolerance", options_.parameter_tolerance},
          {"nonmonotonic_steps", options_.nonmonotonic_steps},
          {"cost_only_line_search", options_.cost_only_line_search},
          {"hold_active_bounds", options_.hold_active_bounds}};
}

namespace {

struct RoundResult {
  ceres::TerminationType termination = ceres::FAILURE;
  std::string message;
  int iterations = 0;
  double final_radius = 0.0;
  bool stalled = false;
  std::vector<int> newly_active;  // indices into the whole parameter vector
};

// Options both paths share.
ceres::Solver::Options SolverOptions(const CeresOptions& settings, int max_iterations) {
  ceres::Solver::Options options;
  options.minimizer_type = ceres::TRUST_REGION;
  options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = max_iterations;
  options.function_tolerance = settings.function_tolerance;
  options.gradient_tolerance = settings.gradient_tolerance;
  options.parameter_tolerance = settings.parameter_tolerance;
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  options.use_nonmonotonic_steps = settings.nonmonotonic_steps;
  if (settings.cost_only_line_search) options.line_search_interpolation_type = ceres::QUADRATIC;
  return options;
}

// The sparse path (CeresSolver::uses_residual_sparsity), a round as SolveRound's: a parameter
// block per parameter, the held ones constant; from and into `x`.
RoundResult SolveSparseRound(const CountingProblem& problem, const CeresOptions& settings,
                             const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                             const std::vector<bool>& held, int max_iterations, double radius,
                             bool watch_bounds, Eigen::VectorXd* x) {
  SparseEvaluation evaluation(problem, x->data());
  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  problem_options.evaluation_callback = &evaluation;
  ceres::Problem ceres_problem(problem_options);
  const SparsityPattern& pattern = *problem.residual_sparsity();
  for (Eigen::Index j = 0; j < x->size(); ++j) {
    double* block = x->data() + j;
    ceres_problem.AddParameterBlock(block, 1);
    if (held[static_cast<std::size_t>(j)]) {
      ceres_problem.SetParameterBlockConstant(block);
      continue;
    }
    if (std::isfinite(lower[j])) ceres_problem.SetParameterLowerBound(block, 0, lower[j]);
    if (std::isfinite(upper[j])) ceres_problem.SetParameterUpperBound(block, 0, upper[j]);
  }
  std::vector<double*> blocks;
  for (int row = 0; row < problem.residual_count(); ++row) {
    // A residual of no parameter is a constant: it moves no step (the cost is the protocol's).
    if (evaluation.row_start(row) == evaluation.row_start(row + 1)) continue;
    blocks.clear();
    for (std::size_t k = evaluation.row_start(row); k < evaluation.row_start(row + 1); ++k) {
      blocks.push_back(x->data() + pattern.cols[k]);
    }
    ceres_problem.AddResidualBlock(new SparseRowCost(evaluation, row), nullptr, blocks);
  }
  ceres::Solver::Options options = SolverOptions(settings, max_iterations);
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  if (radius > 0.0) options.initial_trust_region_radius = radius;
  BudgetCallback budget(problem);
  options.callbacks.push_back(&budget);  // a budget, or an interrupt
  // The watch sees the free parameters' bounds only: the held ones sit on theirs throughout.
  Eigen::VectorXd watched_lower = lower, watched_upper = upper;
  for (Eigen::Index j = 0; j < x->size(); ++j) {
    if (!held[static_cast<std::size_t>(j)]) continue;
    watched_lower[j] = -std::numeric_limits<double>::infinity();
    watched_upper[j] = std::numeric_limits<double>::infinity();
  }
  ActiveBoundsWatch watch(*x, watched_lower, watched_upper, CeresSolver::kStallSteps);
  if (watch_bounds) {
    options.callbacks.push_back(&watch);
    options.update_state_every_iteration = true;
  }
  ceres::Solver::Summary summary;
  ceres::Solve(options, &ceres_problem, &summary);
  RoundResult result;
  result.termination = summary.termination_type;
  result.message = summary.message;
  result.iterations = summary.num_successful_steps + summary.num_unsuccessful_steps;
  if (!summary.iterations.empty())
    result.final_radius = summary.iterations.back().trust_region_radius;
  result.stalled = watch.stalled() && !problem.budget_exhausted();
  if (result.stalled) result.newly_active = watch.active();
  return result;
}

// One Ceres solve for the parameters not held, from and into `x`; `all_lower` and `all_upper`
// are the problem's bounds.
RoundResult SolveRound(const CountingProblem& problem, const CeresOptions& settings,
                       const Eigen::VectorXd& all_lower, const Eigen::VectorXd& all_upper,
                       const std::vector<bool>& held, int max_iterations, double radius,
                       bool watch_bounds, Eigen::VectorXd* x) {
  std::vector<int> free;
  for (Eigen::Index i = 0; i < x->size(); ++i)
    if (!held[i]) free.push_back(static_cast<int>(i));
  RoundResult result;
  if (free.empty()) {
    result.termination = ceres::CONVERGENCE;
    result.message = "every parameter is held on a bound";
    return result;
  }
  const Eigen::VectorXd lower = all_lower(free);
  const Eigen::VectorXd upper = all_upper(free);
  Eigen::VectorXd y = (*x)(free);

  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem ceres_problem(problem_options);
  ProblemCostFunction cost(problem, *x, free);
  ceres_problem.AddResidualBlock(&cost, nullptr, y.data());
  for (Eigen::Index i = 0; i < y.size(); ++i) {
    const int index = static_cast<int>(i);
    if (std::isfinite(lower[i])) ceres_problem.SetParameterLowerBound(y.data(), index, lower[i]);
    if (std::isfinite(upper[i])) ceres_problem.SetParameterUpperBound(y.data(), index, upper[i]);
  }
  ceres::Solver::Options options = SolverOptions(settings, max_iterations);
  if (radius > 0.0) options.initial_trust_region_radius = radius;
  BudgetCallback budget(problem);
  options.callbacks.push_back(&budget);  // a budget, or an interrupt
  ActiveBoundsWatch watch(y, lower, upper, CeresSolver::kStallSteps);
  if (watch_bounds) {
    options.callbacks.push_back(&watch);
    options.update_state_every_iteration = true;
  }
  ceres::Solver::Summary summary;
  ceres::Solve(options, &ceres_problem, &summary);

  (*x)(free) = y;
  result.termination = summary.termination_type;
  result.message = summary.message;
  result.iterations = summary.num_successful_steps + summary.num_unsuccessful_steps;
  if (!summary.iterations.empty())
    result.final_radius = summary.iterations.back().trust_region_radius;
  result.stalled = watch.stalled() && !problem.budget_exhausted();
  if (result.stalled)
    for (int k : watch.active()) result.newly_active.push_back(free[k]);
  return result;
}

// The held parameters whose gradient points into the box, where releasing them lowers the cost.
// Gradients below `tolerance` are taken as zero. Empty when the gradient cannot be evaluated.
std::vector<int> HeldToRelease(const CountingProblem& problem, const Eigen::VectorXd& lower,
                               const Eigen::VectorXd& upper, const Eigen::VectorXd& x,
                               const std::vector<bool>& held, double tolerance) {
  // Jᵀr, from the sparse Jacobian where the problem states one (Problem::Objective).
  Eigen::VectorXd gradient(x.size());
  double cost = 0.0;
  if (!problem.Objective(x.data(), &cost, gradient.data())) return {};
  std::vector<int> release;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    if (!held[i] || lower[i] >= upper[i]) continue;  // a parameter its bounds fix stays held
    const double inward = x[i] <= lower[i] ? -gradient[i] : gradient[i];
    if (inward > tolerance) release.push_back(static_cast<int>(i));
  }
  return release;
}

}  // namespace

void CeresSolver::Minimize(const CountingProblem& problem, const SolveLimits&,
                           SolverSummary* summary) const {
  QuietenGlog();
  Eigen::VectorXd x = problem.start();
  const bool sparse = problem.residual_sparsity() != nullptr;
  // Ceres refuses a parameter whose bounds are equal ("infeasible bound"): it is held throughout.
  const Eigen::VectorXd lower = problem.lower_bounds();
  const Eigen::VectorXd upper = problem.upper_bounds();
  std::vector<bool> fixed(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) fixed[i] = lower[i] >= upper[i];
  std::vector<bool> held = fixed;
  int iterations = 0;
  int rounds = 0;
  double radius = 0.0;
  RoundResult round;
  while (true) {
    const bool watch = options_.hold_active_bounds && rounds < kMaxRounds;
    if (!watch) held = fixed;
    const int budget = std::max(0, options_.max_iterations - iterations);
    round = sparse
                ? SolveSparseRound(problem, options_, lower, upper, held, budget, radius, watch, &x)
                : SolveRound(problem, options_, lower, upper, held, budget, radius, watch, &x);
    ++rounds;
    iterations += round.iterations;
    if (iterations >= options_.max_iterations || !watch) break;
    if (round.stalled) {
      for (int i : round.newly_active) held[i] = true;
      radius = round.final_radius;
      continue;
    }
    if (round.termination != ceres::CONVERGENCE || held == fixed) break;
    // The gradient test that Ceres applies to its free parameters, applied to the held ones.
    const std::vector<int> release =
        HeldToRelease(problem, lower, upper, x, held, std::max(options_.gradient_tolerance, 1e-8));
    if (release.empty() || problem.budget_exhausted()) break;
    for (int i : release) held[i] = false;
    radius = round.final_radius;
  }
  summary->status = StatusOf(round.termination);
  summary->message = round.message;
  if (round.termination == ceres::USER_SUCCESS && !problem.budget_exhausted()) {
    // Ceres says "User callback returned SOLVER_TERMINATE_SUCCESSFULLY": a round's bound watch
    // ended at the iteration limit (the protocol names a spent budget itself).
    summary->message = "iteration limit of " + std::to_string(options_.max_iterations) +
                       " reached (the last round ended on its active bounds)";
  }
  if (rounds > 1) {
    const auto count =
        std::count(held.begin(), held.end(), true) - std::count(fixed.begin(), fixed.end(), true);
    summary->message +=
        " (round " + std::to_string(rounds) + ", " + std::to_string(count) +
        (count == 1 ? " parameter held on its bound)" : " parameters held on their bounds)");
  }
  summary->parameters = x;
  summary->iterations = iterations;
}

CeresOptions WholeMechanismCeresOptions(const SolverSettings& settings) {
  CeresOptions options;
  options.max_iterations = settings.max_iterations > 0 ? settings.max_iterations : 1000;
  options.function_tolerance = 1e-10;
  options.gradient_tolerance = 1e-10;
  options.parameter_tolerance = 1e-10;
  options.cost_only_line_search = true;
  return options;
}

void RegisterCeresSolvers(SolverRegistry& registry) {
  registry.Add({.name = "ceres",
                .help = "Ceres Levenberg-Marquardt (dense QR), least squares with bounds and exact "
                        "Jacobians",
                .uses = {SolverUse::kGeneral, SolverUse::kWholeMechanism},
                .make = [](const SolverSettings& settings, SolverUse use) {
                  if (use == SolverUse::kWholeMechanism) {
                    return std::make_unique<CeresSolver>(WholeMechanismCeresOptions(settings));
                  }
                  CeresOptions options;
                  if (settings.max_iterations > 0) options.max_iterations = settings.max_iterations;
                  return std::make_unique<CeresSolver>(options);
                }});
}

}  // namespace suspopt
