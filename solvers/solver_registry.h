// The solvers by name: one registry beside their dispatch (docs/library.md "Registries"). Every
// name a user types (`--solver`, `--solvers`, `--polish`), every list in a help text and every
// factory call goes through it; adding a solver is one file and one Add.
#pragma once

#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/error.h"
#include "core/opt/solver.h"

namespace suspopt {

// Settings common to the configurations; 0 keeps each configuration's default.
struct SolverSettings {
  int max_iterations = 0;
  // Run each Ipopt solve in a child process (IsolatedSolver), which survives MUMPS aborting but
  // forks the calling program: the command line and the benchmark harness ask for it. The
  // library's default runs Ipopt in this process (about twice as fast here).
  bool isolate_ipopt = false;
  // The seed of the stochastic solvers (NLopt's global algorithms, e.g. nlopt-isres); unset: each
  // one's fixed default, so that runs repeat.
  std::optional<unsigned> seed = std::nullopt;
};

// What a configuration is set up for: general problems (the paper's fits, the reference suites)
// or the whole-mechanism least squares, whose residuals are deviations in tolerances and whose
// presets (tolerances, iteration limits) differ.
enum class SolverUse { kGeneral, kWholeMechanism };

struct SolverEntry {
  std::string name;  // "ceres", "ipopt-lbfgs", "nlopt-slsqp"
  std::string help;  // one line for --help: the method and what it needs
  std::vector<SolverUse> uses;
  // Makes the configuration for `use` (one of `uses`) with `settings`. Must not return null.
  std::function<std::unique_ptr<Solver>(const SolverSettings& settings, SolverUse use)> make;
};

// Thread-safe: entries are added under a lock and never removed, so a looked-up entry stays valid.
class SolverRegistry {
 public:
  // The registry of the built-in solvers (lls, ceres, the Ipopt and NLopt configurations), made
  // on first use; a program or a test may Add its own.
  static SolverRegistry& Global();

  // Throws std::invalid_argument for an empty name, a name with '+' or ',' (they separate
  // portfolios and lists), a name already registered, no use or no factory.
  void Add(SolverEntry entry);

  // The entry named `name` that offers `use`, or nullptr.
  const SolverEntry* Find(std::string_view name, SolverUse use) const;
  // The names offered for `use`, in registration order.
  std::vector<std::string> Names(SolverUse use) const;
  // "lls, ceres, ipopt, ...": for messages and help.
  std::string NameList(SolverUse use) const;

  // The solver `name` for `use`; for kGeneral, "A+B+..." makes a portfolio of those (the lowest
  // converged cost). Throws InputError "unknown solver 'NAME' (expected one of: ...)".
  std::unique_ptr<Solver> Make(const std::string& name, const SolverSettings& settings,
                               SolverUse use) const;

 private:
  mutable std::mutex mutex_;
  std::vector<std::unique_ptr<SolverEntry>> entries_;  // owned one by one: stable addresses
};

// Shorthands of SolverRegistry::Global().Make and .Names.
std::unique_ptr<Solver> MakeSolver(const std::string& name, const SolverSettings& settings = {});
std::vector<std::string> SolverNames();
std::unique_ptr<Solver> MakeWholeMechanismSolver(const std::string& name,
                                                 const SolverSettings& settings = {});
std::vector<std::string> WholeMechanismSolverNames();

}  // namespace suspopt
