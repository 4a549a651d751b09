// Google Benchmark of the whole synthesis of the paper's case (analysis, imposed trajectory, five
// joint fits, analysis of the result) per solver.
//   build/benchmarks/synthesis_benchmark
#include <benchmark/benchmark.h>

#include <string>

#include "core/io/mechanism_file.h"
#include "problems/mechanism_synthesis.h"
#include "solvers/solver_registry.h"

namespace {

void Synthesis(benchmark::State& state, const std::string& solver_name, bool isolate_ipopt) {
  const suspopt::Mechanism mechanism =
      suspopt::LoadMechanism(std::string(SUSPOPT_EXAMPLES_DIR) + "/paper_3link_rear.yaml");
  const auto solver = suspopt::MakeSolver(solver_name, {0, isolate_ipopt});
  double fit_seconds = 0.0;
  int iterations = 0;
  for (auto _ : state) {
    const suspopt::SynthesisResult result = suspopt::Synthesize(mechanism, *solver, {});
    if (!result.ok()) state.SkipWithError(result.message.c_str());
    fit_seconds = 0.0;
    iterations = 0;
    for (const auto& fit : result.fits) {
      fit_seconds += fit.summary.wall_time_s;
      iterations += fit.summary.iterations;
    }
    benchmark::DoNotOptimize(result.criteria);
  }
  state.counters["fits_ms"] = fit_seconds * 1e3;
  state.counters["solver_iterations"] = iterations;
}

}  // namespace

BENCHMARK_CAPTURE(Synthesis, lls, "lls", true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Synthesis, ceres, "ceres", true)->Unit(benchmark::kMillisecond);
// Wall time: the fits run in child processes, which the CPU column does not see.
BENCHMARK_CAPTURE(Synthesis, ipopt, "ipopt", true)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(Synthesis, ipopt_in_process, "ipopt", false)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
