#include "apps/bench_study.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <exception>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "apps/exit_codes.h"
#include "apps/mpi_job.h"
#include "apps/option_checks.h"
#include "benchmarks/bench_report.h"
#include "benchmarks/harness.h"
#include "benchmarks/provenance.h"
#include "benchmarks/suite.h"
#include "core/common/error.h"
#include "core/common/names.h"
#include "core/io/output_file.h"
#include "solvers/solver_registry.h"

namespace suspopt::cli {

std::vector<bench::BenchCase> BenchCases(const BenchOptions& options) {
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

namespace {

// What a rank has set up for its share of the study.
struct StudySetup {
  std::vector<std::unique_ptr<Solver>> owned;
  std::vector<const Solver*> solvers;
  std::vector<bench::BenchCase> cases;
};

StudySetup Prepare(const BenchOptions& options, bool root) {
  if (options.suites.size() > 1 &&
      std::find(options.suites.begin(), options.suites.end(), "all") != options.suites.end()) {
    throw UsageError("--suite: 'all' already holds nist, hs, mgh and suspension: give it alone");
  }
  CheckOutputPaths({options.data, options.examples}, {options.out}, OutputKind::kDirectories);
  StudySetup setup;
  SolverSettings settings;
  settings.max_iterations = options.max_iterations;
  settings.seed = options.seed;
  // Each run is already isolated in a child of its own (benchmarks/harness.h): a second child per
  // Ipopt solve would be timed as the solver's.
  settings.isolate_ipopt = false;
  for (const std::string& name : options.solvers) {
    try {
      setup.owned.push_back(MakeSolver(name, settings));
    } catch (const InputError& e) {
      throw UsageError(std::string("--solvers: ") + e.what());
    }
    setup.solvers.push_back(setup.owned.back().get());
  }
  // Before the runs, not after them: a study must not end in an unwritable directory.
  if (root) CheckWritableDirectory(options.out);
  setup.cases = BenchCases(options);
  return setup;
}

// What every rank of a job must agree on: the options that shape the runs, by their names on
// the command line (an ordered list, compared in this order), then the cases they make here (the
// data directories may differ between hosts, their cases may not).
nlohmann::json StudyDigest(const BenchOptions& options, const StudySetup& setup) {
  nlohmann::json solver_options = nlohmann::json::array();
  for (const Solver* s : setup.solvers) solver_options.push_back({{s->name(), s->options()}});
  nlohmann::json cases = nlohmann::json::array();
  for (const bench::BenchCase& c : setup.cases) {
    cases.push_back(c.suite + "/" + c.problem + "/" + c.start);
  }
  return nlohmann::json::array({{"--suite", options.suites},
                                {"--filter", options.filter},
                                {"--solvers", options.solvers},
                                {"--repeat", options.repeat},
                                {"--time-limit", options.time_limit_s},
                                {"--max-evaluations", options.max_evaluations},
                                {"--max-iterations", options.max_iterations},
                                {"--seed", options.seed ? nlohmann::json(*options.seed) : nullptr},
                                {"--no-isolation", options.no_isolation},
                                {"solver options", solver_options},
                                {"cases", cases}});
}

// The first difference between a rank's digest and rank 0's, for people.
std::string DigestDifference(const nlohmann::json& mine, const nlohmann::json& root) {
  for (std::size_t k = 0; k < root.size() && k < mine.size(); ++k) {
    const nlohmann::json &a = mine[k][1], &b = root[k][1];
    if (a == b) continue;
    const std::string key = root[k][0];
    if (key == "cases") {
      return "its " + std::to_string(a.size()) + " cases are not rank 0's " +
             std::to_string(b.size());
    }
    return "its " + key + " is " + Printable(a.dump(), 100) + ", rank 0's " +
           Printable(b.dump(), 100);
  }
  return "its options differ from rank 0's";
}

// Rank 0's part: the records of every rank's `gathered` shard, the reports and the summary.
// Returns kRunFailed when a run failed; throws when a shard is a failure or unreadable, or a
// report cannot be written.
int ReportStudy(const BenchOptions& options, const std::vector<std::string>& gathered,
                nlohmann::json provenance, int ranks,
                std::chrono::steady_clock::time_point started) {
  std::vector<std::vector<bench::RunRecord>> shards;
  nlohmann::json hosts = nlohmann::json::array();
  for (std::size_t rank = 0; rank < gathered.size(); ++rank) {
    const nlohmann::json j = nlohmann::json::parse(gathered[rank]);
    const std::string where = "rank " + std::to_string(rank);
    if (j.contains("code")) throw InputError(where + ": " + j.at("message").get<std::string>());
    hosts.push_back(j.at("host"));
    shards.emplace_back();
    for (std::size_t k = 0; k < j.at("runs").size(); ++k) {
      shards.back().push_back(
          bench::RunRecordFromJson(j.at("runs")[k], where + ": runs[" + std::to_string(k) + "]"));
    }
  }
  const std::vector<bench::RunRecord> runs = bench::MergeShards(shards);
  provenance["processes"] = {{"count", ranks}, {"hosts", hosts}};
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  bench::WriteReports(runs, wall, provenance, options.out);
  int failed = 0;
  for (const bench::RunRecord& r : runs) failed += r.run_failed();
  std::cout << bench::SummaryTable(runs).Aligned() << "\n"
            << runs.size() << " (case, solver) pairs in " << wall << " s"
            << (ranks > 1 ? " on " + std::to_string(ranks) + " processes" : "") << "; reports in "
            << options.out
            << "/ (results.json, results.csv, summary.md, profile-SUITE.svg, "
               "data-profile-SUITE.svg)\n";
  if (failed == 0) return kSuccess;
  std::cerr << "suspopt bench: " << failed << " run(s) failed (crash, time-out or error); see "
            << options.out << "/results.csv\n";
  return kRunFailed;
}

// The exit status and the one line of `failure`, as main reports them.
int ExitCodeOf(const std::exception_ptr& failure) {
  try {
    std::rethrow_exception(failure);
  } catch (const UsageError&) {
    return kUsageError;
  } catch (...) {
    return kInputError;
  }
}
nlohmann::json FailureReport(const std::exception_ptr& failure) {
  std::string message = "unknown error";
  try {
    std::rethrow_exception(failure);
  } catch (const std::exception& e) {
    message = e.what();
  } catch (...) {
  }
  return {{"code", ExitCodeOf(failure)}, {"message", message}};
}

// Every rank's set-up `report` ({"code", "message"} after a failure, else {"study": digest}) on
// rank 0, which picks the first failure, or else the first rank whose study is not its own; every
// rank returns the job's status. Rank 0 throws the failure (its own, or another rank's line
// prefixed with that rank) for main to print, so that a job prints one line; the other ranks
// return the status silently. Collective.
int AgreeOnStudy(const MpiJob& mpi, const nlohmann::json& report,
                 const std::exception_ptr& own_failure) {
  int status = kSuccess;
  std::string message;
  const std::vector<std::string> reports = mpi.GatherOnRoot(report.dump());
  std::optional<nlohmann::json> root_study;
  for (std::size_t r = 0; r < reports.size() && status == kSuccess; ++r) {
    const nlohmann::json j = nlohmann::json::parse(reports[r]);
    const std::string rank = "rank " + std::to_string(r) + " of " + std::to_string(reports.size());
    if (j.contains("code")) {
      status = j.at("code").get<int>();
      message = rank + ": " + j.at("message").get<std::string>();
    } else if (!root_study) {
      root_study = j.at("study");
    } else if (j.at("study") != *root_study) {
      status = kUsageError;
      message =
          rank + " runs another study than rank 0: " + DigestDifference(j.at("study"), *root_study);
    }
  }
  status = mpi.BroadcastFromRoot(status);
  if (status == kSuccess || mpi.rank() != 0) return status;
  if (own_failure) std::rethrow_exception(own_failure);
  if (status == kUsageError) throw UsageError(message);
  throw InputError(message);
}

}  // namespace

int RunBenchStudy(const BenchOptions& options) {
  const MpiJob mpi;
  const bool root = mpi.rank() == 0;
  const auto started = std::chrono::steady_clock::now();
  StudySetup setup;
  nlohmann::json report;
  std::exception_ptr failure;
  try {
    setup = Prepare(options, root);
    report = {{"study", StudyDigest(options, setup)}};
  } catch (...) {
    failure = std::current_exception();
    report = FailureReport(failure);
  }
  if (const int status = AgreeOnStudy(mpi, report, failure); status != kSuccess) return status;

  bench::HarnessOptions harness;
  harness.repeat = options.repeat;
  harness.time_limit_s = options.time_limit_s;
  harness.isolate = !options.no_isolation;
  harness.limits.max_evaluations = options.max_evaluations;
  harness.limits.record_history = true;
  harness.limits.record_gradient_norm = true;
  harness.shard = mpi.rank();
  harness.shards = mpi.ranks();
  nlohmann::json provenance =
      bench::Provenance(setup.solvers, bench::ProcessCommandLine(), options.data);
  nlohmann::json shard = {{"host", provenance["machine"]["host"]},
                          {"runs", nlohmann::json::array()}};
  try {
    const std::vector<bench::RunRecord> mine =
        bench::RunGrid(setup.cases, setup.solvers, harness,
                       options.quiet || !root ? nullptr : &std::cerr, isatty(STDERR_FILENO) != 0);
    for (const bench::RunRecord& r : mine) shard["runs"].push_back(bench::ToJson(r));
  } catch (...) {
    shard = FailureReport(std::current_exception());
  }
  const std::vector<std::string> gathered = mpi.GatherOnRoot(shard.dump());
  int status = kSuccess;
  failure = nullptr;
  if (root) {
    try {
      status = ReportStudy(options, gathered, provenance, mpi.ranks(), started);
    } catch (...) {
      failure = std::current_exception();
      status = ExitCodeOf(failure);
    }
  }
  status = mpi.BroadcastFromRoot(status);
  if (failure) std::rethrow_exception(failure);
  return status;
}

}  // namespace suspopt::cli
