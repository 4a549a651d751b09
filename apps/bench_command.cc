#include "apps/bench_command.h"

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "apps/bench_study.h"
#include "apps/exit_codes.h"
#include "apps/option_checks.h"
#include "benchmarks/bench_compare.h"
#include "benchmarks/suite.h"
#include "core/common/names.h"
#include "core/io/text_table.h"
#include "solvers/solver_registry.h"

namespace suspopt::cli {
namespace {

struct CompareOptions {
  std::string before;
  std::string after;
  bool quality_only = false;
};

int ListCases(const BenchOptions& options) {
  const std::vector<bench::BenchCase> cases = BenchCases(options);
  TextTable table({"suite", "problem", "start", "variables", "residuals", "constraints", "bounds",
                   "known optimum", "source"});
  for (const bench::BenchCase& c : cases) {
    table.AddRow({c.suite, c.problem, c.start, std::to_string(c.variables),
                  std::to_string(c.residuals), std::to_string(c.constraints), c.bounds, c.optimum,
                  c.source});
  }
  std::cout << table.Aligned();
  std::cout << cases.size() << " cases\n";
  return kSuccess;
}

int RunCompare(const CompareOptions& options) {
  const bench::Study before = bench::ReadStudy(options.before);
  const bench::Study after = bench::ReadStudy(options.after);
  const bench::Comparison comparison = bench::CompareStudies(before, after);
  std::cout << bench::ComparisonReport(comparison, !options.quality_only);
  if (comparison.losses > 0) {
    std::cerr << "suspopt bench compare: " << comparison.losses
              << " loss(es) of solved problems or of quality in " << Printable(options.after, 200)
              << "\n";
    return kStudyRegressed;
  }
  return kSuccess;
}

}  // namespace

void AddBenchCommand(CLI::App& app, std::function<int()>* run) {
  auto options = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bench",
      "Solver comparison study: every problem of a suite with every solver, each run in a "
      "process of its own, with JSON/CSV/Markdown reports, performance and data profiles");
  std::string suites;
  suites += bench::SuiteRegistry::Global().NameList();
  suites +=
      " (all: nist, hs, mgh and suspension; whole runs on its own); several separated by "
      "commas";
  AddListOption(cmd, "--suite", &options->suites, suites, bench::SuiteRegistry::Global().Names());
  const std::string known = SolverRegistry::Global().NameList(SolverUse::kGeneral);
  AddListOption(cmd, "--solvers", &options->solvers,
                "Comma-separated solvers (" + known + "), or a portfolio A+B (the best of both)");
  cmd->add_option("--repeat", options->repeat, "Runs per (problem, solver) for the timing")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--out", options->out, "Report directory")->capture_default_str();
  cmd->add_option("--time-limit", options->time_limit_s,
                  "Seconds per (problem, solver), all repeats; a run past it is killed")
      ->check(FiniteNumber(0.0, 86400.0))
      ->capture_default_str();
  cmd->add_option("--max-evaluations", options->max_evaluations,
                  "Function evaluations (residual vectors or objective values) per solve; every "
                  "solver stops at its first check past it. Default: no budget")
      ->check(CLI::Range(1, 1000000000));
  cmd->add_option("--max-iterations", options->max_iterations,
                  "Iteration limit of every solver (NLopt: evaluations). Default: each solver's")
      ->check(CLI::Range(1, 1000000000));
  cmd->add_option("--seed", options->seed,
                  "Seed of every stochastic solver (nlopt-isres, ...), recorded with their "
                  "options in the provenance. Default: each solver's fixed seed")
      ->check(CLI::Range(0u, 4294967295u));
  cmd->add_flag("--no-isolation", options->no_isolation,
                "Run every (problem, solver) in this process, for timing studies of trusted "
                "solvers: no fork, but a crash ends the study and --time-limit is not enforced");
  cmd->add_option("--data", options->data, "Directory with nist/ and hs/ reference data")
      ->capture_default_str();
  cmd->add_option("--examples", options->examples, "Directory with the example mechanisms")
      ->capture_default_str();
  cmd->add_option("--filter", options->filter, "Only the problems whose name contains this");
  cmd->add_flag("--list", options->list,
                "List the cases of the suites (variables, residuals, constraints, bounds, known "
                "optimum, source) and exit");
  cmd->add_flag("--quiet", options->quiet, "No progress line");

  auto compare = std::make_shared<CompareOptions>();
  CLI::App* compare_cmd = cmd->add_subcommand(
      "compare",
      "Compare two studies run by run: solved <-> unsolved, quality, median time outside the "
      "runs' spread of samples; solvers and problems only one study ran are reported once; "
      "exits " +
          std::to_string(kStudyRegressed) + " on a loss of solved problems or of quality");
  compare_cmd->add_option("OLD_DIR", compare->before, "The earlier study")->required();
  compare_cmd->add_option("NEW_DIR", compare->after, "The later study")->required();
  compare_cmd->add_flag("--quality-only", compare->quality_only, "Leave out the time changes");
  compare_cmd->callback([compare, run] { *run = [compare] { return RunCompare(*compare); }; });
  cmd->callback([options, run, compare_cmd] {
    if (compare_cmd->parsed()) return;
    *run = [options] { return options->list ? ListCases(*options) : RunBenchStudy(*options); };
  });
}

}  // namespace suspopt::cli
