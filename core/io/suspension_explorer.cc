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
#include "core/io/internal/suspension_explorer_format.h"
#include "core/io/internal/yaml_reader.h"

namespace suspopt {
namespace explorer {
namespace {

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

// The axle block of `s` from the hardpoints: the U-bar or T-bar and the heave link, each side
// from its own point set (`right` null for a mirrored axle), the bars' axis or pivot from the
// centre's.
AxleDescription AxleBlock(const YamlReader& r, const Setup& s, const YAML::Node& hardpoints,
                          PointSet& left, PointSet* right, PointSet* center) {
  AxleDescription axle;
  if (s.anti_roll == "u_bar") {
    if (center == nullptr)
      r.Fail(hardpoints, "hardpoints.center", "missing: the U-bar's axis is there");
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
        .right = right != nullptr ? std::optional<AntiRollBarSide>(side(*right)) : std::nullopt,
        .rate = std::nullopt};
  }
  if (s.anti_roll == "t_bar") {
    if (center == nullptr)
      r.Fail(hardpoints, "hardpoints.center", "missing: the T-bar's pivot is there");
    const auto side = [&](PointSet& p) {
      const std::string why = "the T-bar's drop link";
      return TBarSide{.end = p.Take(r, "droplink_t_bar", why),
                      .drop = {.on = "rocker", .point = p.Take(r, "droplink_rocker", why)}};
    };
    axle.t_bar = TBarDescription{
        .name = "t_bar",
        .pivot = center->Take(r, "arb_t_bar_pivot", "the T-bar's pivot"),
        .left = side(left),
        .right = right != nullptr ? std::optional<TBarSide>(side(*right)) : std::nullopt,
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
        .right =
            right != nullptr ? std::optional<BodyPointDescription>(end(*right)) : std::nullopt};
  }
  return axle;
}

void ImportAxle(YamlReader& r, const YAML::Node& root, const std::string& type,
                const SuspensionExplorerOptions& options, SuspensionExplorerImport& out) {
  const auto e = r.Entries(
      root, "",
      {"type", "scope", "name", "version", "units", "vehicle_config", "axle_config", "hardpoints"});
  CheckUnits(r, e);
  Setup s = ParseAxleConfig(r, root, e, type, out.notes);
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

  out.corner.axle =
      AxleBlock(r, s, hardpoints, left, right ? &*right : nullptr, center ? &*center : nullptr);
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

// The design's wheel-centre heights and inner track-rod ends, left and right, that absolute
// targets are measured from.
Design DesignOf(const SuspensionExplorerImport& out) {
  Design design;
  design.wheel_center_z[0] = out.corner.wheel.center.z();
  design.trackrod_inboard_y[0] = TrackRodInner(out.corner).y();
  const MechanismDescription& right = out.right ? *out.right : out.corner;
  design.wheel_center_z[1] = right.wheel.center.z();
  design.trackrod_inboard_y[1] =
      out.right ? TrackRodInner(right).y() : -design.trackrod_inboard_y[0];
  return design;
}

// A sweep's targets, one per input at most (by Input), every swept one with `*count` values.
using SweepTargets = std::array<std::optional<Target>, 3>;

SweepTargets ReadTargets(YamlReader& r, const YAML::Node& targets, std::optional<int> steps,
                         bool axle, const Design& design, std::size_t* count) {
  if (!targets.IsSequence() || targets.size() == 0) {
    r.Fail(targets, "targets", "expected a list of targets");
  }
  SweepTargets inputs;
  *count = 0;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    Target t =
        ParseTarget(r, targets[i], "targets[" + std::to_string(i) + "]", steps, axle, design);
    auto& slot = inputs[static_cast<std::size_t>(t.input)];
    if (slot) r.Fail(targets[i], t.key, "a second target for the same input as " + slot->key);
    if (!t.values.empty()) {
      if (*count != 0 && t.values.size() != *count) {
        r.Fail(targets[i], t.key,
               "has " + std::to_string(t.values.size()) + " values, the targets before it " +
                   std::to_string(*count) + ": all move together, position by position");
      }
      *count = t.values.size();
    }
    slot = std::move(t);
  }
  if (*count == 0) r.Fail(targets, "targets", "every target is held: nothing is swept");
  return inputs;
}

// The sweep's `steps` (nullopt: not given), its version checked.
std::optional<int> SweepSteps(YamlReader& r, const YamlReader::EntryList& e) {
  if (const auto version = YamlReader::Find(e, "version")) {
    NumberIn(r, *version, "version", 1.0, 1.0);
  }
  const auto s = YamlReader::Find(e, "steps");
  if (!s) return std::nullopt;
  const double n = NumberIn(r, *s, "steps", 1.0, static_cast<double>(kMaxSweepSteps));
  if (n != std::floor(n)) r.Fail(*s, "steps", "expected a whole number");
  return static_cast<int>(n);
}

void ImportSweep(std::string_view text, const std::string& source, SuspensionExplorerImport& out) {
  YamlReader r(source);
  const YAML::Node root = r.Load(text, "a suspension-explorer sweep file");
  if (!root.IsMap()) r.Fail(root, "", "expected a sweep (a mapping with targets and steps)");
  const auto e = r.Entries(root, "", {"version", "steps", "targets", "analysis"});
  const std::optional<int> steps = SweepSteps(r, e);
  if (YamlReader::Find(e, "analysis")) {
    out.notes.push_back(source + ": analysis: the peer's virtual-steering options: left out");
  }
  const bool axle = out.is_axle();
  const YAML::Node targets = r.Require(root, e, "", "targets");
  std::size_t count = 0;
  const SweepTargets inputs = ReadTargets(r, targets, steps, axle, DesignOf(out), &count);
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
}  // namespace explorer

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
      scope_node ? explorer::WordOf(r, *scope_node, "scope", {"corner", "axle"}) : "corner";
  const std::string type = explorer::TypeWord(r, root, entries);
  if (scope == "axle") {
    explorer::ImportAxle(r, root, type, options, out);
  } else {
    explorer::ImportCorner(r, root, type, options, out);
  }
  if (sweep) explorer::ImportSweep(*sweep, sweep_source, out);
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
