#include "core/io/suspension_explorer.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/common/names.h"
#include "core/io/input_file.h"
#include "core/io/internal/yaml_reader.h"

namespace suspopt {
namespace {

constexpr double kMmPerInch = 25.4;
// The most positions a sweep file gives, as `steps` or as a target's `values`: the table written
// from them stays far below the 16 MiB that `analyze --sweep` reads.
constexpr std::size_t kMaxSweepSteps = 100000;
// The peer reads its enumerations and point ids in any case ("MILLIMETERS", "Z").
std::string Lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

std::string Joined(const std::vector<std::string>& words) {
  std::string list;
  for (const std::string& w : words) list += (list.empty() ? "" : ", ") + w;
  return list;
}

// One of `words`, read in any case.
std::string WordOf(const YamlReader& r, const YAML::Node& node, const std::string& key,
                   const std::vector<std::string>& words) {
  const std::string text = r.String(node, key);
  const std::string word = Lower(text);
  if (std::find(words.begin(), words.end(), word) == words.end()) {
    r.Fail(node, key, Quoted(text) + " is not one of: " + Joined(words));
  }
  return word;
}

// A point {x: .., y: .., z: ..} in mm.
Vec3 PointOf(YamlReader& r, const YAML::Node& node, const std::string& key) {
  const auto e = r.Entries(node, key, {"x", "y", "z"});
  const auto coordinate = [&](const char* axis) {
    return r.Bounded(r.Require(node, e, key, axis), key + "." + axis, limits::kMaxCoordinateMm,
                     "coordinate");
  };
  return {coordinate("x"), coordinate("y"), coordinate("z")};
}

// A number in [low, high].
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

// The hardpoints suspopt imports, by the peer's names, and those of the peer's mechanisms it does
// not (so that a refusal says why).
const std::vector<std::string> kCornerPoints = {"lower_wishbone_inboard_front",
                                                "lower_wishbone_inboard_rear",
                                                "lower_wishbone_outboard",
                                                "upper_wishbone_inboard_front",
                                                "upper_wishbone_inboard_rear",
                                                "upper_wishbone_outboard",
                                                "trackrod_inboard",
                                                "trackrod_outboard",
                                                "axle_inboard",
                                                "axle_outboard",
                                                "strut_top",
                                                "strut_bottom",
                                                "pushrod_outboard",
                                                "pushrod_inboard",
                                                "rocker_axis_a",
                                                "rocker_axis_b",
                                                "droplink_rocker",
                                                "droplink_u_bar",
                                                "droplink_t_bar",
                                                "heave_link_rocker",
                                                "damper_chassis",
                                                "damper_rocker"};
const std::vector<std::string> kCenterPoints = {"arb_u_bar_axis_a", "arb_u_bar_axis_b",
                                                "arb_t_bar_pivot"};
const std::vector<std::pair<std::string, std::string>> kOtherMechanismPoints = {
    {"toe_link_inboard", "a multi-link's toe link"},
    {"toe_link_outboard", "a multi-link's toe link"},
    {"trailing_arm_pivot_a", "a trailing arm"},
    {"trailing_arm_pivot_b", "a trailing arm"},
    {"trailing_arm_outboard", "a trailing arm"},
    {"torsion_bar_axis_a", "a trailing arm's torsion bar"},
    {"torsion_bar_axis_b", "a trailing arm's torsion bar"}};

// One side's (or the centre's) hardpoints, and which of them the conversion used.
class PointSet {
 public:
  PointSet(YamlReader& r, const YAML::Node& node, std::string key,
           const std::vector<std::string>& known)
      : node_(node), key_(std::move(key)) {
    for (const auto& [name, value] : r.Entries(node, key_, {}, YamlReader::Keys::kAny)) {
      const std::string id = Lower(name);
      for (const auto& [other, what] : kOtherMechanismPoints) {
        if (id == other) {
          r.Fail(value, key_ + "." + name,
                 "this hardpoint belongs to " + what + ", which suspopt does not import");
        }
      }
      if (std::find(known.begin(), known.end(), id) == known.end()) {
        r.Fail(value, key_ + "." + name,
               "unknown hardpoint " + Quoted(name) + " (docs/import.md lists those imported)");
      }
      // The peer reads its ids in any case: two spellings of one point are one point twice.
      if (!points_.emplace(id, Entry{PointOf(r, value, key_ + "." + name), name}).second) {
        r.Fail(value, key_ + "." + name,
               "hardpoint appears twice (its names are read in any case)");
      }
    }
  }

