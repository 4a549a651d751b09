#include "core/solver.h"

#include <cstdio>
#include <limits>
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
  s.iterations = j.at("iterations");
  s.residual_evaluations = j.at("residual_evaluations");
  s.jacobian_evaluations = j.at("jacobian_evaluations");
  s.wall_time_s = j.at("wall_time_s");
  return s;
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
