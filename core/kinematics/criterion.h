// Design criteria as data: each is the variation of a channel (core/kinematics/channel.h) over
// the travel, with its unit, its sign and the scale of its residuals. One registry holds them
// (docs/library.md "Registries"): the mechanism file's synthesis.scale keys, the targets of
// --targets and --gradient, the objectives of a Pareto front, the CLI's help and every report
// iterate over it, so that a new criterion is one entry.
#pragma once

#include <cstddef>
#include <deque>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "core/kinematics/channel.h"

namespace suspopt {

// Which criteria a criterion sits with: the paper's four (which its closed-form imposed trajectory
// imposes, core/kinematics/imposed_trajectory.h), the steering-axis ones, or any other.
enum class CriterionGroup { kPaper, kSteering, kOther };

struct Criterion {
  std::string_view name;     // the report's key and the scale coefficient's: "track"
  std::string_view channel;  // the channel it reads: "d_track_mm"
  std::string_view unit;     // the channel's unit: "mm" or "deg"
  // A deviation of this size is one unit of residual in the whole-mechanism problems
  // (docs/optimisation.md "Targets": 1 mm for track and wheelbase, 0.1° for toe and camber).
  double tolerance = 1.0;
  // The channel is an absolute value (caster_deg): the criterion is its variation from design.
  bool from_design = false;
  // What a positive variation means (docs/conventions.md), for plots and help.
  std::string_view sign;
  CriterionGroup group = CriterionGroup::kOther;
};

// What Add takes: a criterion's facts, owned.
struct CriterionEntry {
  std::string name;
  std::string channel;    // a value channel of ChannelRegistry
  std::string unit = {};  // the channel's; empty: taken from it
  double tolerance = 1.0;
  bool from_design = false;
  std::string sign;
  CriterionGroup group = CriterionGroup::kOther;
};

// Thread-safe; entries are never removed, so a Criterion found (its string_views) stays valid.
class CriterionRegistry {
 public:
  // The built-in criteria: track, wheelbase, toe, camber (the paper's), caster, kpi and
  // scrub_radius (the steering axis'); a program or a test may Add its own.
  static CriterionRegistry& Global();

  // Throws std::invalid_argument for a name that is not a part name (core/common/names.h) or is
  // registered already, a channel that is not a registered value channel, a unit other than the
  // channel's, a tolerance that is not positive and finite.
  void Add(const CriterionEntry& entry);

  // The criterion named `name`, or nullptr.
  const Criterion* Find(std::string_view name) const;
  // Every criterion, in registration order, or those of one group.
  std::vector<Criterion> All() const;
  std::vector<Criterion> Group(CriterionGroup group) const;

 private:
  struct Owned {
    CriterionEntry entry;
    Criterion view;
  };
  mutable std::mutex mutex_;
  std::deque<Owned> entries_;  // a deque: adding never moves the others
};

// The paper's four criteria, in report order: track (d_track_mm), wheelbase (d_wheelbase_mm), toe
// (d_toe_deg) and camber (d_camber_deg), as docs/conventions.md signs them. The paper's
// closed-form imposed trajectory imposes exactly these.
std::vector<Criterion> PaperCriteria();

// The steering-axis criteria (the paper's conclusion names caster and kingpin inclination as the
// next ones): caster (caster_deg), kpi (kpi_deg) and scrub_radius (scrub_radius_mm), each the
// variation from design. The per-joint synthesis imposes caster, through the rotation about the
// spin axis that the paper's four leave free (it turns the kingpin in side view); kpi and the
// scrub radius follow the camber there, and are targets for a whole-mechanism optimisation.
std::vector<Criterion> SteeringCriteria();

// The criterion's curve from a channel table that holds its channel: the column, less its value at
// `design_row` (the table's row of the design position) for a from_design criterion. An empty
// column (a sweep that did not solve) gives an empty curve.
std::vector<double> CriterionCurve(const Criterion& criterion, const ChannelTable& table,
                                   std::size_t design_row);

// The registered criterion named `name`, or nullptr.
const Criterion* FindCriterion(std::string_view name);

// The names of every registered criterion, for messages and help: "track, wheelbase, ...".
std::string CriterionNameList();

}  // namespace suspopt
