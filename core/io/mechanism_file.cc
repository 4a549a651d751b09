#include "core/io/mechanism_file.h"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <unordered_set>
#include <vector>

#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/common/names.h"
#include "core/common/utf8.h"
#include "core/io/input_file.h"
#include "core/kinematics/criterion.h"

namespace suspopt {
namespace {

// Walks a YAML tree, remembering the line of every key it visits so that errors found later (by
// the Mechanism's validation) can be placed in the file.
// An example of what `key` holds, for a message about a value of the wrong shape: what to write
// (docs/mechanism-file.md has every key), one line.
std::string ShapeExample(const std::string& key) {
  static const std::pair<const char*, const char*> kExamples[] = {
      {"frame", "frame: {x: forward, y: left}"},
      {"wheel", "wheel: {center: [0, 750, 0], static: {camber: -1.0, toe: 0.1}, radius: 300}"},
      {"wheel.static", "static: {camber: -1.0, toe: 0.1}"},
      {"carrier", "carrier: {lower_ball_joint: [5, 705, -135], tie_rod_outer: [-140, 690, -45]}"},
      {"links",
       "links: [{name: lower_arm, type: RS, chassis: {front: [160, 360, -115], rear: [-220, 370, "
       "-100]}, carrier: [lower_ball_joint]}, ...] (a list, one entry per link)"},
      {"travel", "travel: {from: -80, to: 80, step: 1}"},
      {"steering",
       "steering: {joint: tie_rod.inner, direction: [0, 1, 0], travel: {from: -40, to: 40, step: "
       "1}}"},
      {"rockers",
       "rockers: [{name: rocker, axis: [[-30, 330, 290], [30, 330, 290]], rod: {on: lower_arm, "
       "point: [0, 640, -110], rocker_point: [0, 370, 320]}}] (a list)"},
      {"dampers",
       "dampers: [{name: coilover, chassis: [-20, 520, 420], on: lower_arm, point: [-20, 600, "
       "-95]}] (a list)"},
      {"vehicle",
       "vehicle: {axle: front, wheelbase: 2650, cg_height: 540, brake_front_fraction: 0.68, "
       "drive_front_fraction: 1.0}"},
      {"synthesis",
       "synthesis: {scale: {track: 0.5, wheelbase: 0.5, camber: 0.5, toe: 0.2}, envelope: "
       "{default: {half_width: [40, 40, 40]}}}"},
      {"axle",
       "axle: {right: mirror, anti_roll_bar: {axis: [[-150, 300, 250], [-150, -300, 250]], left: "
       "{arm: [-50, 320, 250], drop_link: {on: rocker, point: [-50, 340, 380]}}, rate: 4.0}}"},
      {"synthesis.scale", "scale: {track: 0.5, wheelbase: 0.5, camber: 0.5, toe: 0.2}"},
      {"synthesis.envelope",
       "envelope: {default: {half_width: [40, 40, 40]}, lower_arm.front: {min: [100, 300, -150], "
       "max: [200, 400, -80]}}"},
  };
  for (const auto& [name, example] : kExamples) {
    if (key == name) return example;
  }
  const auto ends = [&](std::string_view suffix) { return key.ends_with(suffix); };
  if (key.starts_with("links") && ends(".chassis")) {
    return "chassis: {front: [160, 360, -115], rear: [-220, 370, -100]} (a joint name and its "
           "point per chassis joint)";
  }
  if (key.starts_with("links") && ends(".carrier")) {
    return "carrier: [lower_ball_joint] (a list of carrier point names)";
  }
  if (ends(".half_width")) return "half_width: [40, 40, 40] (mm along x, y and z)";
  if (key.starts_with("synthesis.envelope.")) {
    return "{half_width: [40, 40, 40]} or {min: [100, 300, -150], max: [200, 400, -80]}";
  }
  if (key.starts_with("links[") ||
      (key.starts_with("links.") && key.find('.', 6) == std::string::npos)) {
    return "{name: lower_arm, type: RS, chassis: {front: [160, 360, -115], rear: [-220, 370, "
           "-100]}, carrier: [lower_ball_joint]}";
  }
  return {};
}

// `what` was expected at `key`, with an example where there is one.
std::string Expected(const std::string& key, const std::string& what) {
  const std::string example = ShapeExample(key);
  return "expected " + what + (example.empty() ? "" : ", e.g. " + example);
}

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void Fail(const YAML::Node& node, const std::string& key,
                         const std::string& message) const {
    int line = -1;
    if (node.IsDefined() && node.Mark().line >= 0) line = node.Mark().line + 1;
    throw InputError(Where(line, key) + message, key);
  }

  std::string Where(int line, const std::string& key) const {
    std::string where = source_;
    if (line > 0) {
      where += ':';
      where += std::to_string(line);
    }
    where += ": ";
    // Keys can hold text from the file that was refused: keep the message on one line.
    if (!key.empty()) where += OneLine(key) + ": ";
    return where;
  }

  // Line of `key` or of its nearest recorded parent; -1 when unknown.
  int LineOf(std::string key) const {
    while (true) {
      if (const auto it = lines_.find(key); it != lines_.end()) return it->second;
      const std::size_t dot = key.rfind('.');
      if (dot == std::string::npos) return -1;
      key.resize(dot);
    }
  }

