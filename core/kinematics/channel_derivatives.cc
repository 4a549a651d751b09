#include <stdexcept>

#include "core/kinematics/channel.h"
#include "core/kinematics/internal/wheel_state_eval.h"

namespace suspopt {
namespace {

// A channel that has a derivative along a pose direction: a value channel that applies and does
// not read a screw axis.
void RequireDifferentiable(const Mechanism& mechanism, const Channel& channel) {
  if (channel.kind != Channel::Kind::kValue) {
    throw std::logic_error(channel.name + " is not a value channel");
  }
  RequireApplies(mechanism, channel);
  if (NeedsDerivatives(mechanism, channel)) {
    throw std::logic_error(channel.name +
                           " reads the screw axis, itself a derivative: no directional derivative");
  }
}

}  // namespace

double DirectionalDerivative(const Mechanism& mechanism, const Channel& channel,
                             const CarrierPose& pose, const CarrierPose& direction) {
  RequireDifferentiable(mechanism, channel);
  const SteeringBallJoints joints = FindSteeringBallJoints(mechanism);
  const ChannelContext context{mechanism, StateAt(mechanism, joints, mechanism.design_pose())};
  return channel.dual(context, StateAt(mechanism, joints, pose, direction), channel.argument).v(0);
}

Eigen::Matrix<double, Eigen::Dynamic, 12> ChannelGradients(const Mechanism& mechanism,
                                                           std::span<const Channel* const> channels,
                                                           const CarrierPose& pose) {
  bool steering = false;
  for (const Channel* channel : channels) {
    RequireDifferentiable(mechanism, *channel);
    steering = steering || (channel->needs & Channel::kSteeringAxis) != 0;
  }
  // Without a steering channel nothing reads the steering axis (nor the top mount, whose columns
  // stay zero): the state skips it, and the passes for the mount (measured on the paper's
  // whole-mechanism Jacobian: 3 % of its time in the axis).
  const SteeringBallJoints joints =
      steering ? FindSteeringBallJoints(mechanism) : SteeringBallJoints{};
  const ChannelContext context{mechanism, StateAt(mechanism, joints, mechanism.design_pose())};
  Eigen::Matrix<double, Eigen::Dynamic, 12> gradient =
      Eigen::Matrix<double, Eigen::Dynamic, 12>::Zero(static_cast<Eigen::Index>(channels.size()),
                                                      12);
  // One Dual pass per input: measured faster than one pass of a twelve-derivative Jet, whose
  // vector arithmetic and copies outweigh the repeated values; what every pass reads (atan2
  // included) is evaluated once, in `at`.
  const Vec3 top = joints.top_mount ? *joints.top_mount : Vec3::Zero().eval();
  const int inputs = joints.top_mount ? 12 : 9;
  const WheelState<double> at = StateAt(mechanism, joints, pose);
  for (int k = 0; k < inputs; ++k) {
    const Eigen::Matrix<double, 12, 1> unit = Eigen::Matrix<double, 12, 1>::Unit(k);
    const Vec3Of<Dual> seeded_top = Seeded(top, unit.segment<3>(9));
    const WheelState<Dual> state = StateOf<Dual>(
        mechanism, joints, Seeded(pose.g, unit.segment<3>(0)), Seeded(pose.gs, unit.segment<3>(3)),
        Seeded(pose.gd, unit.segment<3>(6)), joints.top_mount ? &seeded_top : nullptr, &at);
    for (std::size_t c = 0; c < channels.size(); ++c) {
      gradient(static_cast<Eigen::Index>(c), k) =
          channels[c]->dual(context, state, channels[c]->argument).v(0);
    }
  }
  return gradient;
}

}  // namespace suspopt
