// What the wheel's state, the channels and their derivatives share (core/kinematics/
// wheel_state.cc, channel.cc, channel_derivatives.cc): the state of the wheel built from the
// carrier's three points in any scalar type, inline, so that the Dual passes of a gradient compile
// as one loop; the states at a pose and along its derivatives; the channels' checks.
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <type_traits>

#include "core/kinematics/body_motion.h"
#include "core/kinematics/channel.h"
#include "core/kinematics/wheel_state.h"

namespace suspopt {

// Below this rotation rate (rad per mm of input) a motion is a translation.
inline constexpr double kNoRotation = 1e-12;
inline constexpr double kInfinity = std::numeric_limits<double>::infinity();
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

inline double Value(double x) { return x; }
template <int N>
double Value(const ceres::Jet<double, N>& x) {
  return x.a;
}

inline Vec3 ValuesOf(const Vec3Of<Dual>& v) { return {v.x().a, v.y().a, v.z().a}; }

inline Vec3 Derivative(const Vec3Of<Dual>& v) { return {v.x().v(0), v.y().v(0), v.z().v(0)}; }

// The angular velocity ω of a rigid motion from two carrier vectors and their rates, ė_i = ω × e_i:
// the least-squares solution of Σ [e_i]×ᵀ[e_i]× ω = Σ e_i × ė_i, exact for a rigid motion and
// well posed while e1 and e2 are not parallel (they span the carrier triad).
// The same system gives the angular acceleration α from ë_i = α × e_i + ω × ė_i with the rates
// ë_i − ω × ė_i, and the rotation rate of any other motion of the carrier (the rack's): one
// factorisation of the normal matrix per pose serves them all.
class RotationRates {
 public:
  // The normal matrix is symmetric positive definite while e1 and e2 are not parallel; its
  // closed-form 3 × 3 inverse (Eigen's cofactors) costs a fraction of a factorisation and solves.
  explicit RotationRates(const CarrierPose& pose) : e_{pose.gd - pose.gs, pose.g - pose.gs} {
    Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
    for (const Vec3& e : e_)
      normal += e.squaredNorm() * Eigen::Matrix3d::Identity() - e * e.transpose();
    inverse_ = normal.inverse();
  }
  // ω with ė_i = ω × e_i for the pose rate `rate`.
  Vec3 Of(const CarrierPose& rate) const {
    return inverse_ * (e_[0].cross(rate.gd - rate.gs) + e_[1].cross(rate.g - rate.gs));
  }
  // α for the second rate `acceleration`, given ω and the first rate `velocity`.
  Vec3 Of(const CarrierPose& acceleration, const Vec3& omega, const CarrierPose& velocity) const {
    const Vec3 r0 = acceleration.gd - acceleration.gs - omega.cross(velocity.gd - velocity.gs);
    const Vec3 r1 = acceleration.g - acceleration.gs - omega.cross(velocity.g - velocity.gs);
    return inverse_ * (e_[0].cross(r0) + e_[1].cross(r1));
  }

