// Runs a piece of work in a forked child process and brings its text result back.
#pragma once

#include <functional>
#include <limits>
#include <string>

namespace suspopt {

struct ChildOutcome {
  enum class Kind {
    kFinished,    // the work returned; `output` holds its result
    kSignaled,    // killed by a signal (a crash): `signal`
    kFailed,      // exited without a result (non-zero status, or the work threw): `exit_code`
    kTimedOut,    // still running at the time limit; it was killed
    kNotStarted,  // pipe() or fork() failed: `error`
  };
  Kind kind = Kind::kNotStarted;
  std::string output;
  int signal = 0;
  int exit_code = 0;
  std::string error;

  // One line for a record: "killed by signal 6 (Aborted)", "exited with status 2 without a
  // result", ...
  std::string Describe(double time_limit_s) const;
};

// Forks; the child runs `work` and writes its return value through a pipe, then _exits (no
// destructors or atexit handlers run in it). The parent reads until the child closes the pipe or
// `time_limit_s` passes (then the child is killed with SIGKILL), and reaps it. A crash, a hang or
// an exception in `work` thus cannot take the calling process down. The child cannot outlive the
// caller either: it is killed when the calling thread dies (PR_SET_PDEATHSIG), and it holds the
// time limit itself (SIGALRM and RLIMIT_CPU one second past it) should the parent stop watching.
ChildOutcome RunInChild(const std::function<std::string()>& work,
                        double time_limit_s = std::numeric_limits<double>::infinity());

}  // namespace suspopt
