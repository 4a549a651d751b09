// The benchmark harness: every case × every solver, each run isolated in a child process.
#pragma once

#include <iosfwd>
#include <vector>

#include "benchmarks/bench_case.h"
#include "core/solver.h"

namespace suspopt::bench {

struct HarnessOptions {
  int repeat = 1;              // runs per (case, solver); times are their median, min and max
  double time_limit_s = 30.0;  // per (case, solver), all repeats together
  SolveLimits limits;          // every run's evaluation budget and history recording
};

// Runs every supported (case, solver) pair in a forked child process, so that a crash (a signal),
// a hang (killed at the time limit) or an exception inside a solver becomes a failed run and the
// grid carries on; unsupported pairs are recorded without running. Ipopt's thread-unsafety does not
// matter either: each run has a process of its own. `progress`, when not null, gets a progress
// line: rewritten in place after every run when `progress_is_terminal`, else printed every 25 runs
// and at the end. Returns the records in case-major order.
std::vector<RunRecord> RunGrid(const std::vector<BenchCase>& cases,
                               const std::vector<const Solver*>& solvers,
                               const HarnessOptions& options, std::ostream* progress,
                               bool progress_is_terminal = false);

}  // namespace suspopt::bench
