// Google Benchmark of the axle's optimisation (docs/performance.md "Axle optimisation"): the
// problem of docs/axles.md's example (a motion ratio of −0.6, no roll steer, the camber curve
// held; the joints and the rocker moving, 23 coordinates; bump and roll over ±40 mm at 10 mm):
// one evaluation of its residuals, one central-difference Jacobian, and the whole Ceres solve.
//   build/benchmarks/axle_design_benchmark
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "core/io/mechanism_file.h"
#include "problems/axle_design_problem.h"
#include "problems/central_difference_problem.h"
#include "usecases/optimize_axle.h"

namespace {

suspopt::AxleDesignSpec ExampleSpec() {
  const suspopt::TravelRange range{-40.0, 40.0, 10.0};
  suspopt::AxleDesignSpec spec{
      .groups = {suspopt::AxlePointGroup::kJoints, suspopt::AxlePointGroup::kRockers},
      .move_tolerance_mm = 100.0,
      .ranges = {.bump = range, .roll = range}};
  for (const char* target : {"bump:coilover_motion_ratio_left=-0.6", "roll:toe_deg_left=design",
                             "bump:camber_deg_left=initial"}) {
    spec.targets.push_back(suspopt::ParseAxleTarget(target));
  }
  return spec;
}

suspopt::AxleDesign Example() {
  return suspopt::LoadAxleDesign(std::string(SUSPOPT_EXAMPLES_DIR) + "/pushrod_axle.yaml");
}

void Residuals(benchmark::State& state) {
  const suspopt::AxleDesignProblem problem(Example(), ExampleSpec());
  const Eigen::VectorXd x = problem.start();
  std::vector<double> r(problem.residual_count());
  for (auto _ : state) {
    if (!problem.Residuals(x.data(), r.data(), nullptr)) state.SkipWithError("outside the domain");
    benchmark::DoNotOptimize(r.data());
  }
  state.counters["coordinates"] = problem.parameter_count();
  state.counters["residuals"] = problem.residual_count();
}

void Jacobian(benchmark::State& state) {
  const auto problem = std::make_shared<const suspopt::AxleDesignProblem>(Example(), ExampleSpec());
  const suspopt::CentralDifferenceProblem differenced(problem);
  const Eigen::VectorXd x = problem->start();
  std::vector<double> r(problem->residual_count());
  std::vector<double> j(r.size() * static_cast<std::size_t>(problem->parameter_count()));
  for (auto _ : state) {
    if (!differenced.Residuals(x.data(), r.data(), j.data())) state.SkipWithError("no Jacobian");
    benchmark::DoNotOptimize(j.data());
  }
}

void Optimize(benchmark::State& state) {
  const suspopt::AxleDesign design = Example();
  const suspopt::AxleOptimizeSpec spec{.design = ExampleSpec()};
  int iterations = 0;
  for (auto _ : state) {
    const suspopt::AxleOptimizeResult result = suspopt::OptimizeAxle(design, spec);
    if (result.status != suspopt::AxleOptimizeStatus::kConverged) state.SkipWithError("no solve");
    iterations = result.best_run().iterations;
  }
  state.counters["iterations"] = iterations;
}

}  // namespace

BENCHMARK(Residuals)->Unit(benchmark::kMicrosecond);
BENCHMARK(Jacobian)->Unit(benchmark::kMillisecond);
BENCHMARK(Optimize)->Unit(benchmark::kMillisecond)->Iterations(5);

BENCHMARK_MAIN();