  void Record(const std::string& key, const YAML::Node& node) {
    if (node.IsDefined()) lines_.emplace(key, node.Mark().line + 1);
  }

  // What the keys of a mapping are: fixed words (`allowed`), names of parts (validated by
  // PartNameProblem), or anything (joint ids, checked later against the mechanism).
  enum class Keys { kWords, kPartNames, kAny };

  // The entries of a mapping, in file order, each recorded under `key.entry`. Fails on anything
  // but a mapping, on duplicate keys (in linear time: a hash set), on keys outside `allowed`
  // (kWords) and on invalid names (kPartNames).
  std::vector<std::pair<std::string, YAML::Node>> Entries(const YAML::Node& node,
                                                          const std::string& key,
                                                          const std::vector<std::string>& allowed,
                                                          Keys keys = Keys::kWords) {
    if (!node.IsMap()) Fail(node, key, Expected(key, "a mapping (key: value pairs)"));
    std::vector<std::pair<std::string, YAML::Node>> entries;
    std::unordered_set<std::string> seen;
    for (const auto& entry : node) {
      if (!entry.first.IsScalar()) Fail(entry.first, key, "expected a plain key");
      const std::string name = entry.first.Scalar();
      if (keys == Keys::kPartNames) {
        if (const std::string problem = PartNameProblem(name); !problem.empty()) {
          Fail(entry.first, key, problem);
        }
      }
      const std::string child = key.empty() ? name : key + "." + name;
      if (!seen.insert(name).second) Fail(entry.first, child, "key appears twice");
      if (keys == Keys::kWords &&
          std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
        std::string expected;
        for (const std::string& a : allowed) {
          if (!expected.empty()) expected += ", ";
          expected += a;
        }
        Fail(entry.first, key,
             "unknown key " + Quoted(name) + " (expected one of: " + expected + ")");
      }
      Record(child, entry.first);
      entries.emplace_back(name, entry.second);
    }
    return entries;
  }

  static std::optional<YAML::Node> Find(
      const std::vector<std::pair<std::string, YAML::Node>>& entries, const std::string& name) {
    for (const auto& [key, value] : entries) {
      if (key == name) return value;
    }
    return std::nullopt;
  }

  YAML::Node Require(const YAML::Node& map,
                     const std::vector<std::pair<std::string, YAML::Node>>& entries,
                     const std::string& key, const std::string& name) const {
    if (auto value = Find(entries, name)) return *value;
    Fail(map, key.empty() ? name : key + "." + name, "missing required key '" + name + "'");
  }

  // A plain (unquoted) or !!float / !!int tagged scalar that reads as a finite number: "260" in
  // quotes is a string, not a number.
  double Number(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) Fail(node, key, "expected a number");
    const std::string& text = node.Scalar();
    const std::string& tag = node.Tag();
    if (tag != "?" && tag != "tag:yaml.org,2002:float" && tag != "tag:yaml.org,2002:int") {
      Fail(node, key,
           "expected a number, got the string " + Quoted(text) +
               (tag == "!" ? " (a quoted value is text: remove the quotes)" : ""));
    }
    double value = 0.0;
    if (!YAML::convert<double>::decode(node, value)) {
      Fail(node, key, "expected a number, got " + Quoted(text));
    }
    if (std::isnan(value)) Fail(node, key, "NaN is not a valid number here");
    if (!std::isfinite(value))
      Fail(node, key, "infinite value " + Quoted(text) + " is not allowed");
    return value;
  }

  // A number with limit ≥ |value|.
  double Bounded(const YAML::Node& node, const std::string& key, double limit,
                 const char* what) const {
    const double value = Number(node, key);
    if (std::abs(value) > limit) {
      std::ostringstream text;
      text << what << " " << value << " is beyond the plausible limit of ±" << limit << " mm";
      Fail(node, key, text.str());
    }
    return value;
  }

  Vec3 Point(const YAML::Node& node, const std::string& key) const {
    if (!node.IsSequence() || node.size() != 3) {
      Fail(node, key, Expected(key, "a point [x, y, z] of three numbers in mm"));
    }
    const double limit = limits::kMaxCoordinateMm;
    return {Bounded(node[0], key, limit, "coordinate"), Bounded(node[1], key, limit, "coordinate"),
            Bounded(node[2], key, limit, "coordinate")};
  }

  std::string String(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar() || node.Scalar().empty()) Fail(node, key, "expected a name");
    return node.Scalar();
  }

  // A part name (link, joint, carrier point): see core/common/names.h.
  std::string Name(const YAML::Node& node, const std::string& key) const {
    std::string name = String(node, key);
    if (const std::string problem = PartNameProblem(name); !problem.empty()) {
      Fail(node, key, problem);
    }
    return name;
  }

 private:
  std::string source_;
  std::map<std::string, int> lines_;
};

// Counts documents without building them; only the start of the second one is kept.
class DocumentStarts final : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& mark) override { line_ = mark.line; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
  int line() const { return line_; }

 private:
  int line_ = -1;
};

