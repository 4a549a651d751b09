// The paper's linearized least squares for chassis-joint fits (eq. 9–22).
#pragma once

#include "core/opt/solver.h"
#include "solvers/solver_registry.h"

namespace suspopt {

// Solves a JointFitProblem by the paper's method: the sphere equation (eq. 9) is linear in
// (X, Y, Z) = −2c once the first position is subtracted (eq. 11); around the base solution X' (the
// base joint) the correction δ solves a_k δx + b_k δy + c_k δz = d_k (eq. 12–13) in the least-
// squares sense (eq. 14–16) and c = −(X' + δ)/2 (eq. 17–18). The correction is restricted to the
// problem's free directions (for RS/RR guidance the revolute axis of eq. 19–22 is frozen) and
// solved by SVD as the minimum-norm solution, which is eq. 16 without squaring the condition
// number. Declines every other problem. One linear solve: no iterations, no constraints.
class LinearizedLeastSquares final : public Solver {
 public:
  std::string name() const override { return "lls"; }
  std::string Unsupported(const Problem& problem) const override;
  bool handles_constraints() const override { return false; }
  nlohmann::json options() const override;

 private:
  // Evaluates nothing: the linear system comes from the fit's trajectories.
  void Minimize(const CountingProblem& problem, const SolveLimits& limits,
                SolverSummary* summary) const override;
};

// Registers "lls" (general use).
void RegisterLinearizedLeastSquares(SolverRegistry& registry);

}  // namespace suspopt
