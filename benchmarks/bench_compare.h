// Comparison of two benchmark studies: what changed per (problem, start, solver).
#pragma once

#include <string>
#include <vector>

#include "benchmarks/study.h"

namespace suspopt::bench {

enum class ChangeKind {
  kLostSolved,    // solved before, not now: a loss
  kWorseQuality,  // quality beyond its threshold (below): a loss
  kMissing,       // run before, absent now: a loss
  kGainedSolved,
  kBetterQuality,
  kAdded,   // absent before, run now
  kSlower,  // median time ratio above the threshold (reported, never a loss)
  kFaster,
};

std::string ToString(ChangeKind kind);  // "lost", "worse", "missing", "gained", ...
bool IsLoss(ChangeKind kind);

struct Change {
  std::string id;  // suite/problem/start solver
  ChangeKind kind;
  std::string detail;
};

struct Comparison {
  std::vector<Change> changes;
  int compared = 0;  // runs present in both
  int losses = 0;
};

// Per run id (suite, problem, start, solver): solved ↔ unsolved; quality, a loss when NIST's LRE
// drops by more than 0.5 digits, |f − f*| or the constraint violation (HS, MGH) grows tenfold and
// past 1e-9, or a deviation (suspension, whole) grows by more than 0.1 % and 1e-9; the median
// time ratio when both times exceed `time_floor_s` and the ratio passes `time_ratio` or
// 1/`time_ratio` (timing noise below that is not reported). Throws UsageError when the studies
// cover different suites.
Comparison CompareStudies(const Study& before, const Study& after, double time_ratio = 1.5,
                          double time_floor_s = 0.01);

// The comparison for people: one line per change, then a count; time lines left out when
// `with_times` is false.
std::string ComparisonReport(const Comparison& comparison, bool with_times);

}  // namespace suspopt::bench
