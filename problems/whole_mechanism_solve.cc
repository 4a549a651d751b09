#include "problems/whole_mechanism_solve.h"

#include <cmath>
#include <random>
#include <utility>

#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/opt/problem.h"

namespace suspopt {

WholeMechanismSolve SolveWholeMechanism(const Mechanism& mechanism, const WholeMechanismSpec& spec,
                                        const Solver& solver) {
  WholeMechanismSolve solve;
  WholeMechanismSpec stage = spec;
  stage.with_constraints = false;
  const auto run = [&](const WholeMechanismSpec& s, const char* name) {
    const WholeMechanismProblem problem(mechanism, s);
    solve.stages.push_back(solver.Solve(problem));
    solve.stage_names.emplace_back(name);
    const SolverSummary& last = solve.stages.back();
    solve.joints.clear();
    if (last.parameters.size() == problem.parameter_count() && std::isfinite(last.final_cost)) {
      solve.joints = problem.Joints(last.parameters.data());
    }
  };
  if (spec.loss.kind != RobustLoss::Kind::kNone) {
    stage.loss = RobustLoss{};
    run(stage, "least_squares");
    if (!solve.joints.empty()) stage.start = solve.joints;
    stage.loss = spec.loss;
    run(stage, "robust");
  } else {
    run(stage, "least_squares");
  }
  if (!spec.with_constraints || solve.joints.empty()) return solve;
  // A result that meets the constraints is a local optimum of the constrained problem too;
  // otherwise the constrained problem is solved from the spec's start.
  WholeMechanismSpec check = spec;
  check.bounded = false;
  check.start = solve.joints;
  const WholeMechanismProblem constrained(mechanism, check);
  if (ConstraintViolation(constrained, constrained.start()) <= 1e-6) return solve;
  run(spec, "constrained");
  return solve;
}

std::vector<std::vector<Vec3>> RandomStarts(const Mechanism& mechanism, int count,
                                            std::uint64_t seed, const NewtonOptions& newton) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<std::vector<Vec3>> starts;
  for (int k = 0; k < count; ++k) {
    for (int draw = 0; draw < 100; ++draw) {
      std::vector<Vec3> joints;
      for (const ChassisJointInfo& j : mechanism.chassis_joints()) {
        const bool bounded = j.envelope.IsBounded();
        const double half = limits::kDefaultEnvelopeHalfWidthMm;
        const Vec3 low = bounded ? j.envelope.min : Vec3(j.position.array() - half);
        const Vec3 high = bounded ? j.envelope.max : Vec3(j.position.array() + half);
        Vec3 p;
        for (int axis = 0; axis < 3; ++axis) {
          p(axis) = low(axis) + (high(axis) - low(axis)) * unit(rng);
        }
        joints.push_back(p);
      }
      try {
        const Mechanism candidate(WithChassisJoints(mechanism, joints));
        SweepData sweep(TravelGrid::FromRange(candidate.description().travel));
        RunSweep(candidate, newton, sweep);
        if (!sweep.complete()) continue;
      } catch (const InputError&) {
        continue;  // coincident joints, a zero-length link, ...
      }
      starts.push_back(std::move(joints));
      break;
    }
  }
  return starts;
}

}  // namespace suspopt
