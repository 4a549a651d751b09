#include "problems/simultaneous_mechanism_problem.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>

#include "core/common/error.h"
#include "core/kinematics/channel.h"
#include "core/kinematics/newton_sweep.h"
#include "core/kinematics/pose_sensitivity.h"
#include "core/kinematics/travel_grid.h"
#include "core/opt/dense_view.h"
#include "problems/whole_mechanism_solve.h"

namespace suspopt {

// The last joints this thread evaluated, as WholeMechanismProblem keeps them: the mechanism moved
// in place, and a sweep record whose poses are the unknowns' (for the criteria's curves).
struct SimultaneousMechanismProblem::Evaluation {
  std::uint64_t problem = 0;
  std::optional<Mechanism> design;
  std::optional<SweepData> sweep;
  std::vector<double> x;
  bool valid = false;
  std::vector<std::vector<double>> curves;
};

namespace {

// Refuses what the simultaneous formulation cannot take (InputError).
void CheckSimultaneous(const Mechanism& mechanism, const WholeMechanismSpec& s,
                       double tolerance_mm) {
  if (s.with_constraints) {
    throw InputError("the simultaneous formulation takes no constraints (the nested one does)");
  }
  if (s.loss.kind != RobustLoss::Kind::kNone) {
    throw InputError("the simultaneous formulation takes no robust loss (the nested one does)");
  }
  if (!(tolerance_mm > 0.0) || !std::isfinite(tolerance_mm)) {
    throw InputError("the position equations' tolerance must be a positive number of mm");
  }
  const std::vector<const Channel*> channels = TargetChannels(s.targets);
  for (std::size_t c = 0; c < channels.size(); ++c) {
    if (channels[c]->kind != Channel::Kind::kValue) {
      throw InputError("criterion " + std::string(s.targets[c].criterion.name) + " reads " +
                       channels[c]->name + ", a derivative of the motion: the simultaneous " +
                       "formulation has the poses, not their derivatives, as unknowns");
    }
  }
  try {
    ChannelGradients(mechanism, channels, mechanism.design_pose());
  } catch (const std::logic_error& e) {
    throw InputError(std::string("the simultaneous formulation cannot take these targets: ") +
                     e.what());
  }
}

}  // namespace

SimultaneousMechanismProblem::SimultaneousMechanismProblem(const Mechanism& mechanism,
                                                           WholeMechanismSpec spec,
                                                           double constraint_tolerance_mm,
                                                           const Eigen::VectorXd& start)
    : nested_(mechanism, std::move(spec)),
      tolerance_(constraint_tolerance_mm),
      top_mount_(TopMountJoint(mechanism)),
      id_(NewProblemId()) {
  CheckSimultaneous(mechanism, nested_.spec(), tolerance_);
  BuildPattern(mechanism, PlaceStart(mechanism, start));
}

std::size_t SimultaneousMechanismProblem::PlaceStart(const Mechanism& mechanism,
                                                     const Eigen::VectorXd& start) {
  const Eigen::VectorXd joints_start = nested_.start();
  const Mechanism start_design(nested_.DescriptionAt(joints_start.data()));
  SweepData sweep(TravelGrid::FromRange(mechanism.description().travel));
  RunSweep(start_design, nested_.spec().newton, sweep);
  if (!sweep.complete()) {
    throw InputError(mechanism.name() +
                     ": the start cannot assemble over its travel: " + sweep.Describe());
  }
  const std::size_t n = sweep.grid.size(), design = sweep.grid.design_index;
  const int p = nested_.parameter_count();
  joint_columns_.assign(mechanism.chassis_joints().size(), {});
  for (int k = 0; k < p; ++k) {
    joint_columns_[static_cast<std::size_t>(
                       nested_.coordinates()[static_cast<std::size_t>(k)].joint)]
        .push_back(k);
  }
  start_.resize(p + kUnknowns * static_cast<Eigen::Index>(n - 1));
  start_.head(p) = joints_start;
  slot_.assign(n, 0);
  std::size_t next = static_cast<std::size_t>(p);
  for (std::size_t i = 0; i < n; ++i) {
    if (i == design) continue;
    slot_[i] = next;
    const CarrierPose& pose = sweep.poses[i];
    start_.segment<kUnknowns>(static_cast<Eigen::Index>(next)) << pose.g, pose.gs.x(), pose.gs.y(),
        pose.gd;
    next += kUnknowns;
  }
  if (start.size() != 0) {
    if (start.size() != start_.size() || !start.allFinite()) {
      throw InputError("the simultaneous problem's start has " + std::to_string(start.size()) +
                       " values where it needs " + std::to_string(start_.size()) + " finite ones");
    }
    start_ = start;
  }
  return design;
}

void SimultaneousMechanismProblem::BuildPattern(const Mechanism& mechanism, std::size_t design) {
  const std::size_t n = slot_.size();
  const std::size_t target_count = nested_.spec().targets.size();
  // Row by row, columns ascending: a row's joint columns all precede its pose columns.
  pattern_.col_count = static_cast<int>(start_.size());
  const auto add_row = [&](const std::vector<int>* joints, std::size_t slot) {
    if (joints != nullptr) {
      for (const int col : *joints) {
        pattern_.rows.push_back(pattern_.row_count);
        pattern_.cols.push_back(col);
      }
    }
    for (int u = 0; slot != 0 && u < kUnknowns; ++u) {
      pattern_.rows.push_back(pattern_.row_count);
      pattern_.cols.push_back(static_cast<int>(slot) + u);
    }
    ++pattern_.row_count;
  };
  const std::vector<int>* mount =
      top_mount_ >= 0 ? &joint_columns_[static_cast<std::size_t>(top_mount_)] : nullptr;
  for (std::size_t i = 0; i < n; ++i) {
    if (i != design) {
      for (int k = 0; k < kUnknowns; ++k) {
        const int constraint = k - 3;  // rows 0-2: the carrier's own distances
        add_row(
            constraint < 0
                ? nullptr
                : &joint_columns_[static_cast<std::size_t>(
                      mechanism.constraints()[static_cast<std::size_t>(constraint)].chassis_joint)],
            slot_[i]);
      }
    }
    for (std::size_t c = 0; c < target_count; ++c) add_row(mount, slot_[i]);
  }
}

int SimultaneousMechanismProblem::parameter_count() const { return pattern_.col_count; }

const SimultaneousMechanismProblem::Evaluation* SimultaneousMechanismProblem::Evaluate(
    const double* x) const {
  thread_local Evaluation last;
  const std::size_t count = static_cast<std::size_t>(parameter_count());
  if (last.problem == id_ && std::equal(x, x + count, last.x.begin(), last.x.end())) {
    return last.valid ? &last : nullptr;
  }
  if (last.problem != id_) {
    last.problem = 0;
    last.design.emplace(nested_.mechanism());
    last.sweep.emplace(TravelGrid::FromRange(nested_.mechanism().description().travel));
    last.problem = id_;
  }
  last.x.assign(x, x + count);
  last.valid = false;
  if (!std::all_of(x, x + count, [](double v) { return std::isfinite(v); })) return nullptr;
  try {
    last.design->SetChassisJoints(nested_.Joints(x));
  } catch (const InputError&) {
    return nullptr;
  }
  SweepData& sweep = *last.sweep;
  const std::size_t n = sweep.grid.size();
  const double z0 = last.design->design_pose().gs.z();
  for (std::size_t i = 0; i < n; ++i) {
    if (i == sweep.grid.design_index) {
      sweep.poses[i] = last.design->design_pose();
    } else {
      const UnknownVector u = Eigen::Map<const UnknownVector>(x + slot_[i]);
      sweep.poses[i] = PoseOfUnknowns(u, z0 + sweep.grid.travel[i]);
    }
  }
  sweep.first_solved = 0;
  sweep.last_solved = n - 1;
  sweep.design_solved = true;
  last.curves = CriterionCurvesOf(*last.design, sweep, nested_.targets());
  last.valid = true;
  return &last;
}

bool SimultaneousMechanismProblem::SparseResiduals(const double* x, double* residuals,
                                                   double* values) const {
  const Evaluation* e = Evaluate(x);
  if (e == nullptr) return false;
  const Mechanism& m = *e->design;
  const SweepData& sweep = *e->sweep;
  const std::vector<CriterionTarget>& targets = nested_.targets();
  const std::vector<WholeMechanismProblem::Coordinate>& layout = nested_.coordinates();
  const std::size_t design = sweep.grid.design_index;
  std::vector<const Channel*> channels;
  Eigen::Matrix<double, Eigen::Dynamic, 3> mount_at_design;
  if (values != nullptr) {
    channels = TargetChannels(targets);
    if (top_mount_ >= 0) mount_at_design = TopMountAtDesign(m, targets);
  }
  double* r = residuals;
  double* v = values;
  for (std::size_t i = 0; i < sweep.grid.size(); ++i) {
    const CarrierPose& pose = sweep.poses[i];
    if (i != design) {
      ConstraintResidual f;
      ConstraintJacobian f_pose;
      EvaluateConstraintEquations(m, pose, &f, values != nullptr ? &f_pose : nullptr);
      for (int k = 0; k < kUnknowns; ++k) *r++ = f(k) / tolerance_;
      if (values != nullptr) {
        const Eigen::Matrix<double, kUnknowns, Eigen::Dynamic> f_joints =
            ConstraintJointDerivatives(m, pose);
        const UnknownJacobian f_unknowns = UnknownColumns(f_pose);
        for (int k = 0; k < kUnknowns; ++k) {
          if (k >= 3) {
            const int joint = m.constraints()[static_cast<std::size_t>(k - 3)].chassis_joint;
            for (const int col : joint_columns_[static_cast<std::size_t>(joint)]) {
              const int axis = layout[static_cast<std::size_t>(col)].axis;
              *v++ = f_joints(k, 3 * joint + axis) / tolerance_;
            }
          }
          for (int u = 0; u < kUnknowns; ++u) *v++ = f_unknowns(k, u) / tolerance_;
        }
      }
    }
    Eigen::Matrix<double, Eigen::Dynamic, 12> gradients;
    if (values != nullptr) gradients = ChannelGradients(m, channels, pose);
    for (std::size_t c = 0; c < targets.size(); ++c) {
      const CriterionTarget& t = targets[c];
      const double scale = t.weight / t.criterion.tolerance;
      *r++ = scale * (e->curves[c][i] - t.target[i]);
      if (values == nullptr) continue;
      const auto row = static_cast<Eigen::Index>(c);
      if (top_mount_ >= 0) {
        for (const int col : joint_columns_[static_cast<std::size_t>(top_mount_)]) {
          const int axis = layout[static_cast<std::size_t>(col)].axis;
          *v++ = scale * (gradients(row, 9 + axis) - mount_at_design(row, axis));
        }
      }
      if (i == design) continue;
      for (int u = 0; u < 9; ++u) {
        if (u != kDriverColumn) *v++ = scale * gradients(row, u);
      }
    }
  }
  return true;
}

bool SimultaneousMechanismProblem::Residuals(const double* x, double* residuals,
                                             double* jacobian) const {
  if (jacobian == nullptr) return SparseResiduals(x, residuals, nullptr);
  thread_local std::vector<double> values;
  values.resize(pattern_.nonzeros());
  if (!SparseResiduals(x, residuals, values.data())) return false;
  const std::size_t cols = static_cast<std::size_t>(pattern_.col_count);
  std::fill(jacobian, jacobian + static_cast<std::size_t>(pattern_.row_count) * cols, 0.0);
  for (std::size_t k = 0; k < values.size(); ++k) {
    jacobian[static_cast<std::size_t>(pattern_.rows[k]) * cols +
             static_cast<std::size_t>(pattern_.cols[k])] = values[k];
  }
  return true;
}

Eigen::VectorXd SimultaneousMechanismProblem::lower_bounds() const {
  Eigen::VectorXd lower =
      Eigen::VectorXd::Constant(parameter_count(), -std::numeric_limits<double>::infinity());
  lower.head(nested_.parameter_count()) = nested_.lower_bounds();
  return lower;
}

Eigen::VectorXd SimultaneousMechanismProblem::upper_bounds() const {
  Eigen::VectorXd upper =
      Eigen::VectorXd::Constant(parameter_count(), std::numeric_limits<double>::infinity());
  upper.head(nested_.parameter_count()) = nested_.upper_bounds();
  return upper;
}

double SimultaneousMechanismProblem::MaxPositionError(const double* x) const {
  const Evaluation* e = Evaluate(x);
  if (e == nullptr) return std::numeric_limits<double>::infinity();
  double largest = 0.0;
  for (std::size_t i = 0; i < e->sweep->grid.size(); ++i) {
    if (i == e->sweep->grid.design_index) continue;
    ConstraintResidual f;
    EvaluateConstraintEquations(*e->design, e->sweep->poses[i], &f, nullptr);
    largest = std::max(largest, f.cwiseAbs().maxCoeff());
  }
  return largest;
}

WholeMechanismSolve SolveSimultaneous(const Mechanism& mechanism, const WholeMechanismSpec& spec,
                                      const Solver& solver,
                                      const SimultaneousSolveOptions& options) {
  WholeMechanismSolve solve;
  Eigen::VectorXd x;
  for (const double tolerance : options.tolerances_mm) {
    auto problem =
        std::make_shared<const SimultaneousMechanismProblem>(mechanism, spec, tolerance, x);
    solve.stages.push_back(options.dense ? solver.Solve(DenseView(problem))
                                         : solver.Solve(*problem));
    char name[64];
    std::snprintf(name, sizeof name, "position_tolerance_%.0e_mm", tolerance);
    solve.stage_names.emplace_back(name);
    const SolverSummary& last = solve.stages.back();
    solve.joints.clear();
    if (last.parameters.size() != problem->parameter_count() || !last.parameters.allFinite() ||
        !std::isfinite(last.final_cost)) {
      break;
    }
    x = last.parameters;
    solve.joints = problem->nested().Joints(x.data());
  }
  return solve;
}

}  // namespace suspopt
