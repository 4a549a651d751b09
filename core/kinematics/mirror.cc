#include "core/kinematics/mirror.h"

#include <utility>

namespace suspopt {

MechanismDescription Reflected(MechanismDescription corner, const Vec3& signs) {
  const auto reflect = [&](const Vec3& v) { return Vec3(v.cwiseProduct(signs)); };
  WheelDescription& wheel = corner.wheel;
  wheel.center = reflect(wheel.center);
  if (wheel.axis_point) wheel.axis_point = reflect(*wheel.axis_point);
  for (CarrierPoint& point : corner.carrier) point.position = reflect(point.position);
  for (Link& link : corner.links) {
    for (ChassisJoint& joint : link.chassis) joint.position = reflect(joint.position);
  }
  if (corner.steering) corner.steering->direction = reflect(corner.steering->direction);
  for (RockerDescription& rocker : corner.rockers) {
    for (Vec3& point : rocker.axis) point = reflect(point);
    rocker.rod.point = reflect(rocker.rod.point);
    rocker.rod.rocker_point = reflect(rocker.rod.rocker_point);
  }
  for (DamperDescription& damper : corner.dampers) {
    damper.chassis = reflect(damper.chassis);
    damper.point = reflect(damper.point);
  }
  if (corner.axle) {
    const auto reflect_end = [&](BodyPointDescription& end) { end.point = reflect(end.point); };
    if (auto& bar = corner.axle->anti_roll_bar) {
      for (Vec3& point : bar->axis) point = reflect(point);
      for (AntiRollBarSide* side : {&bar->left, bar->right ? &*bar->right : nullptr}) {
        if (side == nullptr) continue;
        side->arm = reflect(side->arm);
        reflect_end(side->drop);
      }
    }
    if (auto& bar = corner.axle->t_bar) {
      bar->pivot = reflect(bar->pivot);
      for (TBarSide* side : {&bar->left, bar->right ? &*bar->right : nullptr}) {
        if (side == nullptr) continue;
        side->end = reflect(side->end);
        reflect_end(side->drop);
      }
    }
    if (auto& link = corner.axle->heave_link) {
      reflect_end(link->left);
      if (link->right) reflect_end(*link->right);
    }
  }
  if (corner.synthesis) {
    for (auto& [joint, envelope] : corner.synthesis->joint_envelopes) {
      if (!envelope.box) continue;
      // A negated axis swaps its bounds (infinite ones included: ±1 keeps them numbers).
      const Vec3 a = reflect(envelope.box->min), b = reflect(envelope.box->max);
      envelope.box->min = a.cwiseMin(b);
      envelope.box->max = a.cwiseMax(b);
    }
  }
  return corner;
}

// The frame's lateral axis is y whichever way it points (FrameConvention::Left).
MechanismDescription Mirrored(MechanismDescription corner) {
  return Reflected(std::move(corner), Vec3(1.0, -1.0, 1.0));
}

}  // namespace suspopt
