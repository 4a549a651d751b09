// The immutable, validated model of a suspension mechanism (Pinocchio's Model): geometry at design
// position plus everything the analysis precomputes once.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/error.h"
#include "core/kinematics/body_point.h"
#include "core/kinematics/carrier_pose.h"
#include "core/kinematics/driver.h"
#include "core/kinematics/mechanism_description.h"
#include "core/kinematics/position_constraint.h"
#include "core/kinematics/rocker.h"

namespace suspopt {

struct DamperInfo {
  std::string name;
  Vec3 chassis = Vec3::Zero();
  BodyPoint end;  // its lower end: on the carrier, a link or a rocker
  double design_length = 0.0;
  std::optional<double> rate;  // the spring's rate, N/mm
};

// The steering rack, resolved: which chassis joint it moves, along which unit direction.
struct SteeringRack {
  int joint = -1;  // index into Mechanism::chassis_joints()
  Vec3 direction = Vec3::UnitY();
};

struct ChassisJointInfo {
  std::string id;  // "link.joint"
  int link = 0;
  int joint = 0;  // index within the link
  Vec3 position = Vec3::Zero();
  Box envelope;  // unbounded unless the synthesis block gives one (or WithDefaultEnvelopes)
};

class Mechanism {
 public:
  // The links' equations on the carrier: 6 − 5 = one degree of freedom, the wheel travel.
  static constexpr int kConstraintCount = 5;
  // The carrier's unknowns: its three points' nine coordinates but Z_Gs, the driver.
  static constexpr int kCarrierUnknowns = 8;

  // Validates `description` and precomputes the design pose, the carrier coordinates and the link
  // lengths. Throws InputError, whose key() names the offending entry, for: non-finite numbers,
  // unknown or duplicate names, a wrong number of joints or carrier points for a link type,
  // coincident joints, zero-length links or strut axes, mobility ≠ 1, a degenerate wheel or
  // reference point, a bad travel range, a bad steering, rockers, dampers, vehicle or synthesis
  // block; a rocker whose axis is degenerate, whose rod is zero-length, ends on its axis or lies
  // within a degree of a dead point at design.
  explicit Mechanism(MechanismDescription description);

  const MechanismDescription& description() const { return description_; }
  const std::string& name() const { return description_.name; }
  const FrameConvention& frame() const { return description_.frame; }
  double wheel_radius() const { return description_.wheel.radius; }
  const std::vector<CarrierPoint>& carrier_points() const { return description_.carrier; }
  const std::vector<Link>& links() const { return description_.links; }

  // Unit spin axis at design position, pointing outboard.
  const Vec3& spin_axis() const { return spin_axis_; }
  // Unit lateral vector pointing outboard (the wheel's side follows from the sign of its centre's
  // Y).
  const Vec3& outboard() const { return outboard_; }
  // +1 when G_s − G_d points outboard along the spin axis, −1 otherwise; constant over the motion.
  double axis_orientation() const { return axis_orientation_; }

  int reference_point() const { return reference_point_; }
  const CarrierPose& design_pose() const { return design_pose_; }
  const RigidBodyDistances& rigid_distances() const { return rigid_distances_; }
  // Constant coordinates of carrier point i in the carrier frame (eq. 5) and in the triad basis.
  const Vec3& carrier_local(int i) const { return carrier_local_[static_cast<std::size_t>(i)]; }
  const Vec3& carrier_triad(int i) const { return carrier_triad_[static_cast<std::size_t>(i)]; }
  // The five position equations of the links, in link order (a strut's two are consecutive).
  const std::array<PositionConstraint, kConstraintCount>& constraints() const {
    return constraints_;
  }
  const std::vector<ChassisJointInfo>& chassis_joints() const { return chassis_joints_; }
  const std::optional<SteeringRack>& steering() const { return steering_; }
  // The drivers besides the wheel travel (core/kinematics/driver.h): the steering rack, when
  // there is one. A position's DriverValues follow this order.
  const std::vector<Driver>& drivers() const { return drivers_; }
  // The steering rack's index in drivers(), -1 without a rack.
  int rack_driver() const { return rack_driver_; }
  // `rack_mm` as the value of the steering rack (at 0 without one), every other driver at 0.
  DriverValues RackAt(double rack_mm) const;
  const std::vector<RockerInfo>& rockers() const { return rockers_; }
  const std::vector<DamperInfo>& dampers() const { return dampers_; }
  // The unknowns of the position analysis: the carrier's eight, then one angle per rocker. The
  // equations are block triangular (the carrier's do not read the rockers), so the sweep solves
  // the carrier by Newton and each rocker after it in closed form (docs/library.md "Bodies").
  int unknown_count() const { return kCarrierUnknowns + static_cast<int>(rockers_.size()); }
  const std::optional<VehicleDescription>& vehicle() const { return description_.vehicle; }

