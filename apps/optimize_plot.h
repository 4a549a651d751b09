// `optimize --plot`: every target criterion over the travel, initial, target, per-joint synthesis
// and result.
#pragma once

#include <string>

#include "usecases/optimize.h"

namespace suspopt::cli {

// Draws STEM.svg, STEM.png and STEM.gp (PlotCurvePanels); `result` has a design.
void PlotOptimization(const OptimizeResult& result, const std::string& path_stem);

}  // namespace suspopt::cli
