// The position equations between a chassis joint and a carrier point, one kind per type: each
// supplies its residual with its row of ∂F/∂pose, its term of a driver's column, its curvature term
// along a pose direction, its derivative with respect to its chassis joint and its placement (its
// parameters from the design). The constraint equations, the Newton sweep, the pose sensitivities
// and the whole-mechanism problem visit the kind (std::visit), so the library's kinds are types
// here with their entry in ConstraintKind, and a program's own kind is a UserConstraintKind
// (docs/library.md "Link kinds"): no other code assumes which kinds exist. Hot path: fixed-size
// types, no allocation.
#pragma once

#include <Eigen/Core>
#include <concepts>
#include <memory>
#include <string_view>
#include <variant>

#include "core/common/error.h"
#include "core/kinematics/carrier_pose.h"
#include "core/kinematics/driver.h"
#include "core/kinematics/geometry.h"

namespace suspopt {

// The carrier's triad at a pose: e1 = G_d − G_s, e2 = G − G_s, e3 = e1 × e2. A carrier point with
// triad coordinates t is G_s + t_x e1 + t_y e2 + t_z e3 (PointFromTriad).
struct PoseTriad {
  Vec3 gs, e1, e2, e3;
  explicit PoseTriad(const CarrierPose& pose)
      : gs(pose.gs), e1(pose.gd - pose.gs), e2(pose.g - pose.gs), e3(e1.cross(e2)) {}
  Vec3 Point(const Vec3& t) const { return gs + t.x() * e1 + t.y() * e2 + t.z() * e3; }
  Vec3 Direction(const Vec3& t) const { return t.x() * e1 + t.y() * e2 + t.z() * e3; }
};

// The triad's first and second derivatives along a pose direction v: v1 = v_Gd − v_Gs,
// v2 = v_G − v_Gs, v3 = v1 × e2 + e1 × v2, and the curvature 2 v1 × v2 of e3.
struct TriadMotion {
  Vec3 gs, v1, v2, v3, a3;
  TriadMotion(const PoseTriad& triad, const CarrierPose& v)
      : gs(v.gs),
        v1(v.gd - v.gs),
        v2(v.g - v.gs),
        v3(v1.cross(triad.e2) + triad.e1.cross(v2)),
        a3(2.0 * v1.cross(v2)) {}
  Vec3 Direction(const Vec3& t) const { return t.x() * v1 + t.y() * v2 + t.z() * v3; }
};

// One row of ∂F/∂pose: the derivatives with respect to G, G_s and G_d.
struct PoseRow {
  Vec3 g = Vec3::Zero();
  Vec3 gs = Vec3::Zero();
  Vec3 gd = Vec3::Zero();
};

// What a kind's derivative with respect to its chassis joint reads: the carrier point at the pose
// and at design, the joint as displaced (by its driver) and at design, and the two poses.
struct JointContext {
  Vec3 point;         // M at the pose
  Vec3 design_point;  // M at design
  Vec3 chassis;       // C, moved by its driver
  Vec3 design_chassis;
  const CarrierPose* pose;
  const CarrierPose* design_pose;
};

// What a kind reads to set its parameters at design: the joint and the carrier point there, the
// design pose, and the names its error messages quote (views valid during the call).
struct ConstraintPlacement {
  Vec3 chassis = Vec3::Zero();
  Vec3 point = Vec3::Zero();
  CarrierPose design_pose = {};
  std::string_view link = {};
  std::string_view joint = {};          // "link.joint"
  std::string_view carrier_point = {};  // the carrier point's name
};

// |M − C| = length, written (|M − C|² − l²) / (2 l): the paper's eq. 23 divided by a constant, so
// its roots and Newton iterates are the paper's while the residual reads as a length error in mm.
struct DistanceConstraint {
  double length = 0.0;

  double Residual(const PoseTriad& triad, const Vec3& t, const Vec3& m, const Vec3& chassis,
                  PoseRow* row) const;
  double DriverTerm(const PoseTriad& triad, const Vec3& m, const Vec3& chassis,
                    const Vec3& direction) const;
  double Curvature(const PoseTriad& triad, const TriadMotion& motion, const Vec3& t, const Vec3& m,
                   const Vec3& chassis) const;
  // A length defined at design moves with its joint.
  Vec3 JointDerivative(const JointContext& at) const;
  // The length at design; throws InputError (key links.LINK) when the point and joint coincide.
  void Place(const ConstraintPlacement& at);
};

// n · (C − M) = 0: a strut's top mount on the strut axis, n a unit normal of the axis fixed in
// the carrier, n = a e1 + b e2 + c e3 with (a, b, c) = normal_triad. A strut has two, normal 0
// and normal 1 (Mechanism's rule: n1 = unit(u × e_k), e_k the coordinate axis least aligned with
// u = unit(T − M), n2 = u × n1), whose design directions turn with the top mount.
struct PointOnLineConstraint {
  Vec3 normal_triad = Vec3::Zero();
  int normal = 0;

