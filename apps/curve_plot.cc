#include "apps/curve_plot.h"

#include <cstdio>
#include <sstream>

#include "apps/plot_files.h"
#include "core/io/internal/gnuplot.h"
#include "core/kinematics/channel.h"
#include "core/kinematics/criterion.h"

namespace suspopt::cli {
namespace {

// $curves: travel, then every panel's series in order.
std::string Datablock(const std::vector<double>& travel, const std::vector<CurvePanel>& panels) {
  std::string data = "$curves << EOD\n";
  char field[32];
  for (std::size_t i = 0; i < travel.size(); ++i) {
    std::snprintf(field, sizeof field, "%.10g", travel[i]);
    data += field;
    for (const CurvePanel& p : panels) {
      for (const CurveSeries& series : p.series) {
        std::snprintf(field, sizeof field, " %.10g", series.values.at(i));
        data += field;
      }
    }
    data += "\n";
  }
  return data + "EOD\n";
}

std::string PlotCommands(const std::string& title, const std::vector<CurvePanel>& panels,
                         const std::string& x_label) {
  std::ostringstream s;
  const std::size_t rows = (panels.size() + 1) / 2;
  s << "set multiplot layout " << rows << ",2 title " << GnuplotLabel(title)
    << "\nset grid\nset key top left box opaque\n";
  int column = 2;
  for (const CurvePanel& panel : panels) {
    s << "set title " << GnuplotLabel(panel.title) << "\nset xlabel " << GnuplotLabel(x_label)
      << "\nset ylabel " << GnuplotLabel("[" + panel.unit + "]") << "\nplot ";
    for (std::size_t k = 0; k < panel.series.size(); ++k) {
      s << (k ? ", " : "") << "$curves using 1:" << column++
        << (panel.series[k].points ? " with points " : " with lines ") << panel.series[k].style
        << " title " << GnuplotLabel(panel.series[k].label);
    }
    s << "\n";
  }
  s << "unset multiplot\n";
  return s.str();
}

}  // namespace

void PlotCurvePanels(const std::string& title, const std::vector<double>& travel,
                     const std::vector<CurvePanel>& panels, const std::string& path_stem,
                     const std::string& x_label) {
  if (panels.empty()) return;
  const std::string body = Datablock(travel, panels) + PlotCommands(title, panels, x_label);
  const double height = 300.0 * static_cast<double>((panels.size() + 1) / 2);
  char svg_terminal[96], png_terminal[96];
  std::snprintf(svg_terminal, sizeof svg_terminal,
                "svg size 1200,%.0f dynamic enhanced font 'sans,11'", height);
  std::snprintf(png_terminal, sizeof png_terminal,
                "pngcairo size 1200,%.0f enhanced font 'sans,10'", height);
  WritePlotFiles(title, svg_terminal, png_terminal, body, path_stem);
}

// The paper's four criteria over the travel, conventional signs (docs/conventions.md).
void PlotPaperCriteria(const Mechanism& mechanism, const SweepData& sweep,
                       const std::string& stem) {
  std::vector<Channel> channels;
  for (const Criterion& criterion : PaperCriteria()) {
    channels.push_back(*FindChannel(criterion.channel));
  }
  const ChannelTable table = ComputeChannelTable(mechanism, sweep, channels);
  std::vector<CurvePanel> panels;
  for (const Criterion& criterion : PaperCriteria()) {
    panels.push_back(
        {.title = std::string(criterion.name) + " variation (" + std::string(criterion.sign) + ")",
         .unit = std::string(criterion.unit),
         .series = {{.label = std::string(criterion.channel),
                     .values = table.column(criterion.channel),
                     .style = "lw 2 lc rgb 'black'"}}});
  }
  PlotCurvePanels(mechanism.name() + ": kinematic functions over the wheel travel", table.travel,
                  panels, stem);
}

}  // namespace suspopt::cli
