// One benchmark case (a problem of a suite, from one start) and the record of one run of it.
#pragma once

#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/solver.h"

namespace suspopt::bench {

// The record of one (case, solver) run: DESIGN.md "Machine-readable outputs", results.json.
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
  int iterations = 0;
  int evaluations = 0;
  double time_median_s = 0.0;
  double time_min_s = 0.0;
  double time_max_s = 0.0;

  // The run failed as a run (not as a solve): the harness caught a crash, hang or exception.
  bool run_failed() const {
    return status == "crashed" || status == "timeout" || status == "error";
  }
};

nlohmann::json ToJson(const RunRecord& record);
RunRecord RunRecordFromJson(const nlohmann::json& json);

struct BenchCase {
  std::string suite;
  std::string problem;
  std::string start;
  // Why `solver` does not apply to this case (empty when it does).
  std::function<std::string(const Solver&)> unsupported;
  // Runs the case once: fills status, message, solved, cost, quality, iterations and evaluations.
  // May throw; may crash (the harness isolates it).
  std::function<void(const Solver&, RunRecord&)> run;
};

// Where the reference data and the example mechanisms are.
struct SuiteData {
  std::string nist_dir;      // problems/data/nist
  std::string examples_dir;  // examples
};

// The cases of a suite: "nist" (27 datasets × 2 starts), "hs" (12 problems), "suspension" (the
// paper case with its q, and a round trip with q = 1 from starts 20 mm off for every example),
// "whole" (per-joint synthesis and the whole-mechanism problem on every example with a synthesis
// block, same envelopes and targets), "all" (nist, hs and suspension; not whole).
// Throws InputError for an unknown suite or missing data.
std::vector<BenchCase> MakeSuite(const std::string& suite, const SuiteData& data);

}  // namespace suspopt::bench
