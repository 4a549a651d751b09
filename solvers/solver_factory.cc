#include "solvers/solver_factory.h"

#include "core/error.h"
#include "solvers/ceres_solver.h"
#include "solvers/ipopt_solver.h"
#include "solvers/linearized_least_squares.h"

namespace suspopt {

std::vector<std::string> SolverNames() { return {"lls", "ceres", "ipopt"}; }

std::unique_ptr<Solver> MakeSolver(const std::string& name, const SolverSettings& settings) {
  if (name == "lls") return std::make_unique<LinearizedLeastSquares>();
  if (name == "ceres") {
    CeresOptions options;
    if (settings.max_iterations > 0) options.max_iterations = settings.max_iterations;
    return std::make_unique<CeresSolver>(options);
  }
  if (name == "ipopt") {
    IpoptOptions options;
    if (settings.max_iterations > 0) options.max_iterations = settings.max_iterations;
    return std::make_unique<IpoptSolver>(options);
  }
  std::string known;
  for (const std::string& n : SolverNames()) {
    if (!known.empty()) known += ", ";
    known += n;
  }
  throw InputError("unknown solver '" + name + "' (expected one of: " + known + ")");
}

}  // namespace suspopt
