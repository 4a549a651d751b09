// An axle's table: at every position both corners reached, the axle's own quantities (roll,
// heave, track, the roll centre, the bar's twist, the heave link, the roll stiffness) and every
// channel of each corner with the suffix _left or _right (docs/axles.md "Columns").
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/kinematics/axle_mechanism.h"
#include "core/kinematics/axle_sweep.h"

namespace suspopt {

struct AxleColumn {
  std::string name;        // e.g. "roll_deg", "camber_deg_left"
  std::string unit;        // "mm", "deg", "N·m/deg", ... ("" for iterations)
  std::string definition;  // one line: how it is computed and its sign
  std::vector<double> values = {};
};

struct AxleTable {
  // The axle's inputs (travel_mm_left, travel_mm_right, rack_mm when it steers), its quantities,
  // then the left corner's columns and the right's: rack_mm (its own rack value),
  // max_residual_mm, iterations and every channel that applies (ApplicableChannels' order), all
  // over the same rows.
  std::vector<AxleColumn> columns;

  std::size_t size() const { return columns.empty() ? 0 : columns.front().values.size(); }
  // The column `name`; throws std::out_of_range when the table does not hold it.
  const AxleColumn& column(std::string_view name) const;
};

// The table of the positions data.first_solved..last_solved. Requires a sweep whose design
// position solved on both corners and that stored velocities (AxleSweepData's with_velocities):
// std::logic_error otherwise. Every rate column is exact (forward mode along each corner's pose
// velocity).
AxleTable ComputeAxleTable(const AxleMechanism& axle, const AxleSweepData& data);

// The definitions of the axle's own columns (those not of a corner), in table order, for
// `axle`: its name, unit and definition (values empty). What the docs and --help list.
std::vector<AxleColumn> AxleQuantityColumns(const AxleMechanism& axle);

}  // namespace suspopt
