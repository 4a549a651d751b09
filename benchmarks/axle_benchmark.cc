// Google Benchmark of an axle's roll sweep against two corner sweeps of the same positions
// (docs/performance.md "Axles"): the pushrod axle (a rocker per corner, a U-bar whose arms are two
// more rockers, a heave link) rolled over 41 positions, and the pushrod corner swept twice over
// the same 41 travels.
//   build/benchmarks/axle_benchmark
#include <benchmark/benchmark.h>

#include <string>

#include "core/io/mechanism_file.h"
#include "core/kinematics/axle_quantities.h"
#include "core/kinematics/axle_sweep.h"
#include "core/kinematics/channel.h"
#include "core/kinematics/newton_sweep.h"

namespace {

const suspopt::TravelRange kRoll{-40.0, 40.0, 2.0};  // 41 positions

std::string Example(const std::string& file) {
  return std::string(SUSPOPT_EXAMPLES_DIR) + "/" + file;
}

// Both corners of the axle along the roll path, with the pose derivatives the table reads; with
// `table`, the axle's table too (every axle and corner column).
void AxleRoll(benchmark::State& state, bool table) {
  const suspopt::AxleMechanism axle = suspopt::LoadAxle(Example("pushrod_axle.yaml"));
  suspopt::AxleSweepData data(suspopt::AxlePath::Roll(kRoll), /*with_velocities=*/true);
  for (auto _ : state) {
    suspopt::RunAxleSweep(axle, {}, data);
    if (table) benchmark::DoNotOptimize(suspopt::ComputeAxleTable(axle, data));
    benchmark::ClobberMemory();
  }
  if (!data.complete()) state.SkipWithError(data.Describe().c_str());
  state.counters["positions"] = static_cast<double>(data.path.size());
}

// The pushrod corner swept twice over the same travels, with derivatives; with `table`, each
// sweep's table of every applicable channel.
void TwoCorners(benchmark::State& state, bool table) {
  const suspopt::Mechanism corner = suspopt::LoadMechanism(Example("pushrod_front.yaml"));
  suspopt::SweepData sweep(suspopt::TravelGrid::FromRange(kRoll), /*with_velocities=*/true);
  const auto channels = suspopt::ApplicableChannels(corner);
  for (auto _ : state) {
    for (int side = 0; side < 2; ++side) {
      suspopt::RunSweep(corner, {}, sweep);
      if (table) benchmark::DoNotOptimize(suspopt::ComputeChannelTable(corner, sweep, channels));
    }
    benchmark::ClobberMemory();
  }
  if (!sweep.complete()) state.SkipWithError(sweep.Describe().c_str());
  state.counters["positions"] = static_cast<double>(sweep.grid.size());
}

}  // namespace

// clang-format off
BENCHMARK_CAPTURE(AxleRoll, sweep, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(TwoCorners, sweep, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(AxleRoll, sweep_and_table, true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(TwoCorners, sweep_and_table, true)->Unit(benchmark::kMicrosecond);
// clang-format on

BENCHMARK_MAIN();
