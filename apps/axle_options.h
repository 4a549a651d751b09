// The options an axle adds to `optimize`, `identify` and `pareto` (docs/axles.md "Optimising an
// axle"): which points move and inside what, the targets and the sweeps, as typed, and the spec
// they make.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "problems/axle_design_problem.h"

namespace suspopt::cli {

// Which points move and inside what, as typed.
struct AxlePointOptions {
  std::vector<std::string> vary;   // --vary groups; empty: the command's default
  std::string sides = "mirrored";  // --sides mirrored|free
  double half_width_mm = 20.0;     // --half-width
  double move_tolerance_mm = 0.0;  // --move-tolerance
};

// The axle's optimisation options as typed.
struct AxleOptimizeOptions {
  std::vector<std::string> targets;  // --target items
  AxlePointOptions points;
  std::string bump, roll, steer;  // FROM:TO:STEP; empty: the defaults
};

// The option names each adds, for the commands' checks of what applies.
inline const std::vector<std::string> kAxlePointOptionNames = {"--vary", "--sides", "--half-width",
                                                               "--move-tolerance"};
inline const std::vector<std::string> kAxleOptimizeOptionNames = [] {
  std::vector<std::string> names = kAxlePointOptionNames;
  names.insert(names.end(), {"--bump", "--roll", "--steer"});
  return names;
}();

// Adds --vary, --sides, --half-width and --move-tolerance to `cmd`.
void AddAxlePointOptions(CLI::App* cmd, AxlePointOptions* options);
// Adds --target, the point options, --bump, --roll and --steer to `cmd`.
void AddAxleOptimizeOptions(CLI::App* cmd, AxleOptimizeOptions* options);

// The targets, points and sweeps of `options` (ParseAxleTarget, ParseTravelOption's errors).
AxleDesignSpec AxleDesignSpecOf(const AxleOptimizeOptions& options);

// --vary, --half-width and --move-tolerance into `design` (--vary empty: its groups stay).
void ApplyPoints(const AxlePointOptions& points, AxleDesignSpec* design);

}  // namespace suspopt::cli
