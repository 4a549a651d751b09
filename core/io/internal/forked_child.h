// The two ends of a forked child process that the project's runners share (the isolated solver
// runs and bench runs of solvers/child_process.h, gnuplot of core/io/gnuplot.h).
#pragma once

#include <sys/types.h>

#include <limits>
#include <string>

namespace suspopt {

// In the parent, right before fork(): writes out what the C and C++ standard streams hold, so that
// a child (which inherits their buffers) can never write the parent's output a second time.
void FlushStandardStreams();

// In a child that only computes, right after fork(): standard output and error go to /dev/null,
// so that nothing it or a library in it prints (Ipopt's banner, a solver's messages) reaches the
// parent's streams; its result travels through its pipe. Async-signal-safe.
void SilenceStandardStreams();

// In the child, right after fork(): the child gets SIGKILL when the forking thread of `parent`
// ends, even by kill -9 (PR_SET_PDEATHSIG); if `parent` is already gone, it _exits with
// `exit_code`. Async-signal-safe.
void DieWithParent(pid_t parent, int exit_code);

// What the parent learns of a child: its output, its wait status, whether it was killed late.
struct ChildExit {
  std::string output;
  int status = 0;  // as from waitpid: WIFEXITED, WEXITSTATUS, WIFSIGNALED, ...
  bool timed_out = false;
};

// In the parent: reads `fd`, the read end of the child's output pipe, until the child closes it or
// `time_limit_s` has passed (infinity: no limit), kills the child with SIGKILL if it is still
// running then, reaps it and closes `fd`.
ChildExit CollectChild(pid_t child, int fd,
                       double time_limit_s = std::numeric_limits<double>::infinity());

}  // namespace suspopt
