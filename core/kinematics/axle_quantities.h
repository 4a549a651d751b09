// An axle's table: at every position both corners reached, the axle's own quantities (roll,
// heave, track, the roll centre, the bar's twist, the heave link, the roll stiffness) and every
// channel of each corner with the suffix _left or _right (docs/axles.md "Columns").
#pragma once

#include <ceres/jet.h>

#include <string>
#include <string_view>
#include <vector>

#include "core/kinematics/axle_mechanism.h"
#include "core/kinematics/axle_sweep.h"
#include "core/kinematics/channel.h"
#include "core/kinematics/frame_convention.h"
#include "core/kinematics/geometry.h"

namespace suspopt {

// A number with its derivatives with respect to the left (component 0) and the right (1) wheel's
// travel.
using AxleJet = ceres::Jet<double, 2>;
// `x`, a derivative along `side`'s own travel, as an AxleJet.
AxleJet OnSide(const Dual& x, Side side);
Vec3Of<AxleJet> OnSide(const Vec3Of<Dual>& v, Side side);

// The road's line through the two contact points, seen in the body (front view: the car's lateral
// and up axes).
struct RoadLine {
  AxleJet roll;   // rad: + = the body's left side rises (the road falls to the left, in the body)
  AxleJet heave;  // the line's height at the centre plane, mm
  AxleJet track;  // the contact points' lateral distance, mm
};
RoadLine RoadOf(const FrameConvention& frame, const Vec3Of<AxleJet>& left_contact,
                const Vec3Of<AxleJet>& right_contact);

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
