// An axle's optimisation as a library call (docs/axles.md "Optimising an axle"): the points of
// both corners and of the bars inside their envelopes, towards targets on any column of the axle's
// bump, roll and steer tables, by each solver from the design, the lowest cost kept. What
// `suspopt optimize AXLE.yaml --target ...` runs.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/common/error.h"
#include "core/kinematics/axle_design.h"
#include "core/opt/parameter_covariance.h"
#include "core/opt/solver.h"
#include "problems/axle_design_problem.h"

namespace suspopt {

struct AxleOptimizeSpec {
  // Solvers (solvers/solver_registry.h, SolverUse::kWholeMechanism), each from the design, on the
  // problem's central-difference derivatives (nlopt-bobyqa: none).
  std::vector<std::string> solvers = {"ceres"};
  int max_iterations = 200;  // per solve
  AxleDesignSpec design = {};
  // "free" sides: the right corner's points move on their own. A mirrored axle is given an
  // explicit right corner first (WithExplicitRight), named `right_file` in its axle block.
  bool free_sides = false;
  std::string right_file = "right.yaml";
  // Also estimate how well the targets determine each coordinate (an identification: the
  // Gauss–Newton covariance at the result, from the central-difference Jacobian).
  bool estimate = false;
  // Each Ipopt solve in a child process (SolverSettings::isolate_ipopt), as the command line asks.
  bool isolate_ipopt = false;
};

enum class AxleOptimizeStatus {
  kConverged,     // the best solve converged
  kNoDesign,      // no solver returned a design
  kNotConverged,  // the best solve stopped short (its iteration limit, a failure)
};
std::string_view ToString(AxleOptimizeStatus status);

struct AxleOptimizeResult {
  std::shared_ptr<const AxleDesignProblem> problem;  // targets, coordinates, tolerances, start
  bool identification = false;                       // AxleOptimizeSpec::estimate: `identify`
  AxleOptimizeStatus status = AxleOptimizeStatus::kNoDesign;
  std::vector<SolverSummary> runs = {};  // one per solver, in the spec's order
  std::size_t best = 0;                  // meaningless for kNoDesign
  std::optional<AxleDesign> result = {};
  std::vector<AxleTargetCurve> initial_curves = {};
  std::vector<AxleTargetCurve> result_curves = {};  // empty for kNoDesign
  std::vector<AxleTargetDeviation> initial_deviation = {};
  std::vector<AxleTargetDeviation> deviation = {};
  // The weighted RMS deviation over every target's rows, in tolerances: √(2 cost / rows).
  double initial_rms = 0.0;
  double result_rms = 0.0;
  // With AxleOptimizeSpec::estimate and a design: per coordinate (the problem's order).
  std::optional<ParameterCovariance> covariance = {};

  const SolverSummary& best_run() const { return runs.at(best); }
};

// Refuses a target that no coordinate of `problem` moves (AxleDesignProblem::UnmovedTargets at the
// start, by central differences: 2 n sweeps): InputError (key "target") "bump:camber_deg_left: no
// point of the groups varied (rockers) moves it". A start whose differences leave the domain is
// not judged.
void CheckEveryTargetMoves(const std::shared_ptr<const AxleDesignProblem>& problem);

// Throws InputError where AxleDesignProblem refuses the design or the targets and where
// CheckEveryTargetMoves refuses one, and for an unknown solver. A solver that fails is a
// run without a design, not an exception.
AxleOptimizeResult OptimizeAxle(AxleDesign design, const AxleOptimizeSpec& spec);

// The table `suspopt optimize` prints for an axle: the run, each target's deviation before and
// after, every point that moved and, with an estimate, every coordinate's standard error.
std::string AxleOptimizeTable(const AxleOptimizeResult& result);

// Why `result` is not a success, in one line naming `source`; empty for kConverged.
std::string AxleFailureLine(const AxleOptimizeResult& result, const std::string& source);

// The JSON report: the spec's targets, each run's SolverSummary, the deviations and the curves.
nlohmann::json ToJson(const AxleOptimizeResult& result);

}  // namespace suspopt
