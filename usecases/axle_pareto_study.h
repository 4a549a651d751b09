// An axle's Pareto front as a library call (docs/axles.md "Pareto fronts of an axle"): each target
// of an axle's optimisation an objective (its RMS deviation in tolerances), the front found by
// ParetoSearch (NSGA-II, each front design polished by weighted solves), its hypervolume, and what
// `suspopt pareto AXLE.yaml --target ...` prints and writes (front.csv, pareto.json).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "core/common/error.h"
#include "core/kinematics/axle_design.h"
#include "problems/axle_design_objectives.h"
#include "solvers/pareto_search.h"

namespace suspopt {

struct AxleParetoSpec {
  AxleDesignSpec design = {};  // two targets or more
  bool free_sides = false;     // as AxleOptimizeSpec's
  std::string right_file = "right.yaml";
  int population = 64;  // NSGA-II: a multiple of 4 from 8
  int generations = 100;
  std::uint64_t seed = 1;
  int threads = 1;
  std::string polish = "ceres";  // a whole-mechanism solver, or "none"
  int polish_iterations = 100;
  std::vector<double> reference = {};  // the hypervolume's; empty: the initial design's objectives
  std::function<void(int, int)> progress = {};
};

struct AxleParetoReport {
  std::shared_ptr<const AxleDesignObjectives> objectives;
  std::vector<std::string> names = {};  // "rms_" + target name, one per objective
  ParetoResult search = {};
  std::vector<AxleDesign> designs = {};  // per front design
  std::vector<double> reference = {};
  std::string reference_kind = {};  // "given", "initial design" or "front's nadir + 10 %"
  double hypervolume = 0.0;
  int designs_counted = 0;
};

// What AxleParetoFront refuses of `spec` before it reads the design: SpecError (core/common/
// error.h) for fewer than two design.targets, a reference of the wrong size or not in (0, 1e11].
void CheckAxleParetoSpec(const AxleParetoSpec& spec);

// Throws CheckAxleParetoSpec's errors and SpecError "AxleParetoSpec::population: ..." for
// options ParetoSearch refuses; InputError where AxleDesignProblem refuses the design or targets
// and CheckEveryTargetMoves a target, and for an unknown polish solver. The front may be empty
// (no design reaches every position).
AxleParetoReport AxleParetoFront(AxleDesign design, const AxleParetoSpec& spec);

// front.csv: design, the objectives, then every coordinate (POINT_AXIS_mm, with _right for the
// right corner's); numbers only (each design's origin is in pareto.json).
std::string AxleFrontCsv(const AxleParetoReport& report);
// pareto.json: the targets, the search's counts and times, the front and the hypervolume.
nlohmann::json ToJson(const AxleParetoReport& report);
// The table `suspopt pareto` prints for an axle.
std::string AxleParetoTable(const AxleParetoReport& report);

}  // namespace suspopt
