#include "usecases/result_record.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <utility>

#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/common/names.h"
#include "core/io/input_file.h"
#include "core/io/internal/json_input.h"
#include "core/io/mechanism_file.h"

namespace suspopt {
namespace {

using nlohmann::json;

constexpr std::array<std::pair<ResultCommand, std::string_view>, 5> kCommands{{
    {ResultCommand::kAnalyze, "analyze"},
    {ResultCommand::kSynthesize, "synthesize"},
    {ResultCommand::kOptimize, "optimize"},
    {ResultCommand::kIdentify, "identify"},
    {ResultCommand::kPareto, "pareto"},
}};

class RecordReader {
 public:
  explicit RecordReader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void Fail(const std::string& key, const std::string& what) const {
    throw InputError(path_ + ": " + key + ": " + what);
  }
  const json& Member(const json& object, const std::string& key, const std::string& where) const {
    const auto it = object.find(key);
    if (it == object.end()) Fail(where.empty() ? key : where + "." + key, "missing");
    return *it;
  }
  std::string String(const json& object, const std::string& key, const std::string& where) const {
    const json& value = Member(object, key, where);
    if (!value.is_string()) Fail(where.empty() ? key : where + "." + key, "expected a string");
    return value.get<std::string>();
  }
  Vec3 Point(const json& value, const std::string& key) const {
    if (!value.is_array() || value.size() != 3) Fail(key, "expected three coordinates, mm");
    Vec3 p;
    for (int k = 0; k < 3; ++k) {
      const json& c = value[static_cast<std::size_t>(k)];
      if (!c.is_number() || !std::isfinite(c.get<double>()) ||
          std::abs(c.get<double>()) > limits::kMaxCoordinateMm) {
        Fail(key, "expected finite coordinates within ±" +
                      std::to_string(static_cast<int>(limits::kMaxCoordinateMm)) + " mm");
      }
      p[k] = c.get<double>();
    }
    return p;
  }

