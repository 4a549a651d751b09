// Binary guiding links between the chassis and the wheel carrier (paper, fig. 1), each of a kind
// (core/kinematics/link_kind.h).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/kinematics/geometry.h"
#include "core/kinematics/link_kind.h"

namespace suspopt {

struct ChassisJoint {
  std::string name;  // the joint's own name; its id in files and reports is "link.joint"
  Vec3 position = Vec3::Zero();
};

struct Link {
  std::string name;
  std::shared_ptr<const LinkKind> kind;  // never null in a Mechanism
  std::vector<ChassisJoint> chassis;     // kind->chassis_joint_count() joints
  std::vector<std::string> carrier;      // kind->carrier_point_count() carrier point names

  std::string JointId(std::size_t joint) const { return name + "." + chassis[joint].name; }
  std::string_view type() const { return kind->name(); }
};

}  // namespace suspopt
