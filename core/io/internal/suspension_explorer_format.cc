#include "core/io/internal/suspension_explorer_format.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include "core/common/input_limits.h"

namespace suspopt::explorer {

std::string Lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

std::string Joined(const std::vector<std::string>& words) {
  std::string list;
  for (const std::string& w : words) list += (list.empty() ? "" : ", ") + w;
  return list;
}

std::string WordOf(const YamlReader& r, const YAML::Node& node, const std::string& key,
                   const std::vector<std::string>& words) {
  const std::string text = r.String(node, key);
  const std::string word = Lower(text);
  if (std::find(words.begin(), words.end(), word) == words.end()) {
    r.Fail(node, key, Quoted(text) + " is not one of: " + Joined(words));
  }
  return word;
}

Vec3 PointOf(YamlReader& r, const YAML::Node& node, const std::string& key) {
  const auto e = r.Entries(node, key, {"x", "y", "z"});
  const auto coordinate = [&](const char* axis) {
    return r.Bounded(r.Require(node, e, key, axis), key + "." + axis, limits::kMaxCoordinateMm,
                     "coordinate");
  };
  return {coordinate("x"), coordinate("y"), coordinate("z")};
}

double NumberIn(const YamlReader& r, const YAML::Node& node, const std::string& key, double low,
                double high) {
  const double value = r.Number(node, key);
  if (value < low || value > high) {
    std::ostringstream text;
    text << value << " is outside [" << low << ", " << high << "]";
    r.Fail(node, key, text.str());
  }
  return value;
}

void ParseSteering(YamlReader& r, const YAML::Node& node, const std::string& key, Setup& s) {
  const auto e = r.Entries(node, key, {"type"});
  s.rack = WordOf(r, r.Require(node, e, key, "type"), key + ".type", {"none", "rack"}) == "rack";
}

void ParseWheel(YamlReader& r, const YAML::Node& node, const std::string& key, Setup& s) {
  const auto e = r.Entries(node, key, {"offset", "tire"});
  s.wheel_offset = NumberIn(r, r.Require(node, e, key, "offset"), key + ".offset", -500.0, 500.0);
  const std::string tire_key = key + ".tire";
  const YAML::Node tire = r.Require(node, e, key, "tire");
  const auto t = r.Entries(tire, tire_key, {"aspect_ratio", "section_width", "rim_diameter"});
  const double aspect = NumberIn(r, r.Require(tire, t, tire_key, "aspect_ratio"),
                                 tire_key + ".aspect_ratio", 0.0, 1.0);
  const double width = NumberIn(r, r.Require(tire, t, tire_key, "section_width"),
                                tire_key + ".section_width", 1.0, 2000.0);
  const double rim = NumberIn(r, r.Require(tire, t, tire_key, "rim_diameter"),
                              tire_key + ".rim_diameter", 1.0, 100.0);  // inches
  s.tyre_radius = rim * kMmPerInch / 2.0 + aspect * width;
}

void ParseCamberShim(YamlReader& r, const YAML::Node& node, const std::string& key,
                     std::vector<std::string>& notes) {
  const auto e = r.Entries(node, key,
                           {"shim_face_point_a", "shim_face_point_b", "shim_face_normal",
                            "design_thickness", "setup_thickness"});
  for (const char* point : {"shim_face_point_a", "shim_face_point_b", "shim_face_normal"}) {
    PointOf(r, r.Require(node, e, key, point), key + "." + point);
  }
  const double design = NumberIn(r, r.Require(node, e, key, "design_thickness"),
                                 key + ".design_thickness", 0.0, 1000.0);
  const YAML::Node setup_node = r.Require(node, e, key, "setup_thickness");
  const double setup = NumberIn(r, setup_node, key + ".setup_thickness", 0.0, 1000.0);
  if (setup != design) {
    std::ostringstream text;
    text << "a camber shim set to " << setup << " mm against its design " << design
         << " mm is not modelled: suspopt takes the hardpoints as they stand (move them by the "
            "shim)";
    r.Fail(setup_node, key + ".setup_thickness", text.str());
  }
  notes.push_back(key + ": at its design thickness, it changes nothing: left out");
}

void ParseVehicleField(YamlReader& r, const std::string& name, const YAML::Node& value,
                       const std::string& key, Setup& s, std::vector<std::string>& notes) {
  const std::string child = key + "." + name;
  if (name == "cg_position") {
    s.cg_position = PointOf(r, value, child);
  } else if (name == "wheelbase") {
    s.wheelbase = NumberIn(r, value, child, 50.0, 1e5);
  } else if (name == "opposite_axle_axis_height") {
    NumberIn(r, value, child, 0.0, 1e5);
    notes.push_back(child +
                    ": the other axle's pitch pivot: suspopt analyses an axle without pitch "
                    "(docs/axles.md): left out");
  } else if (name == "front_brake_bias") {
    s.brake_front_fraction = NumberIn(r, value, child, 0.0, 1.0);
  } else if (name == "driven_axle") {
    s.drive_front_fraction = WordOf(r, value, child, {"front", "rear"}) == "front" ? 1.0 : 0.0;
  } else if (name == "axle_position") {
    s.axle_position =
        WordOf(r, value, child, {"front", "rear"}) == "front" ? Axle::kFront : Axle::kRear;
  }
}

void ParseActuation(YamlReader& r, const YAML::Node& node, const std::string& key, Setup& s) {
  const auto e = r.Entries(node, key, {"type", "mount"});
  s.actuation =
      WordOf(r, r.Require(node, e, key, "type"), key + ".type", {"direct", "pushrod_rocker"});
  s.mount =
      WordOf(r, r.Require(node, e, key, "mount"), key + ".mount", {"lower_wishbone", "upright"});
}

std::string TypeOf(YamlReader& r, const YAML::Node& node, const std::string& key,
                   const std::vector<std::string>& words) {
  const auto e = r.Entries(node, key, {"type"});
  return WordOf(r, r.Require(node, e, key, "type"), key + ".type", words);
}

void NoteTorsionBars(const Setup& s, const std::string& key, std::vector<std::string>& notes) {
  if (s.spring != "torsion_bar") return;
  notes.push_back(key +
                  ": a torsion bar on each rocker's axis, whose rate the file does not give: the "
                  "rocker angles are reported; rockers[].torsion_rate adds the wheel rates");
}

void CheckSetup(const YamlReader& r, const YAML::Node& root, const std::string& key,
                const Setup& s) {
  const bool rocker = s.actuation == "pushrod_rocker";
  if (s.spring == "torsion_bar" && !rocker) {
    r.Fail(root, key + ".spring.type", "a torsion bar needs pushrod_rocker actuation");
  }
  if (s.damper == "linear" && !rocker) {
    r.Fail(root, key + ".damper.type", "a linear damper ends on the rocker: pushrod_rocker only");
  }
  if (s.anti_roll == "u_bar" && !rocker) {
    r.Fail(root, key + ".anti_roll.type",
           "a U-bar's drop links end on the rockers: pushrod_rocker");
  }
  if (s.heave_link == "rocker_to_rocker" && !rocker) {
    r.Fail(root, key + ".heave_link.type", "a heave link joins the rockers: pushrod_rocker only");
  }
}

void CheckSide(const YamlReader& r, const YAML::Node& node, const std::string& key,
               const std::string& side, const MechanismDescription& corner) {
  const double y = corner.wheel.center.y();
  if ((side == "left") != (y > 0.0)) {
    std::ostringstream text;
    text << "the " << side << " corner's wheel centre lies at y = " << y
         << " mm: in ISO 8855 a left wheel has y > 0";
    r.Fail(node, key, text.str());
  }
}

std::string NameOf(YamlReader& r, const YamlReader::EntryList& e) {
  const auto node = YamlReader::Find(e, "name");
  const std::string name = node ? r.String(*node, "name") : "suspension-explorer import";
  if (const std::string problem = MechanismNameProblem(name); !problem.empty()) {
    r.Fail(*node, "name", problem);
  }
  return name;
}

void CheckUnits(YamlReader& r, const YamlReader::EntryList& e) {
  if (const auto units = YamlReader::Find(e, "units")) WordOf(r, *units, "units", {"millimeters"});
}

std::string TypeWord(YamlReader& r, const YAML::Node& root, const YamlReader::EntryList& e) {
  const YAML::Node type = r.Require(root, e, "", "type");
  const std::string word = Lower(r.String(type, "type"));
  if (word != "double_wishbone" && word != "macpherson") {
    r.Fail(type, "type",
           Quoted(r.String(type, "type")) +
               " is not imported: suspopt imports double_wishbone and macpherson");
  }
  return word;
}

Vec3 AxisOf(YamlReader& r, const YAML::Node& node, const std::string& key) {
  const auto e = r.Entries(node, key, {"axis", "vector"});
  const auto axis = YamlReader::Find(e, "axis");
  const auto vector = YamlReader::Find(e, "vector");
  if (axis.has_value() == vector.has_value()) {
    r.Fail(node, key, "expected exactly one of axis or vector");
  }
  if (axis) {
    const std::string word = WordOf(r, *axis, key + ".axis", {"x", "y", "z"});
    return word == "x" ? Vec3::UnitX() : word == "y" ? Vec3::UnitY() : Vec3::UnitZ();
  }
  const Vec3 v = r.Point(*vector, key + ".vector");
  if (v.norm() == 0.0) r.Fail(*vector, key + ".vector", "a zero direction");
  return v.normalized();
}

namespace {

// The sweep input a target of `type` drives: the wheel centre along z (its side's travel) or the
// rack along y.
Input TargetInput(YamlReader& r, const YAML::Node& node, const YamlReader::EntryList& e,
                  const std::string& key, const std::string& type,
                  const std::optional<std::string>& side, bool axle) {
  const Vec3 direction = AxisOf(r, r.Require(node, e, key, "direction"), key + ".direction");
  const auto along = [&](const Vec3& axis) { return (direction - axis).norm() < 1e-12; };
  if (type != "point") {
    const YAML::Node actuator = r.Require(node, e, key, "actuator");
    if (Lower(r.String(actuator, key + ".actuator")) != "rack" || !along(Vec3::UnitY())) {
      r.Fail(actuator, key + ".actuator", "suspopt's only actuator is the rack, along y");
    }
    return Input::kRack;
  }
  const YAML::Node point = r.Require(node, e, key, "point");
  const std::string what = Lower(r.String(point, key + ".point"));
  if (what == "wheel_center" && along(Vec3::UnitZ())) {
    if (axle && !side) {
      r.Fail(node, key + ".side", "an axle's wheel_center target names its side (left, right)");
    }
    return side == "right" ? Input::kTravelRight : Input::kTravelLeft;
  }
  if (what != "trackrod_inboard" || !along(Vec3::UnitY())) {
    r.Fail(point, key + ".point",
           "suspopt sweeps the wheel centre along z and the rack (trackrod_inboard along y), not " +
               Quoted(r.String(point, key + ".point")) + " along this direction");
  }
  return Input::kRack;
}

// The values of a target that is not held, from its values or its start, stop and the file's
// steps, relative to the design (an absolute value less its design's).
std::vector<double> TargetValues(YamlReader& r, const YAML::Node& node,
                                 const YamlReader::EntryList& e, const Target& t,
                                 const std::string& type, const std::optional<std::string>& side,
                                 std::optional<int> steps, const Design& design) {
  const std::string& key = t.key;
  const auto find = [&](const char* name) { return YamlReader::Find(e, name); };
  const std::string mode =
      find("mode") ? WordOf(r, *find("mode"), key + ".mode", {"relative", "absolute"}) : "relative";
  double origin = 0.0;  // what an absolute value is measured from
  if (mode == "absolute") {
    const int s = side == "right" ? 1 : 0;
    if (type != "point") {
      r.Fail(*find("mode"), key + ".mode", "the rack's position is relative to its design");
    }
    origin = t.input == Input::kRack ? design.trackrod_inboard_y[s]
                                     : design.wheel_center_z[t.input == Input::kTravelRight];
  }
  const auto value = [&](const YAML::Node& n, const std::string& k) {
    return r.Bounded(n, k, limits::kMaxTravelMm + std::abs(origin), "value") - origin;
  };
  std::vector<double> values;
  if (const auto list = find("values")) {
    if (find("start") || find("stop")) {
      r.Fail(*list, key + ".values", "give either values or start and stop, not both");
    }
    if (!list->IsSequence() || list->size() == 0) {
      r.Fail(*list, key + ".values", "expected a list of numbers");
    }
    if (list->size() > kMaxSweepSteps) {
      r.Fail(*list, key + ".values",
             std::to_string(list->size()) + " values, more than the " +
                 std::to_string(kMaxSweepSteps) + " a sweep may have (as its steps)");
    }
    for (std::size_t i = 0; i < list->size(); ++i) {
      values.push_back(value((*list)[i], key + ".values"));
    }
    return values;
  }
  if (!find("start") || !find("stop")) {
    r.Fail(node, key, "needs either values or both start and stop");
  }
  if (!steps) r.Fail(node, key, "start and stop need the file's steps (how many values)");
  const double start = value(*find("start"), key + ".start");
  const double stop = value(*find("stop"), key + ".stop");
  for (int i = 0; i < *steps; ++i) {
    values.push_back(*steps == 1 ? start : start + (stop - start) * i / (*steps - 1));
  }
  return values;
}

}  // namespace

Target ParseTarget(YamlReader& r, const YAML::Node& node, const std::string& key,
                   std::optional<int> steps, bool axle, const Design& design) {
  const auto e = r.Entries(node, key,
                           {"type", "name", "side", "hold", "mode", "start", "stop", "values",
                            "point", "direction", "actuator", "element"});
  const auto find = [&](const char* name) { return YamlReader::Find(e, name); };
  const std::string type = find("type") ? WordOf(r, *find("type"), key + ".type",
                                                 {"point", "actuator_position", "element_length"})
                                        : "point";
  if (type == "element_length") {
    r.Fail(*find("type"), key + ".type",
           "an element's length is not a suspopt sweep input: it drives the wheel centres' "
           "height and the rack");
  }
  std::optional<std::string> side;
  if (find("side")) side = WordOf(r, *find("side"), key + ".side", {"left", "right"});
  Target t{.key = key, .node = node};
  t.input = TargetInput(r, node, e, key, type, side, axle);
  if (find("hold") && r.Boolean(*find("hold"), key + ".hold")) {
    for (const char* v : {"mode", "start", "stop", "values"}) {
      if (find(v)) r.Fail(*find(v), key + "." + v, "a held target has no values");
    }
    return t;
  }
  t.values = TargetValues(r, node, e, t, type, side, steps, design);
  return t;
}

Setup ParseAxleConfig(YamlReader& r, const YAML::Node& root, const YamlReader::EntryList& e,
                      const std::string& type, std::vector<std::string>& notes) {
  Setup s{.type = type};
  const YAML::Node vehicle = r.Require(root, e, "", "vehicle_config");
  for (const auto& [name, value] : r.Entries(vehicle, "vehicle_config", kVehicleFields)) {
    ParseVehicleField(r, name, value, "vehicle_config", s, notes);
  }
  const YAML::Node config = r.Require(root, e, "", "axle_config");
  std::vector<std::string> config_keys = {"axle_position", "steering",   "anti_roll",  "heave_link",
                                          "wheel",         "left_setup", "right_setup"};
  if (type == "double_wishbone")
    config_keys.insert(config_keys.end(), {"actuation", "spring", "damper"});
  const auto c = r.Entries(config, "axle_config", config_keys);
  for (const auto& [name, value] : c) {
    const std::string key = "axle_config." + name;
    if (name == "axle_position") {
      ParseVehicleField(r, name, value, "axle_config", s, notes);
    } else if (name == "steering") {
      ParseSteering(r, value, key, s);
    } else if (name == "wheel") {
      ParseWheel(r, value, key, s);
    } else if (name == "actuation") {
      ParseActuation(r, value, key, s);
    } else if (name == "spring") {
      s.spring = TypeOf(r, value, key, {"none", "coilover", "torsion_bar"});
    } else if (name == "damper") {
      s.damper = TypeOf(r, value, key, {"none", "linear"});
    } else if (name == "anti_roll") {
      s.anti_roll = TypeOf(r, value, key, {"none", "u_bar", "t_bar"});
    } else if (name == "heave_link") {
      s.heave_link = TypeOf(r, value, key, {"none", "rocker_to_rocker"});
    } else {  // left_setup, right_setup
      const auto setup = r.Entries(value, key, {"camber_shim"});
      if (const auto shim = YamlReader::Find(setup, "camber_shim")) {
        ParseCamberShim(r, *shim, key + ".camber_shim", notes);
      }
    }
  }
  for (const char* required : {"axle_position", "steering", "wheel", "anti_roll", "heave_link"}) {
    r.Require(config, c, "axle_config", required);
  }
  if (type == "double_wishbone") {
    r.Require(config, c, "axle_config", "actuation");
    r.Require(config, c, "axle_config", "spring");
  }
  CheckSetup(r, config, "axle_config", s);

  return s;
}

}  // namespace suspopt::explorer
