// The record a command writes of its result (docs/report.md "Records"), read back: which command,
// the mechanism it started from (the record's "mechanism_file") and the designs it found. What
// `suspopt report` draws; programs can read records with it too.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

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
  Mechanism mechanism;                // the record's "mechanism_file": the initial design
  std::vector<ResultDesign> designs;  // none for analyze; pareto: the best design per objective
  nlohmann::json json;                // the record itself, for its tables
};

// Reads the record a command wrote (`analyze --out FILE.json`, `synthesize --report`, `optimize
// --report`, `identify --report`, `pareto`'s pareto.json). Throws InputError with one line naming
// the file and the key: not JSON, no or an unknown "command", a "mechanism_file" the mechanism
// reader refuses ("PATH mechanism_file:LINE: KEY: ..."), joints that are missing, repeated,
// unknown, not three finite numbers within limits::kMaxCoordinateMm, a front design out of range.
ResultRecord ReadResult(const std::string& path);
ResultRecord ParseResult(std::string_view text, const std::string& path);

}  // namespace suspopt
