// A benchmark study of `suspopt bench`, run by one process or spread over the ranks of an MPI
// job (mpirun -np N suspopt bench ...): the options, the cases they select, and the study with
// its reports.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "apps/installed_data.h"
#include "benchmarks/bench_case.h"

namespace suspopt::cli {

// The command line of a study; the defaults are the command's.
struct BenchOptions {
  std::vector<std::string> suites = {"all"};
  std::vector<std::string> solvers = {"lls",         "ceres",        "ceres+nlopt-bobyqa", "ipopt",
                                      "nlopt-slsqp", "nlopt-cobyla", "nlopt-isres"};
  int repeat = 1;
  std::string out = "bench-results";
  double time_limit_s = 30.0;
  int max_evaluations = 0;
  int max_iterations = 0;
  std::optional<unsigned> seed;
  bool no_isolation = false;
  std::string data = DefaultDataDir();
  std::string examples = DefaultExamplesDir();
  std::string filter;
  bool list = false;
  bool quiet = false;
};

// The cases of the suites, less those --filter leaves out. Throws InputError when the data
// directory holds no NIST data, a suite is unknown or the filter matches nothing.
std::vector<bench::BenchCase> BenchCases(const BenchOptions& options);

// Runs the study; under mpirun the (problem, solver) pairs are spread over the ranks and rank 0
// gathers the records and writes the reports. A rank that fails, or whose options or cases are
// not rank 0's, stops the whole job before its runs with one line from rank 0; a failure while
// reporting ends every rank too (no rank waits for one that has given up). Every rank returns the
// job's status.
int RunBenchStudy(const BenchOptions& options);

}  // namespace suspopt::cli
