#include "benchmarks/bench_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "benchmarks/data_profile.h"
#include "benchmarks/number_format.h"
#include "benchmarks/suite.h"
#include "core/common/error.h"
#include "core/common/names.h"
#include "core/io/internal/csv.h"
#include "core/io/internal/gnuplot.h"
#include "core/io/output_file.h"

namespace suspopt::bench {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double QualityNumber(const nlohmann::json& q, const char* key) {
  return q.contains(key) && q[key].is_number() ? q[key].get<double>() : std::nan("");
}

// "Solved: SUITE: when; ... " for the suites of `runs` that say when (SuiteOrCustom), in the order
// they first appear; empty when none does.
std::string SolvedLegend(const std::vector<RunRecord>& runs) {
  std::vector<std::string> seen;
  std::string legend;
  for (const RunRecord& r : runs) {
    if (std::find(seen.begin(), seen.end(), r.suite) != seen.end()) continue;
    seen.push_back(r.suite);
    const std::string& when = SuiteOrCustom(r.suite).solved_when;
    if (when.empty()) continue;
    legend += (legend.empty() ? "Solved: " : "; ") + r.suite + ": " + when;
  }
  return legend.empty() ? legend : legend + ". ";
}

// One solver's profile: the sorted per-case values (infinity: never solved).
struct StepCurve {
  std::string solver;
  std::vector<double> values;
};

// Draws profiles as steps, one panel per (title, curves), into DIR/STEM.svg and .png, with
// their data in DIR/STEM.csv (panel, solver, x, fraction) and the script in DIR/STEM.gp.
void WriteProfileFigure(const std::string& dir, const std::string& stem, const std::string& title,
                        const std::string& xlabel, const std::string& xname, bool log_x,
                        const std::vector<std::pair<std::string, std::vector<StepCurve>>>& panels) {
  double max_x = 2.0, min_x = 1.0;
  for (const auto& [panel, curves] : panels) {
    for (const StepCurve& c : curves) {
      for (double v : c.values) {
        if (!std::isfinite(v)) continue;
        max_x = std::max(max_x, v);
        if (v > 0.0) min_x = std::min(min_x, v);
      }
    }
  }
  const double left = log_x ? min_x / 1.5 : 0.0;
  const double right = log_x ? 2.0 * max_x : 1.05 * max_x;
  std::string csv = "panel,solver," + xname + ",fraction\n";
  std::ostringstream plot;
  plot << "set multiplot layout 1," << panels.size() << " title " << GnuplotLabel(title) << "\n"
       << "set xlabel " << GnuplotLabel(xlabel) << "\nset ylabel 'fraction of cases'\n"
       << "set yrange [0:1.05]\nset grid\nset key bottom right box\n"
       << (log_x ? "set logscale x 2\n" : "") << "set xrange [" << left << ":" << right << "]\n";
  int block = 0;
  std::string data;
  for (const auto& [panel, curves] : panels) {
    plot << "set title " << GnuplotLabel(panel) << "\nplot ";
    for (std::size_t i = 0; i < curves.size(); ++i) {
      const StepCurve& c = curves[i];
      const double n = static_cast<double>(c.values.size());
      data += "# " + OneLine(panel) + " " + OneLine(c.solver) + "\n" + Formatted(left, "%.10g") +
              " 0\n";
      double solved = 0.0;
      for (std::size_t k = 0; k < c.values.size() && std::isfinite(c.values[k]); ++k) {
        const double fraction = static_cast<double>(k + 1) / n;
        data += Formatted(c.values[k], "%.10g") + " " + Formatted(fraction, "%.10g") + "\n";
        csv += CsvField(panel) + "," + CsvField(c.solver) + "," + Formatted(c.values[k], "%.10g") +
               "," + Formatted(fraction, "%.10g") + "\n";
        solved = k + 1;
      }
      data +=
          Formatted(right, "%.10g") + " " + Formatted(n > 0 ? solved / n : 0.0, "%.10g") + "\n\n\n";
      plot << (i ? ", " : "") << "$profile index " << block++ << " using 1:2 with steps lw 2 title "
           << GnuplotLabel(c.solver);
    }
    plot << "\n";
  }
  plot << "unset multiplot\n";
  const std::string script = "$profile << EOD\n" + data + "EOD\n" + plot.str();
  const int width = 500 + 450 * static_cast<int>(panels.size());
  const std::string svg_script = "set terminal svg size " + std::to_string(width) +
                                 ",600 dynamic enhanced font 'sans,11'\n" + script;
  WriteOutputFile(dir + "/" + stem + ".csv", csv);
  WriteOutputFile(dir + "/" + stem + ".gp",
                  "# Redraw: gnuplot " + stem + ".gp > " + stem + ".svg\n" + svg_script);
  WriteOutputFile(dir + "/" + stem + ".svg", RenderGnuplot(svg_script));
  WriteOutputFile(dir + "/" + stem + ".png",
                  RenderGnuplot("set terminal pngcairo size " + std::to_string(width) +
                                ",600 enhanced font 'sans,10'\n" + script));
}

}  // namespace