// The 1-based line where a second YAML document starts, 0 when there is none. Two calls of
// HandleNextDocument at most: yaml-cpp 0.7's LoadAll loops forever, allocating, on input such as
// "," (its issue #1040), so it is not used.
int SecondDocumentLine(std::string_view text) {
  std::istringstream in{std::string(text)};
  YAML::Parser parser(in);
  DocumentStarts starts;
  if (!parser.HandleNextDocument(starts)) return 0;
  if (!parser.HandleNextDocument(starts)) return 0;
  // The mark can lie on the previous document's last line: report the separator's line.
  int line = 0;
  for (std::size_t begin = 0; begin < text.size(); ++line) {
    const std::size_t end = std::min(text.find('\n', begin), text.size());
    const std::string_view row = text.substr(begin, end - begin);
    if (line >= starts.line() && (row.rfind("---", 0) == 0 || row.rfind("...", 0) == 0)) {
      return line + 1;
    }
    begin = end + 1;
  }
  return std::max(starts.line(), 0) + 1;
}

int LineAt(std::string_view text, std::size_t offset) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + offset, '\n'));
}

void CheckText(std::string_view text, const std::string& source) {
  if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos) {
    throw InputError(source + ":" + std::to_string(LineAt(text, nul)) +
                     ": binary data (NUL bytes): not a YAML mechanism file");
  }
  // Strict UTF-8 (no overlong forms, no surrogates): a binary file would otherwise surface as an
  // odd parse error, and names must be valid text for every output.
  if (const auto bad = FirstInvalidUtf8(text)) {
    throw InputError(source + ":" + std::to_string(LineAt(text, *bad)) +
                     ": not UTF-8 text (an invalid byte sequence): not a YAML mechanism file");
  }
  if (text.find_first_not_of(" \t\r\n") == std::string_view::npos) {
    throw InputError(source + ": the file is empty");
  }
}

void ParseWheel(Reader& r, const YAML::Node& node, WheelDescription& wheel) {
  const auto entries = r.Entries(node, "wheel", {"center", "axis_point", "static", "radius"});
  wheel.center = r.Point(r.Require(node, entries, "wheel", "center"), "wheel.center");
  const YAML::Node radius = r.Require(node, entries, "wheel", "radius");
  wheel.radius = r.Number(radius, "wheel.radius");
  if (!(wheel.radius > 0.0 && wheel.radius <= limits::kMaxWheelRadiusMm)) {
    std::ostringstream text;
    text << "wheel radius " << wheel.radius << " mm is outside (0, " << limits::kMaxWheelRadiusMm
         << "] mm";
    r.Fail(radius, "wheel.radius", text.str());
  }
  const auto axis_point = Reader::Find(entries, "axis_point");
  const auto angles = Reader::Find(entries, "static");
  if (axis_point.has_value() == angles.has_value()) {
    r.Fail(node, "wheel", "give the spin axis by exactly one of 'axis_point' and 'static'");
  }
  if (axis_point) wheel.axis_point = r.Point(*axis_point, "wheel.axis_point");
  if (angles) {
    const auto a = r.Entries(*angles, "wheel.static", {"camber", "toe"});
    wheel.static_angles = StaticWheelAngles{
        r.Number(r.Require(*angles, a, "wheel.static", "camber"), "wheel.static.camber"),
        r.Number(r.Require(*angles, a, "wheel.static", "toe"), "wheel.static.toe")};
  }
}

Link ParseLink(Reader& r, const YAML::Node& node, std::size_t index) {
  // Keys are named after the link ("links.toe_link.chassis") once its name is known.
  std::string key = "links[" + std::to_string(index) + "]";
  Link link;
  if (node.IsMap()) {
    for (const auto& entry : node) {
      if (entry.first.IsScalar() && entry.first.Scalar() == "name") {
        link.name = r.Name(entry.second, key + ".name");
        key = "links." + link.name;
      }
    }
  }
  r.Record(key, node);
  const auto entries = r.Entries(node, key, {"name", "type", "chassis", "carrier"});
  r.Require(node, entries, key, "name");
  const YAML::Node type_node = r.Require(node, entries, key, "type");
  const std::string type = r.String(type_node, key + ".type");
  link.kind = LinkKindRegistry::Global().Find(type);
  if (link.kind == nullptr) {
    r.Fail(type_node, key + ".type",
           "unknown link type " + Quoted(type) + " (expected " +
               LinkKindRegistry::Global().NameList() + ")");
  }
  const YAML::Node chassis = r.Require(node, entries, key, "chassis");
  for (const auto& [name, point] :
       r.Entries(chassis, key + ".chassis", {}, Reader::Keys::kPartNames)) {
    link.chassis.push_back({name, r.Point(point, key + ".chassis." + name)});
  }
  const YAML::Node carrier = r.Require(node, entries, key, "carrier");
  if (!carrier.IsSequence())
    r.Fail(carrier, key + ".carrier", Expected(key + ".carrier", "a list of carrier point names"));
  r.Record(key + ".carrier", carrier);
  for (const auto& point : carrier) link.carrier.push_back(r.Name(point, key + ".carrier"));
  return link;
}

