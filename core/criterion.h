// Synthesis criteria as data: each is the variation of a channel (core/channel.h) over the
// travel, with the scale of its residuals. Reports, tables and plots iterate over the list; a new
// criterion (caster, kingpin inclination, ...) is a new entry once its targets can be imposed.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/channel.h"

namespace suspopt {

struct Criterion {
  std::string_view name;     // the report's key and the scale coefficient's: "track"
  std::string_view channel;  // the channel it reads, a variation from design: "dE_mm"
  std::string_view unit;     // the channel's unit: "mm" or "deg"
  // A deviation of this size is one unit of residual in the whole-mechanism problems
  // (docs/optimisation.md "Targets": 1 mm for track and wheelbase, 0.1° for toe and camber).
  double tolerance = 1.0;
  // The channel is an absolute value (caster_deg): the criterion is its variation from design.
  bool from_design = false;
  // What a positive variation means (docs/conventions.md), for plots and help.
  std::string_view sign;
};

// The paper's four criteria, in report order: track (dE_mm), wheelbase (dL_mm), toe (d_toe_deg)
// and camber (d_camber_deg). The paper's closed-form imposed trajectory (core/imposed_trajectory.h)
// imposes exactly these.
std::span<const Criterion> PaperCriteria();

// The steering-axis criteria (the paper's conclusion names caster and kingpin inclination as the
// next ones): caster (caster_deg), kpi (kpi_deg) and scrub_radius (scrub_radius_mm), each the
// variation from design. The per-joint synthesis imposes caster, through the rotation about the
// spin axis that the paper's four leave free (it turns the kingpin in side view); kpi and the
// scrub radius follow the camber there, and are targets for a whole-mechanism optimisation.
std::span<const Criterion> SteeringCriteria();

// The criterion's curve from a channel table that holds its channel: the column, less its value at
// `design_row` (the table's row of the design position) for a from_design criterion. An empty
// column (a sweep that did not solve) gives an empty curve.
std::vector<double> CriterionCurve(const Criterion& criterion, const ChannelTable& table,
                                   std::size_t design_row);

// The criterion named `name` among both lists, or nullptr.
const Criterion* FindCriterion(std::string_view name);

// The names of both lists, for messages and help: "track, wheelbase, ..., scrub_radius".
std::string CriterionNameList();

}  // namespace suspopt
