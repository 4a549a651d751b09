// A problem of the user's own, written once as a functor templated on its scalar type: its
// Jacobian comes from automatic differentiation (AutoDiffProblem). Solved by every solver that
// takes it, then run as a benchmark suite of its own through the harness, which writes the same
// reports as `suspopt bench` (docs/library.md "A problem of your own").
//
//   user_problem OUT_DIR
#include <suspopt/benchmarks/bench_report.h>
#include <suspopt/benchmarks/harness.h>
#include <suspopt/benchmarks/suite.h>
#include <suspopt/core/opt/autodiff_problem.h>
#include <suspopt/solvers/solver_registry.h>

#include <cmath>
#include <iostream>
#include <memory>

namespace {

// y = a exp(−b t) through six measurements (made with a = 2, b = 0.5 and a little noise):
// least squares over (a, b). Its minimum, by an independent Gauss–Newton iteration: a = 2.00804,
// b = 0.502228, ½‖r‖² = 6.35503e-05.
struct DecayFit {
  static constexpr int kParameters = 2;
  static constexpr int kResiduals = 6;
  template <class T>
  bool operator()(const T* p, T* r) const {
    const double t[kResiduals] = {0.0, 1.0, 2.0, 3.0, 4.0, 5.0};
    const double y[kResiduals] = {2.01, 1.21, 0.74, 0.44, 0.27, 0.17};
    using std::exp;
    for (int k = 0; k < kResiduals; ++k) r[k] = p[0] * exp(-p[1] * t[k]) - y[k];
    return true;
  }
};

constexpr double kB = 0.502228;

std::shared_ptr<const suspopt::Problem> Decay(double a, double b) {
  return std::make_shared<suspopt::AutoDiffProblem<DecayFit>>("decay", Eigen::Vector2d(a, b));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: user_problem OUT_DIR\n";
    return 2;
  }
  using namespace suspopt;
  const std::shared_ptr<const Problem> problem = Decay(1.0, 1.0);
  std::vector<std::unique_ptr<Solver>> solvers;
  for (const std::string& name : SolverNames()) {
    std::unique_ptr<Solver> solver = MakeSolver(name);
    if (!solver->Unsupported(*problem).empty()) continue;
    const SolverSummary s = solver->Solve(*problem);
    std::cout << s.BriefReport() << "\n";
    solvers.push_back(std::move(solver));
  }
  // The same problem as a suite: two starts, "solved" when b is within 1e-4 of b*.
  bench::SuiteRegistry::Global().Add(
      {.name = "decay",
       .description = "an exponential decay fitted to six points",
       .quality = {{.key = "b_error", .factor = 10.0, .floor = 1e-9, .label = "max |b - b*|"}},
       .make = [](const bench::SuiteData&) {
         std::vector<bench::BenchCase> cases;
         for (const double b0 : {1.0, 3.0}) {
           cases.push_back(bench::CaseFromProblem(
               Decay(1.0, b0), "decay", "b0=" + std::to_string(b0).substr(0, 3),
               [](const SolverSummary& s) {
                 return nlohmann::json{{"b_error", std::abs(s.parameters[1] - kB)}};
               },
               [](const SolverSummary& s) { return std::abs(s.parameters[1] - kB) < 1e-4; }));
         }
         return cases;
       }});
  std::vector<const Solver*> grid;
  for (const auto& s : solvers) grid.push_back(s.get());
  const std::vector<bench::RunRecord> runs =
      bench::RunGrid(bench::MakeSuite("decay", {}), grid, {}, nullptr);
  bench::WriteReports(runs, 0.0, nlohmann::json::object(), argv[1]);
  std::cout << bench::SummaryTable(runs).Aligned();
  return 0;
}
