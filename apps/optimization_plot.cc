#include "apps/optimization_plot.h"

#include <cstdio>
#include <sstream>

#include "apps/plot_files.h"
#include "core/gnuplot.h"

namespace suspopt::cli {
namespace {

// $curves: travel, then per panel initial, target, per-joint (NaN without one) and result.
std::string Datablock(const std::vector<double>& travel,
                      const std::vector<CriterionPanel>& panels) {
  std::string data = "$curves << EOD\n";
  char field[32];
  for (std::size_t i = 0; i < travel.size(); ++i) {
    std::snprintf(field, sizeof field, "%.10g", travel[i]);
    data += field;
    for (const CriterionPanel& p : panels) {
      for (const std::vector<double>* curve : {&p.initial, &p.target}) {
        std::snprintf(field, sizeof field, " %.10g", (*curve)[i]);
        data += field;
      }
      if (p.per_joint) {
        std::snprintf(field, sizeof field, " %.10g", (*p.per_joint)[i]);
        data += field;
      } else {
        data += " NaN";
      }
      std::snprintf(field, sizeof field, " %.10g", p.result[i]);
      data += field;
    }
    data += "\n";
  }
  return data + "EOD\n";
}

std::string PlotCommands(const std::string& mechanism, const std::string& solver,
                         const std::vector<CriterionPanel>& panels) {
  std::ostringstream s;
  const std::size_t rows = (panels.size() + 1) / 2;
  s << "set multiplot layout " << rows << ",2 title " << GnuplotLabel(mechanism) << " . "
    << GnuplotString(": whole-mechanism optimisation (") << " . " << GnuplotLabel(solver) << " . "
    << GnuplotString(")") << "\nset grid\nset key top left box opaque\n";
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const int column = 2 + 4 * static_cast<int>(p);
    s << "set title " << GnuplotLabel(panels[p].name)
      << "\nset xlabel 'wheel travel dz [mm]'\nset ylabel " << GnuplotLabel(panels[p].unit)
      << "\nplot $curves using 1:" << column
      << " with lines lw 2 lc rgb 'black' title 'initial', $curves using 1:" << column + 1
      << " with lines lw 2 dt 2 lc rgb '#777777' title 'target'";
    if (panels[p].per_joint) {
      s << ", $curves using 1:" << column + 2
        << " with lines lw 1.5 lc rgb '#1f77b4' title 'per-joint synthesis'";
    }
    s << ", $curves using 1:" << column + 3 << " with lines lw 2 lc rgb '#d62728' title 'result'\n";
  }
  s << "unset multiplot\n";
  return s.str();
}

}  // namespace

void PlotOptimization(const std::string& mechanism, const std::string& solver,
                      const std::vector<double>& travel, const std::vector<CriterionPanel>& panels,
                      const std::string& path_stem) {
  if (panels.empty()) return;
  const std::string body = Datablock(travel, panels) + PlotCommands(mechanism, solver, panels);
  const double height = 300.0 * static_cast<double>((panels.size() + 1) / 2);
  char svg_terminal[96], png_terminal[96];
  std::snprintf(svg_terminal, sizeof svg_terminal,
                "svg size 1200,%.0f dynamic enhanced font 'sans,11'", height);
  std::snprintf(png_terminal, sizeof png_terminal,
                "pngcairo size 1200,%.0f enhanced font 'sans,10'", height);
  WritePlotFiles(mechanism + ": whole-mechanism optimisation", svg_terminal, png_terminal, body,
                 path_stem);
}

}  // namespace suspopt::cli
