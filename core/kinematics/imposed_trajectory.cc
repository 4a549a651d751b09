#include "core/kinematics/imposed_trajectory.h"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/common/error.h"
#include "core/kinematics/carrier_frame.h"
#include "core/kinematics/channel.h"
#include "core/kinematics/criterion.h"

namespace suspopt {

namespace {

// Turns each imposed pose about its spin axis (through G_s and G_d, which stay) until the steering
// criterion's channel has its imposed value: design + q · (initial − design).
void ImposeSteeringCriterion(const Mechanism& mechanism, const SweepData& initial,
                             const ScaleCoefficients& q, ImposedTrajectory& imposed) {
  const Criterion* criterion = FindCriterion(q.steering);
  // Only caster: the rotation about the (nearly lateral) spin axis turns the kingpin in side
  // view; kpi and the scrub radius follow the camber and the ball joints' carrier positions.
  if (criterion == nullptr || criterion->name != "caster") {
    throw InputError("the per-joint synthesis can impose caster as a steering criterion, not '" +
                         q.steering + "' (kpi and scrub_radius follow the camber)",
                     "synthesis.scale");
  }
  if (!FindSteeringBallJoints(mechanism).found()) {
    throw InputError("the steering criterion '" + q.steering +
                         "' needs a steering axis through two outer ball joints (two RS arms, or "
                         "a strut and one RS arm)",
                     "synthesis.scale." + q.steering);
  }
  const Channel& channel = *FindChannel(criterion->channel);
  const ChannelContext context{mechanism, ComputeWheelState(mechanism, mechanism.design_pose())};
  const auto value = [&](const CarrierPose& pose) {
    return channel.value(context, ComputeWheelState(mechanism, pose), channel.argument);
  };
  const double design = value(mechanism.design_pose());
  imposed.steering_criterion = q.steering;
  for (std::size_t i = 0; i < imposed.size(); ++i) {
    const double before = value(initial.poses[initial.first_solved + i]);
    const double target = design + q.q_steering * (before - design);
    imposed.steering.push_back(target - design);
    CarrierPose& pose = imposed.poses[i];
    const Vec3 axis = (pose.gd - pose.gs).normalized();
    const Vec3 arm = pose.g - pose.gs;
    const auto turned = [&](double angle) {
      return CarrierPose{pose.gs + Eigen::AngleAxisd(angle, axis) * arm, pose.gs, pose.gd};
    };
    double angle = 0.0;
    bool converged = false;
    for (int k = 0; k < 30 && !converged; ++k) {
      const CarrierPose p = turned(angle);
      const double f = value(p) - target;
      // d pose / d angle: G turns about the axis; G_s and G_d stay.
      const CarrierPose direction{axis.cross(p.g - p.gs), Vec3::Zero(), Vec3::Zero()};
      const double slope = DirectionalDerivative(mechanism, channel, p, direction);
      converged = std::abs(f) < 1e-12 * std::max(1.0, std::abs(target));
      if (!converged) angle -= f / slope;
      if (!std::isfinite(angle) || std::abs(angle) > 1.5) break;
    }
    if (!converged) {
      throw InputError("no rotation about the spin axis gives " + std::string(criterion->name) +
                           " its imposed value at travel " + std::to_string(imposed.travel[i]) +
                           " mm",
                       "synthesis.scale." + q.steering);
    }
    pose = turned(angle);
  }
}

}  // namespace

ImposedTrajectory ImposeTrajectory(const Mechanism& mechanism, const SweepData& initial,
                                   const KinematicCurves& curves, const ScaleCoefficients& q) {
  ImposedTrajectory imposed;
  const std::size_t n = curves.size();
  const CarrierPose& design = mechanism.design_pose();
  const WheelKinematics design_kinematics = ComputeWheelKinematics(mechanism, design);
  const double axis_length = mechanism.rigid_distances().gd_gs;
  // Sign of Y_Gd − Y_Gs, constant while the axis stays near lateral (validated at load).
  const double lateral_sign = (design.gd - design.gs).y() > 0.0 ? 1.0 : -1.0;
  const Vec3 up = FrameConvention::Up();
  imposed.travel = curves.travel;
  imposed.poses.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    imposed.dE.push_back(q.track * curves.dE[i]);
    imposed.dL.push_back(q.wheelbase * curves.dL[i]);
    imposed.d_delta.push_back(q.toe * curves.d_delta[i]);
    imposed.d_gamma.push_back(q.camber * curves.d_gamma[i]);
    // Eq. 1 inverted: G_d − G_s ∝ (tan δ, 1, tan γ) up to the sign of its Y component.
    const double delta = design_kinematics.delta + imposed.d_delta[i];
    const double gamma = design_kinematics.gamma + imposed.d_gamma[i];
    const Vec3 gs_to_gd = lateral_sign * Vec3(std::tan(delta), 1.0, std::tan(gamma)).normalized();
    const Vec3 spin_axis = -mechanism.axis_orientation() * gs_to_gd;  // outboard
    // Eq. 3 inverted: K = G_s + w(a), with w the wheel radius toward the ground in the wheel plane.
    const Vec3 to_contact =
        -mechanism.wheel_radius() * (up - up.dot(spin_axis) * spin_axis).normalized();
    const double contact_x = design_kinematics.contact.x() + imposed.dL[i];
    const double contact_y = design_kinematics.contact.y() + imposed.dE[i];
    const CarrierPose& before = initial.poses[initial.first_solved + i];
    CarrierPose& pose = imposed.poses[i];
    pose.gs = Vec3(contact_x - to_contact.x(), contact_y - to_contact.y(),
                   design.gs.z() + curves.travel[i]);
    pose.gd = pose.gs + axis_length * gs_to_gd;
    const Eigen::Quaterniond turn =
        Eigen::Quaterniond::FromTwoVectors((before.gd - before.gs).normalized(), gs_to_gd);
    pose.g = pose.gs + turn * (before.g - before.gs);
  }
  if (!q.steering.empty()) ImposeSteeringCriterion(mechanism, initial, q, imposed);
  // The paper's four as the criteria's channels read them (docs/conventions.md: the same curves
  // up to a sign fixed by the frame and the side), from the imposed poses themselves.
  const ChannelContext context{mechanism, ComputeWheelState(mechanism, design)};
  for (const Criterion& criterion : PaperCriteria()) {
    const Channel& channel = *FindChannel(criterion.channel);
    std::vector<double> target;
    target.reserve(n);
    for (const CarrierPose& pose : imposed.poses) {
      target.push_back(
          channel.value(context, ComputeWheelState(mechanism, pose), channel.argument));
    }
    imposed.criterion_targets.emplace_back(criterion.name, std::move(target));
  }
  return imposed;
}

