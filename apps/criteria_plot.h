// The paper's figure 5: the four criteria over the travel, initial, imposed and achieved.
#pragma once

#include <string>
#include <vector>

#include "problems/mechanism_synthesis.h"

namespace suspopt::cli {

// Draws track, wheelbase, toe and camber variation against travel for one or more synthesis
// results of the same mechanism (one achieved curve per solver) with gnuplot, writing
// `path_stem`.svg and `path_stem`.png (plus the data and script beside them). Throws InputError
// when gnuplot is missing or fails.
void PlotCriteria(const std::vector<SynthesisResult>& results, const std::string& path_stem);

}  // namespace suspopt::cli
