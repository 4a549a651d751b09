#include "apps/criteria_plot.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/gnuplot.h"

namespace suspopt::cli {
void PlotCriteria(const std::vector<SynthesisResult>& results, const std::string& path_stem) {
  if (results.empty()) return;
  const SynthesisResult& first = results.front();
  const std::string data_path = path_stem + ".dat";
  {
    std::ofstream data(data_path);
    if (!data) throw InputError("cannot write " + data_path);
    data << "# travel_mm; initial dE dL d_toe d_camber; imposed (same); achieved per solver\n";
    char field[32];
    for (std::size_t i = 0; i < first.initial.size(); ++i) {
      const double t = first.initial.travel[i];
      data << t;
      const auto put = [&](double v) {
        std::snprintf(field, sizeof field, " %.10g", v);
        data << field;
      };
      put(first.initial.dE[i]);
      put(first.initial.dL[i]);
      put(first.initial.d_delta[i] * kDegPerRad);
      put(first.initial.d_gamma[i] * kDegPerRad);
      put(first.imposed.dE[i]);
      put(first.imposed.dL[i]);
      put(first.imposed.d_delta[i] * kDegPerRad);
      put(first.imposed.d_gamma[i] * kDegPerRad);
      for (const SynthesisResult& r : results) {
        std::size_t k = 0;
        while (k < r.achieved.size() && r.achieved.travel[k] < t - 1e-9) ++k;
        if (k < r.achieved.size() && std::abs(r.achieved.travel[k] - t) < 1e-9) {
          put(r.achieved.dE[k]);
          put(r.achieved.dL[k]);
          put(r.achieved.d_delta[k] * kDegPerRad);
          put(r.achieved.d_gamma[k] * kDegPerRad);
        } else {
          data << " NaN NaN NaN NaN";
        }
      }
      data << "\n";
    }
  }
  std::ostringstream title;
  title << first.mechanism << ": initial, imposed and achieved variations (q_E "
        << first.scale.track << ", q_L " << first.scale.wheelbase << ", q_{/Symbol g} "
        << first.scale.camber << ", q_{/Symbol d} " << first.scale.toe << ")";
  const char* panels[4][2] = {{"track variation dE", "dE [mm]"},
                              {"wheelbase variation dL", "dL [mm]"},
                              {"toe variation d{/Symbol d}", "d{/Symbol d} [deg]"},
                              {"camber variation d{/Symbol g}", "d{/Symbol g} [deg]"}};
  const char* colors[] = {"#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e"};
  std::ostringstream plots;
  for (int p = 0; p < 4; ++p) {
    plots << "set title '" << panels[p][0] << "'\nset xlabel 'wheel travel dz [mm]'\nset ylabel '"
          << panels[p][1] << "'\n";
    plots << "plot " << GnuplotString(data_path) << " using 1:" << 2 + p
          << " with lines lw 2 lc rgb 'black' title 'initial', '' using 1:" << 6 + p
          << " with lines lw 2 dt 2 lc rgb '#777777' title 'imposed'";
    for (std::size_t s = 0; s < results.size(); ++s) {
      plots << ", '' using 1:" << 10 + 4 * static_cast<int>(s) + p << " with lines lw 1.5 lc rgb '"
            << colors[s % 5] << "' title 'achieved (" << results[s].solver << ")'";
    }
    plots << "\n";
  }
  const std::string script_path = path_stem + ".gp";
  {
    std::ofstream script(script_path);
    if (!script) throw InputError("cannot write " + script_path);
    for (const auto& [terminal, extension] :
         {std::pair{"svg size 1200,900 dynamic enhanced font 'sans,11'", ".svg"},
          std::pair{"pngcairo size 1200,900 enhanced font 'sans,10'", ".png"}}) {
      script << "set terminal " << terminal << "\nset output "
             << GnuplotString(path_stem + extension) << "\nset multiplot layout 2,2 title "
             << GnuplotString(title.str()) << "\nset grid\nset key top left box opaque\n"
             << plots.str() << "unset multiplot\nunset output\n";
    }
  }
  RunGnuplot(script_path);
}

}  // namespace suspopt::cli
