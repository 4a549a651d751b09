// A point fixed in one of the mechanism's moving bodies, as the mechanism resolves it once: on the
// carrier, on a link's body or on a rocker. Dampers' lower ends and rockers' rods are such points;
// BodyPointAt (core/kinematics/body_motion.h) places one at a carrier pose.
#pragma once

#include <array>

#include "core/kinematics/geometry.h"

namespace suspopt {

enum class Body {
  kCarrier,  // the wheel carrier: the point's triad coordinates
  kLink,     // a link's body, which moves with the carrier points and chassis joints it holds
  kRocker,   // a rocker, turned about its chassis axis by its rod (core/kinematics/rocker.h)
};

// A point of a link's frame: a carrier point (its triad coordinates) or a chassis joint (fixed).
struct FramePoint {
  bool on_carrier = false;
  Vec3 value = Vec3::Zero();  // triad coordinates when on_carrier, else the joint's position
};

struct BodyPoint {
  Body body = Body::kCarrier;
  int index = -1;  // the link's or the rocker's index; -1 on the carrier
  // A link's frame o, p1, p2 (p2 = o for an SS link, whose body is its axis).
  std::array<FramePoint, 3> frame{};
  // On the carrier: triad coordinates; on a link: coordinates in the frame (o + c_x (p1 − o) +
  // c_y (p2 − o) + c_z (p1 − o) × (p2 − o)); on a rocker: the point at design.
  Vec3 coefficients = Vec3::Zero();
};

}  // namespace suspopt
