// Comparison of two benchmark studies: what changed per (problem, start, solver).
#pragma once

#include <string>
#include <vector>

#include "benchmarks/study.h"
#include "core/common/error.h"

namespace suspopt::bench {

enum class ChangeKind {
  kLostSolved,    // solved before, not now: a loss
  kWorseQuality,  // quality beyond its threshold (below): a loss
  kMissing,       // run before, absent now: a loss
  kGainedSolved,
  kBetterQuality,
  kAdded,   // absent before, run now
  kSlower,  // median time ratio above the threshold, outside both runs' spread (never a loss)
  kFaster,
  // A solver, or a suite's problem, that only one study ran: one change for all its runs, which
  // are then not reported one by one. Never a loss: the study was asked a different question.
  kSolverRemoved,
  kSolverAdded,
  kProblemRemoved,
  kProblemAdded,
};

std::string ToString(ChangeKind kind);  // "lost", "worse", "missing", "gained", ...,
                                        // "removed solver", ...
bool IsLoss(ChangeKind kind);

struct Change {
  std::string id;  // suite/problem/start solver
  ChangeKind kind;
  std::string detail;
};

// The timing noise the two studies show: per run, the spread max/min of its samples (1 for a
// single sample), as the median over the compared runs.
struct TimeNoise {
  double spread_before = 1.0;
  double spread_after = 1.0;
  // Runs whose median time ratio passed the threshold while their two ranges [min, max]
  // overlapped: noise, not reported as changes.
  int within_spread = 0;
};

struct Comparison {
  std::vector<Change> changes;
  int compared = 0;  // runs present in both
  int losses = 0;
  TimeNoise noise;
};

// Per run id (suite, problem, start, solver): solved ↔ unsolved; quality, a loss when NIST's LRE
// drops by more than 0.5 digits, |f − f*| or the constraint violation (HS, MGH) grows tenfold and
// past 1e-9, or a deviation (suspension, whole) grows by more than 0.1 % and 1e-9 (the suite's
// quality schema, benchmarks/suite.h); a time change when both medians exceed `time_floor_s`,
// their ratio passes `time_ratio` or 1/`time_ratio`, and the two runs' ranges [min, max] of
// their samples (bench --repeat) do not overlap: a slower run's fastest sample is slower than
// every sample before. A run missing from the later study is a loss unless its whole solver or
// problem is (kSolverRemoved, kProblemRemoved). Throws UsageError when the studies cover
// different suites.
Comparison CompareStudies(const Study& before, const Study& after, double time_ratio = 1.5,
                          double time_floor_s = 0.01);

// The comparison for people: one line per change, then a count; time lines left out when
// `with_times` is false.
std::string ComparisonReport(const Comparison& comparison, bool with_times);

}  // namespace suspopt::bench
