// Google Benchmark of AutoDiffProblem's evaluations with sizes fixed at compile time against the
// same functors with run-time sizes (kDynamic): a curve fit of 1000 points (residuals at run
// time: one pass of Jets either way) and the extended Rosenbrock function of 16 parameters
// (parameters at run time: two passes of kJetStride derivatives against one of 16).
//   build/benchmarks/autodiff_benchmark
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "core/opt/autodiff_problem.h"

namespace {

using suspopt::AutoDiffProblem;
using suspopt::kDynamic;

constexpr int kPoints = 1000;

// Measurements of y = 2 exp(−0.5 t), t in [0, 10).
std::vector<double> Times() {
  std::vector<double> t(kPoints);
  for (int k = 0; k < kPoints; ++k) t[k] = 0.01 * k;
  return t;
}
std::vector<double> Values() {
  std::vector<double> y;
  for (const double t : Times()) y.push_back(2.0 * std::exp(-0.5 * t));
  return y;
}

template <int kRows>
struct Decay {
  static constexpr int kParameters = 2;
  static constexpr int kResiduals = kRows;
  std::vector<double> t = Times(), y = Values();
  int residual_count() const { return kPoints; }
  template <class T>
  bool operator()(const T* p, T* r) const {
    using std::exp;
    for (int k = 0; k < kPoints; ++k) r[k] = p[0] * exp(-p[1] * t[k]) - y[k];
    return true;
  }
};

template <int kN>
struct Rosenbrock {
  static constexpr int kParameters = kN;
  static constexpr int kResiduals = kN;
  int parameter_count() const { return 16; }
  int residual_count() const { return 16; }
  template <class T>
  bool operator()(const T* x, T* r) const {
    for (int i = 0; i < 8; ++i) {
      r[2 * i] = 10.0 * (x[2 * i + 1] - x[2 * i] * x[2 * i]);
      r[2 * i + 1] = 1.0 - x[2 * i];
    }
    return true;
  }
};

template <class Functor>
void Jacobian(benchmark::State& state, const Eigen::VectorXd& x) {
  const AutoDiffProblem<Functor> problem("bench", x);
  std::vector<double> r(problem.residual_count());
  std::vector<double> j(r.size() * x.size());
  for (auto _ : state) {
    benchmark::DoNotOptimize(problem.Residuals(x.data(), r.data(), j.data()));
    benchmark::ClobberMemory();
  }
}

void DecayFixed(benchmark::State& state) { Jacobian<Decay<kPoints>>(state, Eigen::Vector2d(1, 1)); }
void DecayDynamic(benchmark::State& state) {
  Jacobian<Decay<kDynamic>>(state, Eigen::Vector2d(1, 1));
}
void RosenbrockFixed(benchmark::State& state) {
  Jacobian<Rosenbrock<16>>(state, Eigen::VectorXd::Constant(16, 0.5));
}
void RosenbrockDynamic(benchmark::State& state) {
  Jacobian<Rosenbrock<kDynamic>>(state, Eigen::VectorXd::Constant(16, 0.5));
}

BENCHMARK(DecayFixed);
BENCHMARK(DecayDynamic);
BENCHMARK(RosenbrockFixed);
BENCHMARK(RosenbrockDynamic);

}  // namespace

BENCHMARK_MAIN();
