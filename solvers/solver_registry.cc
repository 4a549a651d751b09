#include "solvers/solver_registry.h"

#include <algorithm>
#include <stdexcept>

#include "core/common/error.h"
#include "core/common/names.h"
#include "solvers/ceres_solver.h"
#include "solvers/ipopt_solver.h"
#include "solvers/linearized_least_squares.h"
#include "solvers/nlopt_solver.h"
#include "solvers/portfolio_solver.h"

namespace suspopt {

SolverRegistry& SolverRegistry::Global() {
  static SolverRegistry* registry = [] {
    auto* r = new SolverRegistry;
    // One line per solver family: each registers its configurations from its own file.
    RegisterLinearizedLeastSquares(*r);
    RegisterCeresSolvers(*r);
    RegisterIpoptSolvers(*r);
    RegisterNloptSolvers(*r);
    return r;
  }();
  return *registry;
}

void SolverRegistry::Add(SolverEntry entry) {
  if (entry.name.empty() || entry.name.find_first_of("+, ") != std::string::npos) {
    throw std::invalid_argument("a solver's name is not empty and holds no '+', ',' or space: " +
                                Quoted(entry.name));
  }
  if (entry.uses.empty() || !entry.make) {
    throw std::invalid_argument("solver " + Quoted(entry.name) + ": no use or no factory");
  }
  const std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& e : entries_) {
    if (e->name == entry.name) {
      throw std::invalid_argument("solver " + Quoted(entry.name) + " is registered twice");
    }
  }
  entries_.push_back(std::make_unique<SolverEntry>(std::move(entry)));
}

const SolverEntry* SolverRegistry::Find(std::string_view name, SolverUse use) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& e : entries_) {
    if (e->name == name && std::find(e->uses.begin(), e->uses.end(), use) != e->uses.end()) {
      return e.get();
    }
  }
  return nullptr;
}

std::vector<std::string> SolverRegistry::Names(SolverUse use) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> names;
  for (const auto& e : entries_) {
    if (std::find(e->uses.begin(), e->uses.end(), use) != e->uses.end()) names.push_back(e->name);
  }
  return names;
}

std::string SolverRegistry::NameList(SolverUse use) const {
  std::string list;
  for (const std::string& n : Names(use)) list += (list.empty() ? "" : ", ") + n;
  return list;
}

std::unique_ptr<Solver> SolverRegistry::Make(const std::string& name,
                                             const SolverSettings& settings, SolverUse use) const {
  if (use == SolverUse::kGeneral && name.find('+') != std::string::npos) {
    std::vector<std::unique_ptr<Solver>> members;
    for (std::size_t begin = 0; begin <= name.size();) {
      const std::size_t end = std::min(name.find('+', begin), name.size());
      members.push_back(Make(name.substr(begin, end - begin), settings, use));
      begin = end + 1;
    }
    return std::make_unique<PortfolioSolver>(std::move(members));
  }
  if (const SolverEntry* entry = Find(name, use)) return entry->make(settings, use);
  throw InputError("unknown solver " + Quoted(name) + " (expected one of: " + NameList(use) +
                   (use == SolverUse::kGeneral ? ", or a portfolio A+B" : "") + ")");
}

std::unique_ptr<Solver> MakeSolver(const std::string& name, const SolverSettings& settings) {
  return SolverRegistry::Global().Make(name, settings, SolverUse::kGeneral);
}
std::vector<std::string> SolverNames() {
  std::vector<std::string> names = SolverRegistry::Global().Names(SolverUse::kGeneral);
  names.push_back("ceres+nlopt-bobyqa");  // the NIST portfolio; any A+B of these works
  return names;
}
std::unique_ptr<Solver> MakeWholeMechanismSolver(const std::string& name,
                                                 const SolverSettings& settings) {
  return SolverRegistry::Global().Make(name, settings, SolverUse::kWholeMechanism);
}
std::vector<std::string> WholeMechanismSolverNames() {
  return SolverRegistry::Global().Names(SolverUse::kWholeMechanism);
}

}  // namespace suspopt
