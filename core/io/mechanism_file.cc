#include "core/io/mechanism_file.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <vector>

#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/common/names.h"
#include "core/io/input_file.h"
#include "core/io/internal/yaml_reader.h"
#include "core/kinematics/criterion.h"

namespace suspopt {
namespace {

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

using Reader = YamlReader;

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
    r.Fail(carrier, key + ".carrier",
           r.Expected(key + ".carrier", "a list of carrier point names"));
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
           r.Expected(key, "either {half_width: [x, y, z]} or {min: [x, y, z], max: [x, y, z]}"));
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
  if (!node.IsSequence()) r.Fail(node, "rockers", r.Expected("rockers", "a list of rockers"));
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
      r.Fail(axis, key + ".axis", r.Expected(key + ".axis", "a list of two chassis points"));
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
  if (!node.IsSequence()) r.Fail(node, "dampers", r.Expected("dampers", "a list of dampers"));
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
                   r.Expected("synthesis.envelope", "joint ids or default"));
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

// A bar's side: `end_key` (a U-bar's arm, a T-bar's crossbar end), where its drop link meets it,
// and the drop link's lower end.
std::pair<Vec3, BodyPointDescription> ParseBarEnd(Reader& r, const YAML::Node& node,
                                                  const std::string& key, const char* end_key) {
  const auto entries = r.Entries(node, key, {end_key, "drop_link"});
  r.Record(key, node);
  return {r.Point(r.Require(node, entries, key, end_key), key + "." + end_key),
          ParseBodyPoint(r, r.Require(node, entries, key, "drop_link"), key + ".drop_link")};
}

AntiRollBarSide ParseBarSide(Reader& r, const YAML::Node& node, const std::string& key) {
  auto [arm, drop] = ParseBarEnd(r, node, key, "arm");
  return {.arm = arm, .drop = std::move(drop)};
}

TBarSide ParseTBarSide(Reader& r, const YAML::Node& node, const std::string& key) {
  auto [end, drop] = ParseBarEnd(r, node, key, "end");
  return {.end = end, .drop = std::move(drop)};
}

TBarDescription ParseTBar(Reader& r, const YAML::Node& node) {
  const std::string key = "axle.t_bar";
  const auto entries = r.Entries(node, key, {"name", "pivot", "left", "right", "rate"});
  TBarDescription bar;
  if (auto name = Reader::Find(entries, "name")) bar.name = r.Name(*name, key + ".name");
  bar.pivot = r.Point(r.Require(node, entries, key, "pivot"), key + ".pivot");
  bar.left = ParseTBarSide(r, r.Require(node, entries, key, "left"), key + ".left");
  if (auto side = Reader::Find(entries, "right"))
    bar.right = ParseTBarSide(r, *side, key + ".right");
  if (auto rate = Reader::Find(entries, "rate")) {
    r.Record(key + ".rate", *rate);
    bar.rate = r.Number(*rate, key + ".rate");
  }
  return bar;
}

// Whether the relative path `text` names something inside its base directory: not absolute, and
// no ".." that climbs above where it starts.
bool StaysInside(const std::string& text) {
  const std::filesystem::path path(text);
  if (path.is_absolute() || text.find('\0') != std::string::npos) return false;
  int depth = 0;
  for (const std::filesystem::path& part : path) {
    if (part == "..") {
      if (--depth < 0) return false;
    } else if (part != "." && !part.empty()) {
      ++depth;
    }
  }
  return depth > 0;
}

