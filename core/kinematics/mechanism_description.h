// The mechanism as written in a mechanism file: plain data, not yet validated.
#pragma once

#include <algorithm>
#include <array>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/kinematics/frame_convention.h"
#include "core/kinematics/geometry.h"
#include "core/kinematics/link.h"

namespace suspopt {

struct StaticWheelAngles {
  double camber_deg = 0.0;  // conventional: + = top of the wheel leans outboard
  double toe_deg = 0.0;     // conventional: + = toe-in
};

struct WheelDescription {
  Vec3 center = Vec3::Zero();  // G_s at design position, mm
  // The spin axis is given by exactly one of: a second point on it, or the static angles.
  std::optional<Vec3> axis_point;
  std::optional<StaticWheelAngles> static_angles;
  double radius = 0.0;  // r = |G_s K|, mm
};

struct CarrierPoint {
  std::string name;
  Vec3 position = Vec3::Zero();  // global coordinates at design position, mm
};

// Wheel-centre travel dz relative to design, mm; + = bump. The design position dz = 0 lies inside.
struct TravelRange {
  double from = -80.0;
  double to = 80.0;
  double step = 1.0;
};

// Axis-aligned box, mm.
struct Box {
  Vec3 min = Vec3::Constant(-std::numeric_limits<double>::infinity());
  Vec3 max = Vec3::Constant(std::numeric_limits<double>::infinity());

  // Largest distance by which `p` lies outside the box along any axis; 0 inside.
  double Violation(const Vec3& p) const {
    return std::max((min - p).cwiseMax(p - max).maxCoeff(), 0.0);
  }
  bool IsBounded() const { return min.allFinite() && max.allFinite(); }

