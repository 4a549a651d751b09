#include "benchmarks/bench_compare.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "benchmarks/suite.h"
#include "core/common/error.h"
#include "core/common/names.h"

namespace suspopt::bench {
namespace {

std::string Number(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.4g", v);
  return text;
}

std::string SuiteList(const std::set<std::string>& suites) {
  std::string list;
  for (const std::string& s : suites) list += (list.empty() ? "" : ",") + s;
  return list;
}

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
  for (const RunRecord& b : after.runs) {
    const std::string id = b.id();
    seen.insert(id);
    const auto it = old_runs.find(id);
    if (it == old_runs.end()) {
      add(id, ChangeKind::kAdded, b.status + (b.solved ? ", solved" : ""));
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
    if (a.time_median_s > time_floor_s && b.time_median_s > time_floor_s) {
      const double ratio = b.time_median_s / a.time_median_s;
      const std::string text = "median time " + Number(a.time_median_s) + " s -> " +
                               Number(b.time_median_s) + " s (x" + Number(ratio) + ")";
      if (ratio > time_ratio) add(id, ChangeKind::kSlower, text);
      if (ratio < 1.0 / time_ratio) add(id, ChangeKind::kFaster, text);
    }
  }
  for (const RunRecord& a : before.runs) {
    if (!seen.count(a.id()))
      add(a.id(), ChangeKind::kMissing, "not in " + Printable(after.dir, 200));
  }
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
  out << comparison.compared << " runs compared, " << shown << " changes, " << comparison.losses
      << (comparison.losses == 1 ? " loss" : " losses")
      << (comparison.losses == 0 ? ": no loss of solved problems or of quality\n" : "\n");
  return out.str();
}

}  // namespace suspopt::bench
