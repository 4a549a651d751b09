// Ipopt on Hock–Schittkowski 71 bare and inside a study, in one run (docs/performance.md "Ipopt
// inside a study"): the bare program is Ipopt's C interface with HS71's derivatives written by
// hand (the problem of Ipopt's own hs071 example) and the options suspopt's `ipopt` sets; the
// study runs the hs suite's HS71 case through the harness, in process and isolated, and reports
// the time the study records (the solve, timed inside the run).
//   build/benchmarks/ipopt_hs71_benchmark
#include <IpStdCInterface.h>
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "benchmarks/harness.h"
#include "benchmarks/suite.h"
#include "solvers/solver_registry.h"

namespace {

Bool Objective(Index, Number* x, Bool, Number* f, UserDataPtr) {
  *f = x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2];
  return TRUE;
}

Bool Gradient(Index, Number* x, Bool, Number* g, UserDataPtr) {
  g[0] = x[0] * x[3] + x[3] * (x[0] + x[1] + x[2]);
  g[1] = x[0] * x[3];
  g[2] = x[0] * x[3] + 1.0;
  g[3] = x[0] * (x[0] + x[1] + x[2]);
  return TRUE;
}

Bool Constraints(Index, Number* x, Bool, Index, Number* g, UserDataPtr) {
  g[0] = x[0] * x[1] * x[2] * x[3];
  g[1] = x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3];
  return TRUE;
}

// Dense 2 × 4, row-major.
Bool Jacobian(Index, Number* x, Bool, Index, Index, Index* rows, Index* cols, Number* values,
              UserDataPtr) {
  if (values == nullptr) {
    for (Index k = 0; k < 8; ++k) {
      rows[k] = k / 4;
      cols[k] = k % 4;
    }
    return TRUE;
  }
  values[0] = x[1] * x[2] * x[3];
  values[1] = x[0] * x[2] * x[3];
  values[2] = x[0] * x[1] * x[3];
  values[3] = x[0] * x[1] * x[2];
  for (Index j = 0; j < 4; ++j) values[4 + j] = 2.0 * x[j];
  return TRUE;
}

// The Lagrangian's Hessian, lower triangle row by row: (0,0) (1,0) (1,1) (2,0) ... (3,3).
Bool Hessian(Index, Number* x, Bool, Number sigma, Index, Number* lambda, Bool, Index, Index* rows,
             Index* cols, Number* values, UserDataPtr) {
  if (values == nullptr) {
    Index k = 0;
    for (Index i = 0; i < 4; ++i) {
      for (Index j = 0; j <= i; ++j, ++k) {
        rows[k] = i;
        cols[k] = j;
      }
    }
    return TRUE;
  }
  values[0] = sigma * 2.0 * x[3] + lambda[1] * 2.0;                          // (0,0)
  values[1] = sigma * x[3] + lambda[0] * x[2] * x[3];                        // (1,0)
  values[2] = lambda[1] * 2.0;                                               // (1,1)
  values[3] = sigma * x[3] + lambda[0] * x[1] * x[3];                        // (2,0)
  values[4] = lambda[0] * x[0] * x[3];                                       // (2,1)
  values[5] = lambda[1] * 2.0;                                               // (2,2)
  values[6] = sigma * (2.0 * x[0] + x[1] + x[2]) + lambda[0] * x[1] * x[2];  // (3,0)
  values[7] = sigma * x[0] + lambda[0] * x[0] * x[2];                        // (3,1)
  values[8] = sigma * x[0] + lambda[0] * x[0] * x[1];                        // (3,2)
  values[9] = lambda[1] * 2.0;                                               // (3,3)
  return TRUE;
}

// Counts the iterations (the C interface's only way to see them).
Bool CountIteration(Index, Index iteration, Number, Number, Number, Number, Number, Number, Number,
                    Number, Index, UserDataPtr count) {
  *static_cast<int*>(count) = iteration;
  return TRUE;
}

// The options of suspopt's IpoptSolver (solvers/ipopt_solver.cc), exact Hessian.
void SetOptions(IpoptProblem problem) {
  std::string print_level = "print_level", sb = "sb", yes = "yes", mu = "mu_strategy",
              adaptive = "adaptive", relax = "bound_relax_factor", iterations = "max_iter",
              tol = "tol", violation = "constr_viol_tol", hessian = "hessian_approximation",
              exact = "exact";
  AddIpoptIntOption(problem, print_level.data(), 0);
  AddIpoptStrOption(problem, sb.data(), yes.data());
  AddIpoptStrOption(problem, mu.data(), adaptive.data());
  AddIpoptNumOption(problem, relax.data(), 0.0);
  AddIpoptIntOption(problem, iterations.data(), 3000);
  AddIpoptNumOption(problem, tol.data(), 1e-10);
  AddIpoptNumOption(problem, violation.data(), 1e-9);
  AddIpoptStrOption(problem, hessian.data(), exact.data());
}

void Bare(benchmark::State& state) {
  double objective = 0.0;
  int iterations = 0;
  for (auto _ : state) {
    Number lower[4] = {1, 1, 1, 1}, upper[4] = {5, 5, 5, 5};
    Number g_lower[2] = {25, 40}, g_upper[2] = {2e19, 40};
    IpoptProblem problem =
        CreateIpoptProblem(4, lower, upper, 2, g_lower, g_upper, 8, 10, 0, &Objective, &Constraints,
                           &Gradient, &Jacobian, &Hessian);
    SetOptions(problem);
    SetIntermediateCallback(problem, &CountIteration);
    Number x[4] = {1, 5, 5, 1};
    const ApplicationReturnStatus status =
        IpoptSolve(problem, x, nullptr, &objective, nullptr, nullptr, nullptr, &iterations);
    FreeIpoptProblem(problem);
    if (status != Solve_Succeeded) state.SkipWithError("Ipopt did not solve HS71");
  }
  state.counters["f"] = objective;
  state.counters["iterations"] = iterations;
}

// The hs suite's HS71 case as a study runs it; the benchmark's time is the study's record
// (RunRecord::time_median_s), not the harness' set-up around it.
void Study(benchmark::State& state, bool isolate) {
  using namespace suspopt::bench;
  std::vector<BenchCase> cases = MakeSuite("hs", SuiteData{});
  const auto hs71 = std::find_if(cases.begin(), cases.end(),
                                 [](const BenchCase& c) { return c.problem == "HS71"; });
  if (hs71 == cases.end()) throw std::logic_error("no HS71 in the hs suite");
  const std::vector<BenchCase> one = {*hs71};
  const auto solver = suspopt::MakeSolver("ipopt", {.isolate_ipopt = false});
  HarnessOptions options;
  options.isolate = isolate;
  double objective = 0.0, overhead = 0.0;
  int iterations = 0;
  for (auto _ : state) {
    const std::vector<RunRecord> records = RunGrid(one, {solver.get()}, options, nullptr);
    if (records.size() != 1 || !records[0].solved) state.SkipWithError("HS71 not solved");
    state.SetIterationTime(records[0].time_median_s);
    objective = records[0].cost;
    iterations = records[0].iterations;
    if (isolate) overhead = records[0].overhead_s;
  }
  state.counters["f"] = objective;
  state.counters["iterations"] = iterations;
  if (isolate) state.counters["overhead_ms"] = overhead * 1e3;
}

}  // namespace

BENCHMARK(Bare)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(Study, in_process, false)->Unit(benchmark::kMillisecond)->UseManualTime();
BENCHMARK_CAPTURE(Study, isolated, true)->Unit(benchmark::kMillisecond)->UseManualTime();

BENCHMARK_MAIN();
