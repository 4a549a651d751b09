// One benchmark case (a problem of a suite, from one start) and the suites that make them.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "benchmarks/run_record.h"
#include "core/opt/solver.h"

namespace suspopt::bench {

struct BenchCase {
  std::string suite;
  std::string problem;
  std::string start;
  // What `bench --list` shows: dimensions, bound types ("none", "box", "lower", "upper",
  // "mixed"), the known optimum (text, "-" where none is known) and where the problem comes from.
  int variables = 0;
  int residuals = 0;  // 0 for a scalar objective
  int constraints = 0;
  std::string bounds = "none";
  std::string optimum = "-";
  std::string source;
  // Why `solver` does not apply to this case (empty when it does).
  std::function<std::string(const Solver&)> unsupported;
  // Runs the case once within `limits` (for cases of several solves, per solve): fills status,
  // message, solved, cost, quality, iterations and evaluations, and for single-solve cases
  // parameters, initial_cost and history. May throw; may crash (the harness isolates it).
  std::function<void(const Solver&, const SolveLimits&, RunRecord&)> run;
};

// Where the reference data and the example mechanisms are.
struct SuiteData {
  std::string nist_dir;      // problems/data/nist
  std::string examples_dir;  // examples
};

// The cases of a suite: "nist" (27 datasets × 2 starts), "hs" (42 problems), "mgh" (the 35
// Moré–Garbow–Hillstrom functions from x₀, 10 x₀ and 100 x₀; 103 cases), "suspension" (the paper
// case with its q, and a round trip with q = 1 from starts 20 mm off for every example), "whole"
// (per-joint synthesis and the whole-mechanism problem on every example with a synthesis block,
// same envelopes and targets), "all" (nist, hs, mgh and suspension; not whole).
// Throws InputError for an unknown suite or missing data.
std::vector<BenchCase> MakeSuite(const std::string& suite, const SuiteData& data);

// The suite names MakeSuite knows, "all" last.
const std::vector<std::string>& SuiteNames();

// Sets c's variables, residuals, constraints and bounds from `problem`.
void DescribeProblem(const Problem& problem, BenchCase& c);

}  // namespace suspopt::bench
