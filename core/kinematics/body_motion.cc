#include "core/kinematics/body_motion.h"

namespace suspopt {

int RockerAtDeadPoint(const Mechanism& mechanism, const CarrierPose& pose) {
  for (std::size_t r = 0; r < mechanism.rockers().size(); ++r) {
    const RockerInfo& rocker = mechanism.rockers()[r];
    const Vec3 end = BodyPointAt(mechanism, rocker.rod_end, pose.g, pose.gs, pose.gd);
    if (!(rocker.Reach(end) < 1.0 - 1e-9)) return static_cast<int>(r);
  }
  return -1;
}

}  // namespace suspopt
