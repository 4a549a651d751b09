#include "solvers/isolated_solver.h"

#include <nlohmann/json.hpp>
#include <string>

#include "solvers/child_process.h"

namespace suspopt {

nlohmann::json IsolatedSolver::options() const {
  nlohmann::json options = inner_->options();
  options["isolated_process"] = true;
  return options;
}

SolverSummary IsolatedSolver::Solve(const Problem& problem) const {
  SolverSummary summary = StartSummary(*this, problem);
  if (summary.status == SolverStatus::kUnsupported) return summary;
  const ChildOutcome child = RunInChild([&] { return ToJson(inner_->Solve(problem)).dump(); });
  summary.status = SolverStatus::kFailed;
  switch (child.kind) {
    case ChildOutcome::Kind::kFinished:
      try {
        return SolverSummaryFromJson(nlohmann::json::parse(child.output));
      } catch (const std::exception& e) {
        summary.message = std::string("unreadable solver record: ") + e.what();
      }
      return summary;
    case ChildOutcome::Kind::kSignaled:
      summary.message = "the solver crashed: signal " + std::to_string(child.signal) + " (" +
                        strsignal(child.signal) + ")";
      return summary;
    default:
      summary.message = "the solver process " + child.Describe(0.0);
      return summary;
  }
}

}  // namespace suspopt
