// Google Benchmark of sparse problems at scale: Ceres' sparse path (a parameter block per
// unknown, sparse normal Cholesky) and Ipopt's (the sparse Gauss–Newton Hessian, MUMPS; in this
// process) on each least-squares problem of the `large` suite at n = 10² to 10⁵, and Ipopt with
// the exact sparse Hessian on the minimal surface, from its start to convergence. Each benchmark
// also reports the process's peak resident memory, which means the size's own when one size runs
// per process:
//   build/benchmarks/large_problem_benchmark --benchmark_filter='/100000$'
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <memory>
#include <string>

#include "problems/testsets/large_problems.h"
#include "solvers/solver_registry.h"

namespace {

void Solve(benchmark::State& state, const std::string& name, const std::string& solver_name) {
  const std::unique_ptr<suspopt::Problem> problem =
      suspopt::MakeLargeProblem(name, static_cast<int>(state.range(0)));
  const std::unique_ptr<suspopt::Solver> solver = suspopt::SolverRegistry::Global().Make(
      solver_name, {.isolate_ipopt = false}, suspopt::SolverUse::kGeneral);
  suspopt::SolverSummary summary;
  for (auto _ : state) {
    summary = solver->Solve(*problem);
    benchmark::DoNotOptimize(summary.final_cost);
  }
  // Least squares have f* = 0; the minimal surface is solved when Ipopt converges.
  const bool solved = summary.status == suspopt::SolverStatus::kConverged &&
                      (!problem->is_least_squares() || summary.final_cost <= 1e-8);
  if (!solved) {
    state.SkipWithError(("not solved: " + summary.message).c_str());
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  state.counters["n"] = problem->parameter_count();
  state.counters["iterations"] = summary.iterations;
  state.counters["peak_rss_MB"] = static_cast<double>(usage.ru_maxrss) / 1024.0;
}

}  // namespace

// clang-format off
#define SUSPOPT_LARGE(NAME)                                                            \
  BENCHMARK_CAPTURE(Solve, NAME/ceres, #NAME, "ceres")                                 \
      ->Arg(100)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);   \
  BENCHMARK_CAPTURE(Solve, NAME/ipopt, #NAME, "ipopt")                                 \
      ->Arg(100)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond)
// clang-format on

SUSPOPT_LARGE(extended_rosenbrock);
SUSPOPT_LARGE(broyden_tridiagonal);
SUSPOPT_LARGE(broyden_banded);
SUSPOPT_LARGE(discrete_boundary_value);
SUSPOPT_LARGE(discrete_integral_equation);
SUSPOPT_LARGE(bratu);
// clang-format off
BENCHMARK_CAPTURE(Solve, minimal_surface/ipopt, "minimal_surface", "ipopt")
    ->Arg(100)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
// clang-format on

BENCHMARK_MAIN();
