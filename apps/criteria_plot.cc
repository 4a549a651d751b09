#include "apps/criteria_plot.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "apps/plot_files.h"
#include "core/io/internal/gnuplot.h"

namespace suspopt::cli {
namespace {

// The curves as the datablock $criteria: travel; initial dE dL d_toe d_camber; imposed (same);
// achieved per solver (same), NaN where a solver's mechanism did not reach the travel.
std::string Datablock(const std::vector<SynthesisResult>& results) {
  const SynthesisResult& first = results.front();
  std::string data = "$criteria << EOD\n";
  char field[32];
  const auto put = [&](double v) {
    std::snprintf(field, sizeof field, " %.10g", v);
    data += field;
  };
  for (std::size_t i = 0; i < first.initial.size(); ++i) {
    const double t = first.initial.travel[i];
    std::snprintf(field, sizeof field, "%.10g", t);
    data += field;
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
        data += " NaN NaN NaN NaN";
      }
    }
    data += "\n";
  }
  return data + "EOD\n";
}

std::string PlotCommands(const std::vector<SynthesisResult>& results) {
  const SynthesisResult& first = results.front();
  std::ostringstream q;
  q << ": initial, imposed and achieved variations (q_E " << first.scale.track << ", q_L "
    << first.scale.wheelbase << ", q_{/Symbol g} " << first.scale.camber << ", q_{/Symbol d} "
    << first.scale.toe << ")";
  // The paper's figure 5: its own quantities, in its signs (docs/conventions.md "The paper's
  // quantities"), labelled as the paper's.
  const char* panels[4][2] = {{"the paper's track variation dE", "dE [mm]"},
                              {"the paper's wheelbase variation dL", "dL [mm]"},
                              {"the paper's toe variation d{/Symbol d}", "d{/Symbol d} [deg]"},
                              {"the paper's camber variation d{/Symbol g}", "d{/Symbol g} [deg]"}};
  const char* colors[] = {"#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e"};
  std::ostringstream s;
  // The mechanism's name is data: a literal with enhanced-text characters escaped.
  s << "set multiplot layout 2,2 title " << GnuplotLabel(first.mechanism) << " . "
    << GnuplotString(q.str()) << "\nset grid\nset key top left box opaque\n";
  for (int p = 0; p < 4; ++p) {
    s << "set title " << GnuplotString(panels[p][0])
      << "\nset xlabel 'wheel travel dz [mm]'\nset ylabel " << GnuplotString(panels[p][1]) << "\n";
    s << "plot $criteria using 1:" << 2 + p
      << " with lines lw 2 lc rgb 'black' title 'initial', $criteria using 1:" << 6 + p
      << " with lines lw 2 dt 2 lc rgb '#777777' title 'imposed'";
    for (std::size_t k = 0; k < results.size(); ++k) {
      s << ", $criteria using 1:" << 10 + 4 * static_cast<int>(k) + p
        << " with lines lw 1.5 lc rgb '" << colors[k % 5] << "' title 'achieved (' . "
        << GnuplotLabel(results[k].solver) << " . ')'";
    }
    s << "\n";
  }
  s << "unset multiplot\n";
  return s.str();
}

constexpr const char* kSvgTerminal = "svg size 1200,900 dynamic enhanced font 'sans,11'";
constexpr const char* kPngTerminal = "pngcairo size 1200,900 enhanced font 'sans,10'";

}  // namespace

void PlotCriteria(const std::vector<SynthesisResult>& results, const std::string& path_stem) {
  if (results.empty()) return;
  const std::string body = Datablock(results) + PlotCommands(results);
  WritePlotFiles(results.front().mechanism + ": the criteria over the travel", kSvgTerminal,
                 kPngTerminal, body, path_stem);
}

}  // namespace suspopt::cli
