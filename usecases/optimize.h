// The whole-mechanism optimisation as a library call (docs/optimisation.md): every chassis joint
// at once, inside its envelope, towards the targets of a TargetRequest, by several solvers from
// several starts, the best design kept (within the constraints first, then the lower cost). What
// `suspopt optimize` runs; the command parses options into an OptimizeSpec and prints the table.
#pragma once

#include <cstdint>
#include <functional>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/common/error.h"
#include "core/kinematics/criterion.h"
#include "core/kinematics/mechanism.h"
#include "problems/design_targets.h"
#include "problems/robust_loss.h"
#include "problems/whole_mechanism_problem.h"
#include "problems/whole_mechanism_solve.h"
#include "usecases/envelopes.h"

namespace suspopt {

// One solve of the optimisation: a solver from a start, with its stages.
struct OptimizeRun {
  std::string solver;
  std::string start;  // "design", "per-joint" or "random-K"
  WholeMechanismSolve solve;
  // Of every constraint (joint distances, link lengths, ε-bounds), also where the solver did not
  // take them: mm, or the criterion's unit for an ε-constraint; 0 when met, infinity without a
  // result.
  double violation = 0.0;
};

struct OptimizeSpec {
  // Whole-mechanism solvers (solvers/solver_registry.h, SolverUse::kWholeMechanism), each from
  // every start.
  std::vector<std::string> solvers = {"ceres", "ipopt", "nlopt-slsqp"};
  int max_iterations = 1000;  // per solve
  TargetRequest targets;
  // The name the mechanism was read from, for messages about its targets.
  std::string mechanism_path;
  RobustLoss loss;
  // Constraints: the two chassis joints of an R pair at least this far apart (0: none), every
  // link length within [min, max] (unset: no limit), and |variation| of a criterion at most ε.
  double min_joint_distance_mm = 50.0;
  std::optional<std::pair<double, double>> link_length_mm = {};
  std::vector<std::pair<Criterion, double>> max_variation = {};
  // Random starts inside the envelopes besides the design (and the per-joint result where the
  // synthesis block's targets are the goal), from this seed.
  int random_starts = 0;
  std::uint64_t seed = 1;
  // Curves the result is also compared with (a study's true ones); empty: none.
  std::vector<CriterionTarget> reference;
  // Called before each solve with (solve number from 1, solve count, solver, start), and after it
  // with its run; either may be empty.
  std::function<void(std::size_t, std::size_t, const std::string&, const std::string&)> on_solve;
  std::function<void(const OptimizeRun&)> on_run;
  // Each Ipopt solve in a child process (SolverSettings::isolate_ipopt): what `suspopt optimize`
  // asks for; a program that links the library runs Ipopt in its own process by default.
  bool isolate_ipopt = false;
};

enum class OptimizeStatus {
  kConverged,            // the best design's solve converged, or met its targets
  kNoDesign,             // no solver returned a design
  kConstraintsViolated,  // the best design breaks a constraint
  kNotConverged,         // the best design's solve stopped short and its targets are not met
};
std::string_view ToString(OptimizeStatus status);

struct OptimizeResult {
  EnvelopedMechanism initial;  // the mechanism as optimised: every joint with an envelope
  DesignTargets targets = {};
  OptimizeStatus status = OptimizeStatus::kNoDesign;
  std::vector<OptimizeRun> runs = {};  // every solver from every start, in that order
  std::size_t best = 0;                // the index of the kept run (meaningless for kNoDesign)
  int random_starts_found = 0;  // of spec.random_starts, those that found a design that assembles
  std::optional<Mechanism> result = {};      // the best design (not for kNoDesign)
  std::optional<Mechanism> per_joint = {};   // the per-joint synthesis' result, when it assembles
  WeightedDeviation initial_deviation = {};  // of the initial design from the targets
  std::optional<WeightedDeviation> per_joint_deviation = {};
  WeightedDeviation deviation = {};  // of the result
  // Per target: the largest deviation from the reference curve of its criterion, if any.
  std::vector<std::optional<double>> reference_max = {};
  const OptimizeRun& best_run() const { return runs.at(best); }
  bool constraints_met() const;
};

// A constraint met to this (mm or deg) is met: the solvers' own tolerances are 1e-8 relative.
inline constexpr double kConstraintTolerance = 1e-6;

// Throws InputError for an unknown solver and where MakeDesignTargets, WholeMechanismProblem or
// the per-joint synthesis refuse the mechanism; SpecError where MakeDesignTargets refuses
// TargetRequest::free. A solver that fails is a run without a design, not an exception.
OptimizeResult Optimize(const Mechanism& mechanism, const OptimizeSpec& spec);

// The JSON report of `result` (docs/optimisation.md "The report").
nlohmann::json ToJson(const OptimizeResult& result, const OptimizeSpec& spec);

// Why `result` is not a success, in one line naming `spec.mechanism_path` and the best run
// ("FILE: the best design (ceres from the design start) did not converge: ..."); empty for
// kConverged.
std::string FailureLine(const OptimizeResult& result, const OptimizeSpec& spec);

// One line per stage of `run` ("ceres from the design start (least squares): BRIEF REPORT"; the
// stage named only when there are several), as `suspopt optimize` reports each solve.
std::vector<std::string> RunLines(const OptimizeRun& run);

// The table `suspopt optimize` prints: the run, the targets, the envelopes and constraints, the
// deviation of every criterion before and after, and every joint's move.
std::string OptimizeTable(const OptimizeResult& result, const OptimizeSpec& spec);

}  // namespace suspopt
