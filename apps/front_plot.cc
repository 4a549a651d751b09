#include "apps/front_plot.h"

#include <cstdio>
#include <sstream>

#include "apps/plot_files.h"
#include "core/io/internal/gnuplot.h"

namespace suspopt::cli {
namespace {

std::string Datablock(const std::string& name, const std::vector<std::vector<double>>& points) {
  std::string data = "$" + name + " << EOD\n";
  char field[32];
  for (const std::vector<double>& p : points) {
    for (std::size_t k = 0; k < p.size(); ++k) {
      std::snprintf(field, sizeof field, "%s%.10g", k == 0 ? "" : " ", p[k]);
      data += field;
    }
    data += "\n";
  }
  return data + "EOD\n";
}

}  // namespace

void PlotFront(const std::string& title, const std::vector<std::string>& names,
               const std::vector<std::vector<double>>& front,
               const std::optional<std::vector<double>>& initial, const std::string& path_stem) {
  const std::size_t m = names.size();
  if (m < 2 || front.empty()) return;
  std::ostringstream s;
  s << Datablock("front", front);
  if (initial) s << Datablock("initial", {*initial});
  s << "set multiplot layout " << m << "," << m << " title " << GnuplotLabel(title)
    << "\nset grid\nunset key\nset tics font ',8'\n";
  bool legend = false;  // in the first panel off the diagonal
  for (std::size_t i = 0; i < m; ++i) {
    for (std::size_t j = 0; j < m; ++j) {
      if (i == j) {
        // The diagonal names the row's and the column's objective.
        s << "unset xlabel\nunset ylabel\nset border 0\nunset tics\nunset grid\n"
          << "set label 1 " << GnuplotLabel(names[i])
          << " at graph 0.5, graph 0.5 center font ',11'\n"
          << "plot [0:1][0:1] NaN notitle\nunset label 1\nset border\nset tics\nset grid\n";
        continue;
      }
      if (!legend) s << "set key top right box opaque font ',8'\n";
      // Each design carries its number in front.csv (the datablock's row, $0).
      s << "set xlabel " << GnuplotLabel(names[j]) << " font ',8'\nset ylabel "
        << GnuplotLabel(names[i]) << " font ',8'\nplot $front using " << j + 1 << ":" << i + 1
        << " with points pt 7 ps 0.5 lc rgb '#1f77b4' title 'front design (front.csv number)', "
        << "$front using " << j + 1 << ":" << i + 1
        << ":(sprintf('%d', $0)) with labels offset 0.7,0.5 font ',7' tc rgb '#1f77b4' notitle";
      if (initial) {
        s << ", $initial using " << j + 1 << ":" << i + 1
          << " with points pt 2 ps 1.5 lw 2 lc rgb 'black' title 'initial design'";
      }
      s << "\n";
      if (!legend) {
        s << "unset key\n";
        legend = true;
      }
    }
  }
  s << "unset multiplot\n";
  const std::string body = s.str();
  const double size = 300.0 * static_cast<double>(m);
  char svg_terminal[96], png_terminal[96];
  std::snprintf(svg_terminal, sizeof svg_terminal,
                "svg size %.0f,%.0f dynamic enhanced font 'sans,10'", size, size);
  std::snprintf(png_terminal, sizeof png_terminal, "pngcairo size %.0f,%.0f enhanced font 'sans,9'",
                size, size);
  WritePlotFiles(title, svg_terminal, png_terminal, s.str(), path_stem);
}

}  // namespace suspopt::cli
