// `suspopt optimize AXLE.yaml --target SWEEP:COLUMN=AIM ...` and `suspopt identify AXLE.yaml
// --curves MEASURED.csv`: an axle's optimisation and identification (docs/axles.md "Optimising
// an axle"); their options are apps/axle_options.h's.
#pragma once

#include <string>
#include <vector>

#include "apps/axle_options.h"
#include "apps/fit_options.h"

namespace suspopt::cli {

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