ScaleCoefficients ScaleCoefficientsOf(const SynthesisDescription& synthesis,
                                      const std::string& mechanism, bool refuse_others) {
  ScaleCoefficients q{*synthesis.Scale("track"),
                      *synthesis.Scale("wheelbase"),
                      *synthesis.Scale("camber"),
                      *synthesis.Scale("toe"),
                      {},
                      1.0};
  for (const auto& [name, value] : synthesis.scales) {
    const Criterion* criterion = FindCriterion(name);
    if (criterion != nullptr && criterion->group == CriterionGroup::kPaper) continue;
    if (name == "caster") {
      q.steering = name;
      q.q_steering = value;
    } else if (refuse_others) {
      throw InputError(mechanism + ": synthesis.scale." + name + ": " + name +
                           " is set by the camber and where the ball joints sit on the carrier: "
                           "the rotation that the paper's four criteria leave free turns the "
                           "kingpin in side view only, so the per-joint synthesis can impose "
                           "caster but not kpi or scrub_radius (suspopt optimize can)",
                       "synthesis.scale." + name);
    }
  }
  return q;
}

double ScaleCoefficients::Of(std::string_view criterion) const {
  if (criterion == "track") return track;
  if (criterion == "wheelbase") return wheelbase;
  if (criterion == "toe") return toe;
  if (criterion == "camber") return camber;
  if (!steering.empty() && criterion == steering) return q_steering;
  throw std::out_of_range("no scale coefficient for criterion '" + std::string(criterion) + "'");
}

std::vector<double> ImposedTrajectory::Target(std::string_view criterion) const {
  for (const auto& [name, curve] : criterion_targets) {
    if (name == criterion) return curve;
  }
  if (!steering_criterion.empty() && criterion == steering_criterion) return steering;
  throw std::out_of_range("the paper's trajectory imposes no criterion '" + std::string(criterion) +
                          "'");
}

Eigen::Matrix3Xd CarrierPointTrajectory(const Mechanism& mechanism,
                                        const std::vector<CarrierPose>& poses, int carrier_point) {
  Eigen::Matrix3Xd trajectory(3, static_cast<Eigen::Index>(poses.size()));
  const Vec3& local = mechanism.carrier_local(carrier_point);
  for (std::size_t k = 0; k < poses.size(); ++k) {
    trajectory.col(static_cast<Eigen::Index>(k)) = CarrierFrame(poses[k]).ToGlobal(local);
  }
  return trajectory;
}

}  // namespace suspopt
