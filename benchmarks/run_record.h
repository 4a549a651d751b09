// The record of one (case, solver) run of a study, and its JSON form (results.json's "runs",
// docs/benchmarks.md "Study files").
#pragma once

#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/common/error.h"
#include "core/opt/counting_problem.h"

namespace suspopt::bench {

struct RunRecord {
  std::string suite;
  std::string problem;
  std::string start;
  std::string solver;
  nlohmann::json options = nlohmann::json::object();
  // The solver's status (converged, iteration_limit, ...), "unsupported", or a failure of the run
  // itself: "crashed" (killed by a signal), "timeout" (past the time limit), "error" (an
  // exception).
  std::string status = "error";
  std::string message;
  bool solved = false;
  double cost = std::numeric_limits<double>::quiet_NaN();
  nlohmann::json quality = nlohmann::json::object();
  int parameters = 0;  // the problem's dimension n (data profiles count in units of n + 1)
  double initial_cost = std::numeric_limits<double>::quiet_NaN();  // f(x₀) as the solver saw it
  std::vector<double> x;  // where the solve ended (SolverSummary::parameters); empty: no solve
  // SolverSummary::gradient_norm, the KKT error; NaN (JSON null) without derivatives.
  double gradient_norm = std::numeric_limits<double>::quiet_NaN();
  int iterations = -1;             // SolverSummary::iterations (summed over fits); -1: unknown
  int evaluations = 0;             // function evaluations (EvaluationCounts)
  int derivative_evaluations = 0;  // Jacobian and gradient evaluations
  // With a recorded history (HarnessOptions::limits.record_history, single-solve cases): the
  // best feasible cost after each improving function evaluation, in `cost`'s units.
  std::vector<HistoryPoint> history;
  double time_median_s = 0.0;
  double time_min_s = 0.0;
  double time_max_s = 0.0;
  std::vector<double> time_samples_s;  // every repeat's time, ascending (--repeat N)
  // An isolated run's process overhead: its wall time from the fork to its record read back,
  // less the repeats' times (fork, start-up, serialisation). NaN (JSON null) in process.
  double overhead_s = std::numeric_limits<double>::quiet_NaN();

  // The run failed as a run (not as a solve): the harness caught a crash, hang or exception.
  bool run_failed() const {
    return status == "crashed" || status == "timeout" || status == "error";
  }
  // "suite/problem/start solver": what identifies the run within a study.
  std::string id() const { return suite + "/" + problem + "/" + start + " " + solver; }
};

nlohmann::json ToJson(const RunRecord& record);

// The inverse of ToJson, checked against the schema of docs/benchmarks.md: every key of ToJson
// present with its type (history, x, gradient_norm, time_s.samples and time_s.overhead optional:
// older studies and the baseline lack them); suite and status identifiers (letters, digits, '_',
// '-'; at most 64 bytes); problem, start and solver printable UTF-8 text of 1 to 256 bytes (no
// control character, line break or direction override); option and quality keys the same; times
// finite, at least 0 and min <= median <= max, samples within [min, max]; x numbers or null (at
// most 10^6); counts integers >= 0. Throws InputError "WHERE.KEY: what was expected" (WHERE
// names the record, e.g. "results.json: runs[3]").
RunRecord RunRecordFromJson(const nlohmann::json& json, const std::string& where);

}  // namespace suspopt::bench
