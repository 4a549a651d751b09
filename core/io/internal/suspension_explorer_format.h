// suspension-explorer's files as that tool writes them (docs/import.md): its YAML read key by key
// (enumerations and hardpoint ids in any case, points as {x, y, z}), its configuration blocks
// in its own words (Setup), its hardpoints by side (PointSet) and its sweep targets; what
// core/io/suspension_explorer.cc builds suspopt's model from. Every refusal is the reader's one
// line, "SOURCE:LINE: KEY: what" (YamlReader::Fail).
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/common/error.h"
#include "core/common/names.h"
#include "core/io/internal/yaml_reader.h"
#include "core/kinematics/geometry.h"
#include "core/kinematics/mechanism_description.h"

namespace suspopt::explorer {

inline constexpr double kMmPerInch = 25.4;

// The most positions a sweep file gives, as `steps` or as a target's `values`: the table written
// from them stays far below the 16 MiB that `analyze --sweep` reads.
inline constexpr std::size_t kMaxSweepSteps = 100000;

// The peer reads its enumerations and point ids in any case ("MILLIMETERS", "Z").
std::string Lower(std::string text);

std::string Joined(const std::vector<std::string>& words);

// One of `words`, read in any case.
std::string WordOf(const YamlReader& r, const YAML::Node& node, const std::string& key,
                   const std::vector<std::string>& words);

// A point {x: .., y: .., z: ..} in mm.
Vec3 PointOf(YamlReader& r, const YAML::Node& node, const std::string& key);

// A number in [low, high].
double NumberIn(const YamlReader& r, const YAML::Node& node, const std::string& key, double low,
                double high);

// The hardpoints suspopt imports, by the peer's names, and those of the peer's mechanisms it does
// not (so that a refusal says why).
inline const std::vector<std::string> kCornerPoints = {"lower_wishbone_inboard_front",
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

inline const std::vector<std::string> kCenterPoints = {"arb_u_bar_axis_a", "arb_u_bar_axis_b",
                                                       "arb_t_bar_pivot"};

inline const std::vector<std::pair<std::string, std::string>> kOtherMechanismPoints = {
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

void ParseSteering(YamlReader& r, const YAML::Node& node, const std::string& key, Setup& s);

void ParseWheel(YamlReader& r, const YAML::Node& node, const std::string& key, Setup& s);

// A camber shim is a setup change: at its design thickness it changes nothing.
void ParseCamberShim(YamlReader& r, const YAML::Node& node, const std::string& key,
                     std::vector<std::string>& notes);

// The vehicle fields, shared by a corner's `config` and an axle's `vehicle_config`.
void ParseVehicleField(YamlReader& r, const std::string& name, const YAML::Node& value,
                       const std::string& key, Setup& s, std::vector<std::string>& notes);

inline const std::vector<std::string> kVehicleFields = {
    "cg_position", "wheelbase", "opposite_axle_axis_height", "front_brake_bias", "driven_axle"};

void ParseActuation(YamlReader& r, const YAML::Node& node, const std::string& key, Setup& s);

std::string TypeOf(YamlReader& r, const YAML::Node& node, const std::string& key,
                   const std::vector<std::string>& words);

// The peer's torsion bar springs the rocker with no rate in the file: only its angle is reported.
void NoteTorsionBars(const Setup& s, const std::string& key, std::vector<std::string>& notes);

// Refuses the combinations neither tool builds, and those suspopt does not model.
void CheckSetup(const YamlReader& r, const YAML::Node& root, const std::string& key,
                const Setup& s);

// The side a corner's wheel centre is on must be the side the file names.
void CheckSide(const YamlReader& r, const YAML::Node& node, const std::string& key,
               const std::string& side, const MechanismDescription& corner);

std::string NameOf(YamlReader& r, const YamlReader::EntryList& e);

void CheckUnits(YamlReader& r, const YamlReader::EntryList& e);

std::string TypeWord(YamlReader& r, const YAML::Node& root, const YamlReader::EntryList& e);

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

Vec3 AxisOf(YamlReader& r, const YAML::Node& node, const std::string& key);

Target ParseTarget(YamlReader& r, const YAML::Node& node, const std::string& key,
                   std::optional<int> steps, bool axle, const Design& design);

// An axle file's vehicle_config and axle_config (of the root's entries `e`): the setup they
// select, each required key present, each combination one both tools build (CheckSetup).
Setup ParseAxleConfig(YamlReader& r, const YAML::Node& root, const YamlReader::EntryList& e,
                      const std::string& type, std::vector<std::string>& notes);

}  // namespace suspopt::explorer
