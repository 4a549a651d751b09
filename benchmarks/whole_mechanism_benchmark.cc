// Google Benchmark of the whole-mechanism problem (problems/whole_mechanism_problem.h) on the
// paper's case with the paper's q: one evaluation of the residuals (a sweep and the criteria at
// 161 positions), the residuals followed by the exact Jacobian at the same design, and a whole
// Ceres solve from the design, with the active bounds held and, for comparison, without.
//   build/benchmarks/whole_mechanism_benchmark
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "core/io/mechanism_file.h"
#include "problems/design_targets.h"
#include "problems/whole_mechanism_problem.h"
#include "solvers/ceres_solver.h"
#include "solvers/solver_registry.h"

namespace {

struct PaperCase {
  suspopt::Mechanism mechanism =
      suspopt::LoadMechanism(std::string(SUSPOPT_EXAMPLES_DIR) + "/paper_3link_rear.yaml");
  suspopt::WholeMechanismSpec Spec() const {
    suspopt::WholeMechanismSpec spec;
    spec.targets = suspopt::TargetsFromSynthesis(mechanism, *mechanism.description().synthesis);
    return spec;
  }
};

// Alternating between two designs 1 mm apart, so that no evaluation meets the design it needs
// already solved in the problem's per-thread cache. `with_jacobian`: each design's residuals and
// then its Jacobian, the two evaluations of an accepted Levenberg-Marquardt step (the Jacobian
// reuses the residuals' sweep).
void Evaluate(benchmark::State& state, bool with_jacobian) {
  const PaperCase paper;
  const suspopt::WholeMechanismProblem problem(paper.mechanism, paper.Spec());
  const Eigen::VectorXd x0 = problem.start();
  const Eigen::VectorXd x1 = x0 + Eigen::VectorXd::Constant(x0.size(), 1.0);
  Eigen::VectorXd r(problem.residual_count());
  Eigen::MatrixXd j(problem.residual_count(), problem.parameter_count());
  bool odd = false;
  for (auto _ : state) {
    const Eigen::VectorXd& x = odd ? x1 : x0;
    odd = !odd;
    bool ok = problem.Residuals(x.data(), r.data(), nullptr);
    if (with_jacobian) ok = ok && problem.Residuals(x.data(), r.data(), j.data());
    if (!ok) state.SkipWithError("the design is outside the domain");
    benchmark::DoNotOptimize(r.data());
    benchmark::ClobberMemory();
  }
  state.counters["evaluations_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// What an evaluation spends on the model before its sweep: the joints moved in place
// (Mechanism::SetChassisJoints, what the problem does), alternating between two designs 1 mm
// apart; and, for comparison, a Mechanism made (and validated) from the moved description, what
// it did before.
void MoveModel(benchmark::State& state) {
  const PaperCase paper;
  suspopt::Mechanism moved = paper.mechanism;
  std::vector<suspopt::Vec3> joints[2];
  for (const auto& joint : paper.mechanism.chassis_joints()) {
    joints[0].push_back(joint.position);
    joints[1].push_back(joint.position + suspopt::Vec3::Constant(1.0));
  }
  bool odd = false;
  for (auto _ : state) {
    moved.SetChassisJoints(joints[odd]);
    odd = !odd;
    benchmark::DoNotOptimize(moved.constraints().data());
  }
}

void RebuildModel(benchmark::State& state) {
  const PaperCase paper;
  std::vector<suspopt::Vec3> joints;
  for (const auto& joint : paper.mechanism.chassis_joints()) joints.push_back(joint.position);
  for (auto _ : state) {
    const suspopt::Mechanism moved(suspopt::WithChassisJoints(paper.mechanism, joints));
    benchmark::DoNotOptimize(moved.constraints().data());
  }
}

// `hold_active_bounds` false: Ceres' own projection of the steps on the bounds, for comparison.
void CeresSolve(benchmark::State& state, bool hold_active_bounds) {
  const PaperCase paper;
  const suspopt::WholeMechanismProblem problem(paper.mechanism, paper.Spec());
  suspopt::CeresOptions options = suspopt::WholeMechanismCeresOptions();
  options.hold_active_bounds = hold_active_bounds;
  const suspopt::CeresSolver solver(options);
  suspopt::SolverSummary summary;
  for (auto _ : state) {
    summary = solver.Solve(problem);
    // By const reference: GCC's "+r" constraint of the mutable overload can clobber a double.
    benchmark::DoNotOptimize(std::as_const(summary.final_cost));
  }
  if (!summary.converged()) state.SkipWithError(summary.BriefReport().c_str());
  state.counters["iterations"] = summary.iterations;
  state.counters["residual_evaluations"] = summary.evaluations.residuals;
  state.counters["jacobian_evaluations"] = summary.evaluations.jacobians;
  state.counters["final_cost"] = summary.final_cost;
}

}  // namespace

BENCHMARK_CAPTURE(Evaluate, residuals, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(Evaluate, residuals_then_jacobian, true)->Unit(benchmark::kMicrosecond);
BENCHMARK(MoveModel)->Unit(benchmark::kMicrosecond);
BENCHMARK(RebuildModel)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(CeresSolve, held_bounds, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(CeresSolve, plain_bounds, false)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
