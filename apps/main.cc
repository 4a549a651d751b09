// The suspopt command line tool.
#include <fcntl.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <functional>
#include <iostream>

#include "apps/analyze_command.h"
#include "apps/bench_command.h"
#include "apps/exit_codes.h"
#include "apps/synthesize_command.h"
#include "core/error.h"
#include "core/names.h"

namespace {

// A closed standard stream would be reused by the next file opened, and the table meant for
// stdout would land in an output file. Hold the descriptor with /dev/null: read-only for stdout,
// so that writing the table still fails (EBADF) and is reported.
void HoldStandardDescriptors() {
  for (const int fd : {STDIN_FILENO, STDOUT_FILENO, STDERR_FILENO}) {
    if (fcntl(fd, F_GETFD) >= 0 || errno != EBADF) continue;
    const int held = open("/dev/null", fd == STDERR_FILENO ? O_WRONLY : O_RDONLY);
    if (held >= 0 && held != fd) {
      dup2(held, fd);
      close(held);
    }
  }
}

// Standard output is an output like any other: a full disk or a closed pipe is an error.
int CheckStandardOutput(int code) {
  std::cout.flush();
  errno = 0;
  const bool failed = !std::cout || std::fflush(stdout) != 0 || std::ferror(stdout);
  if (!failed) return code;
  const int error = errno != 0 ? errno : EIO;
  std::cerr << "suspopt: cannot write to standard output: " << std::strerror(error) << "\n";
  return code == suspopt::cli::kSuccess ? suspopt::cli::kInputError : code;
}

}  // namespace

int main(int argc, char** argv) {
  HoldStandardDescriptors();
  CLI::App app{"suspopt: kinematic analysis and multi-criteria synthesis of wheel suspensions"};
  app.require_subcommand(1);
  std::function<int()> run;
  suspopt::cli::AddAnalyzeCommand(app, &run);
  suspopt::cli::AddSynthesizeCommand(app, &run);
  suspopt::cli::AddBenchCommand(app, &run);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return CheckStandardOutput(app.exit(e));
  } catch (const CLI::CallForAllHelp& e) {
    return CheckStandardOutput(app.exit(e));
  } catch (const CLI::ParseError& e) {
    std::cerr << "suspopt: " << suspopt::OneLine(e.what()) << " (see suspopt --help)\n";
    return suspopt::cli::kUsageError;
  }
  int code = suspopt::cli::kSuccess;
  try {
    code = run();
  } catch (const suspopt::UsageError& e) {
    std::cerr << "suspopt: " << e.what() << " (see suspopt --help)\n";
    return suspopt::cli::kUsageError;
  } catch (const suspopt::InputError& e) {
    std::cerr << "suspopt: " << e.what() << "\n";
    code = suspopt::cli::kInputError;
  } catch (const suspopt::OutputError& e) {
    std::cerr << "suspopt: " << e.what() << "\n";
    code = suspopt::cli::kInputError;
  } catch (const std::exception& e) {
    std::cerr << "suspopt: internal error: " << suspopt::OneLine(e.what()) << "\n";
    code = suspopt::cli::kInputError;
  }
  return CheckStandardOutput(code);
}
