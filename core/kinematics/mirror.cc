#include "core/kinematics/mirror.h"

#include <utility>

namespace suspopt {
namespace {

// The frame's lateral axis is y whichever way it points (FrameConvention::Left), so the centre
// plane's reflection negates y.
Vec3 Reflected(const Vec3& v) { return Vec3(v.x(), -v.y(), v.z()); }

Box Reflected(const Box& box) {
  Box out = box;
  out.min.y() = -box.max.y();
  out.max.y() = -box.min.y();
  return out;
}

}  // namespace

MechanismDescription Mirrored(MechanismDescription corner) {
  WheelDescription& wheel = corner.wheel;
  wheel.center = Reflected(wheel.center);
  if (wheel.axis_point) wheel.axis_point = Reflected(*wheel.axis_point);
  for (CarrierPoint& point : corner.carrier) point.position = Reflected(point.position);
  for (Link& link : corner.links) {
    for (ChassisJoint& joint : link.chassis) joint.position = Reflected(joint.position);
  }
  if (corner.steering) corner.steering->direction = Reflected(corner.steering->direction);
  for (RockerDescription& rocker : corner.rockers) {
    for (Vec3& point : rocker.axis) point = Reflected(point);
    rocker.rod.point = Reflected(rocker.rod.point);
    rocker.rod.rocker_point = Reflected(rocker.rod.rocker_point);
  }
  for (DamperDescription& damper : corner.dampers) {
    damper.chassis = Reflected(damper.chassis);
    damper.point = Reflected(damper.point);
  }
  if (corner.synthesis) {
    for (auto& [joint, envelope] : corner.synthesis->joint_envelopes) {
      if (envelope.box) envelope.box = Reflected(*envelope.box);
    }
  }
  return corner;
}

}  // namespace suspopt
