// The paper's figure 5: the four criteria over the travel, initial, imposed and achieved.
#pragma once

#include <string>
#include <vector>

#include "problems/mechanism_synthesis.h"

namespace suspopt::cli {

// Draws track, wheelbase, toe and camber variation against travel for one or more synthesis
// results of the same mechanism (one achieved curve per solver) with gnuplot, writing
// `path_stem`.svg and `path_stem`.png, and `path_stem`.gp: the script with its data inline, which
// draws the SVG again (`gnuplot STEM.gp > STEM.svg`). Names reach the script only as gnuplot
// string literals. Throws InputError when gnuplot is missing or fails, OutputError when a file
// cannot be written; each file is written atomically (core/io/output_file.h).
void PlotCriteria(const std::vector<SynthesisResult>& results, const std::string& path_stem);

}  // namespace suspopt::cli
