// Binary guiding links between the chassis and the wheel carrier (paper, fig. 1).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/kinematics/geometry.h"

namespace suspopt {

// First letter: the chassis side, second: the carrier side. S = spherical joint, R = revolute
// joint materialised by two spherical joints. kStrut: a McPherson strut, its top mount (one chassis
// joint) kept on an axis fixed in the carrier through one carrier point (two equations).
enum class LinkType { kSS, kRS, kSR, kRR, kStrut };

std::string_view ToString(LinkType type);
// "SS", "RS", "SR", "RR" or "strut"; nullopt otherwise.
std::optional<LinkType> ParseLinkType(std::string_view word);

// Number of chassis joints (1 for S, 2 for R) and carrier points of a link type.
int ChassisJointCount(LinkType type);
int CarrierPointCount(LinkType type);
// Scalar constraints a link adds: one constant distance per (chassis joint, carrier point) pair;
// two for a strut (the top mount on the axis).
inline int ConstraintCount(LinkType type) {
  if (type == LinkType::kStrut) return 2;
  return ChassisJointCount(type) * CarrierPointCount(type);
}

struct ChassisJoint {
  std::string name;  // the joint's own name; its id in files and reports is "link.joint"
  Vec3 position = Vec3::Zero();
};

struct Link {
  std::string name;
  LinkType type = LinkType::kSS;
  std::vector<ChassisJoint> chassis;  // ChassisJointCount(type) joints
  std::vector<std::string> carrier;   // CarrierPointCount(type) carrier point names

  std::string JointId(std::size_t joint) const { return name + "." + chassis[joint].name; }
};

}  // namespace suspopt