EnvelopeDescription ParseEnvelope(Reader& r, const YAML::Node& node, const std::string& key) {
  const auto entries = r.Entries(node, key, {"half_width", "min", "max"});
  EnvelopeDescription envelope;
  if (auto half = Reader::Find(entries, "half_width")) {
    envelope.half_width = r.Point(*half, key + ".half_width");
  }
  const auto min = Reader::Find(entries, "min");
  const auto max = Reader::Find(entries, "max");
  if (min.has_value() != max.has_value())
    r.Fail(node, key, "an explicit box needs both min and max");
  if (min) envelope.box = Box{r.Point(*min, key + ".min"), r.Point(*max, key + ".max")};
  if (envelope.half_width.has_value() == envelope.box.has_value()) {
    r.Fail(node, key,
           Expected(key, "either {half_width: [x, y, z]} or {min: [x, y, z], max: [x, y, z]}"));
  }
  return envelope;
}

TravelRange ParseRange(Reader& r, const YAML::Node& node, const std::string& key) {
  const auto t = r.Entries(node, key, {"from", "to", "step"});
  TravelRange range;
  range.from =
      r.Bounded(r.Require(node, t, key, "from"), key + ".from", limits::kMaxTravelMm, key.c_str());
  range.to =
      r.Bounded(r.Require(node, t, key, "to"), key + ".to", limits::kMaxTravelMm, key.c_str());
  range.step = r.Number(r.Require(node, t, key, "step"), key + ".step");
  return range;
}

SteeringDescription ParseSteering(Reader& r, const YAML::Node& node) {
  const auto entries = r.Entries(node, "steering", {"joint", "direction", "travel"});
  SteeringDescription steering;
  steering.joint = r.String(r.Require(node, entries, "steering", "joint"), "steering.joint");
  steering.direction =
      r.Point(r.Require(node, entries, "steering", "direction"), "steering.direction");
  steering.travel =
      ParseRange(r, r.Require(node, entries, "steering", "travel"), "steering.travel");
  return steering;
}

std::vector<RockerDescription> ParseRockers(Reader& r, const YAML::Node& node) {
  if (!node.IsSequence()) r.Fail(node, "rockers", Expected("rockers", "a list of rockers"));
  std::vector<RockerDescription> rockers;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const YAML::Node item = node[i];
    std::string key = "rockers[" + std::to_string(i) + "]";
    RockerDescription rocker;
    const auto entries = r.Entries(item, key, {"name", "axis", "rod", "torsion_rate"});
    rocker.name = r.Name(r.Require(item, entries, key, "name"), key + ".name");
    key = "rockers." + rocker.name;
    r.Record(key, item);
    const YAML::Node axis = r.Require(item, entries, key, "axis");
    if (!axis.IsSequence() || axis.size() != 2) {
      r.Fail(axis, key + ".axis", Expected(key + ".axis", "a list of two chassis points"));
    }
    r.Record(key + ".axis", axis);
    for (std::size_t k = 0; k < 2; ++k) rocker.axis[k] = r.Point(axis[k], key + ".axis");
    const YAML::Node rod = r.Require(item, entries, key, "rod");
    r.Record(key + ".rod", rod);
    // Records rod.on, rod.point and rod.rocker_point under the rocker's name.
    const auto rod_entries = r.Entries(rod, key + ".rod", {"on", "point", "rocker_point"});
    if (auto on = Reader::Find(rod_entries, "on")) rocker.rod.on = r.String(*on, key + ".rod.on");
    rocker.rod.point =
        r.Point(r.Require(rod, rod_entries, key + ".rod", "point"), key + ".rod.point");
    rocker.rod.rocker_point = r.Point(r.Require(rod, rod_entries, key + ".rod", "rocker_point"),
                                      key + ".rod.rocker_point");
    if (auto rate = Reader::Find(entries, "torsion_rate")) {
      r.Record(key + ".torsion_rate", *rate);
      rocker.torsion_rate = r.Number(*rate, key + ".torsion_rate");
    }
    rockers.push_back(std::move(rocker));
  }
  return rockers;
}

std::vector<DamperDescription> ParseDampers(Reader& r, const YAML::Node& node) {
  if (!node.IsSequence()) r.Fail(node, "dampers", Expected("dampers", "a list of dampers"));
  std::vector<DamperDescription> dampers;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const YAML::Node item = node[i];
    std::string key = "dampers[" + std::to_string(i) + "]";
    DamperDescription damper;
    const auto entries = r.Entries(item, key, {"name", "chassis", "on", "point", "rate"});
    damper.name = r.Name(r.Require(item, entries, key, "name"), key + ".name");
    key = "dampers." + damper.name;
    r.Record(key, item);
    damper.chassis = r.Point(r.Require(item, entries, key, "chassis"), key + ".chassis");
    if (auto on = Reader::Find(entries, "on")) {
      r.Record(key + ".on", *on);
      damper.on = r.String(*on, key + ".on");
    }
    damper.point = r.Point(r.Require(item, entries, key, "point"), key + ".point");
    if (auto rate = Reader::Find(entries, "rate")) {
      r.Record(key + ".rate", *rate);
      damper.rate = r.Number(*rate, key + ".rate");
    }
    r.Record(key + ".chassis", item["chassis"]);
    r.Record(key + ".point", item["point"]);
    dampers.push_back(std::move(damper));
  }
  return dampers;
}

