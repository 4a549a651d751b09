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

// Sets c's variables, residuals, constraints and bounds from `problem`.
void DescribeProblem(const Problem& problem, BenchCase& c);

}  // namespace suspopt::bench
