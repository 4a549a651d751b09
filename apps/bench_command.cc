#include "apps/bench_command.h"

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "apps/exit_codes.h"
#include "apps/option_checks.h"
#include "benchmarks/bench_report.h"
#include "benchmarks/harness.h"
#include "core/error.h"
#include "core/output_file.h"
#include "solvers/solver_factory.h"

namespace suspopt::cli {
namespace {

struct BenchOptions {
  std::string suite = "all";
  std::vector<std::string> solvers = {"lls",         "ceres",        "ceres+nlopt-bobyqa", "ipopt",
                                      "nlopt-slsqp", "nlopt-cobyla", "nlopt-isres"};
  int repeat = 1;
  std::string out = "bench-results";
  double time_limit_s = 30.0;
  std::string data = SUSPOPT_DEFAULT_DATA_DIR;
  std::string examples = SUSPOPT_DEFAULT_EXAMPLES_DIR;
  std::string filter;
  bool quiet = false;
};

int RunBench(const BenchOptions& options) {
  CheckOutputPaths({options.data, options.examples}, {options.out});
  std::vector<std::unique_ptr<Solver>> owned;
  std::vector<const Solver*> solvers;
  for (const std::string& name : options.solvers) {
    try {
      owned.push_back(MakeSolver(name));
    } catch (const InputError& e) {
      throw UsageError(std::string("--solvers: ") + e.what());
    }
    solvers.push_back(owned.back().get());
  }
  // Before the runs, not after them: a study must not end in an unwritable directory.
  CheckWritableDirectory(options.out);
  if (!std::filesystem::is_directory(options.data + "/nist")) {
    throw InputError("no NIST data in " + options.data +
                     " (give --data DIR holding nist/ and hs/)");
  }
  const auto started = std::chrono::steady_clock::now();
  std::vector<bench::BenchCase> cases =
      bench::MakeSuite(options.suite, {options.data + "/nist", options.examples});
  if (!options.filter.empty()) {
    std::erase_if(cases, [&](const bench::BenchCase& c) {
      return c.problem.find(options.filter) == std::string::npos;
    });
    if (cases.empty()) throw InputError("--filter '" + options.filter + "' matches no problem");
  }
  bench::HarnessOptions harness;
  harness.repeat = options.repeat;
  harness.time_limit_s = options.time_limit_s;
  const std::vector<bench::RunRecord> runs = bench::RunGrid(
      cases, solvers, harness, options.quiet ? nullptr : &std::cerr, isatty(STDERR_FILENO) != 0);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  bench::WriteReports(runs, wall, options.out);
  int failed = 0;
  for (const bench::RunRecord& r : runs) failed += r.run_failed();
  std::cout << bench::SummaryTable(runs) << "\n"
            << runs.size() << " (case, solver) pairs in " << wall << " s; reports in "
            << options.out << "/ (results.json, results.csv, summary.md, profile.svg)\n";
  if (failed > 0) {
    std::cerr << "suspopt bench: " << failed << " run(s) failed (crash, time-out or error); see "
              << options.out << "/results.csv\n";
    return kRunFailed;
  }
  return kSuccess;
}

}  // namespace

void AddBenchCommand(CLI::App& app, std::function<int()>* run) {
  auto options = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bench",
      "Solver comparison study: every problem of a suite with every solver, each run in a "
      "process of its own, with JSON/CSV/Markdown reports and a performance profile");
  cmd->add_option("--suite", options->suite,
                  "nist, hs, suspension, whole, or all (the first three)")
      ->check(CLI::IsMember({"nist", "hs", "suspension", "whole", "all"}))
      ->capture_default_str();
  cmd->add_option(
         "--solvers", options->solvers,
         "Comma-separated solvers: lls, ceres, ipopt, nlopt-{slsqp,cobyla,bobyqa,isres,crs2}, "
         "or a portfolio A+B (the best of both)")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--repeat", options->repeat, "Runs per (problem, solver) for the timing")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--out", options->out, "Report directory")->capture_default_str();
  cmd->add_option("--time-limit", options->time_limit_s,
                  "Seconds per (problem, solver), all repeats; a run past it is killed")
      ->check(FiniteNumber(0.0, 86400.0))
      ->capture_default_str();
  cmd->add_option("--data", options->data, "Directory with nist/ and hs/ reference data")
      ->capture_default_str();
  cmd->add_option("--examples", options->examples, "Directory with the example mechanisms")
      ->capture_default_str();
  cmd->add_option("--filter", options->filter, "Only the problems whose name contains this");
  cmd->add_flag("--quiet", options->quiet, "No progress line");
  cmd->callback([options, run] { *run = [options] { return RunBench(*options); }; });
}

}  // namespace suspopt::cli
