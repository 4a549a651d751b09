#include "problems/whole_mechanism_problem.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <variant>

#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/common/names.h"
#include "core/kinematics/channel.h"
#include "core/kinematics/pose_sensitivity.h"

namespace suspopt {

// The last design this thread evaluated, for the Jacobian that Ceres asks for at a point it has
// just evaluated (an accepted step: measured on the paper's case, 84 of its 85 Jacobians) and for
// the constraints Ipopt asks for at the point of the objective; each would repeat the design's
// sweep and curves. The design is the problem's mechanism, copied once per thread and problem and
// then moved in place (Mechanism::SetChassisJoints), with its sweep's workspace: an evaluation
// neither rebuilds a mechanism nor reallocates a sweep. Per thread, so that evaluations on
// several threads share nothing.
struct WholeMechanismProblem::Evaluation {
  std::uint64_t problem = 0;  // the problem whose design this is; 0: none
  std::optional<Mechanism> design;
  std::optional<SweepData> sweep;
  std::vector<double> x;                    // where it was evaluated
  bool solved = false;                      // whether the design at x assembles over the travel
  std::vector<std::vector<double>> curves;  // of the targets
  std::vector<std::vector<double>> variation_curves;  // of the ε-bounded criteria
};

namespace {

std::atomic<std::uint64_t> next_problem_id{1};

}  // namespace

std::uint64_t NewProblemId() { return next_problem_id++; }

int TopMountJoint(const Mechanism& mechanism) {
  for (std::size_t j = 0; j < mechanism.chassis_joints().size(); ++j) {
    const Link& link =
        mechanism.links()[static_cast<std::size_t>(mechanism.chassis_joints()[j].link)];
    if (link.kind->steering_role() == SteeringRole::kTopMount) return static_cast<int>(j);
  }
  return -1;
}

std::vector<const Channel*> TargetChannels(const std::vector<CriterionTarget>& targets) {
  std::vector<const Channel*> channels;
  for (const CriterionTarget& t : targets) channels.push_back(FindChannel(t.criterion.channel));
  return channels;
}

Eigen::Matrix<double, Eigen::Dynamic, 3> TopMountAtDesign(
    const Mechanism& mechanism, const std::vector<CriterionTarget>& targets) {
  Eigen::Matrix<double, Eigen::Dynamic, 3> at_design =
      ChannelGradients(mechanism, TargetChannels(targets), mechanism.design_pose()).rightCols<3>();
  for (std::size_t c = 0; c < targets.size(); ++c) {
    const CriterionTarget& t = targets[c];
    if (!t.criterion.from_design || t.absolute)
      at_design.row(static_cast<Eigen::Index>(c)).setZero();
  }
  return at_design;
}

WholeMechanismProblem::WholeMechanismProblem(const Mechanism& mechanism, WholeMechanismSpec spec)
    : mechanism_(mechanism), spec_(std::move(spec)), id_(NewProblemId()) {
  grid_size_ = TravelGrid::FromRange(mechanism.description().travel).size();
  for (const CriterionTarget& t : spec_.targets) {
    if (t.target.size() != grid_size_) {
      throw InputError("target curve of " + std::string(t.criterion.name) + " has " +
                       std::to_string(t.target.size()) + " values; the travel grid has " +
                       std::to_string(grid_size_) + " positions");
    }
    if (FindChannel(t.criterion.channel) == nullptr) {
      throw InputError("criterion " + std::string(t.criterion.name) + " reads no known channel");
    }
  }
  residual_count_ = static_cast<int>(spec_.targets.size() * grid_size_);
  const auto& joints = mechanism.chassis_joints();
  if (spec_.start.empty()) {
    for (const ChassisJointInfo& j : joints) spec_.start.push_back(j.position);
  }
  if (spec_.start.size() != joints.size()) {
    throw InputError("the start has " + std::to_string(spec_.start.size()) + " joints; the " +
                     "mechanism has " + std::to_string(joints.size()));
  }
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const Link& link = mechanism.links()[static_cast<std::size_t>(joints[j].link)];
    int dropped = -1;
    if (link.chassis.size() == 2) {
      (link.chassis[1].position - link.chassis[0].position).cwiseAbs().maxCoeff(&dropped);
    }
    if (spec_.bounded && joints[j].envelope.Violation(spec_.start[j]) > Box::kTolerance) {
      throw InputError("the start of " + joints[j].id + " lies outside its envelope");
    }
    for (int axis = 0; axis < 3; ++axis) {
      if (axis != dropped) layout_.push_back({static_cast<int>(j), axis});
    }
  }
  if (spec_.with_constraints) {
    constexpr double kInfinity = std::numeric_limits<double>::infinity();
    if (spec_.min_joint_distance_mm > 0.0) {
      for (std::size_t j = 0; j + 1 < joints.size(); ++j) {
        if (joints[j].link == joints[j + 1].link) {
          rows_.push_back({static_cast<int>(j), static_cast<int>(j + 1), Vec3::Zero(),
                           spec_.min_joint_distance_mm, kInfinity});
        }
      }
    }
    for (const auto& [criterion, epsilon] : spec_.max_variation) {
      if (FindChannel(criterion.channel) == nullptr || !(epsilon >= 0.0)) {
        throw InputError("maximum variation of " + std::string(criterion.name) +
                         ": needs a known criterion and a bound of 0 or more");
      }
      if (const std::string why = WhyNotApplicable(mechanism, *FindChannel(criterion.channel));
          !why.empty()) {
        throw InputError("maximum variation of " + std::string(criterion.name) + ": " + why);
      }
      // The variation from design, whatever the targets compare.
      variation_targets_.push_back({criterion, {}, 1.0, false});
    }
    if (spec_.min_link_length_mm > 0.0 || std::isfinite(spec_.max_link_length_mm)) {
      for (const PositionConstraint& c : mechanism.constraints()) {
        if (!std::holds_alternative<DistanceConstraint>(c.kind)) continue;  // links have lengths
        rows_.push_back(
            {c.chassis_joint, -1,
             mechanism.carrier_points()[static_cast<std::size_t>(c.carrier_point)].position,
             spec_.min_link_length_mm, spec_.max_link_length_mm});
      }
    }
  }
}

