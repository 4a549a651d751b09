#include "solvers/internal/child_process.h"

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

#include "core/io/internal/forked_child.h"

namespace suspopt {
namespace {

// The child dies with its parent (SIGKILL when the forking thread ends, even by kill -9), and
// keeps the time limit on its own: a wall-clock alarm and a CPU-time limit one second past it, so
// that a child whose parent is gone, or stopped, still ends.
void BindToParent(pid_t parent, double time_limit_s) {
  DieWithParent(parent, 4);
  if (std::isfinite(time_limit_s) && time_limit_s > 0.0) {
    const double seconds = std::min(std::ceil(time_limit_s) + 1.0, 1e6);
    signal(SIGALRM, SIG_DFL);
    alarm(static_cast<unsigned>(seconds));
    const auto cpu = static_cast<rlim_t>(seconds);
    const rlimit limit{cpu, cpu + 1};
    setrlimit(RLIMIT_CPU, &limit);
  }
}

[[noreturn]] void ChildMain(const std::function<std::string()>& work, int fd) {
  std::string text;
  try {
    text = work();
  } catch (...) {
    _exit(2);
  }
  for (std::size_t written = 0; written < text.size();) {
    const ssize_t n = write(fd, text.data() + written, text.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) _exit(3);
    written += static_cast<std::size_t>(n);
  }
  close(fd);
  _exit(0);
}

}  // namespace

std::string ChildOutcome::Describe(double time_limit_s) const {
  switch (kind) {
    case Kind::kFinished:
      return "finished";
    case Kind::kSignaled:
      return "killed by signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
    case Kind::kFailed:
      return "exited with status " + std::to_string(exit_code) + " without a result";
    case Kind::kTimedOut:
      return "killed after the time limit of " + std::to_string(time_limit_s) + " s";
    case Kind::kNotStarted:
      return error;
  }
  return error;
}

ChildOutcome RunInChild(const std::function<std::string()>& work, double time_limit_s) {
  ChildOutcome outcome;
  int fds[2];
  if (pipe(fds) != 0) {
    outcome.error = std::string("pipe() failed: ") + std::strerror(errno);
    return outcome;
  }
  const pid_t parent = getpid();
  FlushStandardStreams();
  const pid_t child = fork();
  if (child < 0) {
    close(fds[0]);
    close(fds[1]);
    outcome.error = std::string("fork() failed: ") + std::strerror(errno);
    return outcome;
  }
  if (child == 0) {
    close(fds[0]);
    BindToParent(parent, time_limit_s);
    SilenceStandardStreams();
    ChildMain(work, fds[1]);
  }
  close(fds[1]);
  ChildExit finished = CollectChild(child, fds[0], time_limit_s);
  outcome.output = std::move(finished.output);
  const int status = finished.status;
  if (finished.timed_out) {
    outcome.kind = ChildOutcome::Kind::kTimedOut;
  } else if (WIFSIGNALED(status)) {
    outcome.kind = ChildOutcome::Kind::kSignaled;
    outcome.signal = WTERMSIG(status);
  } else if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || outcome.output.empty()) {
    outcome.kind = ChildOutcome::Kind::kFailed;
    outcome.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  } else {
    outcome.kind = ChildOutcome::Kind::kFinished;
  }
  return outcome;
}

}  // namespace suspopt
