#include "benchmarks/harness.h"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <iomanip>
#include <ostream>
#include <string>

namespace suspopt::bench {
namespace {

using Clock = std::chrono::steady_clock;

// In the child: run the case `repeat` times, write the record as JSON to `fd`.
[[noreturn]] void RunChild(const BenchCase& c, const Solver& solver, RunRecord record, int repeat,
                           int fd) {
  std::vector<double> times;
  try {
    for (int k = 0; k < repeat; ++k) {
      const auto started = Clock::now();
      c.run(solver, record);
      times.push_back(std::chrono::duration<double>(Clock::now() - started).count());
    }
    std::sort(times.begin(), times.end());
    record.time_min_s = times.front();
    record.time_max_s = times.back();
    record.time_median_s = times.size() % 2
                               ? times[times.size() / 2]
                               : 0.5 * (times[times.size() / 2 - 1] + times[times.size() / 2]);
  } catch (const std::exception& e) {
    record.status = "error";
    record.message = std::string("exception: ") + e.what();
  }
  const std::string text = ToJson(record).dump();
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = write(fd, text.data() + written, text.size() - written);
    if (n <= 0) _exit(3);
    written += static_cast<std::size_t>(n);
  }
  close(fd);
  _exit(0);
}

// In the parent: collect the child's record, or what went wrong.
RunRecord Collect(pid_t child, int fd, RunRecord record, double time_limit_s) {
  const auto deadline = Clock::now() + std::chrono::duration<double>(time_limit_s);
  std::string text;
  bool timed_out = false;
  char buffer[65536];
  while (true) {
    const double left = std::chrono::duration<double>(deadline - Clock::now()).count();
    if (left <= 0.0) {
      timed_out = true;
      break;
    }
    pollfd p{fd, POLLIN, 0};
    const int ready = poll(&p, 1, static_cast<int>(std::ceil(left * 1000.0)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;  // re-checks the deadline
    const ssize_t n = read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // EOF: the child finished or died
    text.append(buffer, static_cast<std::size_t>(n));
  }
  close(fd);
  if (timed_out) kill(child, SIGKILL);
  int status = 0;
  while (waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  if (timed_out) {
    record.status = "timeout";
    record.message = "killed after the time limit of " + std::to_string(time_limit_s) + " s";
    record.time_median_s = record.time_min_s = record.time_max_s = time_limit_s;
    return record;
  }
  if (WIFSIGNALED(status)) {
    record.status = "crashed";
    record.message = std::string("killed by signal ") + std::to_string(WTERMSIG(status)) + " (" +
                     strsignal(WTERMSIG(status)) + ")";
    return record;
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || text.empty()) {
    record.status = "error";
    record.message =
        "the run exited with status " + std::to_string(WEXITSTATUS(status)) + " without a result";
    return record;
  }
  try {
    return RunRecordFromJson(nlohmann::json::parse(text));
  } catch (const std::exception& e) {
    record.status = "error";
    record.message = std::string("unreadable result: ") + e.what();
    return record;
  }
}

}  // namespace

std::vector<RunRecord> RunGrid(const std::vector<BenchCase>& cases,
                               const std::vector<const Solver*>& solvers,
                               const HarnessOptions& options, std::ostream* progress,
                               bool progress_is_terminal) {
  std::vector<RunRecord> records;
  const std::size_t total = cases.size() * solvers.size();
  std::size_t failed = 0;
  for (const BenchCase& c : cases) {
    for (const Solver* solver : solvers) {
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
        int pipe_fds[2];
        if (pipe(pipe_fds) != 0) {
          record.message = "pipe() failed";
        } else {
          if (progress != nullptr) progress->flush();
          const pid_t child = fork();
          if (child == 0) {
            close(pipe_fds[0]);
            RunChild(c, *solver, record, options.repeat, pipe_fds[1]);
          }
          close(pipe_fds[1]);
          if (child < 0) {
            close(pipe_fds[0]);
            record.message = "fork() failed";
          } else {
            record = Collect(child, pipe_fds[0], record, options.time_limit_s);
          }
        }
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

}  // namespace suspopt::bench
