#include "solvers/portfolio_solver.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>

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

bool PortfolioSolver::uses_residual_sparsity() const {
  for (const auto& m : members_) {
    if (m->uses_residual_sparsity()) return true;
  }
  return false;
}

bool PortfolioSolver::uses_hessian_sparsity() const {
  for (const auto& m : members_) {
    if (m->uses_hessian_sparsity()) return true;
  }
  return false;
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

void PortfolioSolver::Minimize(const CountingProblem& problem, const SolveLimits& limits,
                               SolverSummary* summary) const {
  const auto better = [](const SolverSummary& a, const SolverSummary& b) {
    if (a.converged() != b.converged()) return a.converged();
    const double ca = std::isfinite(a.final_cost) ? a.final_cost : INFINITY;
    const double cb = std::isfinite(b.final_cost) ? b.final_cost : INFINITY;
    return ca < cb;
  };
  std::optional<SolverSummary> best;
  int iterations = 0;
  bool iterations_known = true;
  std::string story, chosen;
  std::vector<HistoryPoint> history;
  int spent = 0;              // function evaluations of the members so far
  int spent_derivatives = 0;  // and derivative evaluations
  for (const auto& m : members_) {
    if (!m->Unsupported(problem.inner()).empty()) continue;
    SolveLimits member_limits = limits;
    if (limits.max_evaluations > 0) {
      if (spent >= limits.max_evaluations) break;
      member_limits.max_evaluations = limits.max_evaluations - spent;
    }
    SolverSummary s = m->Solve(problem.inner(), member_limits);
    for (const HistoryPoint& p : s.history) {
      if (history.empty() || p.best_cost < history.back().best_cost)
        history.push_back({.evaluation = spent + p.evaluation,
                           .best_cost = p.best_cost,
                           .derivative_evaluations = spent_derivatives + p.derivative_evaluations});
    }
    spent += s.evaluations.function_evaluations();
    spent_derivatives += s.evaluations.derivative_evaluations();
    summary->evaluations += s.evaluations;
    if (s.iterations < 0) iterations_known = false;
    iterations += std::max(s.iterations, 0);
    char line[160];
    std::snprintf(line, sizeof line, "%s%s: %s, cost %.10g", story.empty() ? "" : "; ",
                  m->name().c_str(), ToString(s.status).c_str(), s.final_cost);
    story += line;
    if (!best || better(s, *best)) {
      best = std::move(s);
      chosen = m->name();
    }
  }
  if (!best) {
    summary->status = SolverStatus::kIterationLimit;
    summary->message = "the evaluation budget was spent before any member ran";
    return;
  }
  summary->status = best->status;
  summary->parameters = best->parameters;
  summary->iterations = iterations_known ? iterations : -1;
  summary->history = std::move(history);
  summary->message = "chose " + chosen + " (" + story + ")";
}

}  // namespace suspopt
