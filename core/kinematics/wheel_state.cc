#include "core/kinematics/wheel_state.h"

#include <Eigen/Dense>
#include <cmath>

#include "core/kinematics/internal/wheel_state_eval.h"

namespace suspopt {

// The state along the travel with every derivative of the pose: the angular acceleration, and
// for a mechanism without ball joints the steering axis as the instantaneous screw axis of the
// carrier's motion under the rack (at fixed wheel-centre height): direction ω_r/|ω_r| (upward),
// through G_s + ω_r × v_r / |ω_r|², v_r the rack velocity of G_s.
WheelState<Dual> StateAt(const Mechanism& mechanism, const SteeringBallJoints& joints,
                         const CarrierPose& pose, const PoseDerivatives& derivatives) {
  const RotationRates rates(pose);
  WheelState<Dual> w = StateAt(mechanism, joints, pose, derivatives.velocity, rates);
  w.alpha = rates.Of(derivatives.acceleration, w.omega, derivatives.velocity);
  w.center_acceleration = derivatives.acceleration.gs;
  if (!joints.found() && mechanism.steering()) {
    const CarrierPose& rack_velocity =
        derivatives.driver_velocity[static_cast<std::size_t>(mechanism.rack_driver())];
    const Vec3 omega = rates.Of(rack_velocity);
    const double rate = omega.norm();
    Vec3 point = Vec3::Constant(kNaN), direction = Vec3::Constant(kNaN);
    if (rate > kNoRotation) {
      direction = omega / rate;
      if (direction.z() < 0.0) direction = -direction;
      point = pose.gs + omega.cross(rack_velocity.gs) / (rate * rate);
    }
    for (int k = 0; k < 3; ++k) {
      w.kingpin_lower(k) = Dual(point(k));
      w.kingpin_upper(k) = Dual(point(k) + direction(k));
      w.kingpin_direction(k) = Dual(direction(k));
    }
  }
  return w;
}

WheelState<double> ComputeWheelState(const Mechanism& mechanism, const CarrierPose& pose) {
  return StateAt(mechanism, FindSteeringBallJoints(mechanism), pose);
}

WheelState<Dual> ComputeWheelState(const Mechanism& mechanism, const CarrierPose& pose,
                                   const PoseDerivatives& derivatives) {
  return StateAt(mechanism, FindSteeringBallJoints(mechanism), pose, derivatives);
}

SteeringBallJoints FindSteeringBallJoints(const Mechanism& mechanism) {
  int points[2];
  int count = 0;
  const Link* strut = nullptr;
  for (const Link& link : mechanism.links()) {
    const SteeringRole role = link.kind->steering_role();
    if (role == SteeringRole::kTopMount) strut = &link;
    if (role != SteeringRole::kBallJoint) continue;
    if (count == 2) return {};
    points[count++] = mechanism.FindCarrierPoint(link.carrier[0]);
  }
  if (strut != nullptr) {
    if (count != 1) return {};
    return {points[0], -1, strut->chassis[0].position};
  }
  if (count != 2) return {};
  const auto height = [&](int p) {
    return mechanism.carrier_points()[static_cast<std::size_t>(p)].position.z();
  };
  if (height(points[0]) > height(points[1])) std::swap(points[0], points[1]);
  return {points[0], points[1], std::nullopt};
}

SteeringAxisKind SteeringAxisOf(const Mechanism& mechanism) {
  if (FindSteeringBallJoints(mechanism).found()) return SteeringAxisKind::kBallJoints;
  return mechanism.steering() ? SteeringAxisKind::kScrewAxis : SteeringAxisKind::kNone;
}

}  // namespace suspopt
