// An axle: two corners, a left and a right, joined by what acts across the car — one steering
// rack moving both track rods, a U-bar or T-bar anti-roll bar, a heave link (docs/axles.md).
// Immutable, as Mechanism is: the per-sweep state lives in AxleSweepData
// (core/kinematics/axle_sweep.h).
//
// Each corner stays a one-degree-of-freedom Mechanism driven by its own wheel travel and the
// rack. The bar's arms are rockers of their corners, about the bar's axis, turned by the drop
// links; the bar's twist is the difference of their angles, and the heave link joins two points
// of the corners' bodies. Neither constrains the corners (the bar is a spring, the heave link the
// rod of one), so an axle position is its two corners' positions and the axle's quantities read
// both.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "core/common/error.h"
#include "core/kinematics/body_point.h"
#include "core/kinematics/driver.h"
#include "core/kinematics/mechanism.h"
#include "core/kinematics/mechanism_description.h"
#include "core/kinematics/t_bar.h"

namespace suspopt {

enum class Side { kLeft = 0, kRight = 1 };
inline constexpr std::array<Side, 2> kSides{Side::kLeft, Side::kRight};
inline std::size_t IndexOf(Side side) { return static_cast<std::size_t>(side); }
// "_left", "_right": the suffix of a corner's column in an axle's table.
std::string_view SuffixOf(Side side);
// "left", "right".
std::string_view NameOf(Side side);

// The bar as the axle resolves it: each side's arm is rocker `rocker[side]` of that corner.
struct AntiRollBarInfo {
  std::string name;
  std::array<int, 2> rocker{-1, -1};  // index into each corner's Mechanism::rockers()
  std::optional<double> rate;         // N·m per degree of twist
};

struct HeaveLinkInfo {
  std::string name;
  std::array<BodyPoint, 2> ends{};  // on the left and the right corner's bodies
  double design_length = 0.0;       // mm
};

class AxleMechanism {
 public:
  // `left` is a corner file's description with an `axle` block; `right` the right corner's, read
  // from the block's right file, for an axle that names one (unset for `right: mirror`). The bar's
  // arms join the corners as rockers named after the bar. Throws InputError whose key names the
  // entry (axle..., or the corner's own keys from Mechanism's constructor) for: no axle block; a
  // right corner given with `right: mirror`, or missing for a right file; a left corner whose wheel
  // is not on the car's left or a right one not on its right; corners in different frames; one
  // corner with a rack and the other without; racks that are not parallel; a bar whose axis a
  // mirrored axle's mirror does not map onto itself; a bar or heave link without its right side on
  // an axle with an explicit right corner; a bar's name taken by a rocker, a damper or a link; a
  // non-positive or absurd bar rate; a heave link whose ends coincide at design; a U-bar and a
  // T-bar together; a T-bar whose pivot or crossbar midpoint is off the car's centre plane (y =
  // 0), whose crossbar ends lie on its stem's line, or whose drop link has no length.
  explicit AxleMechanism(MechanismDescription left,
                         std::optional<MechanismDescription> right = std::nullopt);

  const std::string& name() const { return name_; }
  const FrameConvention& frame() const { return corners_[0].frame(); }
  const Mechanism& corner(Side side) const { return corners_[IndexOf(side)]; }
  bool mirrored() const { return mirrored_; }
  // Both corners steer: one rack, whose value is the left corner's rack value (mm, + along the
  // left corner's steering.direction), moves both track rods.
  bool steers() const { return corners_[0].steering().has_value(); }
  // The value `side`'s own rack driver takes per mm of the axle's rack: +1 or −1 (a mirrored
  // corner's rack direction is mirrored, so a lateral rack reads −1 on the right).
  double rack_sign(Side side) const { return rack_sign_[IndexOf(side)]; }
  // `side`'s driver values with the axle's rack at `rack_mm` (all 0 without a rack).
  DriverValues InputsAt(Side side, double rack_mm) const;

  const std::optional<AntiRollBarInfo>& anti_roll_bar() const { return anti_roll_bar_; }
  const std::optional<TBarInfo>& t_bar() const { return t_bar_; }
  const std::optional<HeaveLinkInfo>& heave_link() const { return heave_link_; }
  const std::optional<VehicleDescription>& vehicle() const { return corners_[0].vehicle(); }

 private:
  AxleMechanism(std::array<MechanismDescription, 2> corners, const MechanismDescription& left);
  // The constructor's steps: the corners' sides, frames and racks; each block of the axle.
  void CheckCorners();
  void ResolveAntiRollBar(const AntiRollBarDescription& bar);
  void ResolveTBar(const TBarDescription& bar);
  void ResolveHeaveLink(const HeaveLinkDescription& link);

  std::string name_;
  bool mirrored_ = true;
  std::array<Mechanism, 2> corners_;
  std::array<double, 2> rack_sign_{1.0, 1.0};
  std::optional<AntiRollBarInfo> anti_roll_bar_;
  std::optional<TBarInfo> t_bar_;
  std::optional<HeaveLinkInfo> heave_link_;
};

}  // namespace suspopt
