// The constraint options of `suspopt optimize` (docs/cli.md): --min-joint-distance,
// --link-length and --max-variation, taken by the solvers that take constraints (ipopt,
// nlopt-slsqp) and checked for every result.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/kinematics/criterion.h"

namespace suspopt::cli {

struct ConstraintOptions {
  double min_joint_distance = 50.0;        // mm, 0: none
  std::string link_length;                 // MIN:MAX in mm, empty: no limits
  std::vector<std::string> max_variation;  // CRITERION=BOUND
};

// Adds the three options to `cmd`, read into *options.
void AddConstraintOptions(CLI::App* cmd, ConstraintOptions* options);

// --link-length as OptimizeSpec::link_length_mm (nullopt when not given). Throws UsageError
// naming the option when it is not MIN:MAX with 0 <= MIN < MAX.
std::optional<std::pair<double, double>> LinkLengthLimits(const ConstraintOptions& options);

// --max-variation as OptimizeSpec::max_variation. Throws UsageError naming the option for an
// item that names no criterion or has a negative bound.
std::vector<std::pair<Criterion, double>> MaxVariationBounds(const ConstraintOptions& options);

}  // namespace suspopt::cli
