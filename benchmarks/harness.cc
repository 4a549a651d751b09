#include "benchmarks/harness.h"

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <ostream>
#include <string>

#include "core/common/interrupt.h"
#include "solvers/internal/child_process.h"

namespace suspopt::bench {
namespace {

using Clock = std::chrono::steady_clock;

// Runs the case `repeat` times (in the child, or in process) and returns its record.
RunRecord RunRepeats(const BenchCase& c, const Solver& solver, RunRecord record, int repeat,
                     const SolveLimits& limits) {
  std::vector<double> times;
  try {
    for (int k = 0; k < repeat && (k == 0 || !InterruptRequested()); ++k) {
      const auto started = Clock::now();
      c.run(solver, limits, record);
      times.push_back(std::chrono::duration<double>(Clock::now() - started).count());
    }
    std::sort(times.begin(), times.end());
    record.time_samples_s = times;
    record.time_min_s = times.front();
    record.time_max_s = times.back();
    record.time_median_s = times.size() % 2
                               ? times[times.size() / 2]
                               : 0.5 * (times[times.size() / 2 - 1] + times[times.size() / 2]);
  } catch (const std::exception& e) {
    record.status = "error";
    record.message = std::string("exception: ") + e.what();
  }
  return record;
}

// The record of an isolated run, or what went wrong with it.
RunRecord Isolated(const BenchCase& c, const Solver& solver, RunRecord record,
                   const HarnessOptions& options) {
  const auto started = Clock::now();
  const ChildOutcome child = RunInChild(
      [&] { return ToJson(RunRepeats(c, solver, record, options.repeat, options.limits)).dump(); },
      options.time_limit_s);
  const double wall_s = std::chrono::duration<double>(Clock::now() - started).count();
  using Kind = ChildOutcome::Kind;
  if (child.kind == Kind::kFinished) {
    try {
      RunRecord done = RunRecordFromJson(nlohmann::json::parse(child.output), "the run's record");
      double solving_s = 0.0;
      for (double t : done.time_samples_s) solving_s += t;
      done.overhead_s = std::max(0.0, wall_s - solving_s);
      return done;
    } catch (const std::exception& e) {
      record.status = "error";
      record.message = std::string("unreadable result: ") + e.what();
      return record;
    }
  }
  record.status = child.kind == Kind::kTimedOut   ? "timeout"
                  : child.kind == Kind::kSignaled ? "crashed"
                                                  : "error";
  record.message = child.Describe(options.time_limit_s);
  if (child.kind == Kind::kTimedOut) {
    record.time_median_s = record.time_min_s = record.time_max_s = options.time_limit_s;
  }
  return record;
}

}  // namespace

std::vector<RunRecord> RunGrid(const std::vector<BenchCase>& cases,
                               const std::vector<const Solver*>& solvers,
                               const HarnessOptions& options, std::ostream* progress,
                               bool progress_is_terminal) {
  std::vector<RunRecord> records;
  const std::size_t shards = static_cast<std::size_t>(std::max(1, options.shards));
  const std::size_t shard = static_cast<std::size_t>(std::max(0, options.shard));
  const std::size_t pairs = cases.size() * solvers.size();
  const std::size_t total = pairs / shards + (shard < pairs % shards ? 1 : 0);
  std::size_t failed = 0, index = 0;
  for (const BenchCase& c : cases) {
    for (const Solver* solver : solvers) {
      if (InterruptRequested()) return records;
      if (index++ % shards != shard) continue;
      RunRecord record;
      record.suite = c.suite;
      record.problem = c.problem;
      record.start = c.start;
      record.solver = solver->name();
      record.options = solver->options();
      if (const std::string why = c.unsupported(*solver); !why.empty()) {
        record.status = "unsupported";
        record.message = why;
      } else {
        if (progress != nullptr) progress->flush();  // a forked child must not repeat it
        record = options.isolate ? Isolated(c, *solver, record, options)
                                 : RunRepeats(c, *solver, record, options.repeat, options.limits);
      }
      if (record.run_failed()) ++failed;
      records.push_back(std::move(record));
      const bool last = records.size() == total;
      if (progress != nullptr && (progress_is_terminal || records.size() % 25 == 0 || last)) {
        const RunRecord& r = records.back();
        *progress << (progress_is_terminal ? "\r" : "") << "[" << records.size() << "/" << total
                  << "] " << r.suite << " " << r.problem << " (" << r.start << ") " << r.solver
                  << ": " << r.status << (r.solved ? ", solved" : "")
                  << (failed ? ", failed runs: " + std::to_string(failed) : "")
                  << (progress_is_terminal ? "\033[K" : "\n") << std::flush;
      }
    }
  }
  if (progress != nullptr && progress_is_terminal) *progress << "\n";
  return records;
}

std::vector<RunRecord> MergeShards(const std::vector<std::vector<RunRecord>>& shards) {
  std::vector<RunRecord> merged;
  std::size_t total = 0;
  for (const auto& s : shards) total += s.size();
  for (std::size_t k = 0; k < total; ++k) {
    const auto& from = shards[k % shards.size()];
    if (k / shards.size() < from.size()) merged.push_back(from[k / shards.size()]);
  }
  return merged;
}

}  // namespace suspopt::bench
