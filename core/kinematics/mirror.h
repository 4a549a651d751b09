// A corner mirrored through the car's centre plane (y = 0): the other side of an axle from one
// corner's file (docs/library.md "Mirrored corners").
#pragma once

#include "core/kinematics/mechanism_description.h"

namespace suspopt {

// `corner` with every point and direction reflected through the coordinate planes whose axes
// `signs` negates (each entry +1 or −1; (1, −1, 1) is the centre plane): the wheel, its spin axis
// point, the carrier points, the chassis joints, the rockers, the dampers, the rack's direction,
// the axle block's bars and heave link, and the envelopes' boxes. Everything else stays (names,
// travel, static angles, the frame, the vehicle data, the scale coefficients).
MechanismDescription Reflected(MechanismDescription corner, const Vec3& signs);

// Reflected through the centre plane (y → −y in the file's frame, whichever way y points). The
// mirrored corner's curves are the original's, every lateral coordinate negated: the static angles
// are per-side quantities (docs/conventions.md). Its own rack is mirrored too (its positive rack
// steers its wheel as the original's steers), so on an axle whose rack moves both track rods one
// way the mirrored corner sees the rack's value negated. Mirrored(Mirrored(d)) is d.
MechanismDescription Mirrored(MechanismDescription corner);

// A point mirrored through the car's centre plane y = 0 (either lateral sense).
inline Vec3 MirroredPoint(const Vec3& p) { return Vec3(p.x(), -p.y(), p.z()); }

}  // namespace suspopt
