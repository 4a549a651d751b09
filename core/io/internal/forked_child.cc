#include "core/io/internal/forked_child.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

namespace suspopt {

void FlushStandardStreams() {
  std::cout.flush();
  std::cerr.flush();
  std::clog.flush();
  std::fflush(nullptr);
}

void SilenceStandardStreams() {
  const int null = open("/dev/null", O_WRONLY | O_CLOEXEC);
  if (null < 0) _exit(5);
  if (dup2(null, STDOUT_FILENO) < 0 || dup2(null, STDERR_FILENO) < 0) _exit(5);
  close(null);
}

void DieWithParent(pid_t parent, int exit_code) {
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(exit_code);  // the parent died before prctl took effect
}

ChildExit CollectChild(pid_t child, int fd, double time_limit_s) {
  using Clock = std::chrono::steady_clock;
  const bool limited = std::isfinite(time_limit_s);
  const auto deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(
                         std::chrono::duration<double>(limited ? time_limit_s : 0.0));
  ChildExit exit;
  char buffer[65536];
  while (true) {
    int wait_ms = -1;
    if (limited) {
      const double left = std::chrono::duration<double>(deadline - Clock::now()).count();
      if (left <= 0.0) {
        exit.timed_out = true;
        break;
      }
      wait_ms = static_cast<int>(std::ceil(left * 1000.0));
    }
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, wait_ms) <= 0) continue;  // EINTR or the timeout: re-checks the deadline
    const ssize_t n = read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // end of file: the child finished or died
    exit.output.append(buffer, static_cast<std::size_t>(n));
  }
  close(fd);
  if (exit.timed_out) kill(child, SIGKILL);
  while (waitpid(child, &exit.status, 0) < 0 && errno == EINTR) {
  }
  return exit;
}

}  // namespace suspopt