  // The point `id`; fails, naming what needs it, when the file has none.
  Vec3 Take(const YamlReader& r, const std::string& id, const std::string& needed_by) {
    const auto it = points_.find(id);
    if (it == points_.end()) {
      r.Fail(node_, key_, "missing hardpoint '" + id + "' (" + needed_by + ")");
    }
    it->second.used = true;
    return it->second.point;
  }

  // A note for each point the conversion did not use.
  void NoteUnused(std::vector<std::string>& notes, const std::string& why) const {
    for (const auto& [id, entry] : points_) {
      if (!entry.used) {
        notes.push_back(key_ + "." + entry.name + ": not used by this configuration (" + why +
                        "): left out");
      }
    }
  }

  const std::string& key() const { return key_; }
  const YAML::Node& node() const { return node_; }

 private:
  struct Entry {
    Vec3 point = Vec3::Zero();
    std::string name;  // as the file spells it
    bool used = false;
  };
  YAML::Node node_;
  std::string key_;
  std::map<std::string, Entry> points_;
};

// What the configuration blocks select, in the peer's words.
struct Setup {
  std::string type;                      // double_wishbone or macpherson
  std::string actuation = "direct";      // direct or pushrod_rocker
  std::string mount = "lower_wishbone";  // the body carrying the moving pickup
  std::string spring = "none";           // none, coilover or torsion_bar
  std::string damper = "none";           // none or linear
  std::string anti_roll = "none";        // none or u_bar (an axle)
  std::string heave_link = "none";       // none or rocker_to_rocker (an axle)
  bool rack = false;
  double wheel_offset = 0.0;  // ET, mm: + = the wheel's centre plane inboard of the hub face
  double tyre_radius = 0.0;   // the tyre's nominal unloaded radius, mm
  std::optional<Axle> axle_position = std::nullopt;
  std::optional<Vec3> cg_position = std::nullopt;
  std::optional<double> wheelbase = std::nullopt;
  std::optional<double> brake_front_fraction = std::nullopt;
  std::optional<double> drive_front_fraction = std::nullopt;

