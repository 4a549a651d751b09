// The wheel's state at one pose: what the kinematic channels (core/kinematics/channel.h) are made
// of, each quantity computed once per position, in doubles or with one directional derivative
// (Dual), and the points its steering axis runs through.
#pragma once

#include <ceres/jet.h>

#include <Eigen/Core>
#include <optional>

#include "core/kinematics/carrier_pose.h"
#include "core/kinematics/geometry.h"
#include "core/kinematics/mechanism.h"
#include "core/kinematics/newton_sweep.h"

namespace suspopt {

// A number with one directional derivative (d/d travel here; d/d parameter for sensitivities):
// Ceres' Jet, whose arithmetic and atan2/sqrt compile to a few scalar operations (Eigen's
// AutoDiffScalar measured about twice as slow on the channel table).
using Dual = ceres::Jet<double, 1>;
inline double ValueOf(const Dual& x) { return x.a; }
inline double DerivativeOf(const Dual& x) { return x.v(0); }

// `value` with the directional derivative `derivative`.
inline Vec3Of<Dual> Seeded(const Vec3& value, const Vec3& derivative) {
  Vec3Of<Dual> v;
  for (int k = 0; k < 3; ++k) v(k) = Dual(value(k), Eigen::Matrix<double, 1, 1>(derivative(k)));
  return v;
}

// The wheel's state at one pose, in scalar type T (double, or Dual for derivatives): the
// quantities the kinematic channels are made of, each computed once per position.
template <typename T>
struct WheelState {
  T delta;              // the paper's toe δ = atan((X_Gd − X_Gs)/(Y_Gd − Y_Gs)), rad
  T gamma;              // the paper's camber γ = atan((Z_Gd − Z_Gs)/(Y_Gd − Y_Gs)), rad
  Vec3Of<T> center;     // G_s, mm
  Vec3Of<T> contact;    // K = G_s − r·unit(e_z − (e_z·a) a), mm
  Vec3Of<T> spin_axis;  // a: the unit spin axis, pointing outboard
  T camber;             // atan2(−a·u, a·o), rad; + = top of the wheel leans outboard
  T toe_in;             // atan2(a·f, a·o), rad; + = toe-in
  T lateral_contact;    // K·o, mm: the contact point's outboard coordinate
  // The steering (kingpin) axis through the lower and upper outer ball joints, where the
  // mechanism has them (SteeringBallJoints); zero otherwise.
  Vec3Of<T> kingpin_lower;
  Vec3Of<T> kingpin_upper;
  Vec3Of<T> kingpin_direction;  // unit(upper − lower), pointing up
  // The other two pose points.
  Vec3Of<T> g;
  Vec3Of<T> gd;
  // With Dual only (zero for double): the carrier's twist along the pose velocity, its angular
  // velocity ω (rad per mm of travel; ė = ω × e for every carrier vector e) and the velocity of
  // G_s (mm/mm). Computed once per state for the first-order channels.
  Vec3 omega = Vec3::Zero();
  Vec3 center_velocity = Vec3::Zero();
  // With Dual and the pose's second derivative: the angular acceleration dω/d travel and the
  // acceleration of G_s (zero otherwise).
  Vec3 alpha = Vec3::Zero();
  Vec3 center_acceleration = Vec3::Zero();
};

// The points the steering axis runs through: the outer ball joints of the two RS arms (lower
// first, by height at design), or a strut's top mount and the ball joint of its one RS arm. Not
// found otherwise: with a steering rack the instantaneous screw axis of the carrier's motion
// under the rack stands in (SteeringAxisKind::kScrewAxis); without one the steering channels do
// not apply.
struct SteeringBallJoints {
  int lower = -1;                 // carrier point index
  int upper = -1;                 // carrier point index; -1 with a strut
  std::optional<Vec3> top_mount;  // the strut's top mount (fixed in the chassis)
  bool found() const { return lower >= 0; }
};
SteeringBallJoints FindSteeringBallJoints(const Mechanism& mechanism);

enum class SteeringAxisKind { kNone, kBallJoints, kScrewAxis };
SteeringAxisKind SteeringAxisOf(const Mechanism& mechanism);

// The wheel's state at `pose`; with Dual, `derivatives` seed it (d/d travel; the steering axis of
// a mechanism without ball joints is the screw axis of derivatives.rack_velocity).
WheelState<double> ComputeWheelState(const Mechanism& mechanism, const CarrierPose& pose);
WheelState<Dual> ComputeWheelState(const Mechanism& mechanism, const CarrierPose& pose,
                                   const PoseDerivatives& derivatives);

}  // namespace suspopt
