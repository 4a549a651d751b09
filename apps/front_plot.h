// A Pareto front drawn as a scatter matrix: every pair of objectives in its own panel (objective
// j across, objective i up), the front's designs as points numbered as in front.csv, the initial
// design as a cross, the axes labelled with their units and a legend in the first panel.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace suspopt::cli {

// Draws `front` (one vector of names.size() objectives per design) with gnuplot into the files
// of PlotPaths(path_stem) (apps/plot_files.h); `names` label the axes (with their units).
// `initial` is drawn where given. Names reach the script only as gnuplot string literals. Throws
// InputError when gnuplot is missing or fails, OutputError when a file cannot be written.
void PlotFront(const std::string& title, const std::vector<std::string>& names,
               const std::vector<std::vector<double>>& front,
               const std::optional<std::vector<double>>& initial, const std::string& path_stem);

}  // namespace suspopt::cli