 private:
  std::string path_;
};

// synthesize, optimize, identify: "joints": [{"id", "result"}], one per chassis joint.
ResultDesign ResultJoints(const RecordReader& r, const json& top, const Mechanism& mechanism) {
  const json& joints = r.Member(top, "joints", "");
  if (!joints.is_array()) r.Fail("joints", "expected a list of joints");
  std::vector<std::optional<Vec3>> found(mechanism.chassis_joints().size());
  for (std::size_t k = 0; k < joints.size(); ++k) {
    const std::string where = "joints[" + std::to_string(k) + "]";
    if (!joints[k].is_object()) r.Fail(where, "expected an object with an id and a result");
    const std::string id = r.String(joints[k], "id", where);
    const int index = mechanism.FindChassisJoint(id);
    if (index < 0) r.Fail(where + ".id", "no chassis joint " + Quoted(id) + " in the mechanism");
    if (found[static_cast<std::size_t>(index)]) {
      r.Fail(where + ".id", "joint " + Quoted(id) + " appears twice");
    }
    found[static_cast<std::size_t>(index)] =
        r.Point(r.Member(joints[k], "result", where), where + ".result");
  }
  ResultDesign design{.label = "result", .joints = {}};
  for (std::size_t j = 0; j < found.size(); ++j) {
    if (!found[j])
      r.Fail("joints", "no result for joint " + Quoted(mechanism.chassis_joints()[j].id));
    design.joints.push_back(*found[j]);
  }
  return design;
}

// "criteria": at most kMaxRecordCriteria objects, each of CriterionFields(command)'s fields with
// scalar values (what the report's table shows: a column per field, in linear time).
void CheckCriteria(const RecordReader& r, const json& top, ResultCommand command) {
  const auto it = top.find("criteria");
  if (it == top.end()) return;
  if (!it->is_object()) r.Fail("criteria", "expected an object of criteria");
  if (it->size() > kMaxRecordCriteria) {
    r.Fail("criteria", std::to_string(it->size()) + " criteria, more than the " +
                           std::to_string(kMaxRecordCriteria) + " a record may hold");
  }
  const std::vector<std::string>& fields = CriterionFields(command);
  for (const auto& [name, criterion] : it->items()) {
    const std::string where = "criteria." + Printable(name, 64);
    if (!criterion.is_object()) r.Fail(where, "expected an object");
    for (const auto& [key, value] : criterion.items()) {
      if (std::find(fields.begin(), fields.end(), key) == fields.end()) {
        r.Fail(where + "." + Printable(key, 64),
               "not a field of " + std::string(ToString(command)) + "'s criteria");
      }
      if (!value.is_primitive()) r.Fail(where + "." + key, "expected a number, text or null");
    }
  }
}

// pareto's "objectives": names, at most kMaxRecordObjectives.
std::vector<std::string> Objectives(const RecordReader& r, const json& top) {
  const json& objectives = r.Member(top, "objectives", "");
  if (!objectives.is_array() || objectives.empty()) {
    r.Fail("objectives", "expected a list of objective names");
  }
  if (objectives.size() > kMaxRecordObjectives) {
    r.Fail("objectives", std::to_string(objectives.size()) + " objectives, more than the " +
                             std::to_string(kMaxRecordObjectives) + " a record may hold");
  }
  std::vector<std::string> names;
  for (std::size_t k = 0; k < objectives.size(); ++k) {
    const std::string where = "objectives[" + std::to_string(k) + "]";
    if (!objectives[k].is_string()) r.Fail(where, "expected a name");
    const std::string name = objectives[k].get<std::string>();
    if (name.empty() || name == "design" || name == "origin" || name == "joints" ||
        std::find(names.begin(), names.end(), name) != names.end()) {
      r.Fail(where, Quoted(name) + " is empty, repeated or a front design's own field");
    }
    names.push_back(name);
  }
  return names;
}

// pareto's "front": at most kMaxRecordFront objects of "design", "origin", the objectives (numbers
// or null) and "joints".
void CheckFront(const RecordReader& r, const json& front, const std::vector<std::string>& names) {
  if (!front.is_array() || front.empty()) r.Fail("front", "expected a list of designs");
  if (front.size() > kMaxRecordFront) {
    r.Fail("front", std::to_string(front.size()) + " designs, more than the " +
                        std::to_string(kMaxRecordFront) + " a record may hold");
  }
  for (std::size_t d = 0; d < front.size(); ++d) {
    const std::string where = "front[" + std::to_string(d) + "]";
    if (!front[d].is_object()) r.Fail(where, "expected an object");
    for (const auto& [key, value] : front[d].items()) {
      const bool objective = std::find(names.begin(), names.end(), key) != names.end();
      if (key == "joints") continue;
      if (key != "design" && key != "origin" && !objective) {
        r.Fail(where + "." + Printable(key, 64), "not a field of a front design");
      }
      if (!value.is_primitive()) r.Fail(where + "." + key, "expected a number, text or null");
    }
  }
}

// pareto: the front design best in each objective ("best"), with its joints from "front";
// *names the objectives.
std::vector<ResultDesign> FrontDesigns(const RecordReader& r, const json& top,
                                       const Mechanism& mechanism,
                                       std::vector<std::string>* objective_names) {
  const json& ids = r.Member(top, "joint_ids", "");
  std::vector<std::string> expected;
  for (const ChassisJointInfo& j : mechanism.chassis_joints()) expected.push_back(j.id);
  if (!ids.is_array() || ids != json(expected)) {
    r.Fail("joint_ids", "expected the mechanism's chassis joints, in its order");
  }
  *objective_names = Objectives(r, top);
  const std::vector<std::string>& names = *objective_names;
  const json& front = r.Member(top, "front", "");
  CheckFront(r, front, names);
  const json& best = r.Member(top, "best", "");
  if (!best.is_object() || best.empty()) r.Fail("best", "expected an object per objective");
  std::map<std::size_t, std::vector<std::string>> chosen;  // front index → objectives it leads
  for (const auto& [objective, entry] : best.items()) {
    const std::string where = "best." + Printable(objective, 64);
    if (std::find(names.begin(), names.end(), objective) == names.end()) {
      r.Fail(where, "not one of the record's objectives");
    }
    const json design = entry.is_object() ? entry.value("design", json()) : json();
    if (!design.is_number_unsigned() || design.get<std::size_t>() >= front.size()) {
      r.Fail(where + ".design",
             "expected a design of the front, 0 to " + std::to_string(front.size() - 1));
    }
    chosen[design.get<std::size_t>()].push_back(objective);
  }
  if (chosen.size() > kMaxRecordDesigns) {
    r.Fail("best", std::to_string(chosen.size()) + " designs to draw, more than the " +
                       std::to_string(kMaxRecordDesigns) + " a page holds");
  }
  std::vector<ResultDesign> designs;
  for (const auto& [index, objectives] : chosen) {
    const std::string where = "front[" + std::to_string(index) + "]";
    const json& joints = r.Member(front[index], "joints", where);
    if (!joints.is_array() || joints.size() != expected.size()) {
      r.Fail(where + ".joints", "expected " + std::to_string(expected.size()) + " joints");
    }
    std::string label = "design " + std::to_string(index) + " (best ";
    for (std::size_t k = 0; k < objectives.size(); ++k) {
      label += (k ? ", " : "") + Printable(objectives[k], 64);
    }
    ResultDesign design{.label = label + ")", .joints = {}};
    for (std::size_t j = 0; j < joints.size(); ++j) {
      design.joints.push_back(r.Point(joints[j], where + ".joints[" + std::to_string(j) + "]"));
    }
    designs.push_back(std::move(design));
  }
  return designs;
}

}  // namespace

const std::vector<std::string>& CriterionFields(ResultCommand command) {
  static const std::vector<std::string> kNone;
  static const std::vector<std::string> kSynthesize = {
      "unit",          "initial_max",   "imposed_max", "achieved_max",
      "rms_deviation", "max_deviation", "reduction"};
  static const std::vector<std::string> kOptimize = {"unit",
                                                     "tolerance",
                                                     "held",
                                                     "initial_weighted_rms_deviation",
                                                     "per_joint_weighted_rms_deviation",
                                                     "weighted_rms_deviation",
                                                     "max_abs_deviation",
                                                     "reference_max_abs_deviation"};
  switch (command) {
    case ResultCommand::kSynthesize:
      return kSynthesize;
    case ResultCommand::kOptimize:
    case ResultCommand::kIdentify:
      return kOptimize;
    case ResultCommand::kAnalyze:
    case ResultCommand::kPareto:
      return kNone;
  }
  return kNone;
}

std::string_view ToString(ResultCommand command) {
  for (const auto& [c, name] : kCommands) {
    if (c == command) return name;
  }
  return "analyze";
}

ResultRecord ParseResult(std::string_view text, const std::string& path) {
  json top = ParseJsonInput(text, path, "command's result");
  const RecordReader r(path);
  if (!top.is_object()) r.Fail("command", "expected a JSON object with a \"command\"");
  const std::string name = r.String(top, "command", "");
  if (top.contains("axle")) {
    r.Fail("axle", "the record of an axle's " + Printable(name, 20) +
                       ": the report draws a corner's records; an axle's page is not built yet");
  }
  const auto known = std::find_if(kCommands.begin(), kCommands.end(),
                                  [&](const auto& c) { return c.second == name; });
  if (known == kCommands.end()) {
    r.Fail("command", Quoted(name) + " is not analyze, synthesize, optimize, identify or pareto");
  }
  Mechanism mechanism =
      ParseMechanism(r.String(top, "mechanism_file", ""), path + " mechanism_file");
  CheckCriteria(r, top, known->first);
  std::vector<ResultDesign> designs;
  std::vector<std::string> objectives;
  switch (known->first) {
    case ResultCommand::kAnalyze:
      break;
    case ResultCommand::kSynthesize:
    case ResultCommand::kOptimize:
    case ResultCommand::kIdentify:
      designs.push_back(ResultJoints(r, top, mechanism));
      break;
    case ResultCommand::kPareto:
      designs = FrontDesigns(r, top, mechanism, &objectives);
      break;
  }
  return {.path = path,
          .command = known->first,
          .mechanism = std::move(mechanism),
          .designs = std::move(designs),
          .objectives = std::move(objectives),
          .json = std::move(top)};
}

ResultRecord ReadResult(const std::string& path) {
  return ParseResult(ReadInputFile(path, "command's result"), path);
}

}  // namespace suspopt