 private:
  Vec3 e_[2];
  Eigen::Matrix3d inverse_;
};

// atan2(y, x); with `value` (the angle itself, known), a Dual's derivative alone, which needs no
// transcendental: the Dual passes of a gradient share their values (measured on the paper's
// whole-mechanism Jacobian: atan2 took 17 % of its time).
template <typename T>
T Atan2(const T& y, const T& x, const double* value) {
  using std::atan2;
  if constexpr (std::is_same_v<T, Dual>) {
    if (value != nullptr) return Dual(*value, (x.a * y.v - y.a * x.v) / (x.a * x.a + y.a * y.a));
  }
  return atan2(y, x);
}

// The wheel's state at the carrier points. `at`: the same state's values, known (the Dual passes
// of a gradient), which spares recomputing its angles.
template <typename T>
WheelState<T> StateOf(const Mechanism& mechanism, const SteeringBallJoints& joints,
                      const Vec3Of<T>& g, const Vec3Of<T>& gs, const Vec3Of<T>& gd,
                      const Vec3Of<T>* top_mount = nullptr,
                      const WheelState<double>* at = nullptr) {
  using std::sqrt;
  WheelState<T> w;
  const Vec3Of<T> axis = gd - gs;
  // atan(x/y) as atan2(s·x, s·y) with s the sign of y: the same angle, and Eigen's AutoDiff has
  // atan2 but no atan.
  const double s = Value(axis.y()) < 0.0 ? -1.0 : 1.0;
  w.delta = Atan2(T(s * axis.x()), T(s * axis.y()), at != nullptr ? &at->delta : nullptr);
  w.gamma = Atan2(T(s * axis.z()), T(s * axis.y()), at != nullptr ? &at->gamma : nullptr);
  w.center = gs;
  const T length = sqrt(T(axis.squaredNorm()));
  const Vec3Of<T> a = axis * T(-mechanism.axis_orientation()) / length;  // unit, outboard
  w.spin_axis = a;
  const Vec3Of<T> up = FrameConvention::Up().cast<T>();
  const Vec3Of<T> down_in_plane = up - a.dot(up) * a;
  const T down_norm = sqrt(T(down_in_plane.squaredNorm()));
  w.contact = gs - down_in_plane * T(T(mechanism.wheel_radius()) / down_norm);
  const Vec3Of<T> o = mechanism.outboard().cast<T>();
  const Vec3Of<T> f = mechanism.frame().Forward().cast<T>();
  w.camber = Atan2(T(-a.dot(up)), T(a.dot(o)), at != nullptr ? &at->camber : nullptr);
  w.toe_in = Atan2(T(a.dot(f)), T(a.dot(o)), at != nullptr ? &at->toe_in : nullptr);
  w.lateral_contact = w.contact.dot(o);
  w.g = g;
  w.gd = gd;
  if constexpr (std::is_same_v<T, Dual>) w.center_velocity = Derivative(gs);
  w.kingpin_lower = w.kingpin_upper = w.kingpin_direction = Vec3Of<T>::Zero();
  if (joints.found()) {
    w.kingpin_lower = FromTriad(g, gs, gd, mechanism.carrier_triad(joints.lower));
    if (joints.top_mount) {
      w.kingpin_upper = top_mount != nullptr ? *top_mount : Vec3Of<T>(joints.top_mount->cast<T>());
    } else {
      w.kingpin_upper = FromTriad(g, gs, gd, mechanism.carrier_triad(joints.upper));
    }
    const Vec3Of<T> d = w.kingpin_upper - w.kingpin_lower;
    w.kingpin_direction = d * T(T(1.0) / sqrt(T(d.squaredNorm())));
  }
  return w;
}

// The state at `pose`, and the state at `pose` seeded with the pose direction `direction` (its
// twist ω from `rates`, the pose's, when given): inline, as the channel tables call them at
// every position.
inline WheelState<double> StateAt(const Mechanism& mechanism, const SteeringBallJoints& joints,
                                  const CarrierPose& pose) {
  return StateOf<double>(mechanism, joints, pose.g, pose.gs, pose.gd);
}
inline WheelState<Dual> StateAt(const Mechanism& mechanism, const SteeringBallJoints& joints,
                                const CarrierPose& pose, const CarrierPose& direction,
                                const RotationRates& rates) {
  WheelState<Dual> w = StateOf<Dual>(mechanism, joints, Seeded(pose.g, direction.g),
                                     Seeded(pose.gs, direction.gs), Seeded(pose.gd, direction.gd));
  w.omega = rates.Of(direction);
  return w;
}
inline WheelState<Dual> StateAt(const Mechanism& mechanism, const SteeringBallJoints& joints,
                                const CarrierPose& pose, const CarrierPose& direction) {
  return StateAt(mechanism, joints, pose, direction, RotationRates(pose));
}

// The state along the travel with every derivative of the pose (ComputeWheelState's).
WheelState<Dual> StateAt(const Mechanism& mechanism, const SteeringBallJoints& joints,
                         const CarrierPose& pose, const PoseDerivatives& derivatives);
// The values of a state computed with derivatives.
inline WheelState<double> ValuesOf(const WheelState<Dual>& w) {
  WheelState<double> v;
  v.delta = w.delta.a;
  v.gamma = w.gamma.a;
  v.center = ValuesOf(w.center);
  v.contact = ValuesOf(w.contact);
  v.spin_axis = ValuesOf(w.spin_axis);
  v.camber = w.camber.a;
  v.toe_in = w.toe_in.a;
  v.lateral_contact = w.lateral_contact.a;
  v.kingpin_lower = ValuesOf(w.kingpin_lower);
  v.kingpin_upper = ValuesOf(w.kingpin_upper);
  v.kingpin_direction = ValuesOf(w.kingpin_direction);
  v.g = ValuesOf(w.g);
  v.gd = ValuesOf(w.gd);
  return v;
}

// Throws std::logic_error with WhyNotApplicable's reason when `channel` does not apply.
void RequireApplies(const Mechanism& mechanism, const Channel& channel);
// Whether `channel` needs the pose's derivatives: rate and first-order channels, and the steering
// channels of a screw axis, which read the rack velocity.
bool NeedsDerivatives(const Mechanism& mechanism, const Channel& channel);

}  // namespace suspopt