VehicleDescription ParseVehicle(Reader& r, const YAML::Node& node) {
  const auto entries = r.Entries(
      node, "vehicle",
      {"axle", "wheelbase", "cg_height", "brake_front_fraction", "drive_front_fraction", "track"});
  VehicleDescription vehicle;
  const YAML::Node axle = r.Require(node, entries, "vehicle", "axle");
  const std::string word = r.String(axle, "vehicle.axle");
  if (word != "front" && word != "rear") {
    r.Fail(axle, "vehicle.axle", "axle must be front or rear, got " + Quoted(word));
  }
  vehicle.axle = word == "front" ? Axle::kFront : Axle::kRear;
  const auto number = [&](const char* name) {
    return r.Number(r.Require(node, entries, "vehicle", name), std::string("vehicle.") + name);
  };
  vehicle.wheelbase = number("wheelbase");
  vehicle.cg_height = number("cg_height");
  vehicle.brake_front_fraction = number("brake_front_fraction");
  vehicle.drive_front_fraction = number("drive_front_fraction");
  if (auto track = Reader::Find(entries, "track"))
    vehicle.track = r.Number(*track, "vehicle.track");
  return vehicle;
}

SynthesisDescription ParseSynthesis(Reader& r, const YAML::Node& node) {
  const auto entries = r.Entries(node, "synthesis", {"scale", "envelope"});
  SynthesisDescription synthesis;
  synthesis.scales.clear();  // the file says each one
  const YAML::Node scale = r.Require(node, entries, "synthesis", "scale");
  // Keys: the registered criteria (core/kinematics/criterion.h); the paper's four required.
  const std::vector<Criterion> criteria = CriterionRegistry::Global().All();
  std::vector<std::string> names;
  for (const Criterion& c : criteria) names.emplace_back(c.name);
  const auto q = r.Entries(scale, "synthesis.scale", names);
  for (const Criterion& c : criteria) {
    const std::string key = "synthesis.scale." + std::string(c.name);
    std::optional<YAML::Node> value = Reader::Find(q, std::string(c.name));
    if (!value && c.group == CriterionGroup::kPaper) {
      value = r.Require(scale, q, "synthesis.scale", std::string(c.name));
    }
    if (value) synthesis.scales.emplace_back(c.name, r.Number(*value, key));
  }
  if (auto envelope = Reader::Find(entries, "envelope")) {
    for (const auto& [id, value] :
         r.Entries(*envelope, "synthesis.envelope", {}, Reader::Keys::kAny)) {
      const std::string key = "synthesis.envelope." + id;
      if (id == "half_width" || id == "min" || id == "max") {
        r.Fail(value, "synthesis.envelope",
               "the envelope holds one box per joint id, or a default for every joint: " +
                   Expected("synthesis.envelope", "joint ids or default"));
      }
      if (id == "default") {
        const auto d = r.Entries(value, key, {"half_width"});
        synthesis.default_half_width =
            r.Point(r.Require(value, d, key, "half_width"), key + ".half_width");
      } else {
        synthesis.joint_envelopes.emplace_back(id, ParseEnvelope(r, value, key));
      }
    }
  }
  return synthesis;
}

BodyPointDescription ParseBodyPoint(Reader& r, const YAML::Node& node, const std::string& key) {
  const auto entries = r.Entries(node, key, {"on", "point"});
  r.Record(key, node);
  BodyPointDescription end;
  if (auto on = Reader::Find(entries, "on")) end.on = r.String(*on, key + ".on");
  end.point = r.Point(r.Require(node, entries, key, "point"), key + ".point");
  return end;
}

AntiRollBarSide ParseBarSide(Reader& r, const YAML::Node& node, const std::string& key) {
  const auto entries = r.Entries(node, key, {"arm", "drop_link"});
  r.Record(key, node);
  AntiRollBarSide side;
  side.arm = r.Point(r.Require(node, entries, key, "arm"), key + ".arm");
  side.drop = ParseBodyPoint(r, r.Require(node, entries, key, "drop_link"), key + ".drop_link");
  return side;
}

AxleDescription ParseAxle(Reader& r, const YAML::Node& node) {
  const auto entries = r.Entries(node, "axle", {"right", "anti_roll_bar", "heave_link"});
  AxleDescription axle;
  const YAML::Node right = r.Require(node, entries, "axle", "right");
  const std::string right_text = r.String(right, "axle.right");
  if (right_text != "mirror") axle.right_file = right_text;
  if (auto bar_node = Reader::Find(entries, "anti_roll_bar")) {
    const std::string key = "axle.anti_roll_bar";
    const auto bar_entries = r.Entries(*bar_node, key, {"name", "axis", "left", "right", "rate"});
    AntiRollBarDescription bar;
    if (auto name = Reader::Find(bar_entries, "name")) bar.name = r.Name(*name, key + ".name");
    const YAML::Node axis = r.Require(*bar_node, bar_entries, key, "axis");
    if (!axis.IsSequence() || axis.size() != 2) {
      r.Fail(axis, key + ".axis", Expected(key + ".axis", "a list of two chassis points"));
    }
    r.Record(key + ".axis", axis);
    for (std::size_t k = 0; k < 2; ++k) bar.axis[k] = r.Point(axis[k], key + ".axis");
    bar.left = ParseBarSide(r, r.Require(*bar_node, bar_entries, key, "left"), key + ".left");
    if (auto side = Reader::Find(bar_entries, "right")) {
      bar.right = ParseBarSide(r, *side, key + ".right");
    }
    if (auto rate = Reader::Find(bar_entries, "rate")) {
      r.Record(key + ".rate", *rate);
      bar.rate = r.Number(*rate, key + ".rate");
    }
    axle.anti_roll_bar = std::move(bar);
  }
  if (auto link_node = Reader::Find(entries, "heave_link")) {
    const std::string key = "axle.heave_link";
    const auto link_entries = r.Entries(*link_node, key, {"name", "left", "right"});
    HeaveLinkDescription link;
    if (auto name = Reader::Find(link_entries, "name")) link.name = r.Name(*name, key + ".name");
    link.left = ParseBodyPoint(r, r.Require(*link_node, link_entries, key, "left"), key + ".left");
    if (auto end = Reader::Find(link_entries, "right")) {
      link.right = ParseBodyPoint(r, *end, key + ".right");
    }
    axle.heave_link = std::move(link);
  }
  return axle;
}

