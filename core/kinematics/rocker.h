// A rocker (bell crank): a body pivoting on the chassis about a fixed axis, turned by a rod (a
// pushrod or pullrod: a distance link) from a point of the carrier or of a link. Its one
// coordinate, the angle about the axis, follows from the carrier's pose in closed form, so the
// position analysis solves it after the carrier's Newton system: the mechanism's equations are
// block triangular (docs/library.md "Bodies"). Hot path: fixed-size types, no allocation, any
// scalar type (a Jet gives the angle's exact derivative along the travel).
#pragma once

#include <cmath>
#include <optional>
#include <string>

#include "core/kinematics/body_point.h"
#include "core/kinematics/geometry.h"

namespace suspopt {

// The rocker as the mechanism resolves it. The rod's rocker end R turns on a circle about the
// axis: R(θ) = centre + cos θ · arm + sin θ · arm_normal, |arm| = |arm_normal| = the circle's
// radius ρ, and |R(θ) − P| = rod_length for the rod's lower end P. With d = centre − P that is
// a cos θ + b sin θ = k (a = 2 arm·d, b = 2 arm_normal·d, k = L² − |d|² − ρ²), solved as
// θ = atan2(b, a) + branch · acos(k / √(a² + b²)), branch the sign that gives θ = 0 at design.
struct RockerInfo {
  std::string name;
  Vec3 pivot = Vec3::Zero();       // the axis' first chassis point
  Vec3 axis = Vec3::UnitX();       // unit, from the first chassis point to the second
  BodyPoint rod_end;               // P: on the carrier or a link
  Vec3 centre = Vec3::Zero();      // of the rod's rocker end's circle
  Vec3 arm = Vec3::Zero();         // R(0) − centre
  Vec3 arm_normal = Vec3::Zero();  // axis × arm
  double rod_length = 0.0;
  double branch = 1.0;
  // +1 or −1: the sign that makes the reported angle grow in bump at design (docs/conventions.md).
  double sense = 1.0;
  // A torsion bar on the axis: its rate, N·m/deg.
  std::optional<double> torsion_rate;

  // How close the rod's lower end at `p` leaves the rocker to its dead points: |k| / √(a² + b²),
  // which reaches 1 where the rod and the rocker's arm fall in line; beyond 1 the rod cannot
  // reach the rocker (no position exists on this branch).
  double Reach(const Vec3& p) const {
    const Closure<double> c = ClosureAt(p);
    return std::abs(c.k) / std::sqrt(c.a * c.a + c.b * c.b);
  }

  // θ, right-handed about `axis`, from design, rad, in (−π, π], for the rod's lower end at `p`.
  // NaN beyond the dead points (Reach(p) > 1).
  template <typename T>
  T Angle(const Vec3Of<T>& p) const {
    using std::acos;
    using std::atan2;
    using std::cos;
    using std::sin;
    using std::sqrt;
    const Closure<T> c = ClosureAt(p);
    const T theta = atan2(c.b, c.a) + T(branch) * acos(c.k / sqrt(c.a * c.a + c.b * c.b));
    return atan2(sin(theta), cos(theta));
  }

  // The rod's equation a cos θ + b sin θ = k for its lower end at `p`.
  template <typename T>
  struct Closure {
    T a, b, k;
  };
  template <typename T>
  Closure<T> ClosureAt(const Vec3Of<T>& p) const {
    const Vec3Of<T> d = centre.cast<T>() - p;
    return {T(2.0) * arm.cast<T>().dot(d), T(2.0) * arm_normal.cast<T>().dot(d),
            T(rod_length * rod_length - arm.squaredNorm()) - d.squaredNorm()};
  }

  // A point of the rocker, `design` at design, turned by θ about the axis (Rodrigues).
  template <typename T>
  Vec3Of<T> Turned(const Vec3& design, const T& theta) const {
    using std::cos;
    using std::sin;
    const Vec3 r = design - pivot;
    const Vec3 along = axis * axis.dot(r);
    const Vec3 across = r - along;
    return (pivot + along).cast<T>() + across.cast<T>() * cos(theta) +
           axis.cross(across).cast<T>() * sin(theta);
  }
};

}  // namespace suspopt
