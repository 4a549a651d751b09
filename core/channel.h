// Output channels: the quantities reported at every solved position, each a described value —
// name (the column of `analyze --out`), unit, definition with its sign — with its evaluator.
// Tables, reports and (next) plots, targets and the whole-mechanism optimisation iterate over
// channels instead of fixed fields, so a new quantity (caster, kingpin inclination, ...) is one
// entry in the registry, not a change to every writer.
//
// Two kinds: a value channel reads the pose; a rate channel is the exact derivative of a quantity
// with respect to the wheel travel, evaluated in forward mode along the pose velocity
// (PoseVelocity: the implicit-function tangent, no finite differences).
#pragma once

#include <Eigen/Core>
#include <span>
#include <string_view>
#include <unsupported/Eigen/AutoDiff>
#include <vector>

#include "core/carrier_pose.h"
#include "core/mechanism.h"
#include "core/newton_sweep.h"

namespace suspopt {

// A number with one directional derivative (d/d travel here; d/d parameter for sensitivities).
using Dual = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;

template <typename T>
using Vec3Of = Eigen::Matrix<T, 3, 1>;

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
};

// The carrier points the steering axis runs through: the outer ball joints of the two RS arms
// (lower first, by height at design). Not found unless the mechanism has exactly two RS links;
// the steering channels then do not apply (the instantaneous screw axis will stand in for them).
struct SteeringBallJoints {
  int lower = -1;  // carrier point indices
  int upper = -1;
  bool found() const { return lower >= 0; }
};
SteeringBallJoints FindSteeringBallJoints(const Mechanism& mechanism);

// What a channel reads besides the state: the mechanism and its state at the design position.
struct ChannelContext {
  const Mechanism& mechanism;
  WheelState<double> design;
};

struct Channel {
  enum class Kind {
    kValue,       // the quantity at the pose
    kRate,        // d quantity / d travel, exact
    kFirstOrder,  // a quantity of the pose and its velocity (instant centres, roll centre)
  };
  std::string_view name;        // column name, e.g. "camber_gain_deg_per_mm"
  std::string_view unit;        // "mm", "deg", "deg/mm", "mm/mm"
  std::string_view definition;  // one line: how it is computed and its sign
  Kind kind = Kind::kValue;
  double (*value)(const ChannelContext&, const WheelState<double>&) = nullptr;
  // kRate: the derivative part is the channel; kFirstOrder: the value part is (`value` is null).
  Dual (*dual)(const ChannelContext&, const WheelState<Dual>&) = nullptr;
  bool needs_steering_axis = false;  // applies only where SteeringBallJoints are found
};

// The wheel's state at `pose`; with Dual, `velocity` seeds the derivative (d/d travel).
WheelState<double> ComputeWheelState(const Mechanism& mechanism, const CarrierPose& pose);
WheelState<Dual> ComputeWheelState(const Mechanism& mechanism, const CarrierPose& pose,
                                   const CarrierPose& velocity);

// Every channel of the kinematic analysis, in the column order of `analyze --out`: the paper's
// and the conventional angles and positions (value channels), then the rates (camber gain, bump
// steer, track rate).
std::span<const Channel> KinematicChannels();

// The channel named `name`, or nullptr.
const Channel* FindChannel(std::string_view name);

// The kinematic channels that apply to `mechanism`, in the same order.
std::vector<Channel> ApplicableChannels(const Mechanism& mechanism);

// The derivative of value channel `channel` at `pose` along the pose direction `direction` (a
// pose velocity, or a column of PoseSensitivity as a CarrierPose): its Dual evaluator with the
// pose seeded by `direction`, exact. Throws std::logic_error for rate and first-order channels
// (they would need second derivatives) and for channels that do not apply to the mechanism.
double DirectionalDerivative(const Mechanism& mechanism, const Channel& channel,
                             const CarrierPose& pose, const CarrierPose& direction);

// The channels' values over the solved part of a sweep: column c holds channels[c] at every
// solved position, ascending in travel. Throws std::logic_error for rate channels without a sweep
// with velocities (SweepData's with_velocities) and for channels that do not apply to the
// mechanism (see ApplicableChannels).
struct ChannelTable {
  std::vector<Channel> channels;  // copies: the table does not depend on the caller's list
  std::vector<double> travel;
  std::vector<std::vector<double>> columns;

  std::size_t size() const { return travel.size(); }
  // The column of channel `name`; throws std::out_of_range when the table does not hold it.
  const std::vector<double>& column(std::string_view name) const;
};

// Requires a sweep whose design position converged.
ChannelTable ComputeChannelTable(const Mechanism& mechanism, const SweepData& sweep,
                                 std::span<const Channel> channels);

}  // namespace suspopt
