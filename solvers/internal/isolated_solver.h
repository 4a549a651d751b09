// Runs another solver in a child process, so that a crash inside it is a reported failure.
#pragma once

#include <memory>

#include "core/opt/solver.h"

namespace suspopt {

// Decorator: every Solve forks, runs the wrapped solver's Solve in the child and reads its record
// back through a pipe (evaluations, iterations and history are the child's). A child killed by a
// signal (MUMPS aborts inside Ipopt, a segmentation fault) gives status kFailed with the signal in
// the message; the calling process survives. Name, options and supported problems are the wrapped
// solver's. Costs one fork per solve (about a millisecond); the wrapped solver's state made before
// the fork (Ipopt's application) is reused.
class IsolatedSolver final : public Solver {
 public:
  explicit IsolatedSolver(std::unique_ptr<Solver> inner) : inner_(std::move(inner)) {}
  std::string name() const override { return inner_->name(); }
  std::string Unsupported(const Problem& problem) const override {
    return inner_->Unsupported(problem);
  }
  bool handles_constraints() const override { return inner_->handles_constraints(); }
  bool uses_residual_sparsity() const override { return inner_->uses_residual_sparsity(); }
  bool uses_hessian_sparsity() const override { return inner_->uses_hessian_sparsity(); }
  nlohmann::json options() const override;

 private:
  void Minimize(const CountingProblem& problem, const SolveLimits& limits,
                SolverSummary* summary) const override;

  std::unique_ptr<Solver> inner_;
};

}  // namespace suspopt
