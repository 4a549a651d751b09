#include "benchmarks/bench_compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "benchmarks/suite.h"
#include "benchmarks/upper_median.h"
#include "core/common/error.h"
#include "core/common/names.h"

namespace suspopt::bench {
namespace {

std::string FourDigits(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.4g", v);
  return text;
}

std::string SuiteList(const std::set<std::string>& suites) {
  std::string list;
  for (const std::string& s : suites) list += (list.empty() ? "" : ",") + s;
  return list;
}

std::string ProblemKey(const RunRecord& r) { return r.suite + "/" + r.problem; }

// What one study ran and the other did not, as whole solvers and problems, each with the number of
// its runs: one change each (kSolverRemoved, kProblemAdded, ...) instead of one per run.
struct Absent {
  std::map<std::string, int> solvers, problems;
  // True when `r`'s run is accounted for by its absent solver or problem, which counts it.
  bool Covers(const RunRecord& r) {
    return Counted(solvers, r.solver) || Counted(problems, ProblemKey(r));
  }
  static bool Counted(std::map<std::string, int>& runs, const std::string& name) {
    const auto it = runs.find(name);
    if (it == runs.end()) return false;
    ++it->second;
    return true;
  }
};

// The solvers and problems of `of` that `other` has none of.
Absent AbsentFrom(const Study& of, const Study& other) {
  std::set<std::string> solvers, problems;
  for (const RunRecord& r : other.runs) {
    solvers.insert(r.solver);
    problems.insert(ProblemKey(r));
  }
  Absent absent;
  for (const RunRecord& r : of.runs) {
    if (!solvers.count(r.solver)) absent.solvers.emplace(r.solver, 0);
    if (!problems.count(ProblemKey(r))) absent.problems.emplace(ProblemKey(r), 0);
  }
  return absent;
}

double Spread(const RunRecord& r) { return r.time_min_s > 0.0 ? r.time_max_s / r.time_min_s : 1.0; }

}  // namespace

std::string ToString(ChangeKind kind) {
  switch (kind) {
    case ChangeKind::kLostSolved:
      return "lost";
    case ChangeKind::kWorseQuality:
      return "worse";
    case ChangeKind::kMissing:
      return "missing";
    case ChangeKind::kGainedSolved:
      return "gained";
    case ChangeKind::kBetterQuality:
      return "better";
    case ChangeKind::kAdded:
      return "added";
    case ChangeKind::kSlower:
      return "slower";
    case ChangeKind::kFaster:
      return "faster";
    case ChangeKind::kSolverRemoved:
      return "removed solver";
    case ChangeKind::kSolverAdded:
      return "added solver";
    case ChangeKind::kProblemRemoved:
      return "removed problem";
    case ChangeKind::kProblemAdded:
      return "added problem";
  }
  return "unknown";
}

bool IsLoss(ChangeKind kind) {
  return kind == ChangeKind::kLostSolved || kind == ChangeKind::kWorseQuality ||
         kind == ChangeKind::kMissing;
}

Comparison CompareStudies(const Study& before, const Study& after, double time_ratio,
                          double time_floor_s) {
  std::set<std::string> suites_before, suites_after;
  for (const RunRecord& r : before.runs) suites_before.insert(r.suite);
  for (const RunRecord& r : after.runs) suites_after.insert(r.suite);
  if (suites_before != suites_after) {
    throw UsageError("the studies cover different suites: " + SuiteList(suites_before) + " in " +
                     before.dir + ", " + SuiteList(suites_after) + " in " + after.dir);
  }
  std::map<std::string, const RunRecord*> old_runs;
  for (const RunRecord& r : before.runs) old_runs[r.id()] = &r;
  Comparison comparison;
  std::set<std::string> seen;
  const auto add = [&](const std::string& id, ChangeKind kind, std::string detail) {
    comparison.changes.push_back({id, kind, std::move(detail)});
    comparison.losses += IsLoss(kind);
  };
  Absent added = AbsentFrom(after, before);
  Absent removed = AbsentFrom(before, after);
  std::vector<double> spreads_before, spreads_after;
  for (const RunRecord& b : after.runs) {
    const std::string id = b.id();
    seen.insert(id);
    const auto it = old_runs.find(id);
    if (it == old_runs.end()) {
      if (!added.Covers(b)) add(id, ChangeKind::kAdded, b.status + (b.solved ? ", solved" : ""));
      continue;
    }
    const RunRecord& a = *it->second;
    ++comparison.compared;
    if (a.solved && !b.solved) {
      add(id, ChangeKind::kLostSolved,
          a.status + " -> " + b.status + ": " + Printable(b.message, 200));
    } else if (!a.solved && b.solved) {
      add(id, ChangeKind::kGainedSolved, a.status + " -> " + b.status);
    }
    if (a.status == "unsupported" || b.status == "unsupported") continue;
    std::string detail;
    const int quality = CompareQuality(a, b, &detail);
    if (quality > 0) add(id, ChangeKind::kWorseQuality, detail);
    if (quality < 0) add(id, ChangeKind::kBetterQuality, detail);
    spreads_before.push_back(Spread(a));
    spreads_after.push_back(Spread(b));
    if (a.time_median_s > time_floor_s && b.time_median_s > time_floor_s) {
      const double ratio = b.time_median_s / a.time_median_s;
      const bool slower = ratio > time_ratio, faster = ratio < 1.0 / time_ratio;
      const bool apart = b.time_min_s > a.time_max_s || b.time_max_s < a.time_min_s;
      const std::string text = "median time " + FourDigits(a.time_median_s) + " s -> " +
                               FourDigits(b.time_median_s) + " s (x" + FourDigits(ratio) +
                               "; range " + FourDigits(a.time_min_s) + "-" +
                               FourDigits(a.time_max_s) + " s -> " + FourDigits(b.time_min_s) +
                               "-" + FourDigits(b.time_max_s) + " s)";
      if ((slower || faster) && !apart) ++comparison.noise.within_spread;
      if (slower && apart) add(id, ChangeKind::kSlower, text);
      if (faster && apart) add(id, ChangeKind::kFaster, text);
    }
  }
  for (const RunRecord& a : before.runs) {
    if (!seen.count(a.id()) && !removed.Covers(a)) {
      add(a.id(), ChangeKind::kMissing, "not in " + Printable(after.dir, 200));
    }
  }
  const auto runs = [](int n) { return std::to_string(n) + (n == 1 ? " run" : " runs"); };
  for (const auto& [name, n] : removed.solvers) add(name, ChangeKind::kSolverRemoved, runs(n));
  for (const auto& [name, n] : added.solvers) add(name, ChangeKind::kSolverAdded, runs(n));
  for (const auto& [name, n] : removed.problems) {
    if (n > 0) add(name, ChangeKind::kProblemRemoved, runs(n));
  }
  for (const auto& [name, n] : added.problems) {
    if (n > 0) add(name, ChangeKind::kProblemAdded, runs(n));
  }
  comparison.noise.spread_before = UpperMedian(std::move(spreads_before));
  comparison.noise.spread_after = UpperMedian(std::move(spreads_after));
  return comparison;
}

std::string ComparisonReport(const Comparison& comparison, bool with_times) {
  std::ostringstream out;
  int shown = 0;
  for (const Change& c : comparison.changes) {
    if (!with_times && (c.kind == ChangeKind::kSlower || c.kind == ChangeKind::kFaster)) continue;
    out << ToString(c.kind) << ": " << c.id << ": " << c.detail << "\n";
    ++shown;
  }
  if (with_times) {
    const TimeNoise& noise = comparison.noise;
    out << "time noise: median spread of a run's samples x" << FourDigits(noise.spread_before)
        << " before, x" << FourDigits(noise.spread_after) << " after";
    if (noise.within_spread > 0) {
      out << "; " << noise.within_spread
          << (noise.within_spread == 1 ? " median ratio" : " median ratios")
          << " past the threshold within the runs' ranges, not reported";
    }
    out << "\n";
  }
  out << comparison.compared << " runs compared, " << shown << " changes, " << comparison.losses
      << (comparison.losses == 1 ? " loss" : " losses")
      << (comparison.losses == 0 ? ": no loss of solved problems or of quality\n" : "\n");
  return out.str();
}

}  // namespace suspopt::bench
