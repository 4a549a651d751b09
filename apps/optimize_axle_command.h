// `suspopt optimize AXLE.yaml --target SWEEP:COLUMN=AIM ...`: the axle's optimisation
// (docs/axles.md "Optimising an axle"), the options it adds to `optimize` and its run.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "apps/fit_options.h"

namespace suspopt::cli {

// The axle's options as typed.
struct AxleOptimizeOptions {
  std::vector<std::string> targets;  // --target items
  std::vector<std::string> vary;     // --vary groups; empty: all
  std::string sides = "mirrored";    // --sides mirrored|free
  double half_width_mm = 20.0;       // --half-width
  std::string bump, roll, steer;     // FROM:TO:STEP; empty: the defaults
};

// Adds --target, --vary, --sides, --half-width, --bump, --roll and --steer to `cmd`.
void AddAxleOptimizeOptions(CLI::App* cmd, AxleOptimizeOptions* options);

// Runs the axle's optimisation of `mechanism` with `solvers` (empty: the axle's default), the
// shared options' --max-iterations, --out, --report and --quiet; `ignored` lists the options
// given that an axle run does not take (a usage error, exit 2, naming the first). Returns the
// exit code.
int RunAxleOptimize(const std::string& mechanism, const std::vector<std::string>& solvers,
                    const AxleOptimizeOptions& options, const FitOptions& fit,
                    const std::vector<std::string>& ignored);

}  // namespace suspopt::cli