  double Residual(const PoseTriad& triad, const Vec3& t, const Vec3& m, const Vec3& chassis,
                  PoseRow* row) const;
  double DriverTerm(const PoseTriad& triad, const Vec3& m, const Vec3& chassis,
                    const Vec3& direction) const;
  double Curvature(const PoseTriad& triad, const TriadMotion& motion, const Vec3& t, const Vec3& m,
                   const Vec3& chassis) const;
  // The axis defined at design through its top mount turns with it.
  Vec3 JointDerivative(const JointContext& at) const;
  // The normal `normal` of the axis through the carrier point and the top mount at design; throws
  // InputError (key links.LINK) when they coincide.
  void Place(const ConstraintPlacement& at);
};

// A kind of a program's own (a test's, a user's joint): the same members, virtual, so that it
// needs no change to the library; the built-in kinds stay inline in the Newton sweep's loop and
// only a mechanism that uses such a kind pays a virtual call per equation. Immutable, so that
// copies of a mechanism share it across threads: placing makes a new one.
class UserConstraintKind {
 public:
  virtual ~UserConstraintKind() = default;
  // As DistanceConstraint's: the residual (mm) with its row of ∂F/∂pose when `row` is not null,
  // ∂F/∂(driver value) for a joint moved along `direction`, d²F along the pose direction of
  // `motion`, and ∂F/∂(chassis joint) with the parameters defined at design moving with it.
  virtual double Residual(const PoseTriad& triad, const Vec3& t, const Vec3& m, const Vec3& chassis,
                          PoseRow* row) const = 0;
  virtual double DriverTerm(const PoseTriad& triad, const Vec3& m, const Vec3& chassis,
                            const Vec3& direction) const = 0;
  virtual double Curvature(const PoseTriad& triad, const TriadMotion& motion, const Vec3& t,
                           const Vec3& m, const Vec3& chassis) const = 0;
  virtual Vec3 JointDerivative(const JointContext& at) const = 0;
  // This kind with its parameters set from the design `at` (never null); throws InputError with
  // key "links.LINK" when `at` is degenerate for it.
  virtual std::shared_ptr<const UserConstraintKind> Placed(const ConstraintPlacement& at) const = 0;
};

// The ConstraintKind alternative that holds a UserConstraintKind.
struct UserConstraint {
  std::shared_ptr<const UserConstraintKind> kind;

  double Residual(const PoseTriad& triad, const Vec3& t, const Vec3& m, const Vec3& chassis,
                  PoseRow* row) const {
    return kind->Residual(triad, t, m, chassis, row);
  }
  double DriverTerm(const PoseTriad& triad, const Vec3& m, const Vec3& chassis,
                    const Vec3& direction) const {
    return kind->DriverTerm(triad, m, chassis, direction);
  }
  double Curvature(const PoseTriad& triad, const TriadMotion& motion, const Vec3& t, const Vec3& m,
                   const Vec3& chassis) const {
    return kind->Curvature(triad, motion, t, m, chassis);
  }
  Vec3 JointDerivative(const JointContext& at) const { return kind->JointDerivative(at); }
  void Place(const ConstraintPlacement& at) { kind = kind->Placed(at); }
};

// What every kind supplies, checked at compile time for each alternative of ConstraintKind: a kind
// missing a member or returning another type fails the static_assert below.
template <class K>
concept PositionConstraintKind = requires(const K& k, K& placed, const PoseTriad& triad,
                                          const TriadMotion& motion, const Vec3& v, PoseRow* row,
                                          const JointContext& at,
                                          const ConstraintPlacement& design) {
  { k.Residual(triad, v, v, v, row) } -> std::same_as<double>;
  { k.DriverTerm(triad, v, v, v) } -> std::same_as<double>;
  { k.Curvature(triad, motion, v, v, v) } -> std::same_as<double>;
  { k.JointDerivative(at) } -> std::same_as<Vec3>;
  { placed.Place(design) } -> std::same_as<void>;
};

using ConstraintKind = std::variant<DistanceConstraint, PointOnLineConstraint, UserConstraint>;

namespace internal {
template <class Variant>
struct AllConstraintKinds;
template <class... Kinds>
struct AllConstraintKinds<std::variant<Kinds...>> {
  static constexpr bool value = (PositionConstraintKind<Kinds> && ...);
};
}  // namespace internal
static_assert(internal::AllConstraintKinds<ConstraintKind>::value,
              "every alternative of ConstraintKind is a PositionConstraintKind");

// One scalar position equation between a chassis joint and a carrier point.
struct PositionConstraint {
  ConstraintKind kind;
  int carrier_point = 0;  // index into Mechanism::carrier_points()
  int chassis_joint = 0;  // index into Mechanism::chassis_joints()
  Vec3 chassis = Vec3::Zero();
  Vec3 triad = Vec3::Zero();  // the carrier point's TriadCoordinates
  // The driver (index into Mechanism::drivers()) that moves the chassis joint, -1 for none; the
  // joint is then at chassis + value · driver_direction (a copy of the driver's unit direction).
  int driver = -1;
  Vec3 driver_direction = Vec3::Zero();