  // What the notes about unused points say the configuration is.
  std::string Describe() const {
    std::string text = type;
    if (type == "double_wishbone") text += ", actuation " + actuation + ", spring " + spring;
    if (damper != "none") text += ", damper " + damper;
    return text + ", anti_roll " + anti_roll + ", heave_link " + heave_link;
  }
};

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

// A camber shim is a setup change: at its design thickness it changes nothing.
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

// The vehicle fields, shared by a corner's `config` and an axle's `vehicle_config`.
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

const std::vector<std::string> kVehicleFields = {
    "cg_position", "wheelbase", "opposite_axle_axis_height", "front_brake_bias", "driven_axle"};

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

// The peer's torsion bar springs the rocker with no rate in the file: only its angle is reported.
void NoteTorsionBars(const Setup& s, const std::string& key, std::vector<std::string>& notes) {
  if (s.spring != "torsion_bar") return;
  notes.push_back(key +
                  ": a torsion bar on each rocker's axis, whose rate the file does not give: the "
                  "rocker angles are reported; rockers[].torsion_rate adds the wheel rates");
}

// Refuses the combinations neither tool builds, and those suspopt does not model.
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

std::shared_ptr<const LinkKind> KindOf(const char* name) {
  return LinkKindRegistry::Global().Find(name);
}

// The contact point K at design: the lowest point of the wheel circle (docs/conventions.md).
Vec3 ContactPoint(const WheelDescription& wheel) {
  const Vec3 a = (wheel.center - *wheel.axis_point).normalized();
  const Vec3 up = Vec3::UnitZ();
  return wheel.center - wheel.radius * (up - up.dot(a) * a).normalized();
}

// One corner: the peer's points as suspopt's carrier, links, rocker and dampers.
MechanismDescription BuildCorner(const YamlReader& r, const Setup& s, PointSet& p,
                                 const std::string& name) {
  MechanismDescription d;
  d.name = name;
  d.frame = FrameConvention{};  // ISO 8855: x forward, y left, z up, as the peer's
  const Vec3 axle_in = p.Take(r, "axle_inboard", "the wheel's spin axis");
  const Vec3 axle_out = p.Take(r, "axle_outboard", "the hub face, on the spin axis");
  if ((axle_out - axle_in).norm() < 1e-3) {
    r.Fail(p.node(), p.key() + ".axle_outboard", "coincides with axle_inboard: no spin axis");
  }
  const Vec3 a = (axle_out - axle_in).normalized();
  d.wheel.center = axle_out - s.wheel_offset * a;  // the peer's ET convention
  d.wheel.axis_point = d.wheel.center - 100.0 * a;
  d.wheel.radius = s.tyre_radius;

  const auto arm = [&](const std::string& link, const std::string& prefix,
                       const std::string& ball_joint) {
    d.carrier.push_back({ball_joint, p.Take(r, prefix + "_outboard", link)});
    d.links.push_back({.name = link,
                       .kind = KindOf("RS"),
                       .chassis = {{"front", p.Take(r, prefix + "_inboard_front", link)},
                                   {"rear", p.Take(r, prefix + "_inboard_rear", link)}},
                       .carrier = {ball_joint}});
  };
  arm("lower_arm", "lower_wishbone", "lower_ball_joint");
  if (s.type == "double_wishbone") {
    arm("upper_arm", "upper_wishbone", "upper_ball_joint");
  } else {
    const Vec3 top = p.Take(r, "strut_top", "the strut's top mount");
    const Vec3 bottom = p.Take(r, "strut_bottom", "the strut's clamp on the knuckle");
    d.carrier.push_back({"strut_lower", bottom});
    d.links.push_back({.name = "strut",
                       .kind = KindOf("strut"),
                       .chassis = {{"top", top}},
                       .carrier = {"strut_lower"}});
    d.dampers.push_back({.name = "strut_damper", .chassis = top, .on = "carrier", .point = bottom});
  }
  d.carrier.push_back({"tie_rod_outer", p.Take(r, "trackrod_outboard", "the track rod")});
  d.links.push_back({.name = "tie_rod",
                     .kind = KindOf("SS"),
                     .chassis = {{"inner", p.Take(r, "trackrod_inboard", "the track rod")}},
                     .carrier = {"tie_rod_outer"}});
  d.reference_point = "lower_ball_joint";
  d.travel = TravelRange{.from = -50.0, .to = 50.0, .step = 1.0};
  if (s.rack) {
    d.steering = SteeringDescription{.joint = "tie_rod.inner",
                                     .direction = Vec3::UnitY(),
                                     .travel = {.from = -30.0, .to = 30.0, .step = 1.0}};
  }

  const std::string mount = s.mount == "upright" ? "carrier" : "lower_arm";
  if (s.actuation == "pushrod_rocker") {
    const std::string why = "pushrod_rocker actuation";
    d.rockers.push_back({.name = "rocker",
                         .axis = {p.Take(r, "rocker_axis_a", why), p.Take(r, "rocker_axis_b", why)},
                         .rod = {.on = mount,
                                 .point = p.Take(r, "pushrod_outboard", why),
                                 .rocker_point = p.Take(r, "pushrod_inboard", why)}});
  }
  if (s.spring == "coilover") {
    const bool rocker = s.actuation == "pushrod_rocker";
    d.dampers.push_back({.name = "coilover",
                         .chassis = p.Take(r, "strut_top", "the coil-over's chassis end"),
                         .on = rocker ? "rocker" : mount,
                         .point = p.Take(r, "strut_bottom", "the coil-over's moving end")});
  }
  if (s.damper == "linear") {
    d.dampers.push_back({.name = "damper",
                         .chassis = p.Take(r, "damper_chassis", "the linear damper"),
                         .on = "rocker",
                         .point = p.Take(r, "damper_rocker", "the linear damper")});
  }
  return d;
}

// The vehicle block when the files give (or the options supply) all it needs; else a note.
void SetVehicle(const Setup& s, const SuspensionExplorerOptions& options, double track,
                const std::string& key, MechanismDescription& corner,
                std::vector<std::string>& notes) {
  const std::optional<double> brake =
      s.brake_front_fraction ? s.brake_front_fraction : options.brake_front_fraction;
  const std::optional<double> drive =
      s.drive_front_fraction ? s.drive_front_fraction : options.drive_front_fraction;
  std::vector<std::string> missing;
  if (!s.axle_position) missing.push_back("axle_position");
  if (!s.cg_position) missing.push_back("cg_position");
  if (!s.wheelbase) missing.push_back("wheelbase");
  if (!brake) missing.push_back("front_brake_bias (or --brake-front)");
  if (!drive) missing.push_back("driven_axle (or --drive-front)");
  if (!missing.empty()) {
    notes.push_back(key + ": no " + Joined(missing) +
                    ": the vehicle block (anti-dive, anti-squat, Ackermann) is left out");
    return;
  }
  const Vec3 contact = ContactPoint(corner.wheel);
  corner.vehicle = VehicleDescription{.axle = *s.axle_position,
                                      .wheelbase = *s.wheelbase,
                                      .cg_height = s.cg_position->z() - contact.z(),
                                      .brake_front_fraction = *brake,
                                      .drive_front_fraction = *drive,
                                      .track = track};
}

// The side a corner's wheel centre is on must be the side the file names.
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

void ImportCorner(YamlReader& r, const YAML::Node& root, const std::string& type,
                  const SuspensionExplorerOptions& options, SuspensionExplorerImport& out) {
  std::vector<std::string> keys = {"type",    "scope", "side",       "name",
                                   "version", "units", "hardpoints", "config"};
  if (type == "double_wishbone") keys.insert(keys.end(), {"actuation", "spring", "damper"});
  const auto e = r.Entries(root, "", keys);
  CheckUnits(r, e);
  Setup s{.type = type};
  const std::string side = YamlReader::Find(e, "side")
                               ? WordOf(r, *YamlReader::Find(e, "side"), "side", {"left", "right"})
                               : "left";
  if (type == "double_wishbone") {
    ParseActuation(r, r.Require(root, e, "", "actuation"), "actuation", s);
    s.spring =
        TypeOf(r, r.Require(root, e, "", "spring"), "spring", {"none", "coilover", "torsion_bar"});
    if (const auto damper = YamlReader::Find(e, "damper")) {
      s.damper = TypeOf(r, *damper, "damper", {"none", "linear"});
    }
  }
  const YAML::Node config = r.Require(root, e, "", "config");
  std::vector<std::string> config_keys = {"steering", "wheel", "axle_position", "camber_shim"};
  config_keys.insert(config_keys.end(), kVehicleFields.begin(), kVehicleFields.end());
  const auto c = r.Entries(config, "config", config_keys);
  for (const auto& [name, value] : c) {
    if (name == "steering") {
      ParseSteering(r, value, "config.steering", s);
    } else if (name == "wheel") {
      ParseWheel(r, value, "config.wheel", s);
    } else if (name == "camber_shim") {
      ParseCamberShim(r, value, "config.camber_shim", out.notes);
    } else {
      ParseVehicleField(r, name, value, "config", s, out.notes);
    }
  }
  r.Require(config, c, "config", "steering");
  r.Require(config, c, "config", "wheel");
  CheckSetup(r, root, "", s);
  PointSet points(r, r.Require(root, e, "", "hardpoints"), "hardpoints", kCornerPoints);
  out.corner = BuildCorner(r, s, points, NameOf(r, e));
  CheckSide(r, points.node(), "side", side, out.corner);
  NoteTorsionBars(s, "spring", out.notes);
  points.NoteUnused(out.notes, s.Describe());
  SetVehicle(s, options, 2.0 * std::abs(ContactPoint(out.corner.wheel).y()), "config", out.corner,
             out.notes);
}

void ImportAxle(YamlReader& r, const YAML::Node& root, const std::string& type,
                const SuspensionExplorerOptions& options, SuspensionExplorerImport& out) {
  const auto e = r.Entries(
      root, "",
      {"type", "scope", "name", "version", "units", "vehicle_config", "axle_config", "hardpoints"});
  CheckUnits(r, e);
  Setup s{.type = type};
  const YAML::Node vehicle = r.Require(root, e, "", "vehicle_config");
  for (const auto& [name, value] : r.Entries(vehicle, "vehicle_config", kVehicleFields)) {
    ParseVehicleField(r, name, value, "vehicle_config", s, out.notes);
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
      ParseVehicleField(r, name, value, "axle_config", s, out.notes);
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
        ParseCamberShim(r, *shim, key + ".camber_shim", out.notes);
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

  const YAML::Node hardpoints = r.Require(root, e, "", "hardpoints");
  const auto h = r.Entries(hardpoints, "hardpoints", {"left", "right", "center"});
  PointSet left(r, r.Require(hardpoints, h, "hardpoints", "left"), "hardpoints.left",
                kCornerPoints);
  std::optional<PointSet> right;
  if (const auto node = YamlReader::Find(h, "right")) {
    right.emplace(r, *node, "hardpoints.right", kCornerPoints);
  }
  std::optional<PointSet> center;
  if (const auto node = YamlReader::Find(h, "center")) {
    center.emplace(r, *node, "hardpoints.center", kCenterPoints);
  }
  const std::string name = NameOf(r, e);
  out.corner = BuildCorner(r, s, left, name);
  CheckSide(r, left.node(), "hardpoints.left", "left", out.corner);
  if (right) {
    out.right = BuildCorner(
        r, s, *right, name.size() + 6 <= limits::kMaxMechanismNameBytes ? name + " right" : name);
    CheckSide(r, right->node(), "hardpoints.right", "right", *out.right);
  }

  AxleDescription axle;
  if (s.anti_roll == "u_bar") {
    if (!center) r.Fail(hardpoints, "hardpoints.center", "missing: the U-bar's axis is there");
    const auto side = [&](PointSet& p) {
      const std::string why = "the U-bar's drop link";
      return AntiRollBarSide{.arm = p.Take(r, "droplink_u_bar", why),
                             .drop = {.on = "rocker", .point = p.Take(r, "droplink_rocker", why)}};
    };
    const std::string why = "the U-bar's axis";
    axle.anti_roll_bar = AntiRollBarDescription{
        .name = "arb",
        .axis = {center->Take(r, "arb_u_bar_axis_a", why),
                 center->Take(r, "arb_u_bar_axis_b", why)},
        .left = side(left),
        .right = right ? std::optional<AntiRollBarSide>(side(*right)) : std::nullopt,
        .rate = std::nullopt};
  }
  if (s.anti_roll == "t_bar") {
    if (!center) r.Fail(hardpoints, "hardpoints.center", "missing: the T-bar's pivot is there");
    const auto side = [&](PointSet& p) {
      const std::string why = "the T-bar's drop link";
      return TBarSide{.end = p.Take(r, "droplink_t_bar", why),
                      .drop = {.on = "rocker", .point = p.Take(r, "droplink_rocker", why)}};
    };
    axle.t_bar =
        TBarDescription{.name = "t_bar",
                        .pivot = center->Take(r, "arb_t_bar_pivot", "the T-bar's pivot"),
                        .left = side(left),
                        .right = right ? std::optional<TBarSide>(side(*right)) : std::nullopt,
                        .rate = std::nullopt};
  }
  if (s.heave_link == "rocker_to_rocker") {
    const auto end = [&](PointSet& p) {
      return BodyPointDescription{.on = "rocker",
                                  .point = p.Take(r, "heave_link_rocker", "the heave link")};
    };
    axle.heave_link = HeaveLinkDescription{
        .name = "heave_link",
        .left = end(left),
        .right = right ? std::optional<BodyPointDescription>(end(*right)) : std::nullopt};
  }
  out.corner.axle = axle;
  NoteTorsionBars(s, "axle_config.spring", out.notes);
  const std::string configuration = s.Describe();
  left.NoteUnused(out.notes, configuration);
  if (right) right->NoteUnused(out.notes, configuration);
  if (center) center->NoteUnused(out.notes, configuration);

  const double left_y = ContactPoint(out.corner.wheel).y();
  const double right_y = right ? ContactPoint(out.right->wheel).y() : -left_y;
  SetVehicle(s, options, left_y - right_y, "vehicle_config", out.corner, out.notes);
  if (out.right) out.right->vehicle = out.corner.vehicle;
}

// ---- The sweep file ----

enum class Input { kTravelLeft, kTravelRight, kRack };

struct Target {
  Input input = Input::kTravelLeft;
  std::vector<double> values = {};  // empty when held at design
  std::string key;
  YAML::Node node;
};

// The design value a target's absolute values are measured from.
struct Design {
  std::array<double, 2> wheel_center_z = {0.0, 0.0};      // left, right
  std::array<double, 2> trackrod_inboard_y = {0.0, 0.0};  // left, right
};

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
  const Vec3 direction = AxisOf(r, r.Require(node, e, key, "direction"), key + ".direction");
  const auto along = [&](const Vec3& axis) { return (direction - axis).norm() < 1e-12; };
  Target t{.key = key, .node = node};
  if (type == "point") {
    const YAML::Node point = r.Require(node, e, key, "point");
    const std::string what = Lower(r.String(point, key + ".point"));
    if (what == "wheel_center" && along(Vec3::UnitZ())) {
      if (axle && !side) {
        r.Fail(node, key + ".side", "an axle's wheel_center target names its side (left, right)");
      }
      t.input = side == "right" ? Input::kTravelRight : Input::kTravelLeft;
    } else if (what == "trackrod_inboard" && along(Vec3::UnitY())) {
      t.input = Input::kRack;
    } else {
      r.Fail(point, key + ".point",
             "suspopt sweeps the wheel centre along z and the rack (trackrod_inboard along y), "
             "not " +
                 Quoted(r.String(point, key + ".point")) + " along this direction");
    }
  } else {
    const YAML::Node actuator = r.Require(node, e, key, "actuator");
    if (Lower(r.String(actuator, key + ".actuator")) != "rack" || !along(Vec3::UnitY())) {
      r.Fail(actuator, key + ".actuator", "suspopt's only actuator is the rack, along y");
    }
    t.input = Input::kRack;
  }
  const bool hold = find("hold") && r.Boolean(*find("hold"), key + ".hold");
  if (hold) {
    for (const char* v : {"mode", "start", "stop", "values"}) {
      if (find(v)) r.Fail(*find(v), key + "." + v, "a held target has no values");
    }
    return t;
  }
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
  if (const auto values = find("values")) {
    if (find("start") || find("stop")) {
      r.Fail(*values, key + ".values", "give either values or start and stop, not both");
    }
    if (!values->IsSequence() || values->size() == 0) {
      r.Fail(*values, key + ".values", "expected a list of numbers");
    }
    if (values->size() > kMaxSweepSteps) {
      r.Fail(*values, key + ".values",
             std::to_string(values->size()) + " values, more than the " +
                 std::to_string(kMaxSweepSteps) + " a sweep may have (as its steps)");
    }
    for (std::size_t i = 0; i < values->size(); ++i) {
      t.values.push_back(value((*values)[i], key + ".values"));
    }
    return t;
  }
  if (!find("start") || !find("stop")) {
    r.Fail(node, key, "needs either values or both start and stop");
  }
  if (!steps) r.Fail(node, key, "start and stop need the file's steps (how many values)");
  const double start = value(*find("start"), key + ".start");
  const double stop = value(*find("stop"), key + ".stop");
  for (int i = 0; i < *steps; ++i) {
    t.values.push_back(*steps == 1 ? start : start + (stop - start) * i / (*steps - 1));
  }
  return t;
}

// The track rod's inner joint at design (BuildCorner's tie_rod.inner).
Vec3 TrackRodInner(const MechanismDescription& corner) {
  for (const Link& link : corner.links) {
    if (link.name == "tie_rod") return link.chassis.front().position;
  }
  throw std::logic_error("an imported corner without its tie_rod");
}

// A corner's sweep of one input as suspopt's range {from, to, step}: even, through 0.
TravelRange RangeOf(const YamlReader& r, const Target& t) {
  const std::vector<double>& v = t.values;
  const auto fail = [&]() {
    r.Fail(t.node, t.key,
           "a corner's sweep must be an even range through the design (0), as suspopt's "
           "{from, to, step}; import it as an axle for any other path");
  };
  if (v.size() < 2) fail();
  const double step = v[1] - v[0];
  const double scale = std::max(std::abs(v.front()), std::abs(v.back()));
  if (step == 0.0) fail();
  for (std::size_t i = 1; i < v.size(); ++i) {
    if (std::abs(v[i] - v[i - 1] - step) > 1e-9 * std::max(scale, 1.0)) fail();
  }
  const double from = std::min(v.front(), v.back());
  const double to = std::max(v.front(), v.back());
  const double k = -from / std::abs(step);
  if (from > 0.0 || to < 0.0 || std::abs(k - std::round(k)) > 1e-9 * std::max(k, 1.0)) fail();
  return TravelRange{.from = from, .to = to, .step = std::abs(step)};
}

void ImportSweep(std::string_view text, const std::string& source, SuspensionExplorerImport& out) {
  YamlReader r(source);
  const YAML::Node root = r.Load(text, "a suspension-explorer sweep file");
  if (!root.IsMap()) r.Fail(root, "", "expected a sweep (a mapping with targets and steps)");
  const auto e = r.Entries(root, "", {"version", "steps", "targets", "analysis"});
  if (const auto version = YamlReader::Find(e, "version")) {
    NumberIn(r, *version, "version", 1.0, 1.0);
  }
  std::optional<int> steps;
  if (const auto s = YamlReader::Find(e, "steps")) {
    const double n = NumberIn(r, *s, "steps", 1.0, static_cast<double>(kMaxSweepSteps));
    if (n != std::floor(n)) r.Fail(*s, "steps", "expected a whole number");
    steps = static_cast<int>(n);
  }
  if (YamlReader::Find(e, "analysis")) {
    out.notes.push_back(source + ": analysis: the peer's virtual-steering options: left out");
  }
  const bool axle = out.is_axle();
  Design design;
  design.wheel_center_z[0] = out.corner.wheel.center.z();
  design.trackrod_inboard_y[0] = TrackRodInner(out.corner).y();
  const MechanismDescription& right = out.right ? *out.right : out.corner;
  design.wheel_center_z[1] = right.wheel.center.z();
  design.trackrod_inboard_y[1] =
      out.right ? TrackRodInner(right).y() : -design.trackrod_inboard_y[0];

  const YAML::Node targets = r.Require(root, e, "", "targets");
  if (!targets.IsSequence() || targets.size() == 0) {
    r.Fail(targets, "targets", "expected a list of targets");
  }
  std::array<std::optional<Target>, 3> inputs;
  std::size_t count = 0;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    Target t =
        ParseTarget(r, targets[i], "targets[" + std::to_string(i) + "]", steps, axle, design);
    auto& slot = inputs[static_cast<std::size_t>(t.input)];
    if (slot) r.Fail(targets[i], t.key, "a second target for the same input as " + slot->key);
    if (!t.values.empty()) {
      if (count != 0 && t.values.size() != count) {
        r.Fail(targets[i], t.key,
               "has " + std::to_string(t.values.size()) + " values, the targets before it " +
                   std::to_string(count) + ": all move together, position by position");
      }
      count = t.values.size();
    }
    slot = std::move(t);
  }
  if (count == 0) r.Fail(targets, "targets", "every target is held: nothing is swept");
  const auto swept = [&](Input input) -> const Target* {
    const auto& slot = inputs[static_cast<std::size_t>(input)];
    return slot && !slot->values.empty() ? &*slot : nullptr;
  };
  if (swept(Input::kRack) && !out.corner.steering) {
    r.Fail(swept(Input::kRack)->node, swept(Input::kRack)->key,
           "moves the rack, but the geometry's steering type is none");
  }
  if (!axle) {
    const Target* travel =
        swept(Input::kTravelLeft) ? swept(Input::kTravelLeft) : swept(Input::kTravelRight);
    const Target* rack = swept(Input::kRack);
    if (travel && rack) {
      r.Fail(targets, "targets",
             "a corner sweep that moves the wheel and the rack together is not modelled: "
             "sweep them apart, or import the axle");
    }
    if (travel) out.corner.travel = RangeOf(r, *travel);
    if (rack) out.corner.steering->travel = RangeOf(r, *rack);
    return;
  }
  for (std::size_t k = 0; k < count; ++k) {
    const auto at = [&](Input input) { return swept(input) ? swept(input)->values[k] : 0.0; };
    out.axle_sweep.push_back({.travel_left_mm = at(Input::kTravelLeft),
                              .travel_right_mm = at(Input::kTravelRight),
                              .rack_mm = at(Input::kRack)});
  }
  if (std::none_of(out.axle_sweep.begin(), out.axle_sweep.end(),
                   [](const AxleInput& p) { return p.is_design(); })) {
    r.Fail(targets, "targets",
           "no position at the design (every input 0): suspopt's axle sweeps pass through it");
  }
}

}  // namespace

