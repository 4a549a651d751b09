// The benchmark harness: every case × every solver, each run isolated in a child process.
#pragma once

#include <iosfwd>
#include <vector>

#include "benchmarks/bench_case.h"
#include "core/opt/solver.h"

namespace suspopt::bench {

struct HarnessOptions {
  int repeat = 1;              // runs per (case, solver); times are their median, min and max
  double time_limit_s = 30.0;  // per (case, solver), all repeats together
  SolveLimits limits;          // every run's evaluation budget and history recording
  // Of the (case, solver) pairs in case-major order, run only those whose index k has
  // k % shards == shard (a study spread over processes); 0 of 1 runs them all.
  int shard = 0;
  int shards = 1;
  // false: every run in this process (`bench --no-isolation`, for timing studies of trusted
  // solvers): no fork, so no process overhead, but a crash ends the study, a hang is not stopped
  // at the time limit, and Ipopt's solves are serialised.
  bool isolate = true;
};

// Runs every supported (case, solver) pair in a forked child process (unless !options.isolate), so
// that a crash (a signal), a hang (killed at the time limit) or an exception inside a solver
// becomes a failed run and the grid carries on; unsupported pairs are recorded without running.
// Ipopt's thread-unsafety does not matter either: each run has a process of its own. `progress`,
// when not null, gets a progress line: rewritten in place after every run when
// `progress_is_terminal`, else printed every 25 runs and at the end. An isolated run's record holds
// its process overhead (RunRecord::overhead_s). Returns the records of the shard's pairs in
// case-major order (ShardOf and MergeShards put the shards of a study back together).
std::vector<RunRecord> RunGrid(const std::vector<BenchCase>& cases,
                               const std::vector<const Solver*>& solvers,
                               const HarnessOptions& options, std::ostream* progress,
                               bool progress_is_terminal = false);

// The records of a study from its shards' records (shard s holds pairs s, s + shards, ...): the
// records in case-major order, as one unsharded RunGrid returns them.
std::vector<RunRecord> MergeShards(const std::vector<std::vector<RunRecord>>& shards);

}  // namespace suspopt::bench
