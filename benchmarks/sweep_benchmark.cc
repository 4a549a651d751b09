// Google Benchmark of the kinematic analysis: one full Newton sweep over the travel.
//   build/benchmarks/sweep_benchmark
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "core/io/curves_output.h"
#include "core/io/mechanism_file.h"
#include "core/kinematics/channel.h"
#include "core/kinematics/kinematic_functions.h"
#include "core/kinematics/newton_sweep.h"
#include "usecases/analyze.h"

namespace {

void Sweep(benchmark::State& state, const std::string& file, suspopt::Predictor predictor) {
  const suspopt::Mechanism mechanism =
      suspopt::LoadMechanism(std::string(SUSPOPT_EXAMPLES_DIR) + "/" + file);
  suspopt::SweepData sweep(suspopt::TravelGrid::FromRange(mechanism.description().travel));
  suspopt::NewtonOptions options;
  options.predictor = predictor;
  for (auto _ : state) {
    suspopt::RunSweep(mechanism, options, sweep);
    benchmark::DoNotOptimize(sweep.poses.data());
    benchmark::ClobberMemory();
  }
  if (!sweep.complete()) state.SkipWithError(sweep.Describe().c_str());
  double iterations = 0.0;
  for (int n : sweep.iterations) iterations += n;
  const auto positions = static_cast<double>(sweep.grid.size());
  state.counters["positions"] = positions;
  double factorizations = 0.0;
  for (int n : sweep.factorizations) factorizations += n;
  state.counters["lu_per_position"] = factorizations / positions;
  state.counters["newton_iter_per_position"] = iterations / positions;
  state.counters["time_per_position"] =
      benchmark::Counter(positions * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void SweepAndCurves(benchmark::State& state, const std::string& file) {
  const suspopt::Mechanism mechanism =
      suspopt::LoadMechanism(std::string(SUSPOPT_EXAMPLES_DIR) + "/" + file);
  suspopt::SweepData sweep(suspopt::TravelGrid::FromRange(mechanism.description().travel));
  for (auto _ : state) {
    suspopt::RunSweep(mechanism, {}, sweep);
    benchmark::DoNotOptimize(suspopt::ComputeKinematicCurves(mechanism, sweep));
  }
}

// The first columns of `analyze --out` alone (the conventional angles, track and wheelbase, the
// wheel centre and contact point, and the paper's own functions), through the same channel
// table: the baseline of the extended report's cost.
void SweepAndPaperColumns(benchmark::State& state, const std::string& file) {
  const suspopt::Mechanism mechanism =
      suspopt::LoadMechanism(std::string(SUSPOPT_EXAMPLES_DIR) + "/" + file);
  std::vector<suspopt::Channel> paper;
  for (const suspopt::Channel& c : suspopt::KinematicChannels()) {
    paper.push_back(c);
    if (c.name == "paper_dL_mm") break;
  }
  suspopt::SweepData sweep(suspopt::TravelGrid::FromRange(mechanism.description().travel));
  for (auto _ : state) {
    suspopt::RunSweep(mechanism, {}, sweep);
    benchmark::DoNotOptimize(suspopt::ComputeChannelTable(mechanism, sweep, paper));
  }
}

// The analysis with every channel of `analyze --out`: the sweep with pose velocities (one more
// factorisation per position) and the channel table, rates included. Compare with
// SweepAndCurves: the paper's functions alone.
void SweepAndChannels(benchmark::State& state, const std::string& file) {
  const suspopt::Mechanism mechanism =
      suspopt::LoadMechanism(std::string(SUSPOPT_EXAMPLES_DIR) + "/" + file);
  suspopt::SweepData sweep(suspopt::TravelGrid::FromRange(mechanism.description().travel),
                           /*with_velocities=*/true);
  for (auto _ : state) {
    suspopt::RunSweep(mechanism, {}, sweep);
    benchmark::DoNotOptimize(
        suspopt::ComputeChannelTable(mechanism, sweep, suspopt::ApplicableChannels(mechanism)));
  }
}

// What the Python module's `analyze()` runs, from C++: AnalyzeTravel with every channel (its own
// sweep workspace per call, as a library user's call has) and the columns of `analyze --out`.
// Python's figure for the same call: benchmarks/python_analyze_benchmark.py.
void AnalyzeTravelColumns(benchmark::State& state, const std::string& file) {
  const suspopt::Mechanism mechanism =
      suspopt::LoadMechanism(std::string(SUSPOPT_EXAMPLES_DIR) + "/" + file);
  for (auto _ : state) {
    const suspopt::TravelAnalysis analysis =
        suspopt::AnalyzeTravel(mechanism, {.newton = {}, .with_channels = true});
    benchmark::DoNotOptimize(suspopt::CurvesColumns(*analysis.channels));
  }
}

// The two halves of SweepAndChannels: the sweep with pose derivatives at every position, and
// the channel table of every applicable channel from a solved sweep.
void SweepWithDerivatives(benchmark::State& state, const std::string& file) {
  const suspopt::Mechanism mechanism =
      suspopt::LoadMechanism(std::string(SUSPOPT_EXAMPLES_DIR) + "/" + file);
  suspopt::SweepData sweep(suspopt::TravelGrid::FromRange(mechanism.description().travel),
                           /*with_velocities=*/true);
  for (auto _ : state) {
    suspopt::RunSweep(mechanism, {}, sweep);
    benchmark::DoNotOptimize(sweep.derivatives.data());
    benchmark::ClobberMemory();
  }
}
void ChannelTableOfSolvedSweep(benchmark::State& state, const std::string& file) {
  const suspopt::Mechanism mechanism =
      suspopt::LoadMechanism(std::string(SUSPOPT_EXAMPLES_DIR) + "/" + file);
  suspopt::SweepData sweep(suspopt::TravelGrid::FromRange(mechanism.description().travel),
                           /*with_velocities=*/true);
  suspopt::RunSweep(mechanism, {}, sweep);
  const std::vector<suspopt::Channel> channels = suspopt::ApplicableChannels(mechanism);
  for (auto _ : state) {
    benchmark::DoNotOptimize(suspopt::ComputeChannelTable(mechanism, sweep, channels));
  }
}

}  // namespace

BENCHMARK_CAPTURE(Sweep, paper_3link_cubic, "paper_3link_rear.yaml", suspopt::Predictor::kCubic)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(Sweep, paper_3link_quadratic, "paper_3link_rear.yaml",
                  suspopt::Predictor::kQuadratic)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(Sweep, paper_3link_secant, "paper_3link_rear.yaml", suspopt::Predictor::kSecant)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(Sweep, paper_3link_previous, "paper_3link_rear.yaml",
                  suspopt::Predictor::kPrevious)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(Sweep, five_link_cubic, "five_link_rear.yaml", suspopt::Predictor::kCubic)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(Sweep, five_link_previous, "five_link_rear.yaml", suspopt::Predictor::kPrevious)
    ->Unit(benchmark::kMicrosecond);
// The same corner without and with a pushrod rocker: the rocker's dead-point check per position.
BENCHMARK_CAPTURE(Sweep, double_wishbone_cubic, "double_wishbone_front.yaml",
                  suspopt::Predictor::kCubic)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(Sweep, pushrod_cubic, "pushrod_front.yaml", suspopt::Predictor::kCubic)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(SweepAndCurves, paper_3link, "paper_3link_rear.yaml")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(SweepAndPaperColumns, paper_3link, "paper_3link_rear.yaml")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(SweepAndChannels, paper_3link, "paper_3link_rear.yaml")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(AnalyzeTravelColumns, paper_3link, "paper_3link_rear.yaml")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(SweepAndCurves, mcpherson, "mcpherson_front.yaml")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(SweepAndPaperColumns, mcpherson, "mcpherson_front.yaml")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(SweepAndChannels, mcpherson, "mcpherson_front.yaml")
    ->Unit(benchmark::kMicrosecond);

BENCHMARK_CAPTURE(SweepWithDerivatives, paper_3link, "paper_3link_rear.yaml")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(ChannelTableOfSolvedSweep, paper_3link, "paper_3link_rear.yaml")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(SweepWithDerivatives, mcpherson, "mcpherson_front.yaml")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(ChannelTableOfSolvedSweep, mcpherson, "mcpherson_front.yaml")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(ChannelTableOfSolvedSweep, double_wishbone, "double_wishbone_front.yaml")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(ChannelTableOfSolvedSweep, pushrod, "pushrod_front.yaml")
    ->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
