// The mechanism as the HTML report draws it (docs/report.md): every point of its bodies at each
// solved position of a sweep, and the parts that join them. The page only moves what this places;
// it computes no kinematics of its own.
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "core/kinematics/geometry.h"
#include "core/kinematics/mechanism.h"
#include "core/kinematics/newton_sweep.h"

namespace suspopt {

enum class ScenePartKind {
  kLink,     // a link: each chassis joint to each of its carrier points
  kCarrier,  // the wheel carrier: the wheel centre to each carrier point
  kRocker,   // a rocker: its axis and the arm to the rod's end
  kRod,      // a pushrod or pullrod: from its lower end to the rocker
  kDamper,   // a spring–damper: from the chassis to its lower end
};
std::string_view ToString(ScenePartKind kind);  // "link", "carrier", "rocker", "rod", "damper"

struct ScenePart {
  ScenePartKind kind = ScenePartKind::kLink;
  std::string name;                           // the link's, rocker's or damper's name
  std::vector<std::pair<int, int>> segments;  // indices into MechanismScene::points
  std::vector<std::array<int, 3>> triangles;  // faces drawn filled (a wishbone, the carrier)
};

struct ScenePoint {
  std::string name;    // "lower_arm.front", "carrier.M1", "wheel.centre", "pushrod.rocker_end"
  bool fixed = false;  // a chassis point: the same at every position
};

// The wheel at one position: where its centre is and which way its spin axis points (unit).
struct SceneWheel {
  Vec3 centre = Vec3::Zero();
  Vec3 axis = Vec3::UnitY();
};

struct MechanismScene {
  std::vector<ScenePoint> points;
  std::vector<ScenePart> parts;
  double wheel_radius = 0.0;  // mm
  // Per solved position of the sweep, ascending in travel: the travel, every point, the wheel.
  std::vector<double> travel;
  std::vector<std::vector<Vec3>> frames;
  std::vector<SceneWheel> wheel;
  // The bounded envelopes of the chassis joints: the joint's point index, its box.
  std::vector<std::pair<int, Box>> envelopes;
};

// The scene of `mechanism` over the solved positions of `sweep` (a travel sweep at rack 0).
// Requires a sweep whose design position solved (std::logic_error otherwise).
MechanismScene SceneOf(const Mechanism& mechanism, const SweepData& sweep);

}  // namespace suspopt
