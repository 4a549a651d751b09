#include "solvers/portfolio_solver.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace suspopt {

PortfolioSolver::PortfolioSolver(std::vector<std::unique_ptr<Solver>> members)
    : members_(std::move(members)) {}

std::string PortfolioSolver::name() const {
  std::string joined;
  for (const auto& m : members_) {
    if (!joined.empty()) joined += '+';
    joined += m->name();
  }
  return joined;
}

std::string PortfolioSolver::Unsupported(const Problem& problem) const {
  std::string reasons;
  for (const auto& m : members_) {
    const std::string why = m->Unsupported(problem);
    if (why.empty()) return {};
    if (!reasons.empty()) reasons += "; ";
    reasons += why;
  }
  return reasons;
}

bool PortfolioSolver::handles_constraints() const {
  for (const auto& m : members_) {
    if (!m->handles_constraints()) return false;
  }
  return true;
}

nlohmann::json PortfolioSolver::options() const {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& m : members_) list.push_back({{"solver", m->name()}, {"options", m->options()}});
  return {{"portfolio", list}, {"choice", "lowest final cost among converged members"}};
}

SolverSummary PortfolioSolver::Solve(const Problem& problem) const {
  SolverSummary best = StartSummary(*this, problem);
  if (best.status == SolverStatus::kUnsupported) return best;
  const auto better = [](const SolverSummary& a, const SolverSummary& b) {
    if (a.converged() != b.converged()) return a.converged();
    const double ca = std::isfinite(a.final_cost) ? a.final_cost : INFINITY;
    const double cb = std::isfinite(b.final_cost) ? b.final_cost : INFINITY;
    return ca < cb;
  };
  bool have = false;
  int iterations = 0, residuals = 0, jacobians = 0;
  double time = 0.0;
  std::string story;
  std::string chosen;
  for (const auto& m : members_) {
    if (!m->Unsupported(problem).empty()) continue;
    SolverSummary s = m->Solve(problem);
    iterations += s.iterations;
    residuals += s.residual_evaluations;
    jacobians += s.jacobian_evaluations;
    time += s.wall_time_s;
    char line[160];
    std::snprintf(line, sizeof line, "%s%s: %s, cost %.10g", story.empty() ? "" : "; ",
                  m->name().c_str(), ToString(s.status).c_str(), s.final_cost);
    story += line;
    if (!have || better(s, best)) {
      best = std::move(s);
      chosen = m->name();
      have = true;
    }
  }
  best.solver = name();
  best.iterations = iterations;
  best.residual_evaluations = residuals;
  best.jacobian_evaluations = jacobians;
  best.wall_time_s = time;
  best.message = "chose " + chosen + " (" + story + ")";
  return best;
}

}  // namespace suspopt
