#include "core/kinematics/axle_design.h"

#include <algorithm>
#include <utility>

#include "core/kinematics/mirror.h"

namespace suspopt {
namespace {

BodyPointDescription MirroredBodyPoint(const BodyPointDescription& p) {
  return {.on = p.on, .point = MirroredPoint(p.point)};
}

bool Has(const std::vector<AxlePointGroup>& groups, AxlePointGroup group) {
  return std::find(groups.begin(), groups.end(), group) != groups.end();
}

using Visit = std::function<void(const AxlePointRef&, Vec3&)>;

// A corner's own points: its links' chassis joints, its rockers' and its dampers'.
void VisitCorner(MechanismDescription& corner, Side side, const std::vector<AxlePointGroup>& groups,
                 const Visit& visit) {
  const auto at = [&](AxlePointGroup group, std::string name, Vec3& point,
                      std::array<bool, 3> free = {true, true, true}) {
    if (Has(groups, group)) {
      visit({.side = side, .group = group, .name = std::move(name), .free = free}, point);
    }
  };
  for (Link& link : corner.links) {
    // The two joints of an R pair slide along their axis without changing anything: the
    // coordinate most aligned with it stays (the whole-mechanism problem's rule).
    std::array<bool, 3> free{true, true, true};
    if (link.chassis.size() == 2) {
      int along = 0;
      (link.chassis[1].position - link.chassis[0].position).cwiseAbs().maxCoeff(&along);
      free[static_cast<std::size_t>(along)] = false;
    }
    for (ChassisJoint& joint : link.chassis) {
      at(AxlePointGroup::kJoints, link.name + "." + joint.name, joint.position, free);
    }
  }
  for (RockerDescription& rocker : corner.rockers) {
    at(AxlePointGroup::kRockers, rocker.name + ".axis[0]", rocker.axis[0]);
    at(AxlePointGroup::kRockers, rocker.name + ".axis[1]", rocker.axis[1]);
    at(AxlePointGroup::kRockers, rocker.name + ".rod.rocker_point", rocker.rod.rocker_point);
    at(AxlePointGroup::kRockers, rocker.name + ".rod.point", rocker.rod.point);
  }
  for (DamperDescription& damper : corner.dampers) {
    at(AxlePointGroup::kDampers, damper.name + ".chassis", damper.chassis);
    at(AxlePointGroup::kDampers, damper.name + ".point", damper.point);
  }
}

}  // namespace

AxleDesign WithExplicitRight(AxleDesign design, const std::string& right_file) {
  if (!design.mirrored() || !design.left.axle) return design;
  MechanismDescription right = design.left;
  right.axle.reset();
  design.right = Mirrored(std::move(right));
  AxleDescription& axle = *design.left.axle;
  axle.right_file = right_file;
  if (auto& bar = axle.anti_roll_bar) {
    bar->right = AntiRollBarSide{.arm = MirroredPoint(bar->left.arm),
                                 .drop = MirroredBodyPoint(bar->left.drop)};
  }
  if (auto& bar = axle.t_bar) {
    bar->right =
        TBarSide{.end = MirroredPoint(bar->left.end), .drop = MirroredBodyPoint(bar->left.drop)};
  }
  if (auto& link = axle.heave_link) link->right = MirroredBodyPoint(link->left);
  return design;
}

std::string_view NameOf(AxlePointGroup group) {
  switch (group) {
    case AxlePointGroup::kJoints:
      return "joints";
    case AxlePointGroup::kRockers:
      return "rockers";
    case AxlePointGroup::kDampers:
      return "dampers";
    case AxlePointGroup::kBars:
      return "bars";
  }
  return "";
}

std::optional<AxlePointGroup> AxlePointGroupNamed(std::string_view name) {
  for (AxlePointGroup group : kAxlePointGroups) {
    if (NameOf(group) == name) return group;
  }
  return std::nullopt;
}

void ForEachAxlePoint(AxleDesign& design, const std::vector<AxlePointGroup>& groups,
                      const Visit& visit) {
  VisitCorner(design.left, Side::kLeft, groups, visit);
  if (design.right) VisitCorner(*design.right, Side::kRight, groups, visit);
  if (!design.left.axle || !Has(groups, AxlePointGroup::kBars)) return;
  AxleDescription& axle = *design.left.axle;
  const auto at = [&](Side side, std::string name, Vec3& point,
                      std::array<bool, 3> free = {true, true, true}) {
    visit({.side = side, .group = AxlePointGroup::kBars, .name = std::move(name), .free = free},
          point);
  };
  if (auto& bar = axle.anti_roll_bar) {
    at(Side::kLeft, bar->name + ".axis[0]", bar->axis[0]);
    if (!design.mirrored()) at(Side::kRight, bar->name + ".axis[1]", bar->axis[1]);
    at(Side::kLeft, bar->name + ".left.arm", bar->left.arm);
    at(Side::kLeft, bar->name + ".left.drop_link.point", bar->left.drop.point);
    if (bar->right) {
      at(Side::kRight, bar->name + ".right.arm", bar->right->arm);
      at(Side::kRight, bar->name + ".right.drop_link.point", bar->right->drop.point);
    }
  }
  if (auto& bar = axle.t_bar) {
    at(Side::kLeft, bar->name + ".pivot", bar->pivot, {true, false, true});
    at(Side::kLeft, bar->name + ".left.end", bar->left.end);
    at(Side::kLeft, bar->name + ".left.drop_link.point", bar->left.drop.point);
    if (bar->right) {
      at(Side::kRight, bar->name + ".right.end", bar->right->end);
      at(Side::kRight, bar->name + ".right.drop_link.point", bar->right->drop.point);
    }
  }
  if (auto& link = axle.heave_link) {
    at(Side::kLeft, link->name + ".left.point", link->left.point);
    if (link->right) at(Side::kRight, link->name + ".right.point", link->right->point);
  }
}

void Reconcile(AxleDesign& design) {
  if (!design.mirrored() || !design.left.axle) return;
  if (auto& bar = design.left.axle->anti_roll_bar) bar->axis[1] = MirroredPoint(bar->axis[0]);
}

}  // namespace suspopt
