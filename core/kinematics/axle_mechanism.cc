#include "core/kinematics/axle_mechanism.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/kinematics/geometry.h"
#include "core/kinematics/internal/description_checks.h"
#include "core/kinematics/mirror.h"

namespace suspopt {
namespace {

constexpr const char* kBarKey = "axle.anti_roll_bar";
constexpr const char* kHeaveKey = "axle.heave_link";
constexpr const char* kTBarKey = "axle.t_bar";

// A bar's rate, when given, in (0, limits::kMaxTorsionRateNmPerDeg] N·m/deg; `what` names the bar.
void RequireBarRate(const std::optional<double>& rate, const std::string& what,
                    const std::string& key) {
  if (rate && !(*rate > 0.0 && *rate <= limits::kMaxTorsionRateNmPerDeg)) {
    std::ostringstream text;
    text << what << " rate " << *rate << " N·m/deg is outside (0, "
         << limits::kMaxTorsionRateNmPerDeg << "] N·m/deg";
    throw InputError(text.str(), key);
  }
}

// `p` on the car's centre plane (to 1e-6 mm), for the T-bar's checks.
void RequireOnCentrePlane(const Vec3& p, const std::string& what, const std::string& key) {
  if (std::abs(p.y()) > 1e-6) {
    std::ostringstream text;
    text << what << " lies " << std::abs(p.y())
         << " mm off the car's centre plane (y = 0): the T-bar's midpoint moves in that plane";
    throw InputError(text.str(), key);
  }
}

// The bar's arm on one side as a rocker of that corner about the bar's axis, its drop link the
// rod.
RockerDescription ArmRocker(const AntiRollBarDescription& bar, const AntiRollBarSide& side) {
  return RockerDescription{
      .name = bar.name,
      .axis = bar.axis,
      .rod = {.on = side.drop.on, .point = side.drop.point, .rocker_point = side.arm}};
}

// Checks the bar's name against the corner's parts: its arms become rockers of that name.
void RequireFreeBarName(const MechanismDescription& corner, const std::string& name) {
  const auto taken = [&](const auto& parts) {
    return std::any_of(parts.begin(), parts.end(), [&](const auto& p) { return p.name == name; });
  };
  if (name == "carrier" || taken(corner.links) || taken(corner.rockers) || taken(corner.dampers)) {
    throw InputError("anti-roll bar '" + name +
                         "' has the name of a part of the corner: its arms are the corner's "
                         "rockers of that name (NAME_angle_deg)",
                     std::string(kBarKey) + ".name");
  }
}

// The corner, with errors about the bar's arm (rocker `bar` of the corner) keyed to the bar.
Mechanism CornerWithArm(MechanismDescription corner, const std::string& bar, Side side) {
  try {
    return Mechanism(std::move(corner));
  } catch (const InputError& e) {
    const std::string arm = "rockers." + bar;
    if (bar.empty() || !e.key().starts_with(arm)) throw;
    std::string message = e.what();
    const std::string subject = "rocker '" + bar + "'";
    if (message.starts_with(subject)) {
      message = "anti-roll bar '" + bar + "', its " + std::string(NameOf(side)) + " arm (" +
                "a rocker of the corner about the bar's axis)" + message.substr(subject.size());
    }
    // The rocker's keys as the bar's: its rod is the drop link, its rod's rocker end the arm.
    const std::string rest = e.key().substr(arm.size());
    std::string key = std::string(kBarKey) + "." + std::string(NameOf(side));
    if (rest.starts_with(".rod.rocker_point")) {
      key += ".arm";
    } else if (rest.starts_with(".rod")) {
      key += ".drop_link" + rest.substr(4);
    } else if (rest.starts_with(".axis")) {
      key = std::string(kBarKey) + ".axis";
    }
    throw InputError(message, key);
  }
}

MechanismDescription WithoutAxle(MechanismDescription d) {
  d.axle.reset();
  return d;
}

// A mirrored axle's bar must be one bar: the mirror of its axis the same line.
void RequireSymmetricAxis(const AntiRollBarDescription& bar) {
  const auto axis = Eigen::ParametrizedLine<double, 3>::Through(bar.axis[0], bar.axis[1]);
  for (const Vec3& p : bar.axis) {
    const double off = axis.distance(MirroredPoint(p));
    if (off > 1e-6) {
      std::ostringstream text;
      text << "anti-roll bar '" << bar.name << "' axis is not symmetric about y = 0 (its mirror is "
           << off << " mm off it): a mirrored axle has one bar across the car";
      throw InputError(text.str(), std::string(kBarKey) + ".axis");
    }
  }
}

std::array<MechanismDescription, 2> CornerDescriptions(
    const MechanismDescription& left, const std::optional<MechanismDescription>& right) {
  if (!left.axle) throw InputError("the mechanism has no axle block", "axle");
  const AxleDescription& axle = *left.axle;
  const bool mirrored = !axle.right_file;
  if (mirrored && right) {
    throw InputError("a right corner was given for an axle whose right corner is the mirror",
                     "axle.right");
  }
  if (!mirrored && !right) {
    throw InputError("the axle's right corner (" + *axle.right_file + ") was not read",
                     "axle.right");
  }
  std::array<MechanismDescription, 2> corners{WithoutAxle(left),
                                              mirrored ? MechanismDescription{} : *right};
  if (!mirrored) corners[1].axle.reset();
  if (const auto& bar = axle.anti_roll_bar) {
    RequirePartName(bar->name, std::string(kBarKey) + ".name");
    RequireFreeBarName(corners[0], bar->name);
    if (!mirrored) {
      if (!bar->right) {
        throw InputError("anti-roll bar '" + bar->name +
                             "' has no right side: an axle with an explicit right corner gives it",
                         std::string(kBarKey) + ".right");
      }
      RequireFreeBarName(corners[1], bar->name);
    } else {
      RequireSymmetricAxis(*bar);
      if (bar->right) {
        throw InputError("anti-roll bar '" + bar->name +
                             "' has a right side on a mirrored axle: the mirror gives it",
                         std::string(kBarKey) + ".right");
      }
    }
    corners[0].rockers.push_back(ArmRocker(*bar, bar->left));
    if (!mirrored) corners[1].rockers.push_back(ArmRocker(*bar, *bar->right));
  }
  if (const auto& bar = axle.t_bar) {
    if (axle.anti_roll_bar) {
      throw InputError("an axle has one anti-roll bar: a U-bar (anti_roll_bar) or a T-bar (t_bar)",
                       kTBarKey);
    }
    if (mirrored == bar->right.has_value()) {
      throw InputError(
          "T-bar '" + bar->name +
              (mirrored ? "' has a right side on a mirrored axle: the mirror gives it"
                        : "' has no right side: an axle with an explicit right corner gives it"),
          std::string(kTBarKey) + ".right");
    }
  }
  if (const auto& link = axle.heave_link) {
    if (mirrored == link->right.has_value()) {
      throw InputError(
          "heave link '" + link->name +
              (mirrored ? "' has a right end on a mirrored axle: the mirror gives it"
                        : "' has no right end: an axle with an explicit right corner gives it"),
          std::string(kHeaveKey) + ".right");
    }
  }
  if (mirrored) corners[1] = Mirrored(corners[0]);
  return corners;
}

}  // namespace

std::string_view SuffixOf(Side side) { return side == Side::kLeft ? "_left" : "_right"; }
std::string_view NameOf(Side side) { return side == Side::kLeft ? "left" : "right"; }

AxleMechanism::AxleMechanism(MechanismDescription left, std::optional<MechanismDescription> right)
    : AxleMechanism(CornerDescriptions(left, right), left) {}

AxleMechanism::AxleMechanism(std::array<MechanismDescription, 2> corners,
                             const MechanismDescription& left)
    : name_(left.name),
      mirrored_(!left.axle->right_file),
      corners_{CornerWithArm(std::move(corners[0]),
                             left.axle->anti_roll_bar ? left.axle->anti_roll_bar->name : "",
                             Side::kLeft),
               CornerWithArm(std::move(corners[1]),
                             left.axle->anti_roll_bar ? left.axle->anti_roll_bar->name : "",
                             Side::kRight)} {
  CheckCorners();
  const AxleDescription& axle = *left.axle;
  if (axle.anti_roll_bar) ResolveAntiRollBar(*axle.anti_roll_bar);
  if (axle.t_bar) ResolveTBar(*axle.t_bar);
  if (axle.heave_link) ResolveHeaveLink(*axle.heave_link);
}

void AxleMechanism::CheckCorners() {
  const Vec3 car_left = frame().Left();
  if (!(corners_[0].outboard().dot(car_left) > 0.0)) {
    throw InputError(
        "the axle's own corner is its left one: its wheel centre must lie on the "
        "car's left (y " +
            std::string(frame().y == LateralAxis::kLeft ? "> 0" : "< 0") + " in this frame)",
        "wheel.center");
  }
  if (!(corners_[1].outboard().dot(car_left) < 0.0)) {
    throw InputError("the axle's right corner has its wheel centre on the car's left",
                     "axle.right");
  }
  const FrameConvention& right_frame = corners_[1].frame();
  if (right_frame.x != frame().x || right_frame.y != frame().y) {
    throw InputError("the right corner's frame differs from the left's", "axle.right");
  }
  if (corners_[0].steering().has_value() != corners_[1].steering().has_value()) {
    throw InputError(
        "one corner has a steering block and the other none: an axle's rack moves "
        "both track rods",
        "axle.right");
  }
  if (steers()) {
    const Vec3& a = corners_[0].steering()->direction;
    const Vec3& b = corners_[1].steering()->direction;
    const double cosine = a.dot(b);
    if (!(std::abs(cosine) > 1.0 - 1e-9)) {
      throw InputError("the corners' racks are not parallel: one rack moves both track rods",
                       "axle.right");
    }
    rack_sign_[1] = cosine > 0.0 ? 1.0 : -1.0;
  }
}

void AxleMechanism::ResolveAntiRollBar(const AntiRollBarDescription& bar) {
  AntiRollBarInfo info{.name = bar.name, .rate = bar.rate};
  for (Side side : kSides) {
    const auto& rockers = corner(side).rockers();
    const auto it = std::find_if(rockers.begin(), rockers.end(),
                                 [&](const RockerInfo& r) { return r.name == bar.name; });
    info.rocker[IndexOf(side)] = static_cast<int>(it - rockers.begin());
  }
  RequireBarRate(bar.rate, "anti-roll bar '" + bar.name + "'", std::string(kBarKey) + ".rate");
  anti_roll_bar_ = std::move(info);
}

void AxleMechanism::ResolveTBar(const TBarDescription& bar) {
  const Vec3 car_left = frame().Left();
  const std::string key = kTBarKey;
  RequirePartName(bar.name, key + ".name");
  RequireFinite(bar.pivot, "T-bar '" + bar.name + "' pivot", key + ".pivot");
  RequireOnCentrePlane(bar.pivot, "T-bar '" + bar.name + "' pivot", key + ".pivot");
  const TBarSide right =
      bar.right
          ? *bar.right
          : TBarSide{.end = MirroredPoint(bar.left.end),
                     .drop = {.on = bar.left.drop.on, .point = MirroredPoint(bar.left.drop.point)}};
  const std::array<const TBarSide*, 2> sides{&bar.left, &right};
  TBarInfo info{.name = bar.name, .pivot = bar.pivot, .lateral = car_left, .rate = bar.rate};
  for (Side side : kSides) {
    const TBarSide& s = *sides[IndexOf(side)];
    const std::string at = key + "." + std::string(NameOf(side));
    const std::string what = "T-bar '" + bar.name + "' " + std::string(NameOf(side));
    RequireFinite(s.end, what + " end", at + ".end");
    RequireFinite(s.drop.point, what + " drop link", at + ".drop_link.point");
    info.ends[IndexOf(side)] = s.end;
    info.drops[IndexOf(side)] = corner(side).ResolveBodyPoint(
        s.drop.on, s.drop.point, what + " drop link", at + ".drop_link", /*rockers=*/true);
    info.drop_length[IndexOf(side)] = (s.end - s.drop.point).norm();
    if (info.drop_length[IndexOf(side)] < kCoincidentMm) {
      throw InputError(what + " drop link has zero length at design", at + ".drop_link");
    }
  }
  const Vec3 middle = 0.5 * (info.ends[0] + info.ends[1]);
  RequireOnCentrePlane(middle, "T-bar '" + bar.name + "' crossbar's midpoint", key);
  const Vec3 stem = middle - bar.pivot;
  const Vec3 crossbar = info.ends[0] - info.ends[1];
  if (stem.norm() < kCoincidentMm || crossbar.norm() < kCoincidentMm ||
      stem.normalized().cross(crossbar).norm() < kCoincidentMm) {
    throw InputError("T-bar '" + bar.name +
                         "' is not a T: its pivot, crossbar ends and their midpoint must not "
                         "lie on one line",
                     key);
  }
  info.stem = stem.normalized();
  RequireBarRate(bar.rate, "T-bar '" + bar.name + "'", key + ".rate");
  t_bar_ = std::move(info);
}

void AxleMechanism::ResolveHeaveLink(const HeaveLinkDescription& link) {
  HeaveLinkInfo info{.name = link.name};
  RequirePartName(link.name, std::string(kHeaveKey) + ".name");
  const BodyPointDescription right_end =
      link.right
          ? *link.right
          : BodyPointDescription{.on = link.left.on, .point = MirroredPoint(link.left.point)};
  const std::array<const BodyPointDescription*, 2> ends{&link.left, &right_end};
  for (Side side : kSides) {
    const BodyPointDescription& end = *ends[IndexOf(side)];
    const std::string key = std::string(kHeaveKey) + "." + std::string(NameOf(side));
    RequireFinite(end.point, "heave link '" + link.name + "' end", key + ".point");
    info.ends[IndexOf(side)] = corner(side).ResolveBodyPoint(
        end.on, end.point, "heave link '" + link.name + "' " + std::string(NameOf(side)) + " end",
        key,
        /*rockers=*/true);
  }
  info.design_length = (link.left.point - right_end.point).norm();
  if (info.design_length < kCoincidentMm) {
    throw InputError("heave link '" + link.name + "' has zero length at design",
                     std::string(kHeaveKey));
  }
  heave_link_ = std::move(info);
}

DriverValues AxleMechanism::InputsAt(Side side, double rack_mm) const {
  return corner(side).RackAt(rack_sign(side) * rack_mm);
}

}  // namespace suspopt
