// Importing suspension-explorer's files (core/io/suspension_explorer.h) against independent
// references: the hand-written axle of tests/data/suspension_explorer/ is
// examples/pushrod_axle.yaml raised by 317 mm, so every angle and length of its sweeps equals the
// example's; its explicitly written right corner equals the mirrored import; the wheel centre, spin
// axis and radius against the peer's closed forms (ET offset, tyre size); the sweeps as ranges and
// tables; and every refusal, one line naming the key, from a table.
#include "core/io/suspension_explorer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "cli_test_support.h"
#include "core/common/error.h"
#include "core/io/input_file.h"
#include "core/io/mechanism_file.h"
#include "core/kinematics/axle_mechanism.h"
#include "core/kinematics/mechanism.h"
#include "test_support.h"
#include "usecases/analyze.h"

namespace suspopt {
namespace {

std::string DataPath(const std::string& file) {
  return std::string(SUSPOPT_TEST_DATA_DIR) + "/suspension_explorer/" + file;
}

std::string Text(const std::string& file) { return ReadInputFile(DataPath(file), "test file"); }

SuspensionExplorerImport Import(const std::string& geometry,
                                const std::optional<std::string>& sweep = std::nullopt,
                                const SuspensionExplorerOptions& options = {}) {
  return LoadSuspensionExplorer(DataPath(geometry),
                                sweep ? std::optional<std::string>(DataPath(*sweep)) : std::nullopt,
                                options);
}

bool HasNote(const SuspensionExplorerImport& imported, const std::string& part) {
  for (const std::string& note : imported.notes) {
    if (note.find(part) != std::string::npos) return true;
  }
  return false;
}

AxleAnalysis Analyze(const AxleMechanism& axle, AxlePath path) {
  return AnalyzeAxle(axle, std::move(path), NewtonOptions{});
}

// The columns that depend neither on the origin's height nor on the tyre's radius.
const std::vector<std::string> kShapeColumns = {"camber_deg_left",
                                                "toe_deg_left",
                                                "camber_deg_right",
                                                "toe_deg_right",
                                                "arb_twist_deg",
                                                "heave_link_length_mm",
                                                "rocker_angle_deg_left",
                                                "coilover_length_mm_right",
                                                "coilover_motion_ratio_left",
                                                "bump_steer_deg_per_mm_right"};

TEST(SuspensionExplorerTest, TheRaisedPushrodAxleSweepsAsTheExampleDoes) {
  const SuspensionExplorerImport imported = Import("raised_pushrod_axle.yaml");
  ASSERT_TRUE(imported.is_axle());
  EXPECT_FALSE(imported.right.has_value());
  const AxleMechanism axle(imported.corner, std::nullopt);
  const AxleMechanism example = LoadAxle(testing::ExamplePath("pushrod_axle.yaml"));
  const TravelRange travel{.from = -40.0, .to = 40.0, .step = 5.0};
  for (const AxlePath& path : {AxlePath::Bump(travel), AxlePath::Roll(travel),
                               AxlePath::Steer({.from = -30.0, .to = 30.0, .step = 5.0})}) {
    const AxleAnalysis a = Analyze(axle, path);
    const AxleAnalysis b = Analyze(example, path);
    ASSERT_TRUE(a.complete()) << path.kind << ": " << a.failure();
    ASSERT_TRUE(b.complete()) << path.kind << ": " << b.failure();
    for (const std::string& name : kShapeColumns) {
      const std::vector<double>& x = a.table->column(name).values;
      const std::vector<double>& y = b.table->column(name).values;
      ASSERT_EQ(x.size(), y.size());
      for (std::size_t i = 0; i < x.size(); ++i) {
        // The 12 significant digits of the files' coordinates: 1e-9 mm on 1000 mm.
        EXPECT_NEAR(x[i], y[i], 1e-7) << path.kind << " " << name << " row " << i;
      }
    }
  }
}

TEST(SuspensionExplorerTest, AnExplicitRightCornerEqualsTheMirroredImport) {
  SuspensionExplorerOptions split{.brake_front_fraction = 0.6, .drive_front_fraction = 0.0};
  const SuspensionExplorerImport explicit_axle = Import("explicit_axle.yaml", std::nullopt, split);
  ASSERT_TRUE(explicit_axle.right.has_value());
  SuspensionExplorerImport with_file = explicit_axle;
  with_file.corner.axle->right_file = "right.yaml";
  const AxleMechanism both(with_file.corner, with_file.right);
  SuspensionExplorerImport mirrored = explicit_axle;
  mirrored.corner.axle->right_file.reset();
  const AxleMechanism mirror(mirrored.corner, std::nullopt);
  const AxlePath roll = AxlePath::Roll({.from = -40.0, .to = 40.0, .step = 10.0});
  const AxleAnalysis a = Analyze(both, roll);
  const AxleAnalysis b = Analyze(mirror, roll);
  ASSERT_TRUE(a.complete() && b.complete());
  for (const AxleColumn& column : a.table->columns) {
    const std::vector<double>& y = b.table->column(column.name).values;
    for (std::size_t i = 0; i < y.size(); ++i) {
      if (std::isfinite(y[i])) {
        EXPECT_NEAR(column.values[i], y[i], 1e-7) << column.name;
      }
    }
  }
  // The options fill the split the file does not give; the torsion bars' missing rate is noted.
  ASSERT_TRUE(explicit_axle.corner.vehicle.has_value());
  EXPECT_DOUBLE_EQ(explicit_axle.corner.vehicle->brake_front_fraction, 0.6);
  EXPECT_TRUE(HasNote(explicit_axle, "torsion_rate"));
  const SuspensionExplorerImport without = Import("explicit_axle.yaml");
  EXPECT_FALSE(without.corner.vehicle.has_value());
  EXPECT_TRUE(HasNote(without, "front_brake_bias (or --brake-front)"));
}

TEST(SuspensionExplorerTest, TheWheelFollowsThePeersOffsetAndTyreSize) {
  const SuspensionExplorerImport imported = Import("double_wishbone_corner.yaml");
  const MechanismDescription& d = imported.corner;
  // ET 20: the centre plane 20 mm inboard of the hub face, on the spin axis.
  const Vec3 hub(0.0, 788.0, 317.0);
  const Vec3 inboard(0.0, 768.0 - 100.0 * std::cos(0.8 * M_PI / 180.0),
                     317.0 + 100.0 * std::sin(0.8 * M_PI / 180.0));
  const Vec3 a = (hub - inboard).normalized();
  EXPECT_LT((d.wheel.center - (hub - 20.0 * a)).norm(), 1e-9);
  EXPECT_LT(((d.wheel.center - *d.wheel.axis_point).normalized() - a).norm(), 1e-12);
  // 225/45 R17: 17 in × 25.4 / 2 + 0.45 × 225 mm.
  EXPECT_NEAR(d.wheel.radius, 215.9 + 101.25, 1e-12);
  // The camber of the peer's axle points (docs/conventions.md: atan2(−a·u, a·o)), read back by
  // the analysis at the design position.
  const double camber_deg = std::atan2(-a.z(), a.y()) * 180.0 / M_PI;
  const TravelAnalysis analysis = AnalyzeTravel(Mechanism(d), {.with_channels = true});
  ASSERT_TRUE(analysis.complete()) << analysis.failure();
  const ChannelTable& table = *analysis.channels;
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (table.travel[i] == 0.0) {
      EXPECT_NEAR(table.column("camber_deg")[i], camber_deg, 1e-9);
    }
  }
  ASSERT_TRUE(d.vehicle.has_value());
  EXPECT_EQ(d.vehicle->axle, Axle::kFront);
  EXPECT_DOUBLE_EQ(d.vehicle->drive_front_fraction, 0.0);  // driven_axle: rear
  // The cg's height above the contact point, the radius below the centre in the wheel's plane.
  const double contact_z =
      d.wheel.center.z() - d.wheel.radius * std::cos(camber_deg * M_PI / 180.0);
  EXPECT_NEAR(d.vehicle->cg_height, 520.0 - contact_z, 1e-9);
  ASSERT_EQ(d.dampers.size(), 1u);
  EXPECT_EQ(d.dampers[0].on, "lower_arm");
  EXPECT_TRUE(HasNote(imported, "camber_shim: at its design thickness"));
  EXPECT_TRUE(HasNote(imported, "opposite_axle_axis_height"));
}

TEST(SuspensionExplorerTest, MacPhersonCornersAndAxlesBuildAndSweep) {
  const SuspensionExplorerImport corner =
      Import("macpherson_corner.yaml", "corner_bump_sweep.yaml");
  const Mechanism m(corner.corner);
  EXPECT_EQ(m.description().links.front().name, "lower_arm");
  EXPECT_FALSE(corner.corner.vehicle.has_value());
  // The corner's sweep as its travel: 51 steps from -40 to 60.
  EXPECT_DOUBLE_EQ(corner.corner.travel.from, -40.0);
  EXPECT_DOUBLE_EQ(corner.corner.travel.to, 60.0);
  EXPECT_DOUBLE_EQ(corner.corner.travel.step, 2.0);
  const SuspensionExplorerImport axle = Import("macpherson_axle.yaml", "axle_roll_sweep.yaml");
  ASSERT_EQ(axle.axle_sweep.size(), 17u);
  EXPECT_DOUBLE_EQ(axle.axle_sweep[4].travel_left_mm, 40.0);
  EXPECT_DOUBLE_EQ(axle.axle_sweep[4].travel_right_mm, -40.0);
  EXPECT_DOUBLE_EQ(axle.axle_sweep[4].rack_mm, 0.0);
  const AxleMechanism built(axle.corner, std::nullopt);
  const AxleAnalysis a = Analyze(built, AxlePath::Of("table", axle.axle_sweep));
  ASSERT_TRUE(a.complete()) << a.failure();
  // Out to 40 mm of opposite travel and back: the same pose both ways.
  const std::vector<double>& roll = a.table->column("roll_deg").values;
  EXPECT_NEAR(roll[4], -roll[12], 1e-9);
  EXPECT_NEAR(roll[0], roll[8], 1e-9);
}

// The peer's T-bar: the pivot on the centre line, each crossbar end joined to its rocker.
TEST(SuspensionExplorerTest, AT_BarAxleImportsAndTwistsInRoll) {
  std::string text = Text("raised_pushrod_axle.yaml");
  text = testing::Replaced(text, "type: u_bar", "type: t_bar");
  text = testing::Replaced(text, "    droplink_u_bar: {x: -40, y: 390, z: 517}",
                           "    droplink_t_bar: {x: -40, y: 390, z: 417}");
  text = testing::Replaced(text, "    arb_u_bar_axis_a: {x: -140, y: 390, z: 517}\n", "");
  text = testing::Replaced(text, "    arb_u_bar_axis_b: {x: -140, y: -390, z: 517}",
                           "    arb_t_bar_pivot: {x: -240, y: 0, z: 417}");
  const SuspensionExplorerImport imported =
      ParseSuspensionExplorer(text, "t_bar.yaml", std::nullopt, "", {});
  ASSERT_TRUE(imported.corner.axle->t_bar.has_value());
  EXPECT_FALSE(imported.corner.axle->anti_roll_bar.has_value());
  const AxleMechanism axle(imported.corner, std::nullopt);
  const AxleAnalysis a = Analyze(axle, AxlePath::Roll({.from = -30.0, .to = 30.0, .step = 10.0}));
  ASSERT_TRUE(a.complete()) << a.failure();
  EXPECT_GT(a.table->column("t_bar_twist_deg").values.back(), 1.0);
}

// ---- Refusals: one line, naming the key ----

struct RefusalCase {
  std::string name;
  std::string geometry_file;  // the file edited
  std::string from, to;       // the edit (Replaced); empty: none
  std::string sweep;          // the sweep's text; empty: none
  std::string expected;       // part of the message
};

std::vector<RefusalCase> RefusalCases() {
  const std::string axle = "raised_pushrod_axle.yaml";
  const std::string corner = "double_wishbone_corner.yaml";
  const std::string bump = "targets: [{point: wheel_center, direction: {axis: z}, ";
  return {
      {"OtherType", axle, "type: double_wishbone", "type: multi_link", "",
       "type: 'multi_link' is not imported"},
      {"TBarWithoutPivot", axle, "type: u_bar", "type: t_bar", "",
       "hardpoints.center: missing hardpoint 'arb_t_bar_pivot'"},
      {"ShimAwayFromDesign", corner, "setup_thickness: 3.0", "setup_thickness: 4.5", "",
       "config.camber_shim.setup_thickness: a camber shim set to 4.5 mm"},
      {"Units", axle, "units: millimeters", "units: inches", "",
       "units: 'inches' is not one of: millimeters"},
      {"UnknownHardpoint", axle, "    heave_link_rocker:", "    heave_rocker:", "",
       "hardpoints.left.heave_rocker: unknown hardpoint"},
      {"MultiLinkPoint", corner, "  strut_top:", "  toe_link_inboard:", "",
       "toe_link_inboard: this hardpoint belongs to a multi-link's toe link"},
      {"MissingRockerPoint", axle, "    pushrod_inboard:", "    damper_rocker:", "",
       "hardpoints.left: missing hardpoint 'pushrod_inboard' (pushrod_rocker actuation)"},
      {"WrongSide", corner, "side: left", "side: right", "",
       "side: the right corner's wheel centre lies at y = "},
      {"UnknownKey", axle, "  wheelbase: 2700.0", "  wheel_base: 2700.0", "",
       "vehicle_config: unknown key 'wheel_base'"},
      {"NaN", axle, "cg_position: {x: -1200,", "cg_position: {x: .nan,", "",
       "vehicle_config.cg_position.x: NaN is not a valid number"},
      {"QuotedNumber", corner, "section_width: 225", "section_width: \"225\"", "",
       "config.wheel.tire.section_width: expected a number, got the string"},
      {"NoSpinAxis", corner, "axle_outboard: {x: 0, y: 788, z: 317}",
       "axle_outboard: {x: 0, y: 668.00974759907, z: 318.396218033915}", "",
       "hardpoints.axle_outboard: coincides with axle_inboard"},
      {"DirectTorsionBar", corner, "  type: coilover", "  type: torsion_bar", "",
       "spring.type: a torsion bar needs pushrod_rocker"},
      {"AbsurdAspectRatio", corner, "aspect_ratio: 0.45", "aspect_ratio: 4.5", "",
       "aspect_ratio: 4.5 is outside [0, 1]"},
      {"SecondDocument", corner, "version: \"0.0.1\"", "version: \"0.0.1\"\n---", "",
       "a second YAML document"},
      {"ElementLength", axle, "", "", "targets: [{type: element_length, element: pushrod}]",
       "targets[0].type: an element's length is not a suspopt sweep input"},
      {"OtherPoint", axle, "", "",
       "targets: [{point: pushrod_inboard, side: left, direction: {axis: z}, values: [0]}]",
       "targets[0].point: suspopt sweeps the wheel centre along z"},
      {"NoSide", axle, "", "",
       "targets: [{point: wheel_center, direction: {axis: z}, values: [0]}]",
       "targets[0].side: an axle's wheel_center target names its side"},
      {"UnequalLengths", axle, "", "",
       "targets: [{point: wheel_center, side: left, direction: {axis: z}, values: [0, 1]}, "
       "{point: wheel_center, side: right, direction: {axis: z}, values: [0, 1, 2]}]",
       "targets[1]: has 3 values, the targets before it 2"},
      {"NoDesignRow", axle, "", "",
       "targets: [{point: wheel_center, side: left, direction: {axis: z}, values: [5, 10]}]",
       "targets: no position at the design"},
      {"CornerWheelAndRack", corner, "", "",
       "steps: 3\n" + bump +
           "start: -10, stop: 10}, {point: trackrod_inboard, direction: {axis: y}, start: -5, "
           "stop: 5}]",
       "targets: a corner sweep that moves the wheel and the rack together"},
      {"CornerUneven", corner, "", "", bump + "values: [-10, 0, 5]}]",
       "targets[0]: a corner's sweep must be an even range through the design"},
      {"RackWithoutSteering", "macpherson_corner.yaml", "steering: {type: rack}",
       "steering: {type: none}",
       "steps: 3\ntargets: [{type: actuator_position, actuator: rack, "
       "direction: {axis: y}, start: -5, stop: 5}]",
       "targets[0]: moves the rack, but the geometry's steering type is none"},
      {"StartWithoutSteps", corner, "", "", bump + "start: -10, stop: 10}]",
       "targets[0]: start and stop need the file's steps"},
      {"HeldWithValues", corner, "", "", bump + "hold: true, values: [0]}]",
       "targets[0].values: a held target has no values"},
      {"HoldY", corner, "", "", bump + "hold: y}]",
       "targets[0].hold: expected true or false, got 'y'"},
      {"ManyValues", axle, "", "",
       "targets: [{point: wheel_center, side: left, direction: {axis: z}, values: [0" +
           [] {
             std::string more;
             for (int k = 0; k < 100000; ++k) more += ", 0";
             return more;
           }() +
           "]}]",
       "targets[0].values: 100001 values, more than the 100000 a sweep may have"},
  };
}

class SuspensionExplorerRefusalTest : public ::testing::TestWithParam<RefusalCase> {};

TEST_P(SuspensionExplorerRefusalTest, IsOneLineNamingTheKey) {
  const RefusalCase& c = GetParam();
  std::string geometry = Text(c.geometry_file);
  if (!c.from.empty()) geometry = testing::Replaced(geometry, c.from, c.to);
  const std::optional<std::string_view> sweep =
      c.sweep.empty() ? std::nullopt : std::optional<std::string_view>(c.sweep);
  try {
    ParseSuspensionExplorer(geometry, "g.yaml", sweep, "s.yaml", {});
    FAIL() << c.name << ": accepted";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(c.expected), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    const std::string source = c.sweep.empty() ? "g.yaml:" : "s.yaml:";
    EXPECT_EQ(message.rfind(source, 0), 0u) << message;
  }
}

INSTANTIATE_TEST_SUITE_P(Table, SuspensionExplorerRefusalTest, ::testing::ValuesIn(RefusalCases()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace suspopt
