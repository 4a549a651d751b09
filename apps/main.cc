// The suspopt command line tool.
#include <CLI/CLI.hpp>
#include <exception>
#include <functional>
#include <iostream>

#include "apps/analyze_command.h"
#include "apps/bench_command.h"
#include "apps/exit_codes.h"
#include "apps/synthesize_command.h"
#include "core/error.h"

int main(int argc, char** argv) {
  CLI::App app{"suspopt: kinematic analysis and multi-criteria synthesis of wheel suspensions"};
  app.require_subcommand(1);
  std::function<int()> run;
  suspopt::cli::AddAnalyzeCommand(app, &run);
  suspopt::cli::AddSynthesizeCommand(app, &run);
  suspopt::cli::AddBenchCommand(app, &run);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "suspopt: " << e.what() << " (see suspopt --help)\n";
    return suspopt::cli::kUsageError;
  }
  try {
    return run();
  } catch (const suspopt::InputError& e) {
    std::cerr << "suspopt: " << e.what() << "\n";
    return suspopt::cli::kInputError;
  } catch (const std::exception& e) {
    std::cerr << "suspopt: internal error: " << e.what() << "\n";
    return suspopt::cli::kInputError;
  }
}
