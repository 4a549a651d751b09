// A benchmark suite: its cases, and the schema of the quality its runs record, which the reports
// and `bench compare` read instead of knowing suites by name (docs/benchmarks.md "Suites"). The
// built-in suites (nist, hs, mgh, large, suspension, whole, all) are registered like any other; a
// program adds its own and runs it through RunGrid and WriteReports.
#pragma once

#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "benchmarks/bench_case.h"
#include "core/common/error.h"
#include "core/opt/problem.h"

namespace suspopt::bench {

// One number of RunRecord::quality, and how to read it.
struct QualityMeasure {
  enum class Better { kLower, kHigher };
  enum class Summary { kMean, kMax, kMedian };  // over a (suite, solver)'s runs, in the summary
  std::string key;
  Better better = Better::kLower;
  // `bench compare`: from x to y is a change when y is beyond both `factor` times x and `floor`
  // from x (kLower: y > max(factor x, floor) and y − x > floor); kHigher: beyond `floor` alone
  // (y < x − floor is worse). Infinity or no number where there was one is always worse.
  double factor = 1.0;
  double floor = 0.0;
  Summary summary = Summary::kMax;
  std::string label;            // the summary's words: "max |f − f*|"; the key when empty
  std::string format = "%.2e";  // printf format of the summary's number
};

// |f − f*| against a known optimum, worse when ten times larger and beyond 1e-9: the measure of
// HS and of a program's own cases (SuiteOrCustom).
QualityMeasure CostErrorMeasure();

struct Suite {
  std::string name;
  std::string description;  // for --help and docs
  // When a run counts as solved, for the study's summary: "LRE ≥ 4".
  std::string solved_when = {};
  std::vector<QualityMeasure> quality;
  // The cases; throws InputError when the data it needs is missing.
  std::function<std::vector<BenchCase>(const SuiteData&)> make;
  // The summary table's quality cell for one solver's runs on this suite (none of them failed
  // runs); empty: each measure's summary from `quality`, joined by ", ".
  std::function<std::string(const std::vector<const RunRecord*>&)> summarize = {};
  // A composite suite ("all") is the cases of these, in order; `make` and `quality` unused.
  std::vector<std::string> members = {};
};

// Thread-safe; suites are never removed, so a Suite found stays valid.
class SuiteRegistry {
 public:
  // The built-in suites, "all" last.
  static SuiteRegistry& Global();
  // Throws std::invalid_argument for a name that is not a part name or is taken, a suite without
  // cases (no make and no members) or with a member that is not registered.
  void Add(Suite suite);
  const Suite* Find(std::string_view name) const;
  std::vector<std::string> Names() const;
  std::string NameList() const;  // "nist, hs, ..., all"

 private:
  mutable std::mutex mutex_;
  std::deque<Suite> suites_;
};

// The registered suite `name`, else the schema of a program's own cases (CaseFromProblem with a
// known best cost, the Python module's bench): "f_error", |f − f*|, summarized by its maximum and
// compared as HS's (ten times worse and beyond 1e-9). Its `make` is empty.
const Suite& SuiteOrCustom(std::string_view name);

// The cases of a registered suite (its members' for a composite one). Throws InputError for an
// unknown suite or missing data.
std::vector<BenchCase> MakeSuite(const std::string& suite, const SuiteData& data);

// The summary of `runs` (one solver on one suite, none of them failed runs) by the suite's
// schema or its own summarize; a measure none of them has is left out; "-" without runs or
// measures.
std::string SummarizeQuality(const Suite& suite, const std::vector<const RunRecord*>& runs);

// Of one run between two studies: 1 when its quality got worse by the suite's schema (a loss),
// -1 when better, 0 otherwise; *detail says which measure and how ("f_error 1e-12 -> 3e-06").
// Runs of a suite this process does not know compare by SuiteOrCustom's schema.
int CompareQuality(const RunRecord& before, const RunRecord& after, std::string* detail);

// A case of `problem` from its start, solved by Solver::Solve: the record filled from the
// summary (its cost in the solver's units, ½‖r‖² for least squares), `quality` and `solved`
// judging it. Describes the problem (DescribeProblem); a solver that does not take it is
// recorded as unsupported without running.
BenchCase CaseFromProblem(std::shared_ptr<const Problem> problem, std::string suite,
                          std::string start,
                          std::function<nlohmann::json(const SolverSummary&)> quality,
                          std::function<bool(const SolverSummary&)> solved);

// A record's fields from a single solve's summary; `cost_factor` converts the solver's cost into
// the record's units.
void FillFromSummary(const SolverSummary& summary, RunRecord& record, double cost_factor = 1.0);

}  // namespace suspopt::bench
