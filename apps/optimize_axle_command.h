// `suspopt optimize AXLE.yaml --target SWEEP:COLUMN=AIM ...` and `suspopt identify AXLE.yaml
// --curves MEASURED.csv`: an axle's optimisation and identification (docs/axles.md "Optimising
// an axle"), the options they add to the two commands and their runs.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "apps/fit_options.h"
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

// `optimize AXLE --target ...` with `solvers` (empty: the axle's default) and the shared options'
// --max-iterations, --out, --report and --quiet; `ignored` lists the options given that an axle
// run does not take (a usage error, exit 2, naming the first). Returns the exit code.
int RunAxleOptimize(const std::string& mechanism, const std::vector<std::string>& solvers,
                    const AxleOptimizeOptions& options, const FitOptions& fit,
                    const std::vector<std::string>& ignored);

// `identify AXLE --curves A.csv[,B.csv]`: every column of each axle table fitted along its rows,
// the chassis joints moving unless --vary says otherwise, with each coordinate's standard error.
int RunAxleIdentify(const std::string& mechanism, const std::vector<std::string>& curves,
                    const std::vector<std::string>& solvers, const AxlePointOptions& points,
                    const FitOptions& fit, const std::vector<std::string>& ignored);

}  // namespace suspopt::cli
