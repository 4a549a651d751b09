// Output channels: the quantities reported at every solved position, each a described value —
// name (the column of `analyze --out`), unit, definition with its sign — with its evaluator.
// Tables, reports, plots, targets and the whole-mechanism optimisation iterate over
// channels instead of fixed fields, so a new quantity (caster, kingpin inclination, ...) is one
// entry in the registry, not a change to every writer.
//
// Three kinds: a value channel reads the pose; a rate channel is the exact derivative of a
// quantity with respect to the wheel travel, evaluated in forward mode along the pose velocity
// (the implicit-function tangent, no finite differences); a first-order channel reads the pose
// and its derivatives (instant centres, roll centre and its migration, anti-geometry).
#pragma once

#include <Eigen/Core>
#include <deque>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/kinematics/carrier_pose.h"
#include "core/kinematics/mechanism.h"
#include "core/kinematics/newton_sweep.h"
#include "core/kinematics/wheel_state.h"

namespace suspopt {

// What a channel reads besides the state: the mechanism and its state at the design position.
struct ChannelContext {
  const Mechanism& mechanism;
  WheelState<double> design;
};

struct Channel {
  enum class Kind {
    kValue,       // the quantity at the pose
    kRate,        // d quantity / d travel, exact
    kFirstOrder,  // a quantity of the pose and its derivatives (instant centres, roll centre)
  };
  // What a channel needs of the mechanism beyond the carrier (a bit set).
  enum Needs : unsigned {
    kNothing = 0,
    kSteeringAxis = 1,  // a steering axis (SteeringAxisOf ≠ kNone)
    kRack = 2,          // a steering rack
    kFrontAxle = 4,     // a vehicle block with axle: front
    kRearAxle = 8,      // a vehicle block with axle: rear
    kVehicle = 16,      // a vehicle block
  };
  std::string name = {};        // column name, e.g. "camber_gain_deg_per_mm"
  std::string_view unit = {};   // "mm", "deg", "deg/mm", "mm/mm", "N/mm", "%"
  std::string definition = {};  // one line: how it is computed and its sign
  Kind kind = Kind::kValue;
  // Evaluators: `argument` is the channel's own (a damper's index); the Dual one gives a rate
  // channel its derivative and a first-order channel its value (`value` is then null).
  double (*value)(const ChannelContext&, const WheelState<double>&, int argument) = nullptr;
  Dual (*dual)(const ChannelContext&, const WheelState<Dual>&, int argument) = nullptr;
  unsigned needs = kNothing;
  int argument = -1;
};

// The channels of the kinematic analysis that do not depend on the mechanism's own parts
// (docs/library.md "Registries"): the built-in ones, in the column order of `analyze --out` (the
// paper's and the conventional angles and positions as value channels, the steering axis,
// instant centres and anti-geometry as first-order ones, then the rates: camber gain, bump
// steer, track rate), then those a program adds. A quantity added here is a column of every
// table, a criterion's channel (CriterionRegistry) and a target.
// Thread-safe; entries are never removed, so a Channel found stays valid.
class ChannelRegistry {
 public:
  static ChannelRegistry& Global();

  // Adds `channel` after the others. Throws std::invalid_argument for a name that is not a
  // column name (ASCII letters, digits and '_', from a letter) or is registered already, an empty
  // unit, a value channel without both evaluators, a rate or first-order one without its Dual one.
  void Add(Channel channel);
  // The channel named `name`, or nullptr.
  const Channel* Find(std::string_view name) const;
  // Every channel, in registration order (copies).
  std::vector<Channel> All() const;

 private:
  struct Owned {
    std::string unit;  // what channel.unit views
    Channel channel;
  };
  mutable std::mutex mutex_;
  std::deque<Owned> entries_;  // a deque: adding never moves the others
};

// ChannelRegistry::Global().All().
std::vector<Channel> KinematicChannels();

// The registered channel named `name`, or nullptr.
const Channel* FindChannel(std::string_view name);

// The kinematic channels that apply to `mechanism`, in the same order, then one angle and one
// angle-rate channel per rocker (NAME_angle_deg, NAME_angle_rate_deg_per_mm) and one length and
// one motion-ratio channel per damper (NAME_length_mm, NAME_motion_ratio).
std::vector<Channel> ApplicableChannels(const Mechanism& mechanism);

// Whether `channel` applies to `mechanism` (its needs are met); the reason when it does not.
std::string WhyNotApplicable(const Mechanism& mechanism, const Channel& channel);

// The derivative of value channel `channel` at `pose` along the pose direction `direction` (a
// pose velocity, or a column of PoseSensitivity as a CarrierPose): its Dual evaluator with the
// pose seeded by `direction`, exact. Throws std::logic_error for rate and first-order channels
// (they would need second derivatives), for channels that do not apply to the mechanism and for
// the steering channels of a screw axis (it is itself a derivative).
double DirectionalDerivative(const Mechanism& mechanism, const Channel& channel,
                             const CarrierPose& pose, const CarrierPose& direction);

// The gradients of value channels `channels` at `pose`: row c holds channels[c]'s derivatives with
// respect to the pose (columns 0-8: X_G Y_G Z_G X_Gs Y_Gs Z_Gs X_Gd Y_Gd Z_Gd) and to a strut's
// top mount (columns 9-11, X Y Z: the steering axis runs through it, so the steering channels
// depend on it directly; zero without a strut). Exact: one forward-mode (Dual) pass per input.
// Note that the design state, which the from-design channels subtract, reads the mount too: its
// mount columns at the design pose are that dependence. Throws as DirectionalDerivative does.
Eigen::Matrix<double, Eigen::Dynamic, 12> ChannelGradients(const Mechanism& mechanism,
                                                           std::span<const Channel* const> channels,
                                                           const CarrierPose& pose);

// The channels' values over the solved part of a sweep: column c holds channels[c] at every
// solved position, ascending in the swept input, with the inputs and the solver's record of each
// position. Throws std::logic_error for rate and first-order channels (and the steering channels
// of a screw axis) without a sweep with velocities (SweepData's with_velocities) and for channels
// that do not apply to the mechanism (see ApplicableChannels).
struct ChannelTable {
  std::vector<Channel> channels;  // copies: the table does not depend on the caller's list
  std::vector<double> travel;
  std::vector<double> rack;  // empty unless the mechanism has a steering rack
  std::vector<double> max_residual_mm;
  std::vector<int> iterations;
  std::vector<std::vector<double>> columns;

  std::size_t size() const { return travel.size(); }
  // The column of channel `name`; throws std::out_of_range when the table does not hold it.
  const std::vector<double>& column(std::string_view name) const;
  // Appends the rows of `other`, a table of the same channels (a grid sweep, one rack at a time).
  void Append(const ChannelTable& other);
};

// Requires a sweep whose design position converged.
ChannelTable ComputeChannelTable(const Mechanism& mechanism, const SweepData& sweep,
                                 std::span<const Channel> channels);

}  // namespace suspopt
