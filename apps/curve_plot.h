// Curves over the wheel travel drawn in panels, one per criterion (two columns of panels): the
// analysis (`analyze --plot`), the whole-mechanism optimisation (`optimize --plot`: initial,
// target, per-joint synthesis, result).
#pragma once

#include <string>
#include <vector>

#include "core/kinematics/mechanism.h"
#include "core/kinematics/newton_sweep.h"

namespace suspopt::cli {

struct CurveSeries {
  std::string label;           // the legend's
  std::vector<double> values;  // one per travel position; NaN where there is none
  std::string style;           // gnuplot's: "lw 2 lc rgb 'black'"
  bool points = false;         // drawn as points (measurements) rather than a line
};

struct CurvePanel {
  std::string title;  // "camber variation (+ = top of the wheel outboard)"
  std::string unit;   // "mm" or "deg": the y axis
  std::vector<CurveSeries> series;
};

// Every panel against `travel`, titled `title`, with gnuplot: STEM.svg, STEM.png and STEM.gp
// (the script with its data inline, which draws the SVG again). Names reach the script only as
// gnuplot string literals. Throws InputError when gnuplot is missing or fails, OutputError when a
// file cannot be written (each written atomically).
// `x_label` names the abscissa (`travel`'s values).
void PlotCurvePanels(const std::string& title, const std::vector<double>& travel,
                     const std::vector<CurvePanel>& panels, const std::string& path_stem,
                     const std::string& x_label = "wheel travel dz [mm] (+ = bump)");

// The paper's four criteria over the travel of `sweep`, one panel each, titled with their signs
// (docs/conventions.md): `analyze --plot`. Throws as PlotCurvePanels.
void PlotPaperCriteria(const Mechanism& mechanism, const SweepData& sweep,
                       const std::string& path_stem);

}  // namespace suspopt::cli