  // This mechanism with every chassis joint whose envelope is unbounded (the file gives none)
  // inside a box of ±`half_width` mm around its design position: the envelope in force for the
  // optimisation commands (docs/optimisation.md "Envelopes"). `defaulted`, when not null, gets
  // the ids of the joints that took the default.
  Mechanism WithDefaultEnvelopes(double half_width,
                                 std::vector<std::string>* defaulted = nullptr) const;

  // Moves every chassis joint (one per chassis_joints(), in that order) in place, as Pinocchio
  // updates a model: the link lengths (set at design, so they move with their joints), the strut
  // axis, the points on links and the rockers' senses follow; names, envelopes, the design pose
  // and everything else stay. The same mechanism as constructing one from
  // WithChassisJoints(*this, joints) with the envelopes kept as they are, without re-reading the
  // description. Throws InputError where the constructor would for the moved geometry (a
  // zero-length link, a strut without an axis, a point off an SS link's axis), leaving the
  // mechanism as it was; std::invalid_argument for a wrong number of joints.
  void SetChassisJoints(const std::vector<Vec3>& joints);

  // The point `point` (at design, mm) fixed in body `on`: "carrier", a link's name or, with
  // `rockers`, a rocker's, as BodyPointAt places it at any pose. Throws InputError at `key`.on
  // naming `what` (a message's subject) for an unknown body or a link without a body, at
  // `key`.point for a point off the axis of a link that spins about it.
  BodyPoint ResolveBodyPoint(const std::string& on, const Vec3& point, const std::string& what,
                             const std::string& key, bool rockers) const;

  // Index of a carrier point or chassis joint ("link.joint") by name; -1 when absent.
  int FindCarrierPoint(std::string_view name) const;
  int FindChassisJoint(std::string_view id) const;

 private:
  // The names, the links' joint counts and the mobility, then the reference point: the
  // constructor's first step (ValidateNames), in parts.
  void ValidateNames();
  void ValidateCarrierPoints() const;
  void ValidateLink(const Link& link) const;
  void ResolveReferencePoint();
  void ComputeWheelAxis();
  void ComputeDesignPose();
  void BuildConstraints();
  // The geometry of `c` from its chassis joint's position (a link's length at design, a strut's
  // axis normals); throws InputError for a degenerate one.
  void PlaceConstraint(PositionConstraint& c) const;
  void ResolveEnvelopes();
  void ValidateTravel() const;
  void ResolveSteering();
  void ResolveRockers();
  void ResolveDampers();
  void ValidateVehicle() const;

  MechanismDescription description_;
  Vec3 spin_axis_ = Vec3::UnitY();
  Vec3 outboard_ = Vec3::UnitY();
  double axis_orientation_ = 1.0;
  int reference_point_ = 0;
  CarrierPose design_pose_;
  RigidBodyDistances rigid_distances_;
  std::vector<Vec3> carrier_local_;
  std::vector<Vec3> carrier_triad_;
  std::array<PositionConstraint, kConstraintCount> constraints_{};
  std::vector<ChassisJointInfo> chassis_joints_;
  std::optional<SteeringRack> steering_;
  std::vector<Driver> drivers_;
  int rack_driver_ = -1;
  std::vector<RockerInfo> rockers_;
  std::vector<DamperInfo> dampers_;
};

// `mechanism`'s description with its chassis joints (in chassis_joints() order) moved to
// `joints`. The envelopes become explicit boxes, so that they stay where the chassis can hold the
// joints rather than following them; a joint outside its envelope drops it (the file would
// otherwise be invalid; reports say the joint is outside).
MechanismDescription WithChassisJoints(const Mechanism& mechanism, const std::vector<Vec3>& joints);

}  // namespace suspopt
