#include "problems/whole_mechanism_problem.h"

#include <cmath>
#include <limits>
#include <string>

#include "core/channel.h"
#include "core/error.h"
#include "core/pose_sensitivity.h"

namespace suspopt {
namespace {

// The criteria's curves over the solved part of `sweep` (all of it when complete).
std::vector<std::vector<double>> CurvesOf(const Mechanism& mechanism, const SweepData& sweep,
                                          const std::vector<CriterionTarget>& targets) {
  std::vector<Channel> channels;
  for (const CriterionTarget& t : targets) channels.push_back(*FindChannel(t.criterion.channel));
  const ChannelTable table = ComputeChannelTable(mechanism, sweep, channels);
  std::vector<std::vector<double>> curves;
  for (const CriterionTarget& t : targets) {
    curves.push_back(
        CriterionCurve(t.criterion, table, sweep.grid.design_index - sweep.first_solved));
  }
  return curves;
}

}  // namespace

namespace {

// q × the initial variation of each criterion.
std::vector<CriterionTarget> ScaledTargets(const Mechanism& mechanism,
                                           const std::vector<std::pair<Criterion, double>>& scales,
                                           const NewtonOptions& newton) {
  SweepData sweep(TravelGrid::FromRange(mechanism.description().travel));
  RunSweep(mechanism, newton, sweep);
  if (!sweep.complete()) {
    throw InputError(mechanism.name() + ": the initial mechanism cannot be analysed over its " +
                     "travel: " + sweep.Describe());
  }
  std::vector<CriterionTarget> targets;
  for (const auto& [criterion, q] : scales) {
    const Channel* channel = FindChannel(criterion.channel);
    if (const std::string why = WhyNotApplicable(mechanism, *channel); !why.empty()) {
      throw InputError(mechanism.name() + ": criterion " + std::string(criterion.name) + ": " + why,
                       "synthesis.scale." + std::string(criterion.name));
    }
    targets.push_back({criterion, {}, 1.0});
  }
  const std::vector<std::vector<double>> curves = CurvesOf(mechanism, sweep, targets);
  for (std::size_t c = 0; c < targets.size(); ++c) {
    for (const double v : curves[c]) targets[c].target.push_back(scales[c].second * v);
  }
  return targets;
}

}  // namespace

std::vector<CriterionTarget> TargetsFromScale(const Mechanism& mechanism,
                                              const ScaleCoefficients& q,
                                              const NewtonOptions& newton) {
  std::vector<std::pair<Criterion, double>> scales;
  for (const Criterion& c : PaperCriteria()) scales.emplace_back(c, q.Of(c.name));
  if (!q.steering.empty()) scales.emplace_back(*FindCriterion(q.steering), q.q_steering);
  return ScaledTargets(mechanism, scales, newton);
}

std::vector<CriterionTarget> TargetsFromSynthesis(const Mechanism& mechanism,
                                                  const SynthesisDescription& synthesis,
                                                  const NewtonOptions& newton) {
  std::vector<std::pair<Criterion, double>> scales = {
      {*FindCriterion("track"), synthesis.q_track},
      {*FindCriterion("wheelbase"), synthesis.q_wheelbase},
      {*FindCriterion("toe"), synthesis.q_toe},
      {*FindCriterion("camber"), synthesis.q_camber}};
  for (const auto& [name, q] : synthesis.steering_scales) {
    scales.emplace_back(*FindCriterion(name), q);
  }
  return ScaledTargets(mechanism, scales, newton);
}

WholeMechanismProblem::WholeMechanismProblem(const Mechanism& mechanism, WholeMechanismSpec spec)
    : mechanism_(mechanism), spec_(std::move(spec)) {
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

bool WholeMechanismProblem::Residuals(const double* x, double* residuals, double* jacobian) const {
  for (int k = 0; k < parameter_count(); ++k) {
    if (!std::isfinite(x[k])) return false;
  }
  std::optional<Mechanism> design;
  try {
    design.emplace(DescriptionAt(x));
  } catch (const InputError&) {
    return false;  // not a valid mechanism (coincident joints, zero-length links, ...)
  }
  const Mechanism& m = *design;
  SweepData sweep(TravelGrid::FromRange(m.description().travel));
  RunSweep(m, spec_.newton, sweep);
  if (!sweep.complete()) return false;
  const std::vector<std::vector<double>> curves = CurvesOf(m, sweep, spec_.targets);
  const std::size_t n = grid_size_;
  for (std::size_t c = 0; c < spec_.targets.size(); ++c) {
    const CriterionTarget& t = spec_.targets[c];
    const double scale = t.weight / t.criterion.tolerance;
    for (std::size_t i = 0; i < n; ++i) {
      residuals[c * n + i] = scale * (curves[c][i] - t.target[i]);
    }
  }
  if (jacobian == nullptr) return true;

  // Row (c, i): scale_c ∂channel_c/∂pose · ∂pose/∂joints at position i, minus the design value's
  // derivative for a from_design criterion (the design pose does not move: zero).
  const int p = parameter_count();
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> j(
      jacobian, residual_count_, p);
  j.setZero();
  std::vector<const Channel*> channels;
  for (const CriterionTarget& t : spec_.targets)
    channels.push_back(FindChannel(t.criterion.channel));
  for (std::size_t i = 0; i < n; ++i) {
    const CarrierPose& pose = sweep.poses[i];
    const Eigen::Matrix<double, 9, Eigen::Dynamic> s = PoseSensitivities(m, pose);
    const Eigen::MatrixXd rows = PoseGradients(m, channels, pose) * s;  // targets × 3 joints
    for (std::size_t c = 0; c < spec_.targets.size(); ++c) {
      const double scale = spec_.targets[c].weight / spec_.targets[c].criterion.tolerance;
      for (int k = 0; k < p; ++k) {
        const Coordinate& coordinate = layout_[static_cast<std::size_t>(k)];
        j(static_cast<Eigen::Index>(c * n + i), k) =
            scale * rows(static_cast<Eigen::Index>(c), 3 * coordinate.joint + coordinate.axis);
      }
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

WeightedDeviation WeightedRmsDeviation(const Mechanism& mechanism,
                                       const std::vector<CriterionTarget>& targets,
                                       const NewtonOptions& newton) {
  SweepData sweep(TravelGrid::FromRange(mechanism.description().travel));
  RunSweep(mechanism, newton, sweep);
  if (!sweep.complete()) {
    throw InputError(mechanism.name() + ": cannot assemble over the travel: " + sweep.Describe());
  }
  const std::vector<std::vector<double>> curves = CurvesOf(mechanism, sweep, targets);
  WeightedDeviation result;
  double total = 0.0;
  std::size_t count = 0;
  for (std::size_t c = 0; c < targets.size(); ++c) {
    double sum = 0.0;
    for (std::size_t i = 0; i < curves[c].size(); ++i) {
      const double d = (curves[c][i] - targets[c].target.at(i)) / targets[c].criterion.tolerance;
      sum += d * d;
    }
    result.per_criterion.push_back(std::sqrt(sum / static_cast<double>(curves[c].size())));
    total += sum;
    count += curves[c].size();
  }
  result.total = std::sqrt(total / static_cast<double>(count));
  return result;
}

}  // namespace suspopt