int WholeMechanismProblem::constraint_count() const {
  return static_cast<int>(rows_.size() + variation_targets_.size() * grid_size_);
}

Eigen::VectorXd WholeMechanismProblem::ConstraintBounds(bool upper) const {
  Eigen::VectorXd bounds(constraint_count());
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    bounds(static_cast<Eigen::Index>(r)) = upper ? rows_[r].upper : rows_[r].lower;
  }
  for (std::size_t c = 0; c < variation_targets_.size(); ++c) {
    const double epsilon = spec_.max_variation[c].second;
    bounds
        .segment(static_cast<Eigen::Index>(rows_.size() + c * grid_size_),
                 static_cast<Eigen::Index>(grid_size_))
        .setConstant(upper ? epsilon : -epsilon);
  }
  return bounds;
}

bool WholeMechanismProblem::Constraints(const double* x, double* values, double* jacobian) const {
  for (int k = 0; k < parameter_count(); ++k) {
    if (!std::isfinite(x[k])) return false;
  }
  const std::vector<Vec3> joints = Joints(x);
  const int n = parameter_count();
  if (!variation_targets_.empty()) {
    // The bounded criteria's variations at every position, after the distance rows.
    const Evaluation* evaluation = Evaluate(x);
    if (evaluation == nullptr) return false;
    double* out = values + rows_.size();
    for (const std::vector<double>& curve : evaluation->variation_curves)
      out = std::copy(curve.begin(), curve.end(), out);
    if (jacobian != nullptr) {
      const auto rows = static_cast<Eigen::Index>(variation_targets_.size() * grid_size_);
      Eigen::Map<RowMajorMatrix> j(jacobian + rows_.size() * static_cast<std::size_t>(n), rows, n);
      CurveJacobian(*evaluation->design, *evaluation->sweep, variation_targets_, j);
    }
  }
  if (jacobian != nullptr)
    std::fill(jacobian, jacobian + rows_.size() * static_cast<std::size_t>(n), 0.0);
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    const DistanceRow& row = rows_[r];
    const Vec3 other = row.second >= 0 ? joints[static_cast<std::size_t>(row.second)] : row.point;
    const Vec3 d = joints[static_cast<std::size_t>(row.first)] - other;
    const double length = d.norm();
    values[r] = length;
    if (jacobian == nullptr || length == 0.0) continue;
    const Vec3 unit = d / length;
    for (int k = 0; k < n; ++k) {
      const Coordinate& c = layout_[static_cast<std::size_t>(k)];
      double derivative = 0.0;
      if (c.joint == row.first) derivative += unit(c.axis);
      if (c.joint == row.second) derivative -= unit(c.axis);
      jacobian[r * static_cast<std::size_t>(n) + static_cast<std::size_t>(k)] = derivative;
    }
  }
  return true;
}

