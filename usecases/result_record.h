// The record a command writes of its result (docs/report.md "Records"), read back: which command,
// the mechanism it started from (the record's "mechanism_file") and the designs it found. What
// `suspopt report` draws; programs can read records with it too.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/error.h"
#include "core/kinematics/mechanism.h"

namespace suspopt {

enum class ResultCommand { kAnalyze, kSynthesize, kOptimize, kIdentify, kPareto };
std::string_view ToString(ResultCommand command);  // "analyze", ..., as the records spell it

// A design the record holds besides the mechanism: its label and chassis joints (in
// Mechanism::chassis_joints() order).
struct ResultDesign {
  std::string label;  // "result", "design 4 (best rms_toe)"
  std::vector<Vec3> joints;
};

struct ResultRecord {
  std::string path;
  ResultCommand command = ResultCommand::kAnalyze;
  Mechanism mechanism;                  // the record's "mechanism_file": the initial design
  std::vector<ResultDesign> designs;    // none for analyze; pareto: the best design per objective
  std::vector<std::string> objectives;  // pareto: the front's objectives, in its order
  nlohmann::json json;                  // the record itself, for its tables
};

// The most a record may hold (what a run writes is far below; beyond is a hostile record, whose
// page would take gigabytes): criteria, front designs, objectives, and distinct best designs
// drawn on a page beside the initial one.
inline constexpr std::size_t kMaxRecordCriteria = 1000;
inline constexpr std::size_t kMaxRecordFront = 100000;
inline constexpr std::size_t kMaxRecordObjectives = 64;
inline constexpr std::size_t kMaxRecordDesigns = 12;

// The fields a command's writer gives each entry of its "criteria" (synthesize: initial_max,
// imposed_max, ...; optimize and identify: tolerance, weighted_rms_deviation, ...; none for
// analyze and pareto): the columns of the report's criteria table.
const std::vector<std::string>& CriterionFields(ResultCommand command);

// Reads the record a command wrote (`analyze --out FILE.json`, `synthesize --report`, `optimize
// --report`, `identify --report`, `pareto`'s pareto.json). Throws InputError with one line naming
// the file and the key: not JSON, no or an unknown "command", an axle's record (its page is not
// built), a "mechanism_file" the mechanism reader refuses ("PATH mechanism_file:LINE: KEY: ..."),
// joints that are missing, repeated, unknown, not three finite numbers within
// limits::kMaxCoordinateMm; "criteria" that is not an object of at most kMaxRecordCriteria
// objects of CriterionFields' fields with numbers, strings, booleans or null; a front that is
// not at most kMaxRecordFront objects of the fields pareto writes ("design", "origin", the
// objectives, "joints"), more than kMaxRecordObjectives objectives, a best design out of range,
// more than kMaxRecordDesigns distinct best designs.
ResultRecord ReadResult(const std::string& path);
ResultRecord ParseResult(std::string_view text, const std::string& path);

}  // namespace suspopt
