#include "core/opt/solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "core/common/input_limits.h"
#include "core/common/interrupt.h"
#include "core/opt/first_order_error.h"

namespace suspopt {

std::string ToString(SolverStatus status) {
  switch (status) {
    case SolverStatus::kConverged:
      return "converged";
    case SolverStatus::kIterationLimit:
      return "iteration_limit";
    case SolverStatus::kInfeasible:
      return "infeasible";
    case SolverStatus::kNumericalFailure:
      return "numerical_failure";
    case SolverStatus::kUnsupported:
      return "unsupported";
    case SolverStatus::kFailed:
      return "failed";
  }
  return "failed";
}

std::string SolverSummary::BriefReport() const {
  char line[512];
  const std::string steps = iterations >= 0 ? std::to_string(iterations) + " iterations, " : "";
  std::snprintf(
      line, sizeof line,
      "%s on %s: %s, cost %.6g -> %.6g, violation %.3g, %s%d/%d evaluations, %.3g ms (%s)",
      solver.c_str(), problem.c_str(), ToString(status).c_str(), initial_cost, final_cost,
      constraint_violation, steps.c_str(), evaluations.function_evaluations(),
      evaluations.derivative_evaluations(), wall_time_s * 1e3, message.c_str());
  return line;
}

SolverSummary SolverSummaryFromJson(const nlohmann::json& j) {
  const auto number = [](const nlohmann::json& v) {
    return v.is_number() ? v.get<double>() : std::numeric_limits<double>::quiet_NaN();
  };
  SolverSummary s;
  s.solver = j.at("solver");
  s.problem = j.at("problem");
  const std::string status = j.at("status");
  for (SolverStatus candidate :
       {SolverStatus::kConverged, SolverStatus::kIterationLimit, SolverStatus::kInfeasible,
        SolverStatus::kNumericalFailure, SolverStatus::kUnsupported, SolverStatus::kFailed}) {
    if (ToString(candidate) == status) s.status = candidate;
  }
  s.message = j.at("message");
  const std::vector<double> parameters = j.at("parameters");
  s.parameters = Eigen::Map<const Eigen::VectorXd>(parameters.data(),
                                                   static_cast<Eigen::Index>(parameters.size()));
  s.initial_cost = number(j.at("initial_cost"));
  s.final_cost = number(j.at("final_cost"));
  s.constraint_violation = number(j.at("constraint_violation"));
  s.gradient_norm = j.contains("gradient_norm") ? number(j.at("gradient_norm"))
                                                : std::numeric_limits<double>::quiet_NaN();
  s.iterations = j.at("iterations").is_null() ? -1 : j.at("iterations").get<int>();
  s.evaluations = EvaluationCountsFromJson(j.at("evaluations"));
  for (const nlohmann::json& point : j.at("history")) {
    s.history.push_back({.evaluation = point.at(0).get<int>(),
                         .best_cost = point.at(1).get<double>(),
                         .derivative_evaluations = point.at(2).get<int>()});
  }
  s.wall_time_s = j.at("wall_time_s");
  return s;
}

namespace {

// f(x), NaN when it cannot be evaluated (false, non-finite or an exception).
double CostAt(const Problem& problem, const Eigen::VectorXd& x) {
  double value = std::numeric_limits<double>::quiet_NaN();
  try {
    if (!problem.Objective(x.data(), &value, nullptr))
      value = std::numeric_limits<double>::quiet_NaN();
  } catch (...) {
    value = std::numeric_limits<double>::quiet_NaN();
  }
  return std::isfinite(value) ? value : std::numeric_limits<double>::quiet_NaN();
}

double ViolationAt(const Problem& problem, const Eigen::VectorXd& x) {
  try {
    return ConstraintViolation(problem, x);
  } catch (...) {
    return std::numeric_limits<double>::infinity();
  }
}

// Why `problem` is too large for dense derivatives (empty when it is not): sizes as doubles, so
// that no product overflows. A solver of sparse least squares holds no dense Jacobian of the
// residuals and no n × n matrix.
std::string DenseSizeRefusal(const Problem& problem, bool sparse_residuals, bool sparse_hessian) {
  const double n = problem.parameter_count();
  const double residuals = sparse_residuals ? 0.0 : static_cast<double>(problem.residual_count());
  const double largest =
      std::max({residuals * n, static_cast<double>(problem.constraint_count()) * n,
                sparse_residuals || sparse_hessian ? 0.0 : n * n});
  if (largest <= limits::kMaxDenseDerivativeDoubles) return {};
  std::ostringstream text;
  text << "'" << problem.name() << "' has " << problem.parameter_count() << " parameters, "
       << problem.residual_count() << " residuals and " << problem.constraint_count()
       << " constraints: its dense derivatives would hold " << largest << " doubles ("
       << largest * 8.0 / (1u << 30) << " GiB), beyond the " << limits::kMaxDenseDerivativeDoubles
       << " (1 GiB) a solve holds";
  return text.str();
}

// Why `problem`'s start, bounds or sparsity patterns cannot be solved from (empty: they can);
// *start the start projected into the bounds.
std::string StartProblem(const Problem& problem, Eigen::VectorXd* start) {
  try {
    *start = ProjectIntoBounds(problem.start(), problem.lower_bounds(), problem.upper_bounds());
  } catch (const std::exception& e) {
    return std::string("the problem's start or bounds failed: ") + e.what();
  }
  if (start->size() != problem.parameter_count() || !start->allFinite()) {
    return "the start is not a finite point of the problem's dimension";
  }
  if (const SparsityPattern* pattern = problem.residual_sparsity(); pattern != nullptr) {
    const std::string why = pattern->Problem(problem.residual_count(), problem.parameter_count());
    if (!why.empty()) return "'" + problem.name() + "': " + why;
  }
  if (const SparsityPattern* pattern = problem.hessian_sparsity();
      pattern != nullptr && problem.has_hessian()) {
    const std::string why = pattern->LowerTriangleProblem(problem.parameter_count());
    if (!why.empty()) return "'" + problem.name() + "': Hessian: " + why;
  }
  if (InterruptRequested()) return "interrupted before the solve began";
  return {};
}

// The protocol's verdict on a finished solve of `problem` from `start`: a result that cannot be
// evaluated, or that stayed at a start whose every neighbour failed, is no convergence; the
// result's cost, violation and (when asked) first-order error; a spent budget.
void Judge(const Problem& problem, const Eigen::VectorXd& start, const CountingProblem& counted,
           const SolveLimits& limits, SolverSummary* summary) {
  if (summary->parameters.size() != problem.parameter_count()) {
    summary->parameters = start;
    if (summary->status == SolverStatus::kConverged) summary->status = SolverStatus::kFailed;
  }
  summary->final_cost = CostAt(problem, summary->parameters);
  if (!std::isfinite(summary->final_cost) && summary->status == SolverStatus::kConverged) {
    summary->status = SolverStatus::kNumericalFailure;
    summary->message = "the result cannot be evaluated (" + summary->message + ")";
  }
  if (summary->status == SolverStatus::kConverged && counted.counts().failed > 0 &&
      summary->parameters == start &&
      FirstOrderError(problem, start) > 1e-6 * std::max(1.0, std::abs(summary->final_cost))) {
    // Every step away from the start failed to evaluate (NaN, outside the domain) and the solver
    // stopped there, where the gradient says it is no minimum (Ceres: the trust region shrank to
    // its minimum radius, or to steps too small to move x).
    summary->status = SolverStatus::kNumericalFailure;
    summary->message = "every step away from the start failed to evaluate (" +
                       std::to_string(counted.counts().failed) + " failed evaluations; " +
                       summary->message + ")";
  }
  summary->constraint_violation = ViolationAt(problem, summary->parameters);
  if (limits.record_gradient_norm) {
    summary->gradient_norm = FirstOrderError(problem, summary->parameters);
  }
  if (counted.budget_exhausted() && summary->status != SolverStatus::kConverged &&
      summary->status != SolverStatus::kFailed) {
    summary->status = SolverStatus::kIterationLimit;
    summary->message = "evaluation budget of " + std::to_string(limits.max_evaluations) +
                       " reached (" + summary->message + ")";
  }
}

}  // namespace

std::string Solver::Refusal(const Problem& problem) const {
  if (problem.objective_count() != 1) {
    std::ostringstream text;
    text << "'" << problem.name() << "' has " << problem.objective_count()
         << " objectives; a solver minimises one (ParetoSearch takes several)";
    return text.str();
  }
  const std::string dense = DenseSizeRefusal(
      problem, uses_residual_sparsity() && problem.residual_sparsity() != nullptr,
      uses_hessian_sparsity() && problem.has_hessian() && problem.hessian_sparsity() != nullptr);
  return dense.empty() ? Unsupported(problem) : dense;
}

void Solver::GuardedMinimize(const CountingProblem& counted, const SolveLimits& limits,
                             SolverSummary* summary) const {
  summary->status = SolverStatus::kFailed;
  try {
    Minimize(counted, limits, summary);
  } catch (const std::exception& e) {
    summary->status = SolverStatus::kFailed;
    summary->message = "exception inside " + name() + ": " + e.what();
  } catch (...) {
    summary->status = SolverStatus::kFailed;
    summary->message = "unknown exception inside " + name();
  }
  if (const std::string violation = counted.contract_violation(); !violation.empty()) {
    summary->status = SolverStatus::kFailed;
    summary->message = violation;
  }
  summary->evaluations += counted.counts();
  if (limits.record_history && summary->history.empty()) summary->history = counted.history();
}

SolverSummary Solver::Solve(const Problem& problem, const SolveLimits& limits) const {
  const auto started = std::chrono::steady_clock::now();
  SolverSummary summary;
  summary.solver = name();
  summary.problem = problem.name();
  summary.message = Refusal(problem);
  if (!summary.message.empty()) {
    summary.status = SolverStatus::kUnsupported;
    return summary;
  }
  const auto finish = [&] {
    summary.wall_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return summary;
  };
  Eigen::VectorXd start;
  summary.message = StartProblem(problem, &start);
  if (!summary.message.empty()) {
    summary.status = SolverStatus::kFailed;
    summary.parameters = start;
    return finish();
  }
  summary.parameters = start;
  summary.initial_cost = CostAt(problem, start);
  CountingProblem counted(problem, start, limits);
  GuardedMinimize(counted, limits, &summary);
  if (InterruptRequested()) {
    // No evaluation more: the caller stops (a Python callback is not called again).
    summary.status = SolverStatus::kFailed;
    summary.message = "interrupted (" + summary.message + ")";
    if (summary.parameters.size() != problem.parameter_count()) summary.parameters = start;
    return finish();
  }
  Judge(problem, start, counted, limits, &summary);
  return finish();
}

nlohmann::json ToJson(const SolverSummary& s) {
  const auto number = [](double v) {
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
  };
  nlohmann::json history = nlohmann::json::array();
  for (const HistoryPoint& p : s.history) {
    history.push_back({p.evaluation, p.best_cost, p.derivative_evaluations});
  }
  return {{"solver", s.solver},
          {"problem", s.problem},
          {"status", ToString(s.status)},
          {"message", s.message},
          {"parameters",
           std::vector<double>(s.parameters.data(), s.parameters.data() + s.parameters.size())},
          {"initial_cost", number(s.initial_cost)},
          {"final_cost", number(s.final_cost)},
          {"constraint_violation", number(s.constraint_violation)},
          {"gradient_norm", number(s.gradient_norm)},
          {"iterations", s.iterations >= 0 ? nlohmann::json(s.iterations) : nlohmann::json()},
          {"evaluations", ToJson(s.evaluations)},
          {"history", history},
          {"wall_time_s", s.wall_time_s}};
}

}  // namespace suspopt
