// The files `suspopt optimize` and `suspopt identify` write: the resulting mechanism (--out), the
// JSON report (--report) and the plot of every target criterion (--plot STEM: STEM.svg, STEM.png,
// STEM.gp).
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "usecases/optimize.h"

namespace suspopt::cli {

// Each path empty when not asked for.
struct OptimizeOutputs {
  std::string mechanism;
  std::string report;
  std::string plot_stem;
  bool measured = false;  // the targets are measured curves: the plot draws them as points

  // Every file Write may write, for the collision checks before the optimisation runs.
  std::vector<std::string> Paths() const;

  // Writes the files asked for of `result`, which has a design: `report` as the report, and the
  // mechanism file with the comment `written_by`. Throws OutputError when a file cannot be
  // written, InputError when gnuplot fails.
  void Write(const OptimizeResult& result, const nlohmann::json& report,
             const std::string& written_by) const;
};

}  // namespace suspopt::cli