  // A point this close outside still counts as inside: solvers meet bounds to about 1e-8
  // relative, and files store 12 significant digits.
  static constexpr double kTolerance = 1e-6;
};

// Where one chassis joint may be placed: a box around its initial position or an explicit box.
struct EnvelopeDescription {
  std::optional<Vec3> half_width;
  std::optional<Box> box;
};

// The paper's four criteria by name (core/kinematics/criterion.h), each with scale coefficient `q`
// (eq. 7): what a synthesis block scales before it is read. Defined beside the registry.
std::vector<std::pair<std::string, double>> PaperScales(double q);

// The scale coefficients of eq. 7 and the chassis envelopes.
struct SynthesisDescription {
  // Each criterion the block scales (core/kinematics/criterion.h: the paper's four always, then
  // any other, caster, kpi, scrub_radius, ...) and its q, in the registry's order. The per-joint
  // synthesis imposes the paper's four and caster; the whole-mechanism optimisation takes all.
  // The paper's four at q = 1 unless set.
  std::vector<std::pair<std::string, double>> scales = PaperScales(1.0);
  // q of `criterion`; nullopt when the block does not scale it.
  std::optional<double> Scale(std::string_view criterion) const {
    for (const auto& [name, q] : scales) {
      if (name == criterion) return q;
    }
    return std::nullopt;
  }
  std::optional<Vec3> default_half_width;
  std::vector<std::pair<std::string, EnvelopeDescription>> joint_envelopes;  // by "link.joint"
};

// A steering rack: chassis joint `joint` ("link.joint") moves by rack_mm · unit(direction); the
// rack travel (from, to, step, mm; 0 inside) is swept by `analyze --rack`.
struct SteeringDescription {
  std::string joint;
  Vec3 direction = Vec3::UnitY();
  TravelRange travel{-30.0, 30.0, 1.0};
};

// A rocker: a body pivoting on the chassis about the axis through two chassis points, turned by a
// rod (pushrod or pullrod) from a point on the carrier or on a link (`on`: "carrier" or the link's
// name) to a point of the rocker, all at design position, mm. Dampers may end on it.
struct RockerRodDescription {
  std::string on = "carrier";
  Vec3 point = Vec3::Zero();         // the rod's lower end, on `on`
  Vec3 rocker_point = Vec3::Zero();  // the rod's end on the rocker
};
struct RockerDescription {
  std::string name;
  std::array<Vec3, 2> axis{Vec3::Zero(), Vec3::UnitX()};
  RockerRodDescription rod;
  // The rate of a torsion bar on the rocker's axis, N·m/deg, when it springs the rocker.
  std::optional<double> torsion_rate = std::nullopt;
};

// A spring or damper: from a chassis point to a point on the carrier, a link or a rocker (`on` is
// "carrier" or the link's or rocker's name), both at design position, mm.
struct DamperDescription {
  std::string name;
  Vec3 chassis = Vec3::Zero();
  std::string on = "carrier";
  Vec3 point = Vec3::Zero();
  // The spring's rate along it, N/mm, when it holds one (a coil-over): gives the wheel rate.
  std::optional<double> rate = std::nullopt;
};

enum class Axle { kFront, kRear };

// The car around the suspension, for the anti-geometry and Ackermann (mm; fractions in [0, 1]).
struct VehicleDescription {
  Axle axle = Axle::kFront;
  double wheelbase = 0.0;
  double cg_height = 0.0;
  double brake_front_fraction = 0.0;  // of the braking force, on the front axle
  double drive_front_fraction = 0.0;  // of the driving force, on the front axle
  std::optional<double> track;        // of the analysed axle, for ackermann_pct
};

// A point fixed in one of a corner's bodies: "carrier", a link's or a rocker's name; at design, mm.
struct BodyPointDescription {
  std::string on = "carrier";
  Vec3 point = Vec3::Zero();
};

// A U-bar anti-roll bar: a torsion bar turning in two chassis bearings on `axis`, with an arm at
// each end; a drop link joins each arm's end to a point of its corner (a rocker, a wishbone or the
// upright). Each arm is a rocker of its corner about the bar's axis, turned by the drop link; the
// bar's twist is the difference of the two arms' angles (docs/axles.md).
struct AntiRollBarSide {
  Vec3 arm = Vec3::Zero();    // the arm's end, where the drop link meets it, at design
  BodyPointDescription drop;  // the drop link's lower end
};
struct AntiRollBarDescription {
  std::string name = "arb";
  std::array<Vec3, 2> axis{Vec3::Zero(), Vec3::UnitY()};  // the bar's bearings (chassis points)
  AntiRollBarSide left;
  std::optional<AntiRollBarSide> right;  // unset: the left's mirror (a mirrored axle only)
  std::optional<double> rate;            // N·m per degree of twist
};

// A heave link (a third, "heave" spring's rod): from a point of the left corner to a point of
// the right corner (usually the two rockers); its length is reported.
struct HeaveLinkDescription {
  std::string name = "heave_link";
  BodyPointDescription left;
  std::optional<BodyPointDescription> right;  // unset: the left's mirror (a mirrored axle only)
};

// A T-bar anti-roll bar: a rigid T whose stem pivots on the chassis at `pivot` (on the car's centre
// plane) and whose crossbar's two ends are joined by drop links to points of the corners (usually
// the rockers); its twist and its heave angle are reported (core/kinematics/t_bar.h).
struct TBarSide {
  Vec3 end = Vec3::Zero();    // the crossbar's end, where the drop link meets it, at design
  BodyPointDescription drop;  // the drop link's lower end
};
struct TBarDescription {
  std::string name = "t_bar";
  Vec3 pivot = Vec3::Zero();
  TBarSide left;
  std::optional<TBarSide> right = std::nullopt;  // unset: the left's mirror (a mirrored axle only)
  std::optional<double> rate = std::nullopt;     // N·m per degree of twist
};
// The `axle` block: the file's own corner is the left one; the right one is its mirror through
// y = 0 or another corner file. One rack, when the corners steer, moves both track rods.
struct AxleDescription {
  std::optional<std::string> right_file;  // unset: `right: mirror`
  std::optional<AntiRollBarDescription> anti_roll_bar;
  std::optional<TBarDescription> t_bar;
  std::optional<HeaveLinkDescription> heave_link;
};

struct MechanismDescription {
  std::string name;
  FrameConvention frame;
  WheelDescription wheel;
  std::vector<CarrierPoint> carrier;
  std::string reference_point;  // M1; empty: the first carrier point of the first link
  std::vector<Link> links;
  TravelRange travel;
  std::optional<SteeringDescription> steering;
  std::vector<RockerDescription> rockers;
  std::vector<DamperDescription> dampers;
  std::optional<VehicleDescription> vehicle;
  std::optional<SynthesisDescription> synthesis;
  // An axle: this corner is its left one (docs/axles.md). A corner's own analysis ignores it.
  std::optional<AxleDescription> axle;
};

}  // namespace suspopt
