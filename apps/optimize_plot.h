// `optimize --plot`: every target criterion over the travel, initial, target, per-joint synthesis
// and result.
#pragma once

#include <string>

#include "usecases/optimize.h"

namespace suspopt::cli {

// Draws STEM.svg, STEM.png and STEM.gp (PlotCurvePanels); `result` has a design. `measured`: the
// targets are measured curves (an identification), drawn as points and titled so.
void PlotOptimization(const OptimizeResult& result, const std::string& path_stem,
                      bool measured = false);

}  // namespace suspopt::cli