AxleDescription ParseAxle(Reader& r, const YAML::Node& node) {
  const auto entries = r.Entries(node, "axle", {"right", "anti_roll_bar", "t_bar", "heave_link"});
  AxleDescription axle;
  const YAML::Node right = r.Require(node, entries, "axle", "right");
  const std::string right_text = r.String(right, "axle.right");
  if (right_text != "mirror") {
    if (!StaysInside(right_text)) {
      r.Fail(right, "axle.right",
             "expected mirror or the path of the right corner's file relative to this file's "
             "directory and inside it (no leading /, no .. out of it), got " +
                 Quoted(right_text));
    }
    axle.right_file = right_text;
  }
  if (auto bar_node = Reader::Find(entries, "anti_roll_bar")) {
    const std::string key = "axle.anti_roll_bar";
    const auto bar_entries = r.Entries(*bar_node, key, {"name", "axis", "left", "right", "rate"});
    AntiRollBarDescription bar;
    if (auto name = Reader::Find(bar_entries, "name")) bar.name = r.Name(*name, key + ".name");
    const YAML::Node axis = r.Require(*bar_node, bar_entries, key, "axis");
    if (!axis.IsSequence() || axis.size() != 2) {
      r.Fail(axis, key + ".axis", r.Expected(key + ".axis", "a list of two chassis points"));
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
  if (auto t_bar = Reader::Find(entries, "t_bar")) axle.t_bar = ParseTBar(r, *t_bar);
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

MechanismDescription Parse(Reader& r, std::string_view text) {
  const YAML::Node root = r.Load(text, "a YAML mechanism file");
  if (!root.IsMap())
    r.Fail(root, "", "expected a mechanism (a YAML mapping with name, frame, ...)");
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
    r.Fail(links, "links", r.Expected("links", "a list of links"));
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
  Reader reader(source, ShapeExample);
  return Parse(reader, text);
}

Mechanism ParseMechanism(std::string_view text, const std::string& source) {
  Reader reader(source, ShapeExample);
  MechanismDescription description = Parse(reader, text);
  try {
    return Mechanism(std::move(description));
  } catch (const InputError& e) {
    throw InputError(reader.Where(reader.LineOf(e.key()), e.key()) + e.what(), e.key());
  }
}

Mechanism LoadMechanism(const std::string& path) {
  return ParseMechanism(ReadInputFile(path, "mechanism file"), path);
}

AxleDesign ParseAxleDesign(std::string_view text, const std::string& source) {
  Reader reader(source, ShapeExample);
  MechanismDescription left = Parse(reader, text);
  if (!left.axle) {
    throw InputError(reader.Where(-1, "axle") +
                         "no axle block: this is a corner (an axle file adds `axle: {right: "
                         "mirror}` or names its right corner's file)",
                     "axle");
  }
  std::optional<MechanismDescription> right;
  if (const std::optional<std::string> file = RightCornerPath(source, left)) {
    // Read and validated alone first, so that its errors name its own file and line.
    Mechanism corner = LoadMechanism(*file);
    if (corner.description().axle) {
      throw InputError(*file +
                           ": axle: the right corner's file has an axle block: it is "
                           "a corner of the axle " +
                           source,
                       "axle");
    }
    right = corner.description();
  }
  AxleDesign design{.left = std::move(left), .right = std::move(right)};
  try {
    design.Build();
  } catch (const InputError& e) {
    throw InputError(reader.Where(reader.LineOf(e.key()), e.key()) + e.what(), e.key());
  }
  return design;
}

std::optional<std::string> RightCornerPath(const std::string& axle_path,
                                           const MechanismDescription& left) {
  if (!left.axle || !left.axle->right_file) return std::nullopt;
  return (std::filesystem::path(axle_path).parent_path() / *left.axle->right_file).string();
}

std::vector<std::string> AxleFiles(const std::string& axle_path, const AxleDesign& design) {
  std::vector<std::string> files = {axle_path};
  if (auto right = RightCornerPath(axle_path, design.left)) files.push_back(*right);
  return files;
}

AxleMechanism ParseAxle(std::string_view text, const std::string& source) {
  return ParseAxleDesign(text, source).Build();
}

AxleMechanism LoadAxle(const std::string& path) { return LoadAxleDesign(path).Build(); }

AxleDesign LoadAxleDesign(const std::string& path) {
  return ParseAxleDesign(ReadInputFile(path, "mechanism file"), path);
}

}  // namespace suspopt
