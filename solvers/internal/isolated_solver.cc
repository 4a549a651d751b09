#include "solvers/internal/isolated_solver.h"

#include <nlohmann/json.hpp>
#include <string>

#include "solvers/internal/child_process.h"

namespace suspopt {

nlohmann::json IsolatedSolver::options() const {
  nlohmann::json options = inner_->options();
  options["isolated_process"] = true;
  return options;
}

void IsolatedSolver::Minimize(const CountingProblem& problem, const SolveLimits& limits,
                              SolverSummary* summary) const {
  const ChildOutcome child =
      RunInChild([&] { return ToJson(inner_->Solve(problem.inner(), limits)).dump(); });
  summary->status = SolverStatus::kFailed;
  switch (child.kind) {
    case ChildOutcome::Kind::kFinished:
      try {
        const SolverSummary inner = SolverSummaryFromJson(nlohmann::json::parse(child.output));
        summary->status = inner.status;
        summary->message = inner.message;
        summary->parameters = inner.parameters;
        summary->iterations = inner.iterations;
        summary->evaluations += inner.evaluations;
        summary->history = inner.history;
      } catch (const std::exception& e) {
        summary->message = std::string("unreadable solver record: ") + e.what();
      }
      return;
    case ChildOutcome::Kind::kSignaled:
      summary->message = "the solver crashed: signal " + std::to_string(child.signal) + " (" +
                         strsignal(child.signal) + ")";
      return;
    default:
      summary->message = "the solver process " + child.Describe(0.0);
      return;
  }
}

}  // namespace suspopt