Eigen::VectorXd WholeMechanismProblem::start() const {
  Eigen::VectorXd x(parameter_count());
  for (std::size_t k = 0; k < layout_.size(); ++k) {
    x(static_cast<Eigen::Index>(k)) =
        spec_.start[static_cast<std::size_t>(layout_[k].joint)](layout_[k].axis);
  }
  return x;
}

std::vector<Vec3> WholeMechanismProblem::Joints(const double* x) const {
  std::vector<Vec3> joints = spec_.start;
  for (std::size_t k = 0; k < layout_.size(); ++k) {
    joints[static_cast<std::size_t>(layout_[k].joint)](layout_[k].axis) = x[k];
  }
  return joints;
}

MechanismDescription WholeMechanismProblem::DescriptionAt(const double* x) const {
  return WithChassisJoints(mechanism_, Joints(x));
}

const WholeMechanismProblem::Evaluation* WholeMechanismProblem::Evaluate(const double* x) const {
  thread_local Evaluation last;
  const std::size_t p = static_cast<std::size_t>(parameter_count());
  if (last.problem == id_ && last.x.size() == p && std::equal(x, x + p, last.x.begin())) {
    return last.solved ? &last : nullptr;
  }
  if (last.problem != id_) {
    last.problem = 0;
    last.design.emplace(mechanism_);
    last.sweep.emplace(TravelGrid::FromRange(mechanism_.description().travel));
    last.problem = id_;
  }
  last.x.assign(x, x + p);
  last.solved = false;
  for (std::size_t k = 0; k < p; ++k) {
    if (!std::isfinite(x[k])) return nullptr;
  }
  try {
    last.design->SetChassisJoints(Joints(x));
  } catch (const InputError&) {
    return nullptr;  // not a valid mechanism (coincident joints, zero-length links, ...)
  }
  RunSweep(*last.design, spec_.newton, *last.sweep);
  if (!last.sweep->complete()) return nullptr;
  last.curves = CriterionCurvesOf(*last.design, *last.sweep, spec_.targets);
  if (!variation_targets_.empty()) {
    last.variation_curves = CriterionCurvesOf(*last.design, *last.sweep, variation_targets_);
  }
  last.solved = true;
  return &last;
}