MechanismDescription Parse(Reader& r, std::string_view text, const std::string& source) {
  CheckText(text, source);
  YAML::Node root;
  int second_document = 0;  // its line, 0 when there is none
  try {
    root = YAML::Load(std::string(text));
    second_document = SecondDocumentLine(text);
  } catch (const YAML::DeepRecursion& e) {
    throw InputError(r.Where(e.mark.line + 1, "") + "nested " + std::to_string(e.depth()) +
                     " levels deep, beyond yaml-cpp's limit");
  } catch (const YAML::ParserException& e) {
    throw InputError(r.Where(e.mark.line + 1, "") + "YAML syntax error: " + e.msg);
  }
  if (!root.IsMap())
    r.Fail(root, "", "expected a mechanism (a YAML mapping with name, frame, ...)");
  if (second_document != 0) {
    throw InputError(r.Where(second_document, "") +
                     "a second YAML document (after '---' or '...'): a mechanism file holds one");
  }
  const auto entries =
      r.Entries(root, "",
                {"name", "frame", "wheel", "carrier", "reference_point", "links", "travel",
                 "steering", "rockers", "dampers", "vehicle", "synthesis", "axle"});
  MechanismDescription d;
  const YAML::Node name = r.Require(root, entries, "", "name");
  d.name = r.String(name, "name");
  if (const std::string problem = MechanismNameProblem(d.name); !problem.empty()) {
    r.Fail(name, "name", problem);
  }

  const YAML::Node frame = r.Require(root, entries, "", "frame");
  const auto axes = r.Entries(frame, "frame", {"x", "y"});
  const YAML::Node x = r.Require(frame, axes, "frame", "x");
  const YAML::Node y = r.Require(frame, axes, "frame", "y");
  try {
    d.frame = FrameConvention::Parse(r.String(x, "frame.x"), r.String(y, "frame.y"));
  } catch (const InputError& e) {
    r.Fail(frame, e.key(), e.what());
  }

  ParseWheel(r, r.Require(root, entries, "", "wheel"), d.wheel);

  const YAML::Node carrier = r.Require(root, entries, "", "carrier");
  for (const auto& [point_name, point] :
       r.Entries(carrier, "carrier", {}, Reader::Keys::kPartNames)) {
    d.carrier.push_back({point_name, r.Point(point, "carrier." + point_name)});
  }
  if (d.carrier.empty()) r.Fail(carrier, "carrier", "no carrier points");

  if (auto reference = Reader::Find(entries, "reference_point")) {
    d.reference_point = r.Name(*reference, "reference_point");
  }

  const YAML::Node links = r.Require(root, entries, "", "links");
  if (!links.IsSequence() || links.size() == 0) {
    r.Fail(links, "links", Expected("links", "a list of links"));
  }
  for (std::size_t i = 0; i < links.size(); ++i) d.links.push_back(ParseLink(r, links[i], i));

  d.travel = ParseRange(r, r.Require(root, entries, "", "travel"), "travel");
  if (auto steering = Reader::Find(entries, "steering")) d.steering = ParseSteering(r, *steering);
  if (auto rockers = Reader::Find(entries, "rockers")) d.rockers = ParseRockers(r, *rockers);
  if (auto dampers = Reader::Find(entries, "dampers")) d.dampers = ParseDampers(r, *dampers);
  if (auto vehicle = Reader::Find(entries, "vehicle")) d.vehicle = ParseVehicle(r, *vehicle);

  if (auto synthesis = Reader::Find(entries, "synthesis"))
    d.synthesis = ParseSynthesis(r, *synthesis);
  if (auto axle = Reader::Find(entries, "axle")) d.axle = ParseAxle(r, *axle);
  return d;
}

}  // namespace

MechanismDescription ParseMechanismDescription(std::string_view text, const std::string& source) {
  Reader reader(source);
  return Parse(reader, text, source);
}

Mechanism ParseMechanism(std::string_view text, const std::string& source) {
  Reader reader(source);
  MechanismDescription description = Parse(reader, text, source);
  try {
    return Mechanism(std::move(description));
  } catch (const InputError& e) {
    throw InputError(reader.Where(reader.LineOf(e.key()), e.key()) + e.what(), e.key());
  }
}

Mechanism LoadMechanism(const std::string& path) {
  return ParseMechanism(ReadInputFile(path, "mechanism file"), path);
}

