#include "apps/bench_command.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "apps/exit_codes.h"
#include "apps/installed_data.h"
#include "apps/mpi_job.h"
#include "apps/option_checks.h"
#include "benchmarks/bench_compare.h"
#include "benchmarks/bench_report.h"
#include "benchmarks/harness.h"
#include "benchmarks/provenance.h"
#include "core/error.h"
#include "core/output_file.h"
#include "solvers/solver_factory.h"

namespace suspopt::cli {
namespace {

struct BenchOptions {
  std::vector<std::string> suites = {"all"};
  std::vector<std::string> solvers = {"lls",         "ceres",        "ceres+nlopt-bobyqa", "ipopt",
                                      "nlopt-slsqp", "nlopt-cobyla", "nlopt-isres"};
  int repeat = 1;
  std::string out = "bench-results";
  double time_limit_s = 30.0;
  int max_evaluations = 0;
  int max_iterations = 0;
  std::string data = DefaultDataDir();
  std::string examples = DefaultExamplesDir();
  std::string filter;
  bool list = false;
  bool quiet = false;
};

struct CompareOptions {
  std::string before;
  std::string after;
  bool quality_only = false;
};

std::vector<bench::BenchCase> Cases(const BenchOptions& options) {
  if (!std::filesystem::is_directory(options.data + "/nist")) {
    throw InputError("no NIST data in " + options.data +
                     " (give --data DIR holding nist/ and hs/)");
  }
  std::vector<bench::BenchCase> cases;
  for (const std::string& suite : options.suites) {
    for (bench::BenchCase& c : bench::MakeSuite(suite, {options.data + "/nist", options.examples}))
      cases.push_back(std::move(c));
  }
  if (!options.filter.empty()) {
    std::erase_if(cases, [&](const bench::BenchCase& c) {
      return c.problem.find(options.filter) == std::string::npos;
    });
    if (cases.empty()) throw InputError("--filter '" + options.filter + "' matches no problem");
  }
  return cases;
}

int ListCases(const BenchOptions& options) {
  const std::vector<bench::BenchCase> cases = Cases(options);
  std::cout << "| suite | problem | start | variables | residuals | constraints | bounds | known "
               "optimum | source |\n| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const bench::BenchCase& c : cases) {
    std::cout << "| " << c.suite << " | " << c.problem << " | " << c.start << " | " << c.variables
              << " | " << c.residuals << " | " << c.constraints << " | " << c.bounds << " | "
              << c.optimum << " | " << c.source << " |\n";
  }
  std::cout << cases.size() << " cases\n";
  return kSuccess;
}

// Runs the study; under mpirun the (problem, solver) pairs are spread over the ranks and rank 0
// gathers the records and writes the reports. Every rank returns rank 0's status.
int RunBench(const BenchOptions& options) {
  if (options.list) return ListCases(options);
  const MpiJob mpi;
  const bool root = mpi.rank() == 0;
  CheckOutputPaths({options.data, options.examples}, {options.out});
  std::vector<std::unique_ptr<Solver>> owned;
  std::vector<const Solver*> solvers;
  SolverSettings settings;
  settings.max_iterations = options.max_iterations;
  for (const std::string& name : options.solvers) {
    try {
      owned.push_back(MakeSolver(name, settings));
    } catch (const InputError& e) {
      throw UsageError(std::string("--solvers: ") + e.what());
    }
    solvers.push_back(owned.back().get());
  }
  // Before the runs, not after them: a study must not end in an unwritable directory.
  if (root) CheckWritableDirectory(options.out);
  const auto started = std::chrono::steady_clock::now();
  const std::vector<bench::BenchCase> cases = Cases(options);
  bench::HarnessOptions harness;
  harness.repeat = options.repeat;
  harness.time_limit_s = options.time_limit_s;
  harness.limits.max_evaluations = options.max_evaluations;
  harness.limits.record_history = true;
  harness.shard = mpi.rank();
  harness.shards = mpi.ranks();
  nlohmann::json provenance = bench::Provenance(solvers, bench::ProcessCommandLine(), options.data);
  const std::vector<bench::RunRecord> mine =
      bench::RunGrid(cases, solvers, harness, options.quiet || !root ? nullptr : &std::cerr,
                     isatty(STDERR_FILENO) != 0);
  nlohmann::json shard = {{"host", provenance["machine"]["host"]},
                          {"runs", nlohmann::json::array()}};
  for (const bench::RunRecord& r : mine) shard["runs"].push_back(bench::ToJson(r));
  const std::vector<std::string> gathered = mpi.GatherOnRoot(shard.dump());
  int status = kSuccess;
  if (root) {
    std::vector<std::vector<bench::RunRecord>> shards;
    nlohmann::json hosts = nlohmann::json::array();
    for (const std::string& text : gathered) {
      const nlohmann::json j = nlohmann::json::parse(text);
      hosts.push_back(j["host"]);
      shards.emplace_back();
      for (const nlohmann::json& run : j["runs"])
        shards.back().push_back(bench::RunRecordFromJson(run));
    }
    const std::vector<bench::RunRecord> runs = bench::MergeShards(shards);
    provenance["processes"] = {{"count", mpi.ranks()}, {"hosts", hosts}};
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    bench::WriteReports(runs, wall, provenance, options.out);
    int failed = 0;
    for (const bench::RunRecord& r : runs) failed += r.run_failed();
    std::cout << bench::SummaryTable(runs) << "\n"
              << runs.size() << " (case, solver) pairs in " << wall << " s"
              << (mpi.ranks() > 1 ? " on " + std::to_string(mpi.ranks()) + " processes" : "")
              << "; reports in " << options.out
              << "/ (results.json, results.csv, summary.md, profile-SUITE.svg, "
                 "data-profile-SUITE.svg)\n";
    if (failed > 0) {
      std::cerr << "suspopt bench: " << failed << " run(s) failed (crash, time-out or error); see "
                << options.out << "/results.csv\n";
      status = kRunFailed;
    }
  }
  return mpi.BroadcastFromRoot(status);
}

int RunCompare(const CompareOptions& options) {
  const bench::Study before = bench::ReadStudy(options.before);
  const bench::Study after = bench::ReadStudy(options.after);
  const bench::Comparison comparison = bench::CompareStudies(before, after);
  std::cout << bench::ComparisonReport(comparison, !options.quality_only);
  if (comparison.losses > 0) {
    std::cerr << "suspopt bench compare: " << comparison.losses
              << " loss(es) of solved problems or of quality in " << options.after << "\n";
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
  std::string suites =
      "nist, hs, suspension, whole, or all (nist, hs and suspension); several "
      "separated by commas";
  cmd->add_option("--suite", options->suites, suites)
      ->delimiter(',')
      ->check(CLI::IsMember(bench::SuiteNames()))
      ->capture_default_str();
  std::string known;
  for (const std::string& n : SolverNames()) known += (known.empty() ? "" : ", ") + n;
  cmd->add_option("--solvers", options->solvers,
                  "Comma-separated solvers (" + known + "), or a portfolio A+B (the best of both)")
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
  cmd->add_option("--max-evaluations", options->max_evaluations,
                  "Function evaluations (residual vectors or objective values) per solve; every "
                  "solver stops at its first check past it. Default: no budget")
      ->check(CLI::Range(1, 1000000000));
  cmd->add_option("--max-iterations", options->max_iterations,
                  "Iteration limit of every solver (NLopt: evaluations). Default: each solver's")
      ->check(CLI::Range(1, 1000000000));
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
      "Compare two studies run by run: solved <-> unsolved, quality, median time; exits " +
          std::to_string(kStudyRegressed) + " on a loss of solved problems or of quality");
  compare_cmd->add_option("OLD_DIR", compare->before, "The earlier study")->required();
  compare_cmd->add_option("NEW_DIR", compare->after, "The later study")->required();
  compare_cmd->add_flag("--quality-only", compare->quality_only, "Leave out the time changes");
  compare_cmd->callback([compare, run] { *run = [compare] { return RunCompare(*compare); }; });
  cmd->callback([options, run, compare_cmd] {
    if (compare_cmd->parsed()) return;
    *run = [options] { return RunBench(*options); };
  });
}

}  // namespace suspopt::cli
