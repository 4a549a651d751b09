// An axle as a design: the descriptions an AxleMechanism is built from, and the points of them an
// optimisation may move (docs/axles.md "Optimising an axle"): the links' chassis joints, the
// rockers' axes and rod ends, the dampers' ends, the bars' bearings, arms and drop links.
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/error.h"
#include "core/kinematics/axle_mechanism.h"
#include "core/kinematics/geometry.h"
#include "core/kinematics/mechanism_description.h"

namespace suspopt {

// The axle's files: the left corner with its axle block and, for an axle that names one, the
// right corner (without one).
struct AxleDesign {
  MechanismDescription left;
  std::optional<MechanismDescription> right = std::nullopt;

  bool mirrored() const { return !right.has_value(); }
  // AxleMechanism(left, right): its InputErrors for a design that is not a valid axle.
  AxleMechanism Build() const { return AxleMechanism(left, right); }
};

// The same axle with an explicit right corner: the left one mirrored, the bar's and the heave
// link's right sides the mirrors of their left ones, the block naming `right_file`. Builds the
// same AxleMechanism (every column equal); its right side can then move on its own. Returns
// `design` unchanged when it already has a right corner.
AxleDesign WithExplicitRight(AxleDesign design, const std::string& right_file);

// The kinds of point an axle optimisation moves, each a group the user names (--vary).
enum class AxlePointGroup {
  kJoints,   // the links' chassis joints (the rack's inner joint among them); an R pair's without
             // the coordinate most aligned with its axis, along which it changes nothing
  kRockers,  // each rocker's two axis points, its rod's ends on the rocker and on its body
  kDampers,  // each damper's chassis and body ends
  kBars,     // a U-bar's bearings (a mirrored axle's: the left one, its mirror follows), arms and
             // drop links; a T-bar's pivot (x and z: it stays on the centre plane), ends and drop
             // links; a heave link's ends
};
inline constexpr std::array<AxlePointGroup, 4> kAxlePointGroups{
    AxlePointGroup::kJoints, AxlePointGroup::kRockers, AxlePointGroup::kDampers,
    AxlePointGroup::kBars};
// "joints", "rockers", "dampers", "bars": the one registry of the groups' names.
std::string_view NameOf(AxlePointGroup group);
// The group named `name`, or nullopt.
std::optional<AxlePointGroup> AxlePointGroupNamed(std::string_view name);

// One movable point of a design: where it is and which of its coordinates may move.
struct AxlePointRef {
  Side side = Side::kLeft;  // the corner whose file holds it (the axle's bars: the left's)
  AxlePointGroup group = AxlePointGroup::kJoints;
  std::string name;                            // "lower_arm.front", "rocker.rod.rocker_point", ...
  std::array<bool, 3> free{true, true, true};  // the coordinates that may move
};

// Calls `visit(ref, point)` for every point of `groups` in `design`, in a fixed order (the left
// corner's, then the right's, then the axle's bars), with `point` the design's own coordinate to
// read or assign. On a mirrored design only the left corner's points are visited. After assigning,
// call Reconcile.
void ForEachAxlePoint(AxleDesign& design, const std::vector<AxlePointGroup>& groups,
                      const std::function<void(const AxlePointRef&, Vec3&)>& visit);

// Restores what ties points together after they moved: a mirrored U-bar's right bearing is the
// mirror of its left one (the bar crosses the car).
void Reconcile(AxleDesign& design);

}  // namespace suspopt