AxleMechanism ParseAxle(std::string_view text, const std::string& source) {
  Reader reader(source);
  MechanismDescription left = Parse(reader, text, source);
  if (!left.axle) {
    throw InputError(reader.Where(-1, "axle") +
                         "no axle block: this is a corner (an axle file adds `axle: {right: "
                         "mirror}` or names its right corner's file)",
                     "axle");
  }
  std::optional<MechanismDescription> right;
  if (left.axle->right_file) {
    const std::filesystem::path file =
        std::filesystem::path(source).parent_path() / *left.axle->right_file;
    // Read and validated alone first, so that its errors name its own file and line.
    Mechanism corner = LoadMechanism(file.string());
    if (corner.description().axle) {
      throw InputError(file.string() +
                           ": axle: the right corner's file has an axle block: it is "
                           "a corner of the axle " +
                           source,
                       "axle");
    }
    right = corner.description();
  }
  try {
    return AxleMechanism(std::move(left), std::move(right));
  } catch (const InputError& e) {
    throw InputError(reader.Where(reader.LineOf(e.key()), e.key()) + e.what(), e.key());
  }
}

AxleMechanism LoadAxle(const std::string& path) {
  return ParseAxle(ReadInputFile(path, "mechanism file"), path);
}

std::string MechanismFileText(const MechanismDescription& description) {
  std::ostringstream out;
  WriteMechanismFile(description, out);
  return out.str();
}

