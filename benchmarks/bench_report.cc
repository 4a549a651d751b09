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

#include "core/csv.h"
#include "core/error.h"
#include "core/gnuplot.h"
#include "core/names.h"
#include "core/output_file.h"

namespace suspopt::bench {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string Fixed(double v, const char* format) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, v);
  return buffer;
}

double QualityNumber(const nlohmann::json& q, const char* key) {
  return q.contains(key) && q[key].is_number() ? q[key].get<double>() : std::nan("");
}

}  // namespace

std::vector<ProfileCurve> PerformanceProfile(const std::vector<RunRecord>& runs) {
  std::vector<std::string> solvers;
  std::map<std::string, std::map<std::string, double>> times;  // case → solver → time
  for (const RunRecord& r : runs) {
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

std::string SummaryTable(const std::vector<RunRecord>& runs) {
  struct Row {
    int runs = 0, solved = 0, unsupported = 0, failed = 0;
    double quality_sum = 0.0, worst_a = 0.0, worst_b = 0.0, time = 0.0;
    int quality_count = 0;
    // whole: the weighted RMS deviations of the per-joint and the whole-mechanism results.
    double per_joint_sum = 0.0, whole_sum = 0.0;
    int per_joint_count = 0, whole_count = 0;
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
    if (r.run_failed()) continue;
    if (r.suite == "nist") {
      row.quality_sum += QualityNumber(r.quality, "lre");
      ++row.quality_count;
    } else if (r.suite == "hs") {
      const double e = QualityNumber(r.quality, "f_error");
      const double v = QualityNumber(r.quality, "constraint_violation");
      row.worst_a = std::isfinite(e) ? std::max(row.worst_a, e) : kInf;
      row.worst_b = std::isfinite(v) ? std::max(row.worst_b, v) : kInf;
    } else if (r.suite == "whole") {
      const double d = QualityNumber(r.quality, "weighted_rms_deviation");
      if (!std::isfinite(d)) continue;
      const bool whole =
          r.problem.size() > 6 && r.problem.compare(r.problem.size() - 6, 6, "/whole") == 0;
      (whole ? row.whole_sum : row.per_joint_sum) += d;
      ++(whole ? row.whole_count : row.per_joint_count);
    } else {
      row.worst_a = std::max(row.worst_a, QualityNumber(r.quality, "max_deviation"));
    }
  }
  std::ostringstream out;
  out << "| suite | solver | runs | solved | unsupported | failed runs | quality | total time |\n"
      << "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const auto& key : order) {
    const Row& row = rows[key];
    std::string quality = "-";
    if (row.runs > row.failed) {
      if (key.first == "nist") {
        quality = "mean LRE " + Fixed(row.quality_sum / std::max(1, row.quality_count), "%.2f");
      } else if (key.first == "hs") {
        quality = "max \\|f − f*\\| " + Fixed(row.worst_a, "%.1e") + ", max violation " +
                  Fixed(row.worst_b, "%.1e");
      } else if (key.first == "whole") {
        const auto mean = [](double sum, int count) {
          return count > 0 ? Fixed(sum / count, "%.4f") : std::string("-");
        };
        quality = "mean weighted RMS deviation: per-joint " +
                  mean(row.per_joint_sum, row.per_joint_count) + ", whole " +
                  mean(row.whole_sum, row.whole_count);
      } else {
        quality = "max deviation " + Fixed(row.worst_a, "%.2e");
      }
    }
    out << "| " << key.first << " | " << key.second << " | " << row.runs << " | " << row.solved
        << " | " << row.unsupported << " | " << row.failed << " | " << quality << " | "
        << Fixed(row.time, "%.3f") << " s |\n";
  }
  return out.str();
}

void WriteReports(const std::vector<RunRecord>& runs, double wall_time_s, const std::string& dir) {
  CheckWritableDirectory(dir);
  const auto path = [&](const char* name) { return dir + "/" + name; };
  {
    nlohmann::json list = nlohmann::json::array();
    for (const RunRecord& r : runs) list.push_back(ToJson(r));
    // Messages come from solvers and the system: replace what is not UTF-8 instead of failing.
    WriteOutputFile(path("results.json"),
                    nlohmann::json{{"runs", list}, {"wall_time_s", wall_time_s}}.dump(
                        1, ' ', false, nlohmann::json::error_handler_t::replace) +
                        "\n");
  }
  {
    std::string csv =
        "suite,problem,start,solver,status,solved,cost,lre,f_error,constraint_violation,"
        "max_deviation,weighted_rms_deviation,iterations,evaluations,time_median_s,time_min_s,"
        "time_max_s,message\n";
    for (const RunRecord& r : runs) {
      const auto q = [&](const char* key) {
        const double v = QualityNumber(r.quality, key);
        return std::isfinite(v) ? Fixed(v, "%.10g") : std::string();
      };
      csv += CsvField(r.suite) + "," + CsvField(r.problem) + "," + CsvField(r.start) + "," +
             CsvField(r.solver) + "," + CsvField(r.status) + "," + (r.solved ? "true" : "false") +
             "," + (std::isfinite(r.cost) ? Fixed(r.cost, "%.10g") : "") + "," + q("lre") + "," +
             q("f_error") + "," + q("constraint_violation") + "," + q("max_deviation") + "," +
             q("weighted_rms_deviation") + "," + std::to_string(r.iterations) + "," +
             std::to_string(r.evaluations) + "," + Fixed(r.time_median_s, "%.6g") + "," +
             Fixed(r.time_min_s, "%.6g") + "," + Fixed(r.time_max_s, "%.6g") + "," +
             CsvField(r.message) + "\n";
    }
    WriteOutputFile(path("results.csv"), csv);
  }
  const std::vector<ProfileCurve> curves = PerformanceProfile(runs);
  double max_ratio = 2.0;
  for (const ProfileCurve& c : curves) {
    for (double r : c.ratios) {
      if (std::isfinite(r)) max_ratio = std::max(max_ratio, r);
    }
  }
  // One block per solver (gnuplot's "index"): the profile's steps, ratio and fraction solved.
  std::string data;
  for (const ProfileCurve& c : curves) {
    data += "# " + OneLine(c.solver) + "\n1 0\n";
    const double n = static_cast<double>(c.ratios.size());
    for (std::size_t i = 0; i < c.ratios.size() && std::isfinite(c.ratios[i]); ++i) {
      data +=
          Fixed(c.ratios[i], "%.10g") + " " + Fixed(static_cast<double>(i + 1) / n, "%.10g") + "\n";
    }
    double solved = 0.0;
    for (double r : c.ratios) solved += std::isfinite(r);
    data +=
        Fixed(2.0 * max_ratio, "%.10g") + " " + Fixed(n > 0 ? solved / n : 0.0, "%.10g") + "\n\n\n";
  }
  WriteOutputFile(path("profile.dat"), data);
  std::ostringstream plot;
  plot << "$profile << EOD\n"
       << data << "EOD\n"
       << "set title 'Performance profile of time (Dolan-Moré): fraction of cases solved "
          "within a factor {/Symbol t} of the fastest solver'\n"
       << "set xlabel 'factor {/Symbol t} of the best time (log scale)'\n"
       << "set ylabel 'fraction of cases solved'\nset logscale x 2\nset yrange [0:1.05]\n"
       << "set xrange [1:" << 2.0 * max_ratio << "]\nset grid\nset key bottom right box\n"
       << "plot ";
  for (std::size_t i = 0; i < curves.size(); ++i) {
    plot << (i ? ", " : "") << "$profile index " << i << " using 1:2 with steps lw 2 title "
         << GnuplotLabel(curves[i].solver);
  }
  plot << "\n";
  const std::string svg_script =
      "set terminal svg size 900,600 dynamic enhanced font 'sans,11'\n" + plot.str();
  const std::string svg = RenderGnuplot(svg_script);
  const std::string png =
      RenderGnuplot("set terminal pngcairo size 900,600 enhanced font 'sans,10'\n" + plot.str());
  WriteOutputFile(path("profile.gp"),
                  "# Redraw the profile: gnuplot profile.gp > profile.svg\n" + svg_script);
  WriteOutputFile(path("profile.svg"), svg);
  WriteOutputFile(path("profile.png"), png);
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
     << "wall time " << Fixed(wall_time_s, "%.1f") << " s.\n\n"
     << SummaryTable(runs) << "\n"
     << "Solved: NIST LRE ≥ 4; HS |f − f*| ≤ 1e-6 (relative, absolute where f* = 0) and constraint "
        "violation ≤ 1e-8; suspension: every fit converged, the result assembles over the travel "
        "and (round trips) the achieved curves match the imposed ones within 1e-6 mm / 1e-6°; "
        "whole: the solve converged, the result assembles and every joint lies inside its "
        "envelope (compare weighted_rms_deviation). "
        "Total time: the sum of the runs' median times.\n\n"
     << "![performance profile](profile.svg)\n";
  WriteOutputFile(path("summary.md"), md.str());
}

}  // namespace suspopt::bench
