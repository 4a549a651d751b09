#include "core/solver.h"

#include <cstdio>
#include <nlohmann/json.hpp>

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
  std::snprintf(line, sizeof line,
                "%s on %s: %s, cost %.6g -> %.6g, violation %.3g, %d iterations, %d/%d "
                "evaluations, %.3g ms (%s)",
                solver.c_str(), problem.c_str(), ToString(status).c_str(), initial_cost, final_cost,
                constraint_violation, iterations, residual_evaluations, jacobian_evaluations,
                wall_time_s * 1e3, message.c_str());
  return line;
}

SolverSummary StartSummary(const Solver& solver, const Problem& problem) {
  SolverSummary summary;
  summary.solver = solver.name();
  summary.problem = problem.name();
  summary.message = solver.Unsupported(problem);
  if (!summary.message.empty()) summary.status = SolverStatus::kUnsupported;
  return summary;
}

nlohmann::json ToJson(const SolverSummary& s) {
  const auto number = [](double v) {
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
  };
  return {{"solver", s.solver},
          {"problem", s.problem},
          {"status", ToString(s.status)},
          {"message", s.message},
          {"parameters",
           std::vector<double>(s.parameters.data(), s.parameters.data() + s.parameters.size())},
          {"initial_cost", number(s.initial_cost)},
          {"final_cost", number(s.final_cost)},
          {"constraint_violation", number(s.constraint_violation)},
          {"iterations", s.iterations},
          {"residual_evaluations", s.residual_evaluations},
          {"jacobian_evaluations", s.jacobian_evaluations},
          {"wall_time_s", s.wall_time_s}};
}

}  // namespace suspopt
