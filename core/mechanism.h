// The immutable, validated model of a suspension mechanism (Pinocchio's Model): geometry at design
// position plus everything the analysis precomputes once.
#pragma once

#include <array>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/carrier_pose.h"
#include "core/mechanism_description.h"

namespace suspopt {

// One constant distance between a chassis joint and a carrier point (eq. 8, 23).
struct DistanceConstraint {
  int carrier_point = 0;  // index into Mechanism::carrier_points()
  int chassis_joint = 0;  // index into Mechanism::chassis_joints()
  Vec3 chassis = Vec3::Zero();
  Vec3 triad = Vec3::Zero();  // the carrier point's TriadCoordinates
  double length = 0.0;
};

struct ChassisJointInfo {
  std::string id;  // "link.joint"
  int link = 0;
  int joint = 0;  // index within the link
  Vec3 position = Vec3::Zero();
  Box envelope;  // unbounded unless the synthesis block gives one
};

class Mechanism {
 public:
  static constexpr int kConstraintCount = 5;  // 6 − 5 = one degree of freedom: the wheel travel

  // Validates `description` and precomputes the design pose, the carrier coordinates and the link
  // lengths. Throws InputError, whose key() names the offending entry, for: non-finite numbers,
  // unknown or duplicate names, a wrong number of joints or carrier points for a link type,
  // coincident joints, zero-length links, mobility ≠ 1, a degenerate wheel or reference point, a
  // bad travel range or a bad synthesis block.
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
  const std::array<DistanceConstraint, kConstraintCount>& constraints() const {
    return constraints_;
  }
  const std::vector<ChassisJointInfo>& chassis_joints() const { return chassis_joints_; }

  // Index of a carrier point or chassis joint ("link.joint") by name; -1 when absent.
  int FindCarrierPoint(std::string_view name) const;
  int FindChassisJoint(std::string_view id) const;

 private:
  void ValidateNames();
  void ComputeWheelAxis();
  void ComputeDesignPose();
  void BuildConstraints();
  void ResolveEnvelopes();
  void ValidateTravel() const;

  MechanismDescription description_;
  Vec3 spin_axis_ = Vec3::UnitY();
  Vec3 outboard_ = Vec3::UnitY();
  double axis_orientation_ = 1.0;
  int reference_point_ = 0;
  CarrierPose design_pose_;
  RigidBodyDistances rigid_distances_;
  std::vector<Vec3> carrier_local_;
  std::vector<Vec3> carrier_triad_;
  std::array<DistanceConstraint, kConstraintCount> constraints_{};
  std::vector<ChassisJointInfo> chassis_joints_;
};

}  // namespace suspopt
