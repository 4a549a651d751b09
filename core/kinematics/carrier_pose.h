// The pose of the wheel carrier given by its three specific points (paper, fig. 2).
#pragma once

#include "core/kinematics/geometry.h"

namespace suspopt {

// G_s is the wheel centre, G_d the projection of the reference joint M1 on the spin axis and G its
// projection on the carrier's Zp axis. Three non-collinear points fix a rigid body's pose.
struct CarrierPose {
  Vec3 g = Vec3::Zero();
  Vec3 gs = Vec3::Zero();
  Vec3 gd = Vec3::Zero();
};

// The three rigid-body distances of eq. 4: |G Gd|, |G Gs|, |Gd Gs|.
struct RigidBodyDistances {
  double g_gd = 0.0;
  double g_gs = 0.0;
  double gd_gs = 0.0;
};

inline RigidBodyDistances DistancesOf(const CarrierPose& pose) {
  return {(pose.g - pose.gd).norm(), (pose.g - pose.gs).norm(), (pose.gd - pose.gs).norm()};
}

}  // namespace suspopt