std::vector<ProfileCurve> PerformanceProfile(const std::vector<RunRecord>& runs) {
  std::vector<std::string> solvers;
  std::map<std::string, std::map<std::string, double>> times;  // case → solver → time
  for (const RunRecord& r : runs) {
    if (r.status == "unsupported") continue;
    if (std::find(solvers.begin(), solvers.end(), r.solver) == solvers.end())
      solvers.push_back(r.solver);
    times[r.suite + "/" + r.problem + "/" + r.start][r.solver] =
        r.solved ? std::max(r.time_median_s, 1e-9) : kInf;
  }
  std::vector<ProfileCurve> curves;
  for (const std::string& solver : solvers) curves.push_back({solver, {}});
  for (const auto& [name, by_solver] : times) {
    double best = kInf;
    for (const auto& [solver, t] : by_solver) best = std::min(best, t);
    if (!std::isfinite(best)) continue;  // nobody solved it
    for (ProfileCurve& curve : curves) {
      const auto it = by_solver.find(curve.solver);
      curve.ratios.push_back(it == by_solver.end() ? kInf : it->second / best);
    }
  }
  for (ProfileCurve& curve : curves) std::sort(curve.ratios.begin(), curve.ratios.end());
  return curves;
}

TextTable SummaryTable(const std::vector<RunRecord>& runs) {
  struct Row {
    int runs = 0, solved = 0, unsupported = 0, failed = 0;
    double time = 0.0;
    std::vector<const RunRecord*> judged;  // the runs that did not fail
  };
  std::vector<std::pair<std::string, std::string>> order;
  std::map<std::pair<std::string, std::string>, Row> rows;
  for (const RunRecord& r : runs) {
    const auto key = std::make_pair(r.suite, r.solver);
    if (!rows.count(key)) order.push_back(key);
    Row& row = rows[key];
    if (r.status == "unsupported") {
      ++row.unsupported;
      continue;
    }
    ++row.runs;
    row.solved += r.solved;
    row.failed += r.run_failed();
    row.time += r.time_median_s;
    if (!r.run_failed()) row.judged.push_back(&r);
  }
  TextTable table(
      {"suite", "solver", "runs", "solved", "unsupported", "failed runs", "quality", "total time"});
  for (const auto& key : order) {
    const Row& row = rows[key];
    const std::string quality = SummarizeQuality(SuiteOrCustom(key.first), row.judged);
    table.AddRow({key.first, key.second, std::to_string(row.runs), std::to_string(row.solved),
                  std::to_string(row.unsupported), std::to_string(row.failed), quality,
                  Formatted(row.time, "%.3f") + " s"});
  }
  return table;
}

