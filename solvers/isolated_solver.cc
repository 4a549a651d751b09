#include "solvers/isolated_solver.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>

namespace suspopt {

nlohmann::json IsolatedSolver::options() const {
  nlohmann::json options = inner_->options();
  options["isolated_process"] = true;
  return options;
}

SolverSummary IsolatedSolver::Solve(const Problem& problem) const {
  SolverSummary summary = StartSummary(*this, problem);
  if (summary.status == SolverStatus::kUnsupported) return summary;
  summary.status = SolverStatus::kFailed;
  int fds[2];
  if (pipe(fds) != 0) {
    summary.message = std::string("pipe() failed: ") + std::strerror(errno);
    return summary;
  }
  const pid_t child = fork();
  if (child < 0) {
    close(fds[0]);
    close(fds[1]);
    summary.message = std::string("fork() failed: ") + std::strerror(errno);
    return summary;
  }
  if (child == 0) {
    close(fds[0]);
    std::string text;
    try {
      text = ToJson(inner_->Solve(problem)).dump();
    } catch (...) {
      _exit(2);
    }
    for (std::size_t written = 0; written < text.size();) {
      const ssize_t n = write(fds[1], text.data() + written, text.size() - written);
      if (n <= 0) _exit(3);
      written += static_cast<std::size_t>(n);
    }
    _exit(0);
  }
  close(fds[1]);
  std::string text;
  char buffer[65536];
  while (true) {
    const ssize_t n = read(fds[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
  }
  close(fds[0]);
  int status = 0;
  while (waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFSIGNALED(status)) {
    summary.message = "the solver crashed: signal " + std::to_string(WTERMSIG(status)) + " (" +
                      strsignal(WTERMSIG(status)) + ")";
    return summary;
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || text.empty()) {
    summary.message = "the solver process exited with status " +
                      std::to_string(WEXITSTATUS(status)) + " without a result";
    return summary;
  }
  try {
    return SolverSummaryFromJson(nlohmann::json::parse(text));
  } catch (const std::exception& e) {
    summary.message = std::string("unreadable solver record: ") + e.what();
    return summary;
  }
}

}  // namespace suspopt
