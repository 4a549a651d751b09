// The runs of `suspopt pareto` (apps/pareto_command.h): a corner's front of criteria and an
// axle's front of targets, from the options as typed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "apps/axle_options.h"
#include "apps/target_options.h"

namespace suspopt::cli {

struct ParetoCommandOptions {
  std::string mechanism;
  std::string out;
  std::vector<std::string> objectives;  // criterion names; empty: every target's
  std::string measure = "rms";
  TargetOptions targets;
  int population = 64;
  int generations = 100;
  std::uint64_t seed = 1;
  int threads = 0;  // 0: the machine's cores
  std::string polish = "ceres";
  int polish_iterations = 200;
  std::vector<double> reference;  // the hypervolume's reference point; empty: the initial design's
  std::vector<int> exports;       // designs (front.csv's `design`) to write as mechanism files
  bool quiet = false;
  AxleOptimizeOptions axle;
};

// `pareto MECH`: the front of the criteria (--objectives, --measure, the targets' options).
int RunPareto(const ParetoCommandOptions& options);

// `pareto AXLE --target A,B,...`: each target an objective; `ignored` lists the corner's options
// given (a usage error naming the first).
int RunAxlePareto(const ParetoCommandOptions& options, const std::vector<std::string>& ignored);

}  // namespace suspopt::cli
