// An axle's sweeps: positions that pair the left and right wheel travels and the rack (bump, roll,
// steer or any table of the three), each corner solved by its own Newton sweep along the path
// (docs/axles.md "Sweeps").
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "core/common/error.h"
#include "core/kinematics/axle_mechanism.h"
#include "core/kinematics/mechanism_description.h"
#include "core/kinematics/newton_sweep.h"

namespace suspopt {

// One axle position: each wheel's travel from design (mm, + = bump, docs/conventions.md) and the
// rack (mm, the left corner's rack sign).
struct AxleInput {
  double travel_left_mm = 0.0;
  double travel_right_mm = 0.0;
  double rack_mm = 0.0;

  // The design position: both travels and the rack at 0.
  bool is_design() const {
    return travel_left_mm == 0.0 && travel_right_mm == 0.0 && rack_mm == 0.0;
  }
};

// The positions of an axle sweep in order; the design position (all inputs 0) is one of them.
struct AxlePath {
  std::string kind;  // "bump", "roll", "steer" or "table": what the rows are
  std::vector<AxleInput> positions = {};
  std::size_t design_index = 0;
  // Optionally, each corner's pose at each position, solved before (RollPath's): the corners'
  // sweeps start from them instead of extrapolating, so that large steps along the path solve.
  std::array<std::vector<CarrierPose>, 2> poses = {};

  std::size_t size() const { return positions.size(); }

  // Both wheels by dz over `range` (TravelGrid::FromRange: its errors, key "travel").
  static AxlePath Bump(const TravelRange& range);
  // Opposite travels: the left wheel by dz over `range`, the right by −dz.
  static AxlePath Roll(const TravelRange& range);
  // The rack over `range`, both wheels at design height.
  static AxlePath Steer(const TravelRange& range);
  // `positions` in order (a table's rows: core/io/axle_sweep_table.h). Throws InputError (key
  // "sweep") when no position is the design's (all three inputs 0), from which the sweep starts,
  // when an input is not finite, and for more than limits::kMaxSweepPositions positions.
  static AxlePath Of(std::string kind, std::vector<AxleInput> positions);
};

// Both corners' sweeps along a path (Pinocchio's Data): corner c's position i is the path's
// position i. Only positions both corners solved (and the T-bar followed) count:
// `first_solved`..`last_solved`.
struct AxleSweepData {
  AxlePath path;
  std::array<SweepData, 2> corners;
  // An axle with a T-bar: its pose at each position (core/kinematics/t_bar.h), solved after the
  // corners from the design outwards; sized to the path's positions.
  std::vector<TBarPose> t_bar = {};
  // Where the T-bar could not follow the corners (its drop links at a dead point or out of
  // reach); empty when it followed every position they solved.
  std::string t_bar_failure = {};
  std::size_t first_solved = 0;
  std::size_t last_solved = 0;

  // `with_velocities`: the corners' sweeps store their pose derivatives (rates, roll centre).
  AxleSweepData(AxlePath path, bool with_velocities);

  bool design_solved() const { return corners[0].design_solved && corners[1].design_solved; }
  bool complete() const {
    return corners[0].complete() && corners[1].complete() && t_bar_failure.empty();
  }
  std::size_t solved_count() const { return last_solved - first_solved + 1; }
  // One line: for each corner that stopped (and the T-bar), where and why.
  std::string Describe() const;
};

// Solves both corners along data.path (RunSweep of kPath sweeps), allocating nothing per position,
// then the T-bar, and narrows the solved range to the positions all reached.
void RunAxleSweep(const AxleMechanism& axle, const NewtonOptions& options, AxleSweepData& data);

}  // namespace suspopt
