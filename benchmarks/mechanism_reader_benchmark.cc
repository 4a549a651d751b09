// Reading a mechanism file (parse, validate, build the Mechanism) against its size: the reader is
// linear, so MB/s stays flat from 1 MB to 10 MB. The files are the paper's case with extra carrier
// points (about 40 bytes each), valid mechanisms all of them.
//   build/benchmarks/mechanism_reader_benchmark --benchmark_repetitions=3
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>
#include <string>

#include "core/io/mechanism_file.h"

namespace {

std::string MechanismOfSize(std::size_t bytes) {
  std::ifstream in(std::string(SUSPOPT_EXAMPLES_DIR) + "/paper_3link_rear.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string file = text.str();
  const std::string anchor = "carrier:";
  std::string points = "carrier:\n";
  for (int k = 0; file.size() + points.size() < bytes; ++k) {
    points += "  point_" + std::to_string(k) + ": [12.5, 480.25, -30.125]\n";
  }
  return file.replace(file.find(anchor), anchor.size(), points + "#");
}

void BM_ReadMechanism(benchmark::State& state) {
  const std::string text = MechanismOfSize(static_cast<std::size_t>(state.range(0)) << 20);
  for (auto _ : state) {
    benchmark::DoNotOptimize(suspopt::ParseMechanism(text, "generated.yaml"));
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(text.size()));
  state.counters["MB"] = static_cast<double>(text.size()) / (1 << 20);
}
BENCHMARK(BM_ReadMechanism)->Arg(1)->Arg(2)->Arg(5)->Arg(10)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