SuspensionExplorerImport ParseSuspensionExplorer(std::string_view geometry,
                                                 const std::string& geometry_source,
                                                 std::optional<std::string_view> sweep,
                                                 const std::string& sweep_source,
                                                 const SuspensionExplorerOptions& options) {
  YamlReader r(geometry_source);
  const YAML::Node root = r.Load(geometry, "a suspension-explorer geometry file");
  if (!root.IsMap()) {
    r.Fail(root, "",
           "expected a suspension-explorer geometry (a mapping with type, hardpoints, ...)");
  }
  SuspensionExplorerImport out;
  // The keys a scope allows differ, so type and scope are read before the others are checked.
  const auto entries = r.Entries(root, "", {}, YamlReader::Keys::kAny);
  const auto scope_node = YamlReader::Find(entries, "scope");
  const std::string scope =
      scope_node ? WordOf(r, *scope_node, "scope", {"corner", "axle"}) : "corner";
  const std::string type = TypeWord(r, root, entries);
  if (scope == "axle") {
    ImportAxle(r, root, type, options, out);
  } else {
    ImportCorner(r, root, type, options, out);
  }
  if (sweep) ImportSweep(*sweep, sweep_source, out);
  return out;
}

SuspensionExplorerImport LoadSuspensionExplorer(const std::string& geometry_path,
                                                const std::optional<std::string>& sweep_path,
                                                const SuspensionExplorerOptions& options) {
  const std::string geometry = ReadInputFile(geometry_path, "suspension-explorer geometry file");
  std::optional<std::string> sweep;
  if (sweep_path) sweep = ReadInputFile(*sweep_path, "suspension-explorer sweep file");
  return ParseSuspensionExplorer(geometry, geometry_path,
                                 sweep ? std::optional<std::string_view>(*sweep) : std::nullopt,
                                 sweep_path.value_or(""), options);
}

}  // namespace suspopt
