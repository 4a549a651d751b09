// NLopt algorithms: gradient-based SLSQP, derivative-free COBYLA and BOBYQA, global ISRES and CRS2.
#pragma once

#include <string>
#include <vector>

#include "core/opt/solver.h"
#include "solvers/solver_registry.h"

namespace suspopt {

struct NloptOptions {
  std::string algorithm = "slsqp";  // slsqp, cobyla, bobyqa, isres, crs2
  int max_evaluations = 0;          // 0: 20000 for local, 200000 for global algorithms
  double relative_x_tolerance = 1e-12;
  double relative_f_tolerance = 1e-15;
  double constraint_tolerance = 1e-10;
  unsigned seed = 20261213;  // global algorithms are stochastic: fixed for repeatability
};

// Minimises the problem's objective (½‖r‖² for least squares) with NLopt. Constraints
// lower ≤ c(x) ≤ upper become NLopt equality (lower = upper) and inequality (c − upper ≤ 0,
// lower − c ≤ 0) constraints. Declines what an algorithm cannot do: constraints for BOBYQA and
// CRS2, unbounded variables for ISRES and CRS2, a problem without exact derivatives for SLSQP.
// NLopt's methods cannot reject a point, so a failed evaluation ends the solve with
// kNumericalFailure at the last point NLopt returns. NLopt reports no iterations (-1).
class NloptSolver final : public Solver {
 public:
  explicit NloptSolver(NloptOptions options = {});
  std::string name() const override { return "nlopt-" + options_.algorithm; }
  std::string Unsupported(const Problem& problem) const override;
  bool handles_constraints() const override;
  nlohmann::json options() const override;

  // The algorithm names this adapter offers.
  static const std::vector<std::string>& Algorithms();

 private:
  void Minimize(const CountingProblem& problem, const SolveLimits& limits,
                SolverSummary* summary) const override;

  NloptOptions options_;
};

// Registers "nlopt-ALGORITHM" for every algorithm (general use; max_iterations limits
// evaluations) and the whole-mechanism presets of nlopt-slsqp and nlopt-bobyqa (20000 evaluations,
// tolerances 1e-10 on x and 1e-12 on f).
void RegisterNloptSolvers(SolverRegistry& registry);

}  // namespace suspopt