void WriteMechanismFile(const MechanismDescription& d, std::ostream& out,
                        std::string_view comment) {
  YAML::Emitter e;
  e.SetDoublePrecision(12);
  // The emitter starts every line of a comment with '#': text cannot escape into the document.
  if (!comment.empty()) e << YAML::Comment(OneLine(comment));
  const auto point = [&e](const Vec3& p) {
    e << YAML::Flow << YAML::BeginSeq << p.x() << p.y() << p.z() << YAML::EndSeq;
  };
  e << YAML::BeginMap;
  e << YAML::Key << "name" << YAML::Value << d.name;
  e << YAML::Key << "frame" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "x"
    << YAML::Value << std::string(d.frame.XWord()) << YAML::Key << "y" << YAML::Value
    << std::string(d.frame.YWord()) << YAML::EndMap;
  e << YAML::Key << "wheel" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "center" << YAML::Value;
  point(d.wheel.center);
  if (d.wheel.axis_point) {
    e << YAML::Key << "axis_point" << YAML::Value;
    point(*d.wheel.axis_point);
  }
  if (d.wheel.static_angles) {
    e << YAML::Key << "static" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
      << "camber" << YAML::Value << d.wheel.static_angles->camber_deg << YAML::Key << "toe"
      << YAML::Value << d.wheel.static_angles->toe_deg << YAML::EndMap;
  }
  e << YAML::Key << "radius" << YAML::Value << d.wheel.radius << YAML::EndMap;
  e << YAML::Key << "carrier" << YAML::Value << YAML::BeginMap;
  for (const CarrierPoint& c : d.carrier) {
    e << YAML::Key << c.name << YAML::Value;
    point(c.position);
  }
  e << YAML::EndMap;
  if (!d.reference_point.empty()) {
    e << YAML::Key << "reference_point" << YAML::Value << d.reference_point;
  }
  e << YAML::Key << "links" << YAML::Value << YAML::BeginSeq;
  for (const Link& link : d.links) {
    e << YAML::BeginMap << YAML::Key << "name" << YAML::Value << link.name << YAML::Key << "type"
      << YAML::Value << std::string(link.type()) << YAML::Key << "chassis" << YAML::Value
      << YAML::BeginMap;
    for (const ChassisJoint& joint : link.chassis) {
      e << YAML::Key << joint.name << YAML::Value;
      point(joint.position);
    }
    e << YAML::EndMap << YAML::Key << "carrier" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (const std::string& name : link.carrier) e << name;
    e << YAML::EndSeq << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::Key << "travel" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "from"
    << YAML::Value << d.travel.from << YAML::Key << "to" << YAML::Value << d.travel.to << YAML::Key
    << "step" << YAML::Value << d.travel.step << YAML::EndMap;
  const auto range = [&e](const TravelRange& t) {
    e << YAML::Flow << YAML::BeginMap << YAML::Key << "from" << YAML::Value << t.from << YAML::Key
      << "to" << YAML::Value << t.to << YAML::Key << "step" << YAML::Value << t.step
      << YAML::EndMap;
  };
  if (d.steering) {
    e << YAML::Key << "steering" << YAML::Value << YAML::BeginMap << YAML::Key << "joint"
      << YAML::Value << d.steering->joint << YAML::Key << "direction" << YAML::Value;
    point(d.steering->direction);
    e << YAML::Key << "travel" << YAML::Value;
    range(d.steering->travel);
    e << YAML::EndMap;
  }
  if (!d.rockers.empty()) {
    e << YAML::Key << "rockers" << YAML::Value << YAML::BeginSeq;
    for (const RockerDescription& rocker : d.rockers) {
      e << YAML::BeginMap << YAML::Key << "name" << YAML::Value << rocker.name << YAML::Key
        << "axis" << YAML::Value << YAML::Flow << YAML::BeginSeq;
      point(rocker.axis[0]);
      point(rocker.axis[1]);
      e << YAML::EndSeq << YAML::Key << "rod" << YAML::Value << YAML::Flow << YAML::BeginMap
        << YAML::Key << "on" << YAML::Value << rocker.rod.on << YAML::Key << "point" << YAML::Value;
      point(rocker.rod.point);
      e << YAML::Key << "rocker_point" << YAML::Value;
      point(rocker.rod.rocker_point);
      e << YAML::EndMap;
      if (rocker.torsion_rate)
        e << YAML::Key << "torsion_rate" << YAML::Value << *rocker.torsion_rate;
      e << YAML::EndMap;
    }
    e << YAML::EndSeq;
  }
  if (!d.dampers.empty()) {
    e << YAML::Key << "dampers" << YAML::Value << YAML::BeginSeq;
    for (const DamperDescription& damper : d.dampers) {
      e << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << damper.name
        << YAML::Key << "chassis" << YAML::Value;
      point(damper.chassis);
      e << YAML::Key << "on" << YAML::Value << damper.on << YAML::Key << "point" << YAML::Value;
      point(damper.point);
      if (damper.rate) e << YAML::Key << "rate" << YAML::Value << *damper.rate;
      e << YAML::EndMap;
    }
    e << YAML::EndSeq;
  }
  if (d.vehicle) {
    const VehicleDescription& v = *d.vehicle;
    e << YAML::Key << "vehicle" << YAML::Value << YAML::BeginMap << YAML::Key << "axle"
      << YAML::Value << (v.axle == Axle::kFront ? "front" : "rear") << YAML::Key << "wheelbase"
      << YAML::Value << v.wheelbase << YAML::Key << "cg_height" << YAML::Value << v.cg_height
      << YAML::Key << "brake_front_fraction" << YAML::Value << v.brake_front_fraction << YAML::Key
      << "drive_front_fraction" << YAML::Value << v.drive_front_fraction;
    if (v.track) e << YAML::Key << "track" << YAML::Value << *v.track;
    e << YAML::EndMap;
  }
  if (d.synthesis) {
    const SynthesisDescription& s = *d.synthesis;
    e << YAML::Key << "synthesis" << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "scale" << YAML::Value << YAML::Flow << YAML::BeginMap;
    for (const auto& [name, q] : s.scales) e << YAML::Key << name << YAML::Value << q;
    e << YAML::EndMap;
    if (s.default_half_width || !s.joint_envelopes.empty()) {
      e << YAML::Key << "envelope" << YAML::Value << YAML::BeginMap;
      if (s.default_half_width) {
        e << YAML::Key << "default" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
          << "half_width" << YAML::Value;
        point(*s.default_half_width);
        e << YAML::EndMap;
      }
      for (const auto& [id, envelope] : s.joint_envelopes) {
        e << YAML::Key << id << YAML::Value << YAML::Flow << YAML::BeginMap;
        if (envelope.half_width) {
          e << YAML::Key << "half_width" << YAML::Value;
          point(*envelope.half_width);
        } else {
          e << YAML::Key << "min" << YAML::Value;
          point(envelope.box->min);
          e << YAML::Key << "max" << YAML::Value;
          point(envelope.box->max);
        }
        e << YAML::EndMap;
      }
      e << YAML::EndMap;
    }
    e << YAML::EndMap;
  }
  if (d.axle) {
    const AxleDescription& a = *d.axle;
    const auto body_point = [&](const char* key, const BodyPointDescription& end) {
      e << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "on"
        << YAML::Value << end.on << YAML::Key << "point" << YAML::Value;
      point(end.point);
      e << YAML::EndMap;
    };
    e << YAML::Key << "axle" << YAML::Value << YAML::BeginMap << YAML::Key << "right" << YAML::Value
      << a.right_file.value_or("mirror");
    if (const auto& bar = a.anti_roll_bar) {
      e << YAML::Key << "anti_roll_bar" << YAML::Value << YAML::BeginMap << YAML::Key << "name"
        << YAML::Value << bar->name << YAML::Key << "axis" << YAML::Value << YAML::Flow
        << YAML::BeginSeq;
      point(bar->axis[0]);
      point(bar->axis[1]);
      e << YAML::EndSeq;
      const auto side = [&](const char* key, const AntiRollBarSide& s) {
        e << YAML::Key << key << YAML::Value << YAML::BeginMap << YAML::Key << "arm" << YAML::Value;
        point(s.arm);
        body_point("drop_link", s.drop);
        e << YAML::EndMap;
      };
      side("left", bar->left);
      if (bar->right) side("right", *bar->right);
      if (bar->rate) e << YAML::Key << "rate" << YAML::Value << *bar->rate;
      e << YAML::EndMap;
    }
    if (const auto& link = a.heave_link) {
      e << YAML::Key << "heave_link" << YAML::Value << YAML::BeginMap << YAML::Key << "name"
        << YAML::Value << link->name;
      body_point("left", link->left);
      if (link->right) body_point("right", *link->right);
      e << YAML::EndMap;
    }
    e << YAML::EndMap;
  }
  e << YAML::EndMap;
  out << e.c_str() << "\n";
}

}  // namespace suspopt
