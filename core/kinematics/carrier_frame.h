// The carrier frame P·Xp·Yp·Zp (paper, eq. 5–6) and the constant coordinates of carrier points.
#pragma once

#include "core/common/error.h"
#include "core/kinematics/carrier_pose.h"
#include "core/kinematics/geometry.h"

namespace suspopt {

// Orthonormal frame of the wheel carrier at one pose. Yp lies along the spin axis (from G_d toward
// G_s), the origin P is the foot of G on that axis (eq. 6), Zp points from P to G and
// Xp = Yp × Zp. A carrier point's global position is r_M = r_P + M_P0 · r_M(P) (eq. 5).
class CarrierFrame {
 public:
  // Builds the frame of `pose`. Throws InputError when G_s and G_d coincide or G lies on the spin
  // axis (closer than `kMinSeparationMm`), since no frame is then defined.
  explicit CarrierFrame(const CarrierPose& pose);

  const Vec3& origin() const { return origin_; }
  // Columns Xp, Yp, Zp in global coordinates: the matrix M_P0 of eq. 5.
  const Mat3& rotation() const { return rotation_; }

  Vec3 ToGlobal(const Vec3& local) const { return origin_ + rotation_ * local; }
  Vec3 ToLocal(const Vec3& global) const { return rotation_.transpose() * (global - origin_); }

  static constexpr double kMinSeparationMm = 0.1;

 private:
  Vec3 origin_;
  Mat3 rotation_;
};

// Coordinates (α, β, γ) of a carrier point M in the triad basis of a pose,
//   M = G_s + α (G_d − G_s) + β (G − G_s) + γ (G_d − G_s) × (G − G_s).
// For a rigid motion of the carrier they are constant, like the local coordinates of eq. 5, and
// `PointFromTriad` is bilinear in the nine pose coordinates, which makes the exact Jacobian of the
// Newton system a few cross products. `pose` must define a frame (see CarrierFrame).
Vec3 TriadCoordinates(const CarrierPose& pose, const Vec3& point);

inline Vec3 PointFromTriad(const CarrierPose& pose, const Vec3& triad) {
  const Vec3 e1 = pose.gd - pose.gs;
  const Vec3 e2 = pose.g - pose.gs;
  return pose.gs + triad.x() * e1 + triad.y() * e2 + triad.z() * e1.cross(e2);
}

}  // namespace suspopt