  // The joint where its driver has moved it.
  Vec3 ChassisAt(const DriverValues& inputs) const {
    return driver < 0 ? chassis : Vec3(chassis + inputs[driver] * driver_direction);
  }
  // The residual at `pose`, by the kind: a length error in mm.
  double ResidualAt(const CarrierPose& pose, const DriverValues& inputs) const;
};

// The residuals, driver terms and curvatures are defined here, inline, because the Newton sweep
// evaluates them for every constraint at every iterate: defined out of line they made
// sweep_benchmark's Sweep/* about 1.3x slower.

inline double DistanceConstraint::Residual(const PoseTriad& triad, const Vec3& t, const Vec3& m,
                                           const Vec3& chassis, PoseRow* row) const {
  const Vec3 diff = m - chassis;
  if (row != nullptr) {
    // With w = (M − C)/l and M = G_s + α e1 + β e2 + γ e1 × e2:
    //   ∂F/∂G = β w + γ (w × e1),  ∂F/∂G_d = α w − γ (w × e2),  ∂F/∂G_s = w − ∂F/∂G − ∂F/∂G_d.
    const Vec3 w = diff / length;
    row->g = t.y() * w + t.z() * w.cross(triad.e1);
    row->gd = t.x() * w - t.z() * w.cross(triad.e2);
    row->gs = w - row->g - row->gd;
  }
  return (diff.squaredNorm() - length * length) / (2.0 * length);
}

inline double DistanceConstraint::DriverTerm(const PoseTriad&, const Vec3& m, const Vec3& chassis,
                                             const Vec3& direction) const {
  return -(m - chassis).dot(direction) / length;
}

inline double DistanceConstraint::Curvature(const PoseTriad&, const TriadMotion& motion,
                                            const Vec3& t, const Vec3& m,
                                            const Vec3& chassis) const {
  const Vec3 dm = motion.gs + motion.Direction(t);
  const Vec3 ddm = t.z() * motion.a3;
  return (dm.squaredNorm() + (m - chassis).dot(ddm)) / length;
}

inline double PointOnLineConstraint::Residual(const PoseTriad& triad, const Vec3& t, const Vec3& m,
                                              const Vec3& chassis, PoseRow* row) const {
  // F = n · w with w = C − M and n = a e1 + b e2 + c e1 × e2, both bilinear in the pose:
  //   ∂F/∂e1 = a w + c (e2 × w) − α n − γ (e2 × n),
  //   ∂F/∂e2 = b w + c (w × e1) − β n − γ (n × e1),  ∂F/∂G_s = −n − ∂F/∂e1 − ∂F/∂e2.
  const Vec3& k = normal_triad;
  const Vec3 n = triad.Direction(k);
  const Vec3 w = chassis - m;
  if (row != nullptr) {
    row->gd = k.x() * w + k.z() * triad.e2.cross(w) - t.x() * n - t.z() * triad.e2.cross(n);
    row->g = k.y() * w + k.z() * w.cross(triad.e1) - t.y() * n - t.z() * n.cross(triad.e1);
    row->gs = -n - row->gd - row->g;
  }
  return n.dot(w);
}

inline double PointOnLineConstraint::DriverTerm(const PoseTriad& triad, const Vec3&, const Vec3&,
                                                const Vec3& direction) const {
  return triad.Direction(normal_triad).dot(direction);
}

inline double PointOnLineConstraint::Curvature(const PoseTriad& triad, const TriadMotion& motion,
                                               const Vec3& t, const Vec3& m,
                                               const Vec3& chassis) const {
  const Vec3& k = normal_triad;
  const Vec3 n = triad.Direction(k);
  const Vec3 dn = motion.Direction(k);
  const Vec3 ddn = k.z() * motion.a3;
  const Vec3 dm = motion.gs + motion.Direction(t);
  const Vec3 ddm = t.z() * motion.a3;
  return ddn.dot(chassis - m) - 2.0 * dn.dot(dm) - n.dot(ddm);
}

}  // namespace suspopt
