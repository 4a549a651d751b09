// Google Benchmark of the Pareto search's design evaluations (solvers/pareto_search.h): batches
// of 64 designs of the paper's case drawn inside the envelopes (a sweep and the four criteria at
// 161 positions each), evaluated on 1 and 2 threads, as NSGA-II's batches are.
//   build/benchmarks/pareto_benchmark --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <random>
#include <string>
#include <vector>

#include "core/io/mechanism_file.h"
#include "problems/design_objectives.h"
#include "problems/design_targets.h"
#include "solvers/pareto_search.h"

namespace {

void EvaluateBatch(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const suspopt::Mechanism mechanism =
      suspopt::LoadMechanism(std::string(SUSPOPT_EXAMPLES_DIR) + "/paper_3link_rear.yaml");
  suspopt::WholeMechanismSpec spec;
  spec.targets = suspopt::TargetsFromSynthesis(mechanism, *mechanism.description().synthesis);
  const suspopt::DesignObjectives objectives(mechanism, spec, suspopt::DeviationMeasure::kRms);
  constexpr std::size_t kBatch = 64;
  const std::size_t nx = static_cast<std::size_t>(objectives.parameter_count());
  std::vector<double> designs(kBatch * nx);
  std::mt19937_64 random(1);
  for (std::size_t i = 0; i < kBatch; ++i) {
    for (std::size_t k = 0; k < nx; ++k) {
      const auto at = static_cast<Eigen::Index>(k);
      designs[i * nx + k] = std::uniform_real_distribution<double>(
          objectives.lower_bounds()(at), objectives.upper_bounds()(at))(random);
    }
  }
  std::vector<double> values(kBatch * static_cast<std::size_t>(objectives.objective_count()));
  long long unassembled = 0;
  for (auto _ : state) {
    unassembled =
        suspopt::EvaluateDesigns(objectives, designs.data(), kBatch, values.data(), threads);
    benchmark::DoNotOptimize(values.data());
    benchmark::ClobberMemory();
  }
  state.counters["designs_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * kBatch), benchmark::Counter::kIsRate);
  state.counters["unassembled"] = static_cast<double>(unassembled);
}
BENCHMARK(EvaluateBatch)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
