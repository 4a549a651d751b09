#include "apps/cli.h"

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
#include "apps/identify_command.h"
#include "apps/import_command.h"
#include "apps/optimize_command.h"
#include "apps/option_checks.h"
#include "apps/pareto_command.h"
#include "apps/report_command.h"
#include "apps/synthesize_command.h"
#include "benchmarks/provenance.h"
#include "core/common/error.h"
#include "core/common/names.h"
#include "core/io/interrupt_cleanup.h"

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

// std::cout's buffer: writes to descriptor 1 and keeps the first error, so that a full disk or a
// closed descriptor is reported with the system's own reason.
class StandardOutputBuffer : public std::streambuf {
 public:
  StandardOutputBuffer() { setp(buffer_, buffer_ + sizeof buffer_); }
  int error() const { return error_; }

 protected:
  int_type overflow(int_type c) override {
    if (Drain() != 0) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return Drain(); }

 private:
  int Drain() {
    for (const char* p = pbase(); p < pptr();) {
      const ssize_t n = write(STDOUT_FILENO, p, static_cast<std::size_t>(pptr() - p));
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        if (error_ == 0) error_ = n < 0 ? errno : EIO;
        break;
      }
      p += n;
    }
    setp(buffer_, buffer_ + sizeof buffer_);
    return error_ == 0 ? 0 : -1;
  }

  char buffer_[8192];
  int error_ = 0;
};

// Standard output is an output like any other: a full disk or a closed descriptor is an error.
int CheckStandardOutput(StandardOutputBuffer& buffer, int code) {
  std::cout.flush();
  if (buffer.error() == 0) return code;
  std::cerr << "suspopt: cannot write to standard output: " << std::strerror(buffer.error())
            << "\n";
  return code == suspopt::cli::kSuccess ? suspopt::cli::kInputError : code;
}

// An error's message as one line on the terminal: the parts that come from input are quoted where
// they are made (core/common/names.h); this is the last defence for any that is not.
std::string Shown(const char* message) { return suspopt::Printable(message, 2000); }

}  // namespace

int suspopt::cli::RunSuspopt(int argc, char** argv) {
  HoldStandardDescriptors();
  // Ctrl-C, a kill or a closed terminal removes the temporary files of the writes under way.
  suspopt::InstallInterruptCleanup();
  StandardOutputBuffer standard_output;
  // std::cout writes through the checked buffer while the command runs, and as before after it.
  struct RestoreBuffer {
    std::streambuf* previous;
    ~RestoreBuffer() { std::cout.rdbuf(previous); }
  } restore{std::cout.rdbuf(&standard_output)};
  CLI::App app{"suspopt: kinematic analysis and multi-criteria synthesis of wheel suspensions"};
  app.require_subcommand(1);
  app.set_version_flag("--version", suspopt::bench::VersionLine(),
                       "Print the version and the commit it was built from");
  std::function<int()> run;
  suspopt::cli::AddAnalyzeCommand(app, &run);
  suspopt::cli::AddSynthesizeCommand(app, &run);
  suspopt::cli::AddOptimizeCommand(app, &run);
  suspopt::cli::AddIdentifyCommand(app, &run);
  suspopt::cli::AddParetoCommand(app, &run);
  suspopt::cli::AddReportCommand(app, &run);
  suspopt::cli::AddImportCommand(app, &run);
  suspopt::cli::AddBenchCommand(app, &run);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return CheckStandardOutput(standard_output, app.exit(e));
  } catch (const CLI::CallForAllHelp& e) {
    return CheckStandardOutput(standard_output, app.exit(e));
  } catch (const CLI::CallForVersion& e) {
    return CheckStandardOutput(standard_output, app.exit(e));
  } catch (const CLI::ParseError& e) {
    std::cerr << "suspopt: " << Shown(e.what()) << " (see suspopt --help)\n";
    return CheckStandardOutput(standard_output, suspopt::cli::kUsageError);
  }
  int code = suspopt::cli::kSuccess;
  try {
    code = run();
  } catch (const suspopt::UsageError& e) {
    std::cerr << "suspopt: " << Shown(e.what()) << " (see suspopt --help)\n";
    return CheckStandardOutput(standard_output, suspopt::cli::kUsageError);
  } catch (const suspopt::SpecError& e) {
    // A use case's field, said with the option that sets it.
    std::cerr << "suspopt: " << Shown((suspopt::cli::OptionOf(e) + ": " + e.reason()).c_str())
              << " (see suspopt --help)\n";
    return CheckStandardOutput(standard_output, suspopt::cli::kUsageError);
  } catch (const suspopt::InputError& e) {
    std::cerr << "suspopt: " << Shown(e.what()) << "\n";
    code = suspopt::cli::kInputError;
  } catch (const suspopt::OutputError& e) {
    std::cerr << "suspopt: " << Shown(e.what()) << "\n";
    code = suspopt::cli::kInputError;
  } catch (const suspopt::Error& e) {
    std::cerr << "suspopt: " << Shown(e.what()) << "\n";
    code = suspopt::cli::kInputError;
  } catch (const std::exception& e) {
    std::cerr << "suspopt: internal error: " << Shown(e.what()) << "\n";
    code = suspopt::cli::kInputError;
  }
  return CheckStandardOutput(standard_output, code);
}
