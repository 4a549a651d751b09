#include "core/kinematics/newton_sweep.h"

#include <Eigen/LU>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "core/kinematics/body_motion.h"
#include "core/kinematics/constraint_equations.h"

namespace suspopt {
namespace {

// The pose derivatives at a converged pose from one factorisation of the exact ∂F/∂x there.
// (Measured: a fresh 8 × 8 factorisation and three plain solves cost less than refining the
// solves of Newton's older factorisation, which take two solves each.)
PoseDerivatives DerivativesFrom(const Mechanism& mechanism, const CarrierPose& pose,
                                const DriverValues& inputs, const ConstraintJacobian& jacobian) {
  const Eigen::PartialPivLU<UnknownJacobian> lu(UnknownColumns(jacobian));
  PoseDerivatives d;
  d.velocity = PoseOfUnknowns(lu.solve(-jacobian.col(kDriverColumn)), 1.0);
  d.acceleration =
      PoseOfUnknowns(lu.solve(-ConstraintCurvature(mechanism, pose, d.velocity, inputs)), 0.0);
  const int drivers = static_cast<int>(mechanism.drivers().size());
  for (int k = 0; k < drivers; ++k) {
    d.driver_velocity[static_cast<std::size_t>(k)] =
        PoseOfUnknowns(lu.solve(-DriverColumn(mechanism, pose, inputs, k)), 0.0);
  }
  return d;
}

void ApplyStep(const UnknownVector& step, CarrierPose* pose) {
  pose->g += step.segment<3>(0);
  pose->gs.x() += step(3);
  pose->gs.y() += step(4);
  pose->gd += step.segment<3>(5);
}

// The dot product of a path's steps a → b and c → d in its inputs (the travel and the drivers).
double PathStepDot(const SweepData& data, std::size_t a, std::size_t b, std::size_t c,
                   std::size_t d) {
  double dot =
      (data.path_travel[b] - data.path_travel[a]) * (data.path_travel[d] - data.path_travel[c]);
  const DriverValues &ua = data.path_inputs[a], &ub = data.path_inputs[b];
  const DriverValues &uc = data.path_inputs[c], &ud = data.path_inputs[d];
  for (int i = 0; i < ub.size(); ++i) dot += (ub[i] - ua[i]) * (ud[i] - uc[i]);
  return dot;
}

// Lagrange extrapolation of the poses already solved in this direction (design included) to
// position k, with as many nodes as the predictor's order allows. A path need not move one way
// (a table can go out and back): its nodes are those of the run that leads to k, the same way.
CarrierPose Predict(const SweepData& data, Predictor predictor, std::size_t k, int direction) {
  const int wanted = 1 + static_cast<int>(predictor);
  const auto step = static_cast<long>(direction);
  const auto design = static_cast<long>(data.grid.design_index);
  const std::size_t prev = static_cast<std::size_t>(static_cast<long>(k) - step);
  std::size_t nodes[4];
  int count = 0;
  for (long i = static_cast<long>(prev); count < wanted; i -= step) {
    const auto node = static_cast<std::size_t>(i);
    if (count > 0 && data.input == SweepInput::kPath &&
        !(PathStepDot(data, node, nodes[count - 1], prev, k) > 0.0)) {
      break;
    }
    nodes[count++] = node;
    if (i == design) break;
  }
  const double t = data.grid.travel[k];
  CarrierPose guess{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  for (int a = 0; a < count; ++a) {
    double weight = 1.0;
    const double ta = data.grid.travel[nodes[a]];
    for (int b = 0; b < count; ++b) {
      if (b != a) weight *= (t - data.grid.travel[nodes[b]]) / (ta - data.grid.travel[nodes[b]]);
    }
    const CarrierPose& p = data.poses[nodes[a]];
    guess.g += weight * p.g;
    guess.gs += weight * p.gs;
    guess.gd += weight * p.gd;
  }
  return guess;
}

constexpr std::array<std::pair<Predictor, const char*>, 4> kPredictorNames = {{
    {Predictor::kPrevious, "previous"},
    {Predictor::kSecant, "secant"},
    {Predictor::kQuadratic, "quadratic"},
    {Predictor::kCubic, "cubic"},
}};

}  // namespace

std::string ToString(Predictor predictor) {
  for (const auto& [value, name] : kPredictorNames) {
    if (value == predictor) return name;
  }
  return "unknown";
}

std::optional<Predictor> ParsePredictor(const std::string& name) {
  for (const auto& [value, known] : kPredictorNames) {
    if (name == known) return value;
  }
  return std::nullopt;
}

std::vector<std::string> PredictorNames() {
  std::vector<std::string> names;
  for (const auto& [value, name] : kPredictorNames) names.emplace_back(name);
  return names;
}

std::string ToString(PositionStatus status) {
  switch (status) {
    case PositionStatus::kConverged:
      return "converged";
    case PositionStatus::kMaxIterations:
      return "Newton did not converge (the mechanism cannot assemble there)";
    case PositionStatus::kSingularJacobian:
      return "singular Jacobian (toggle or lock-up position)";
    case PositionStatus::kStepTooLarge:
      return "Newton diverged (update larger than the limit)";
    case PositionStatus::kNonFinite:
      return "a residual became NaN or infinite";
    case PositionStatus::kBranchChange:
      return "the Jacobian changed sign: a toggle position was passed";
    case PositionStatus::kRockerDeadPoint:
      return "a rocker's rod fell in line with its arm (a dead point): the rocker cannot follow";
  }
  return "unknown";
}

PositionSolution SolvePosition(const Mechanism& mechanism, double z_gs,
                               const NewtonOptions& options, CarrierPose* pose,
                               PoseDerivatives* derivatives, const DriverValues& inputs) {
  PositionSolution solution;
  pose->gs.z() = z_gs;
  ConstraintResidual residual;
  ConstraintJacobian jacobian;
  Eigen::PartialPivLU<UnknownJacobian> lu;
  double last_step = std::numeric_limits<double>::infinity();
  for (int iteration = 0;; ++iteration) {
    const bool refactor = last_step > options.refactor_above_mm;
    // After an update below the tolerance this is most likely the converged evaluation: with
    // derivatives wanted, take the exact Jacobian now rather than evaluate again.
    const bool final_jacobian = derivatives != nullptr && last_step <= options.tolerance_mm;
    EvaluateConstraintEquations(mechanism, *pose, &residual,
                                refactor || final_jacobian ? &jacobian : nullptr, inputs);
    solution.iterations = iteration;
    solution.max_residual_mm = residual.cwiseAbs().maxCoeff();
    if (!std::isfinite(solution.max_residual_mm)) {
      solution.status = PositionStatus::kNonFinite;
      return solution;
    }
    if (solution.max_residual_mm <= options.tolerance_mm && last_step <= options.tolerance_mm) {
      solution.status = PositionStatus::kConverged;
      if (derivatives != nullptr) {
        if (!final_jacobian)
          EvaluateConstraintEquations(mechanism, *pose, &residual, &jacobian, inputs);
        *derivatives = DerivativesFrom(mechanism, *pose, inputs, jacobian);
      }
      return solution;
    }
    if (iteration == options.max_iterations) {
      solution.status = PositionStatus::kMaxIterations;
      return solution;
    }
    if (refactor) {
      lu.compute(UnknownColumns(jacobian));
      ++solution.factorizations;
      const auto pivots = lu.matrixLU().diagonal().cwiseAbs();
      solution.pivot_ratio = pivots.minCoeff() / pivots.maxCoeff();
      const double determinant = lu.determinant();
      solution.determinant_sign = determinant > 0.0 ? 1 : (determinant < 0.0 ? -1 : 0);
      if (!(solution.pivot_ratio > options.singular_pivot_ratio)) {
        solution.status = PositionStatus::kSingularJacobian;
        return solution;
      }
    }
    const UnknownVector step = lu.solve(-residual);
    last_step = step.cwiseAbs().maxCoeff();
    solution.last_step_mm = last_step;
    if (!(last_step <= options.max_step_mm)) {
      solution.status = PositionStatus::kStepTooLarge;
      return solution;
    }
    ApplyStep(step, pose);
  }
}

CarrierPose PoseVelocity(const Mechanism& mechanism, const CarrierPose& pose,
                         const DriverValues& inputs) {
  ConstraintResidual residual;
  ConstraintJacobian jacobian;
  EvaluateConstraintEquations(mechanism, pose, &residual, &jacobian, inputs);
  const UnknownVector dx = Eigen::PartialPivLU<UnknownJacobian>(UnknownColumns(jacobian))
                               .solve(-jacobian.col(kDriverColumn));
  return PoseOfUnknowns(dx, 1.0);
}

PoseDerivatives ComputePoseDerivatives(const Mechanism& mechanism, const CarrierPose& pose,
                                       const DriverValues& inputs) {
  ConstraintResidual residual;
  ConstraintJacobian jacobian;
  EvaluateConstraintEquations(mechanism, pose, &residual, &jacobian, inputs);
  return DerivativesFrom(mechanism, pose, inputs, jacobian);
}

SweepData::SweepData(TravelGrid travel_grid, bool velocities_wanted)
    : grid(std::move(travel_grid)),
      with_velocities(velocities_wanted),
      poses(grid.size()),
      derivatives(velocities_wanted ? grid.size() : 0),
      iterations(grid.size(), 0),
      factorizations(grid.size(), 0),
      max_residual_mm(grid.size(), 0.0),
      first_solved(grid.design_index),
      last_solved(grid.design_index) {}

std::string SweepEnd::Failure() const {
  std::ostringstream out;
  out << ToString(failure.status);
  if (failure.status == PositionStatus::kRockerDeadPoint) {
    out << " (rockers[" << failure.rocker << "] of the file)";
  } else {
    out << " (residual " << failure.max_residual_mm << " mm after " << failure.iterations
        << " iterations, pivot ratio " << failure.pivot_ratio << ")";
  }
  return out.str();
}

std::string SweepData::Describe() const {
  std::ostringstream out;
  // A path's parameter has no unit of its own: its positions are named by number and inputs.
  const auto at = [&](std::size_t i) {
    std::ostringstream p;
    p << "travel " << path_travel[i] + 0.0 << " mm";
    for (int d = 0; d < path_inputs[i].size(); ++d) {
      p << ", input " << path_inputs[i][d] + 0.0 << " mm";
    }
    return p.str();
  };
  if (input == SweepInput::kPath) {
    out << "reached positions " << first_solved + 1 << " to " << last_solved + 1 << " of "
        << grid.size() << " (" << at(first_solved) << " to " << at(last_solved) << ")";
  } else {
    out << "reached " << (input == SweepInput::kTravel ? "travel " : "rack ")
        << grid.travel[first_solved] << " to " << grid.travel[last_solved] << " mm of "
        << grid.travel.front() << " to " << grid.travel.back() << " mm";
  }
  for (const auto* end : {&rebound, &bump}) {
    if (end->complete) continue;
    if (input == SweepInput::kPath) {
      out << "; at position " << end->failed_index + 1 << " (" << at(end->failed_index) << ")";
    } else {
      out << "; at " << end->failed_travel_mm << " mm";
    }
    out << ": " << end->Failure();
  }
  return out.str();
}

void RunSweep(const Mechanism& mechanism, const NewtonOptions& options, SweepData& data) {
  const std::size_t design = data.grid.design_index;
  const double z0 = mechanism.design_pose().gs.z();
  const bool driver_sweep = data.input == SweepInput::kDriver;
  if (data.input == SweepInput::kPath && (data.path_travel.size() != data.grid.size() ||
                                          data.path_inputs.size() != data.grid.size())) {
    throw std::invalid_argument(
        "RunSweep: a path sweep needs one travel and one input per position");
  }
  data.bump = SweepEnd{};
  data.rebound = SweepEnd{};
  data.first_solved = data.last_solved = design;
  // Solves position k from `guess` at the inputs of the grid: the carrier, then its rockers.
  const auto solve = [&](std::size_t k, CarrierPose* guess, PoseDerivatives* derivatives) {
    PositionSolution solution = SolvePosition(mechanism, z0 + data.TravelAt(k), options, guess,
                                              derivatives, data.InputsAt(k));
    if (solution.status == PositionStatus::kConverged && !mechanism.rockers().empty()) {
      solution.rocker = RockerAtDeadPoint(mechanism, *guess);
      if (solution.rocker >= 0) solution.status = PositionStatus::kRockerDeadPoint;
    }
    return solution;
  };

  // eq. 24: the design position as first guess
  CarrierPose pose = data.start.value_or(mechanism.design_pose());
  const PositionSolution at_design =
      solve(design, &pose, data.with_velocities ? &data.derivatives[design] : nullptr);
  data.poses[design] = pose;
  data.iterations[design] = at_design.iterations;
  data.factorizations[design] = at_design.factorizations;
  data.max_residual_mm[design] = at_design.max_residual_mm;
  data.design_solved = at_design.status == PositionStatus::kConverged;
  if (!data.design_solved) {
    for (SweepEnd* end : {&data.bump, &data.rebound}) {
      *end = {false, 0.0, 0.0, design, at_design};
    }
    return;
  }

  auto sweep_direction = [&](int direction, SweepEnd& end, std::size_t& reached) {
    end = SweepEnd{};
    int previous_sign = at_design.determinant_sign;
    const auto last = static_cast<long>(direction > 0 ? data.grid.size() - 1 : 0);
    for (long i = static_cast<long>(design) + direction; direction > 0 ? i <= last : i >= last;
         i += direction) {
      const auto k = static_cast<std::size_t>(i);
      const std::size_t prev = k - static_cast<std::size_t>(direction);
      CarrierPose guess = data.path_guesses.size() == data.grid.size()
                              ? data.path_guesses[k]
                              : Predict(data, options.predictor, k, direction);
      // The predictor extrapolates Z_Gs too; a rack sweep holds it.
      if (driver_sweep) guess.gs.z() = z0 + data.travel_mm;
      PoseDerivatives derivatives;
      PositionSolution solution = solve(k, &guess, data.with_velocities ? &derivatives : nullptr);
      if (solution.status == PositionStatus::kConverged && solution.determinant_sign != 0 &&
          solution.determinant_sign != previous_sign) {
        solution.status = PositionStatus::kBranchChange;
      }
      if (solution.status != PositionStatus::kConverged) {
        end = {false, data.grid.travel[prev], data.grid.travel[k], k, solution};
        return;
      }
      previous_sign = solution.determinant_sign;
      data.poses[k] = guess;
      if (data.with_velocities) data.derivatives[k] = derivatives;
      data.iterations[k] = solution.iterations;
      data.factorizations[k] = solution.factorizations;
      data.max_residual_mm[k] = solution.max_residual_mm;
      reached = k;
    }
    end.last_good_travel_mm = data.grid.travel[reached];
  };
  sweep_direction(+1, data.bump, data.last_solved);
  sweep_direction(-1, data.rebound, data.first_solved);
}
}  // namespace suspopt
