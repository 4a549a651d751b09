// Reports of a benchmark study: results.json, results.csv, summary.md and the performance profile.
#pragma once

#include <string>
#include <vector>

#include "benchmarks/bench_case.h"
#include "core/common/error.h"
#include "core/io/text_table.h"

namespace suspopt::bench {

// Writes DIR/results.json ({"provenance": ..., "runs": [...], "wall_time_s"}), DIR/results.csv,
// DIR/summary.md and, per suite, the Dolan–Moré performance profile of time
// DIR/profile-SUITE.{svg,png,csv,gp} and, where runs recorded histories, the Moré–Wild data
// profiles DIR/data-profile-SUITE.{svg,png,csv,gp} (gnuplot). `wall_time_s` is the study's total,
// shown in the summary. Throws InputError when a file cannot be written or gnuplot fails.
void WriteReports(const std::vector<RunRecord>& runs, double wall_time_s,
                  const nlohmann::json& provenance, const std::string& dir);

// The summary table alone: per suite and solver the runs, solved, unsupported and failed counts,
// the mean quality and the total time (Aligned() for a terminal, Markdown() for summary.md).
TextTable SummaryTable(const std::vector<RunRecord>& runs);

// Dolan–Moré profile of `runs` (one suite): for each solver that ran at least one case, the sorted
// ratios t_ps / min_s t_ps over the cases that some solver solved (a run that did not solve, or
// a case the solver does not apply to, has ratio infinity).
struct ProfileCurve {
  std::string solver;
  std::vector<double> ratios;  // ascending; infinity for unsolved
};
std::vector<ProfileCurve> PerformanceProfile(const std::vector<RunRecord>& runs);

}  // namespace suspopt::bench