void WholeMechanismProblem::CurveJacobian(const Mechanism& m, const SweepData& sweep,
                                          const std::vector<CriterionTarget>& targets,
                                          Eigen::Ref<RowMajorMatrix> jacobian) const {
  // Row (c, i): ∂curve_c/∂pose · ∂pose/∂joints at position i, minus the design value's derivative
  // for a from_design criterion (the design pose does not move: only a direct dependence on a
  // joint, the strut's top mount below, remains).
  const std::size_t n = grid_size_;
  const int p = parameter_count();
  jacobian.setZero();
  const std::vector<const Channel*> channels = TargetChannels(targets);
  // A strut's top mount is a point of the steering axis: the steering criteria depend on it
  // directly too, at every position and (from_design criteria) at design.
  const int top_mount = TopMountJoint(m);
  Eigen::Matrix<double, Eigen::Dynamic, 3> top_at_design;
  if (top_mount >= 0) top_at_design = TopMountAtDesign(m, targets);
  for (std::size_t i = 0; i < n; ++i) {
    const CarrierPose& pose = sweep.poses[i];
    const Eigen::Matrix<double, Eigen::Dynamic, 12> gradients = ChannelGradients(m, channels, pose);
    // targets × 3 joints: the criteria's pose gradients times the pose sensitivities.
    Eigen::MatrixXd rows = PoseSensitivityProduct(m, pose, gradients.leftCols<9>());
    if (top_mount >= 0) {
      rows.middleCols<3>(3 * top_mount) += gradients.rightCols<3>() - top_at_design;
    }
    for (std::size_t c = 0; c < targets.size(); ++c) {
      for (int k = 0; k < p; ++k) {
        const Coordinate& coordinate = layout_[static_cast<std::size_t>(k)];
        jacobian(static_cast<Eigen::Index>(c * n + i), k) =
            rows(static_cast<Eigen::Index>(c), 3 * coordinate.joint + coordinate.axis);
      }
    }
  }
}

bool WholeMechanismProblem::Residuals(const double* x, double* residuals, double* jacobian) const {
  const Evaluation* evaluation = Evaluate(x);
  if (evaluation == nullptr) return false;
  const Mechanism& design = *evaluation->design;
  const SweepData& sweep = *evaluation->sweep;
  const std::vector<std::vector<double>>& curves = evaluation->curves;
  const std::size_t n = grid_size_;
  // The loss's chain-rule factor of every residual, for the Jacobian rows.
  std::vector<double> loss_derivative(static_cast<std::size_t>(residual_count_), 1.0);
  for (std::size_t c = 0; c < spec_.targets.size(); ++c) {
    const CriterionTarget& t = spec_.targets[c];
    const double scale = t.weight / t.criterion.tolerance;
    for (std::size_t i = 0; i < n; ++i) {
      residuals[c * n + i] =
          spec_.loss.Apply(scale * (curves[c][i] - t.target[i]), &loss_derivative[c * n + i]);
    }
  }
  if (jacobian == nullptr) return true;
  Eigen::Map<RowMajorMatrix> j(jacobian, residual_count_, parameter_count());
  CurveJacobian(design, sweep, spec_.targets, j);
  for (std::size_t c = 0; c < spec_.targets.size(); ++c) {
    const double scale = spec_.targets[c].weight / spec_.targets[c].criterion.tolerance;
    for (std::size_t i = 0; i < n; ++i) {
      j.row(static_cast<Eigen::Index>(c * n + i)) *= scale * loss_derivative[c * n + i];
    }
  }
  return true;
}

Eigen::VectorXd WholeMechanismProblem::lower_bounds() const {
  Eigen::VectorXd lower(parameter_count());
  for (std::size_t k = 0; k < layout_.size(); ++k) {
    const Box& box =
        mechanism_.chassis_joints()[static_cast<std::size_t>(layout_[k].joint)].envelope;
    lower(static_cast<Eigen::Index>(k)) =
        spec_.bounded ? box.min(layout_[k].axis) : -std::numeric_limits<double>::infinity();
  }
  return lower;
}

Eigen::VectorXd WholeMechanismProblem::upper_bounds() const {
  Eigen::VectorXd upper(parameter_count());
  for (std::size_t k = 0; k < layout_.size(); ++k) {
    const Box& box =
        mechanism_.chassis_joints()[static_cast<std::size_t>(layout_[k].joint)].envelope;
    upper(static_cast<Eigen::Index>(k)) =
        spec_.bounded ? box.max(layout_[k].axis) : std::numeric_limits<double>::infinity();
  }
  return upper;
}

}  // namespace suspopt
