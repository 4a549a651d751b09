#include "solvers/solver_factory.h"

#include "core/error.h"
#include "solvers/ceres_solver.h"
#include "solvers/ipopt_solver.h"
#include "solvers/isolated_solver.h"
#include "solvers/linearized_least_squares.h"
#include "solvers/nlopt_solver.h"
#include "solvers/portfolio_solver.h"

namespace suspopt {

std::vector<std::string> SolverNames() {
  std::vector<std::string> names = {"lls", "ceres", "ipopt", "ipopt-gn", "ipopt-lbfgs"};
  for (const std::string& algorithm : NloptSolver::Algorithms())
    names.push_back("nlopt-" + algorithm);
  names.push_back("ceres+nlopt-bobyqa");  // the NIST portfolio; any A+B of these works
  return names;
}

std::unique_ptr<Solver> MakeSolver(const std::string& name, const SolverSettings& settings) {
  if (const std::size_t plus = name.find('+'); plus != std::string::npos) {
    std::vector<std::unique_ptr<Solver>> members;
    std::size_t begin = 0;
    while (begin <= name.size()) {
      const std::size_t end = std::min(name.find('+', begin), name.size());
      members.push_back(MakeSolver(name.substr(begin, end - begin), settings));
      begin = end + 1;
    }
    return std::make_unique<PortfolioSolver>(std::move(members));
  }
  if (name == "lls") return std::make_unique<LinearizedLeastSquares>();
  if (name == "ceres") {
    CeresOptions options;
    if (settings.max_iterations > 0) options.max_iterations = settings.max_iterations;
    return std::make_unique<CeresSolver>(options);
  }
  if (name == "ipopt" || name == "ipopt-gn" || name == "ipopt-lbfgs") {
    IpoptOptions options;
    if (settings.max_iterations > 0) options.max_iterations = settings.max_iterations;
    options.hessian = name == "ipopt"      ? IpoptHessian::kBest
                      : name == "ipopt-gn" ? IpoptHessian::kGaussNewton
                                           : IpoptHessian::kLimitedMemory;
    auto ipopt = std::make_unique<IpoptSolver>(options, name);
    if (!settings.isolate_ipopt) return ipopt;
    // MUMPS can abort the process: each Ipopt solve runs in a child of its own.
    return std::make_unique<IsolatedSolver>(std::move(ipopt));
  }
  if (name.rfind("nlopt-", 0) == 0) {
    NloptOptions options;
    options.algorithm = name.substr(6);
    if (settings.max_iterations > 0) options.max_evaluations = settings.max_iterations;
    return std::make_unique<NloptSolver>(options);
  }
  std::string known;
  for (const std::string& n : SolverNames()) {
    if (!known.empty()) known += ", ";
    known += n;
  }
  throw InputError("unknown solver '" + name + "' (expected one of: " + known + ")");
}

std::vector<std::string> WholeMechanismSolverNames() {
  return {"ceres", "ipopt", "ipopt-lbfgs", "nlopt-slsqp", "nlopt-bobyqa"};
}

CeresOptions WholeMechanismCeresOptions(const SolverSettings& settings) {
  CeresOptions options;
  options.max_iterations = settings.max_iterations > 0 ? settings.max_iterations : 1000;
  options.function_tolerance = 1e-10;
  options.gradient_tolerance = 1e-10;
  options.parameter_tolerance = 1e-10;
  options.cost_only_line_search = true;
  return options;
}

std::unique_ptr<Solver> MakeWholeMechanismSolver(const std::string& name,
                                                 const SolverSettings& settings) {
  const int max_iterations = settings.max_iterations > 0 ? settings.max_iterations : 1000;
  if (name == "ceres") return std::make_unique<CeresSolver>(WholeMechanismCeresOptions(settings));
  if (name == "ipopt" || name == "ipopt-lbfgs") {
    IpoptOptions options;
    options.max_iterations = max_iterations;
    options.tolerance = 1e-8;
    options.hessian = name == "ipopt" ? IpoptHessian::kGaussNewton : IpoptHessian::kLimitedMemory;
    auto ipopt = std::make_unique<IpoptSolver>(options, name);
    if (!settings.isolate_ipopt) return ipopt;
    return std::make_unique<IsolatedSolver>(std::move(ipopt));
  }
  if (name == "nlopt-slsqp" || name == "nlopt-bobyqa") {
    NloptOptions options;
    options.algorithm = name.substr(6);
    // NLopt counts evaluations: a BOBYQA run needs a few hundred per parameter.
    options.max_evaluations = settings.max_iterations > 0 ? settings.max_iterations : 20000;
    options.relative_x_tolerance = 1e-10;
    options.relative_f_tolerance = 1e-12;
    return std::make_unique<NloptSolver>(options);
  }
  throw UsageError("optimize: unknown solver '" + name +
                   "' (expected ceres, ipopt, ipopt-lbfgs, nlopt-slsqp or nlopt-bobyqa)");
}

}  // namespace suspopt