namespace {

std::string ResultsJson(const std::vector<RunRecord>& runs, double wall_time_s,
                        const nlohmann::json& provenance) {
  nlohmann::json list = nlohmann::json::array();
  for (const RunRecord& r : runs) list.push_back(ToJson(r));
  // Messages come from solvers and the system: replace what is not UTF-8 instead of failing.
  return nlohmann::json{{"provenance", provenance}, {"runs", list}, {"wall_time_s", wall_time_s}}
             .dump(1, ' ', false, nlohmann::json::error_handler_t::replace) +
         "\n";
}

std::string ResultsCsv(const std::vector<RunRecord>& runs) {
  std::string csv =
      "suite,problem,start,solver,status,solved,cost,lre,f_error,constraint_violation,"
      "max_deviation,weighted_rms_deviation,iterations,evaluations,derivative_evaluations,"
      "time_median_s,time_min_s,"
      "time_max_s,message\n";
  for (const RunRecord& r : runs) {
    const auto q = [&](const char* key) {
      const double v = QualityNumber(r.quality, key);
      return std::isfinite(v) ? Formatted(v, "%.10g") : std::string();
    };
    csv += CsvField(r.suite) + "," + CsvField(r.problem) + "," + CsvField(r.start) + "," +
           CsvField(r.solver) + "," + CsvField(r.status) + "," + (r.solved ? "true" : "false") +
           "," + (std::isfinite(r.cost) ? Formatted(r.cost, "%.10g") : "") + "," + q("lre") + "," +
           q("f_error") + "," + q("constraint_violation") + "," + q("max_deviation") + "," +
           q("weighted_rms_deviation") + "," +
           (r.iterations >= 0 ? std::to_string(r.iterations) : std::string()) + "," +
           std::to_string(r.evaluations) + "," + std::to_string(r.derivative_evaluations) + "," +
           Formatted(r.time_median_s, "%.6g") + "," + Formatted(r.time_min_s, "%.6g") + "," +
           Formatted(r.time_max_s, "%.6g") + "," + CsvField(r.message) + "\n";
  }
  return csv;
}

// Writes the data profiles of one suite's runs in `cost` to `dir`; returns the summary's line
// linking the figure (empty: no profile).
std::string WriteDataProfiles(const std::vector<RunRecord>& of_suite, const std::string& suite,
                              ProfileCost cost, const std::string& dir) {
  const std::vector<DataProfileCurve> data = DataProfiles(of_suite, cost);
  if (data.empty()) return {};
  std::vector<std::pair<std::string, std::vector<StepCurve>>> panels;
  for (const DataProfileCurve& c : data) {
    const std::string title = "tau = " + Formatted(c.tau, "%.0e");
    if (panels.empty() || panels.back().first != title) panels.push_back({title, {}});
    panels.back().second.push_back({c.solver, c.costs});
  }
  const bool simplex = cost == ProfileCost::kSimplexGradients;
  const std::string stem = simplex ? "data-profile-" + suite : "data-profile-evaluations-" + suite;
  WriteProfileFigure(dir, stem,
                     "Data profiles, " + suite +
                         (simplex ? " (More-Wild): fraction of cases solved within kappa "
                                    "simplex gradients (a gradient costs n evaluations)"
                                  : ": fraction of cases solved within kappa function "
                                    "evaluations (gradients free)"),
                     simplex ? "kappa: (evaluations + n gradients) / (n + 1) (log scale)"
                             : "kappa: function evaluations (log scale)",
                     "kappa", true, panels);
  return "![data profiles in " + std::string(ToString(cost)) + ", " + suite + "](" + stem +
         ".svg)\n";
}

// Writes the performance and data profiles of each suite to `dir`; returns the summary's lines
// linking them.
std::string WriteProfiles(const std::vector<RunRecord>& runs, const std::string& dir) {
  std::vector<std::string> suites;
  for (const RunRecord& r : runs) {
    if (std::find(suites.begin(), suites.end(), r.suite) == suites.end()) suites.push_back(r.suite);
  }
  std::string figures;
  for (const std::string& suite : suites) {
    std::vector<RunRecord> of_suite;
    std::copy_if(runs.begin(), runs.end(), std::back_inserter(of_suite),
                 [&](const RunRecord& r) { return r.suite == suite; });
    const std::vector<ProfileCurve> curves = PerformanceProfile(of_suite);
    if (!curves.empty()) {
      std::vector<StepCurve> steps;
      for (const ProfileCurve& c : curves) steps.push_back({c.solver, c.ratios});
      WriteProfileFigure(dir, "profile-" + suite,
                         "Performance profile of time, " + suite +
                             " (Dolan-Moré): fraction of cases solved within a factor of the "
                             "fastest",
                         "factor of the best time (log scale)", "ratio", true, {{"", steps}});
      figures += "![performance profile, " + suite + "](profile-" + suite + ".svg)\n";
    }
    for (const ProfileCost cost : {ProfileCost::kSimplexGradients, ProfileCost::kEvaluations}) {
      figures += WriteDataProfiles(of_suite, suite, cost, dir);
    }
  }
  return figures;
}

std::string SummaryMarkdown(const std::vector<RunRecord>& runs, double wall_time_s,
                            const std::string& figures) {
  int failed = 0, solved = 0, supported = 0;
  for (const RunRecord& r : runs) {
    failed += r.run_failed();
    solved += r.solved;
    supported += r.status != "unsupported";
  }
  std::ostringstream md;
  md << "# suspopt benchmark study\n\n"
     << runs.size() << " (case, solver) pairs, " << supported << " run, " << solved << " solved, "
     << failed << " failed runs (crash, time-out or error); "
     << "wall time " << Formatted(wall_time_s, "%.1f") << " s.\n\n"
     << SummaryTable(runs).Markdown() << "\n"
     << SolvedLegend(runs) << "Total time: the sum of the runs' median times.\n\n"
     << "Performance profiles (time; a case counts for the solvers that ran on its suite, "
        "unsolved as infinitely slow) and data profiles (the work until f(x0) - f >= (1 - tau)"
        "(f(x0) - f_L), f_L the best any solver reached: in simplex gradients, a gradient or "
        "Jacobian charged as the n evaluations of forward differences, and in function "
        "evaluations alone; each with its data as CSV):\n\n"
     << figures;
  return md.str();
}

}  // namespace

void WriteReports(const std::vector<RunRecord>& runs, double wall_time_s,
                  const nlohmann::json& provenance, const std::string& dir) {
  CheckWritableDirectory(dir);
  WriteOutputFile(dir + "/results.json", ResultsJson(runs, wall_time_s, provenance));
  WriteOutputFile(dir + "/results.csv", ResultsCsv(runs));
  const std::string figures = WriteProfiles(runs, dir);
  WriteOutputFile(dir + "/summary.md", SummaryMarkdown(runs, wall_time_s, figures));
}

}  // namespace suspopt::bench
