// The whole-mechanism optimisation drawn: every target criterion over the travel, the initial
// design's curve, the target, the per-joint synthesis (where it ran) and the result.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace suspopt::cli {

struct CriterionPanel {
  std::string name;  // "track"
  std::string unit;  // "mm" or "deg"
  std::vector<double> initial, target, result;
  std::optional<std::vector<double>> per_joint;
};

// One panel per criterion against `travel` (two columns of panels), with gnuplot: STEM.svg,
// STEM.png and STEM.gp (the script with its data inline, which draws the SVG again). Names reach
// the script only as gnuplot string literals. Throws InputError when gnuplot is missing or
// fails, OutputError when a file cannot be written (each written atomically).
void PlotOptimization(const std::string& mechanism, const std::string& solver,
                      const std::vector<double>& travel, const std::vector<CriterionPanel>& panels,
                      const std::string& path_stem);

}  // namespace suspopt::cli
