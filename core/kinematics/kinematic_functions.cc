#include "core/kinematics/kinematic_functions.h"

#include <cmath>

namespace suspopt {

WheelKinematics ComputeWheelKinematics(const Mechanism& mechanism, const CarrierPose& pose) {
  WheelKinematics k;
  const Vec3 axis_gd_gs = pose.gd - pose.gs;
  k.delta = std::atan(axis_gd_gs.x() / axis_gd_gs.y());
  k.gamma = std::atan(axis_gd_gs.z() / axis_gd_gs.y());
  k.wheel_center = pose.gs;
  k.spin_axis = -mechanism.axis_orientation() * axis_gd_gs.normalized();
  const Vec3 up = FrameConvention::Up();
  k.contact =
      pose.gs - mechanism.wheel_radius() * (up - up.dot(k.spin_axis) * k.spin_axis).normalized();
  const Vec3& o = mechanism.outboard();
  const Vec3 f = mechanism.frame().Forward();
  k.camber = std::atan2(-k.spin_axis.dot(up), k.spin_axis.dot(o));
  k.toe_in = std::atan2(k.spin_axis.dot(f), k.spin_axis.dot(o));
  return k;
}

KinematicCurves ComputeKinematicCurves(const Mechanism& mechanism, const SweepData& sweep) {
  KinematicCurves curves;
  const std::size_t n = sweep.solved_count();
  curves.travel.reserve(n);
  curves.wheel.reserve(n);
  const WheelKinematics design =
      ComputeWheelKinematics(mechanism, sweep.poses[sweep.grid.design_index]);
  for (std::size_t i = sweep.first_solved; i <= sweep.last_solved; ++i) {
    const WheelKinematics k = ComputeWheelKinematics(mechanism, sweep.poses[i]);
    curves.travel.push_back(sweep.grid.travel[i]);
    curves.wheel.push_back(k);
    curves.d_delta.push_back(k.delta - design.delta);
    curves.d_gamma.push_back(k.gamma - design.gamma);
    curves.dE.push_back(k.contact.y() - design.contact.y());
    curves.dL.push_back(k.contact.x() - design.contact.x());
    curves.d_toe.push_back(k.toe_in - design.toe_in);
    curves.d_camber.push_back(k.camber - design.camber);
    curves.d_track.push_back((k.contact - design.contact).dot(mechanism.outboard()));
    curves.d_wheelbase.push_back((k.contact - design.contact).dot(mechanism.frame().Forward()));
    curves.max_residual_mm.push_back(sweep.max_residual_mm[i]);
    curves.iterations.push_back(sweep.iterations[i]);
  }
  return curves;
}

}  // namespace suspopt
