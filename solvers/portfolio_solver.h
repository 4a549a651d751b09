// A portfolio of solvers: run each, keep the best result.
#pragma once

#include <memory>
#include <vector>

#include "core/opt/solver.h"

namespace suspopt {

// Runs every member that supports the problem, in order, and returns the converged result with
// the lowest final cost (when none converged, the lowest cost of all). Costs are comparable since
// every member minimises the same objective. The record sums the members' iterations and
// evaluations (a budget is shared: each member gets what the ones before it left), and its message
// says what each member reached. Its name is the members' joined by '+'.
class PortfolioSolver final : public Solver {
 public:
  explicit PortfolioSolver(std::vector<std::unique_ptr<Solver>> members);
  std::string name() const override;
  std::string Unsupported(const Problem& problem) const override;
  bool handles_constraints() const override;
  // When a member does: each member's own solve refuses what it cannot hold.
  bool uses_residual_sparsity() const override;
  bool uses_hessian_sparsity() const override;
  nlohmann::json options() const override;

 private:
  void Minimize(const CountingProblem& problem, const SolveLimits& limits,
                SolverSummary* summary) const override;

  std::vector<std::unique_ptr<Solver>> members_;
};

}  // namespace suspopt
