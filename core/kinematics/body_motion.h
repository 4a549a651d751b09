// Where the points of the mechanism's moving bodies are at a carrier pose, in any scalar type
// (double, or a Jet for exact derivatives): the carrier's own points from their triad
// coordinates, a link's from its frame, a rocker's turned by its rod. Hot path: no allocation.
#pragma once

#include <cstddef>

#include "core/kinematics/body_point.h"
#include "core/kinematics/carrier_pose.h"
#include "core/kinematics/mechanism.h"
#include "core/kinematics/rocker.h"

namespace suspopt {

// The carrier point with triad coordinates `triad` (PointFromTriad) in scalar type T.
template <typename T>
Vec3Of<T> FromTriad(const Vec3Of<T>& g, const Vec3Of<T>& gs, const Vec3Of<T>& gd,
                    const Vec3& triad) {
  const Vec3Of<T> e1 = gd - gs;
  const Vec3Of<T> e2 = g - gs;
  return gs + e1 * T(triad.x()) + e2 * T(triad.y()) + e1.cross(e2) * T(triad.z());
}

// The angle of rocker `rocker` from design as reported (RockerInfo::sense applied), rad, for the
// carrier at (g, gs, gd); NaN where its rod cannot reach it.
template <typename T>
T RockerAngleAt(const Mechanism& mechanism, int rocker, const Vec3Of<T>& g, const Vec3Of<T>& gs,
                const Vec3Of<T>& gd);

// `point` for the carrier at (g, gs, gd).
template <typename T>
Vec3Of<T> BodyPointAt(const Mechanism& mechanism, const BodyPoint& point, const Vec3Of<T>& g,
                      const Vec3Of<T>& gs, const Vec3Of<T>& gd) {
  switch (point.body) {
    case Body::kCarrier:
      break;
    case Body::kLink: {
      const auto at = [&](const FramePoint& p) -> Vec3Of<T> {
        return p.on_carrier ? FromTriad(g, gs, gd, p.value) : p.value.cast<T>();
      };
      const Vec3Of<T> o = at(point.frame[0]);
      const Vec3Of<T> e1 = at(point.frame[1]) - o;
      const Vec3Of<T> e2 = at(point.frame[2]) - o;
      const Vec3& c = point.coefficients;
      return o + e1 * T(c.x()) + e2 * T(c.y()) + e1.cross(e2) * T(c.z());
    }
    case Body::kRocker: {
      const RockerInfo& r = mechanism.rockers()[static_cast<std::size_t>(point.index)];
      return r.Turned(point.coefficients, r.Angle(BodyPointAt(mechanism, r.rod_end, g, gs, gd)));
    }
  }
  return FromTriad(g, gs, gd, point.coefficients);
}

template <typename T>
T RockerAngleAt(const Mechanism& mechanism, int rocker, const Vec3Of<T>& g, const Vec3Of<T>& gs,
                const Vec3Of<T>& gd) {
  const RockerInfo& r = mechanism.rockers()[static_cast<std::size_t>(rocker)];
  return T(r.sense) * r.Angle(BodyPointAt(mechanism, r.rod_end, g, gs, gd));
}

// The first rocker (index) whose rod has reached or passed a dead point at `pose`
// (RockerInfo::Reach not below 1 − 1e-9: the rod in line with the arm, where the angle's rate
// is infinite); −1 when every rocker assembles.
int RockerAtDeadPoint(const Mechanism& mechanism, const CarrierPose& pose);

}  // namespace suspopt
