#include "core/io/mechanism_file.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/common/error.h"
#include "test_support.h"

namespace suspopt {
namespace {

// A valid mechanism (the paper's case); each bad-input case edits one line of it.
constexpr const char* kValid = R"(name: paper-3link-rear
frame: {x: forward, y: left}
wheel:
  center: [0.0, 600.0, 0.0]
  axis_point: [0.0, 560.0, 0.0]
  radius: 260.0
carrier:
  lower_ball_joint: [0.0, 560.0, -90.0]
  toe_link_outer: [-70.0, 565.0, -45.0]
  upper_ball_joint: [0.0, 545.0, 100.0]
reference_point: lower_ball_joint
links:
  - name: lower_arm
    type: RS
    chassis: {rear: [-158.54, 303.69, -62.54], front: [205.81, 307.71, -62.67]}
    carrier: [lower_ball_joint]
  - name: toe_link
    type: SS
    chassis: {inner: [-146.39, 300.0, -40.14]}
    carrier: [toe_link_outer]
  - name: upper_arm
    type: RS
    chassis: {rear: [-151.41, 316.19, 80.05], front: [197.14, 320.51, 84.56]}
    carrier: [upper_ball_joint]
travel: {from: -80.0, to: 80.0, step: 1.0}
synthesis:
  scale: {track: 0.5, wheelbase: 0.05, camber: 0.3, toe: 0.05}
  envelope:
    default: {half_width: [50.0, 50.0, 50.0]}
)";

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("test edit not found: " + from);
  return text.replace(at, from.size(), to);
}

TEST(MechanismFileTest, ValidTextParses) {
  const Mechanism m = ParseMechanism(kValid, "valid.yaml");
  EXPECT_EQ(m.name(), "paper-3link-rear");
  EXPECT_EQ(m.links().size(), 3u);
  EXPECT_EQ(m.chassis_joints().size(), 5u);
  EXPECT_EQ(m.chassis_joints()[0].id, "lower_arm.rear");
  EXPECT_EQ(m.chassis_joints()[2].id, "toe_link.inner");
  EXPECT_DOUBLE_EQ(m.chassis_joints()[2].envelope.min.x(), -146.39 - 50.0);
  EXPECT_DOUBLE_EQ(*m.description().synthesis->Scale("wheelbase"), 0.05);
}

TEST(MechanismFileTest, EveryExampleLoads) {
  for (const std::string& file : testing::AnalysisExampleFiles()) {
    EXPECT_NO_THROW(testing::LoadExample(file)) << file;
  }
}

TEST(MechanismFileTest, WrittenFileReadsBackTheSame) {
  for (const std::string& file : testing::AnalysisExampleFiles()) {
    const Mechanism original = testing::LoadExample(file);
    std::ostringstream text;
    WriteMechanismFile(original.description(), text);
    const Mechanism copy = ParseMechanism(text.str(), file + " (rewritten)");
    EXPECT_EQ(copy.name(), original.name());
    ASSERT_EQ(copy.chassis_joints().size(), original.chassis_joints().size());
    for (std::size_t j = 0; j < copy.chassis_joints().size(); ++j) {
      EXPECT_EQ(copy.chassis_joints()[j].id, original.chassis_joints()[j].id);
      EXPECT_LT((copy.chassis_joints()[j].position - original.chassis_joints()[j].position).norm(),
                1e-9);
      EXPECT_EQ(copy.chassis_joints()[j].envelope.IsBounded(),
                original.chassis_joints()[j].envelope.IsBounded());
    }
    EXPECT_LT((copy.spin_axis() - original.spin_axis()).norm(), 1e-12) << file;
    EXPECT_LT((copy.design_pose().g - original.design_pose().g).norm(), 1e-9) << file;
    EXPECT_EQ(copy.description().synthesis.has_value(),
              original.description().synthesis.has_value());
  }
}

struct BadInput {
  const char* label;
  std::string text;
  const char* message;  // expected in the error
  int line;             // expected line in "bad.yaml:LINE:"; 0: none; -1: not checked
};

void PrintTo(const BadInput& c, std::ostream* os) { *os << c.label; }

class BadInputTest : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputTest, HasASpecificMessage) {
  const BadInput& c = GetParam();
  try {
    ParseMechanism(c.text, "bad.yaml");
    FAIL() << "accepted: " << c.label;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(c.message), std::string::npos) << what;
    if (c.line < 0) return;  // the parser's own position
    const std::string prefix =
        c.line > 0 ? "bad.yaml:" + std::to_string(c.line) + ": " : std::string("bad.yaml: ");
    EXPECT_EQ(what.rfind(prefix, 0), 0u) << what;
  }
}

const std::string kV = kValid;

// kValid with a rocker (line 27) turned by a rod from the lower arm; each argument replaces the
// valid one.
std::string WithRocker(const std::string& name, const std::string& axis, const std::string& on,
                       const std::string& point, const std::string& rocker_point) {
  return Replace(kV, "travel: {from: -80.0, to: 80.0, step: 1.0}\n",
                 "travel: {from: -80.0, to: 80.0, step: 1.0}\nrockers:\n  - {name: " + name +
                     ", axis: " + axis + ", rod: {on: " + on + ", point: " + point +
                     ", rocker_point: " + rocker_point + "}}\n");
}
const std::string kAxis = "[[-40, 300, 220], [40, 300, 220]]";
const std::string kRodEnd = "[0, 520, -80]";
const std::string kRockerEnd = "[0, 350, 250]";

INSTANTIATE_TEST_SUITE_P(
    Table, BadInputTest,
    ::testing::Values(
        BadInput{"missing key", Replace(kV, "  radius: 260.0\n", ""),
                 "wheel.radius: missing required key 'radius'", 4},
        BadInput{"wrong type", Replace(kV, "radius: 260.0", "radius: big"),
                 "wheel.radius: expected a number, got 'big'", 6},
        BadInput{"point with two coordinates",
                 Replace(kV, "center: [0.0, 600.0, 0.0]", "center: [0.0, 600.0]"),
                 "wheel.center: expected a point [x, y, z]", 4},
        BadInput{"NaN coordinate", Replace(kV, "[0.0, 560.0, -90.0]", "[.nan, 560.0, -90.0]"),
                 "carrier.lower_ball_joint: NaN", 8},
        BadInput{"infinite coordinate",
                 Replace(kV, "[-146.39, 300.0, -40.14]", "[-146.39, .inf, -40.14]"),
                 "links.toe_link.chassis.inner: infinite value", 19},
        BadInput{"unknown carrier point",
                 Replace(kV, "carrier: [toe_link_outer]", "carrier: [toe_rod_end]"),
                 "uses carrier point 'toe_rod_end', which is not in the carrier block", 20},
        BadInput{
            "SS link with two joints",
            Replace(kV, "chassis: {inner: [-146.39, 300.0, -40.14]}",
                    "chassis: {inner: [-146.39, 300.0, -40.14], outer: [-140.0, 300.0, -40.0]}"),
            "'toe_link' of type SS needs 1 chassis joint, found 2", 19},
        BadInput{
            "RS link with one joint",
            Replace(kV, "chassis: {rear: [-151.41, 316.19, 80.05], front: [197.14, 320.51, 84.56]}",
                    "chassis: {rear: [-151.41, 316.19, 80.05]}"),
            "'upper_arm' of type RS needs 2 chassis joints, found 1", 23},
        BadInput{"coincident RS chassis joints",
                 Replace(kV, "front: [205.81, 307.71, -62.67]", "front: [-158.54, 303.69, -62.54]"),
                 "the two chassis joints of RS link 'lower_arm' coincide", 15},
        BadInput{"mobility 2",
                 Replace(kV,
                         "  - name: toe_link\n    type: SS\n    chassis: {inner: [-146.39, 300.0, "
                         "-40.14]}\n    carrier: [toe_link_outer]\n",
                         ""),
                 "the links add up to 4 constraints", 12},
        BadInput{"mobility 0",
                 Replace(kV, "    type: SS\n", "    type: RS\n    # now two joints\n"),
                 "needs 2 chassis joints", 20},
        BadInput{"left-handed frame",
                 Replace(kV, "{x: forward, y: left}", "{x: forward, y: right}"), "left-handed", 2},
        BadInput{"unknown link type", Replace(kV, "type: SS", "type: SP"),
                 "unknown link type 'SP' (expected SS, RS, SR, RR or strut)", 18},
        BadInput{"unknown key", Replace(kV, "  radius: 260.0", "  radius: 260.0\n  radiuss: 3"),
                 "unknown key 'radiuss'", 7},
        BadInput{"duplicate key",
                 Replace(kV, "  radius: 260.0", "  radius: 260.0\n  radius: 261.0"),
                 "key appears twice", 7},
        BadInput{"unknown reference point",
                 Replace(kV, "reference_point: lower_ball_joint", "reference_point: hub"),
                 "reference_point 'hub' is not in the carrier block", 11},
        BadInput{"reference point on the axis",
                 Replace(kV, "lower_ball_joint: [0.0, 560.0, -90.0]",
                         "lower_ball_joint: [0.0, 560.0, 0.0]"),
                 "G lies on the spin axis", 11},
        BadInput{"zero-length link",
                 Replace(kV, "toe_link_outer: [-70.0, 565.0, -45.0]",
                         "toe_link_outer: [-146.39, 300.0, -40.14]"),
                 "has zero length", 17},
        BadInput{"axis point on the centre",
                 Replace(kV, "axis_point: [0.0, 560.0, 0.0]", "axis_point: [0.0, 600.0, 0.0]"),
                 "wheel.axis_point coincides with wheel.center", 5},
        BadInput{
            "both axis forms",
            Replace(kV, "  radius: 260.0", "  radius: 260.0\n  static: {camber: 1.0, toe: 0.0}"),
            "exactly one of 'axis_point' and 'static'", 4},
        BadInput{"negative radius", Replace(kV, "radius: 260.0", "radius: -260.0"),
                 "wheel radius -260 mm is outside (0, 10000] mm", 6},
        BadInput{"travel without design", Replace(kV, "from: -80.0", "from: 10.0"),
                 "travel must run from a value ≤ 0", 25},
        BadInput{"zero step", Replace(kV, "step: 1.0", "step: 0"), "travel step must be positive",
                 25},
        BadInput{"scale above 1", Replace(kV, "track: 0.5", "track: 1.5"),
                 "scale coefficient track = 1.5", 27},
        BadInput{"negative scale", Replace(kV, "toe: 0.05", "toe: -0.1"),
                 "scale coefficient toe = -0.1", 27},
        BadInput{"envelope min > max",
                 Replace(kV, "    default: {half_width: [50.0, 50.0, 50.0]}\n",
                         "    default: {half_width: [50.0, 50.0, 50.0]}\n    toe_link.inner: {min: "
                         "[-100, 350, 0], max: [-200, 250, -80]}\n"),
                 "has min [-100, 350, 0] > max [-200, 250, -80]", 30},
        BadInput{"envelope excluding the initial joint",
                 Replace(kV, "    default: {half_width: [50.0, 50.0, 50.0]}\n",
                         "    default: {half_width: [50.0, 50.0, 50.0]}\n    toe_link.inner: {min: "
                         "[0, 0, 0], max: [10, 10, 10]}\n"),
                 "of 'toe_link.inner' lies 290 mm outside its envelope", 30},
        BadInput{"envelope of an unknown joint",
                 Replace(kV, "    default: {half_width: [50.0, 50.0, 50.0]}\n",
                         "    default: {half_width: [50.0, 50.0, 50.0]}\n    toe_link.outer: "
                         "{half_width: [1, 1, 1]}\n"),
                 "envelope for 'toe_link.outer', which is not a chassis joint", 30},
        BadInput{
            "synthesis without scale",
            Replace(kV, "  scale: {track: 0.5, wheelbase: 0.05, camber: 0.3, toe: 0.05}\n", ""),
            "synthesis.scale: missing required key 'scale'", 27},
        BadInput{"YAML syntax error", Replace(kV, "radius: 260.0", "radius: [260.0"),
                 "YAML syntax error", -1},
        BadInput{"top level is a list", "- 1\n- 2\n", "expected a mechanism", 1},
        BadInput{"empty file", "", "the file is empty", 0},
        BadInput{"only whitespace", "  \n\n", "the file is empty", 0},
        BadInput{"binary file",
                 std::string("\x7f"
                             "ELF\x02\x01\x01\0\0\0",
                             10),
                 "binary data", 1},
        BadInput{"invalid UTF-8", std::string("name: \xff\xfe\n"), "not UTF-8 text", 1},
        // The strut, steering, dampers and vehicle blocks.
        BadInput{"strut with two chassis points",
                 Replace(kV, "type: SS\n    chassis: {inner: [-146.39, 300.0, -40.14]}",
                         "type: strut\n    chassis: {top: [-146.39, 300.0, 500.0], low: [0, 300, "
                         "0]}"),
                 "link 'toe_link' of type strut needs 1 chassis joint, found 2", 19},
        BadInput{"strut without an axis",
                 Replace(Replace(kV, "type: SS\n    chassis: {inner: [-146.39, 300.0, -40.14]}",
                                 "type: strut\n    chassis: {top: [-70.0, 565.0, -45.0]}"),
                         "type: RS\n    chassis: {rear: [-151.41, 316.19, 80.05], front: "
                         "[197.14, 320.51, 84.56]}",
                         "type: SS\n    chassis: {rear: [-151.41, 316.19, 80.05]}"),
                 "strut 'toe_link' has no axis", 17},
        BadInput{"damper on an unknown link",
                 Replace(kV, "travel: {from: -80.0, to: 80.0, step: 1.0}\n",
                         "travel: {from: -80.0, to: 80.0, step: 1.0}\ndampers:\n  - {name: d1, "
                         "chassis: [0, 400, 300], on: wishbone, "
                         "point: [0, 550, 0]}\n"),
                 "damper 'd1' is on 'wishbone', which is neither 'carrier' nor a link", 27},
        BadInput{"damper with a negative spring rate",
                 Replace(kV, "travel: {from: -80.0, to: 80.0, step: 1.0}\n",
                         "travel: {from: -80.0, to: 80.0, step: 1.0}\ndampers:\n  - {name: d1, "
                         "chassis: [0, 400, 300], point: [0, 550, 0], rate: -40}\n"),
                 "damper 'd1' spring rate -40 N/mm is outside (0, 1e+06] N/mm", 27},
        BadInput{"damper with an infinite spring rate",
                 Replace(kV, "travel: {from: -80.0, to: 80.0, step: 1.0}\n",
                         "travel: {from: -80.0, to: 80.0, step: 1.0}\ndampers:\n  - {name: d1, "
                         "chassis: [0, 400, 300], point: [0, 550, 0], rate: .inf}\n"),
                 "dampers.d1.rate: infinite value", 27},
        BadInput{"damper off an SS rod's axis",
                 Replace(kV, "travel: {from: -80.0, to: 80.0, step: 1.0}\n",
                         "travel: {from: -80.0, to: 80.0, step: 1.0}\ndampers:\n  - {name: d1, "
                         "chassis: [0, 400, 300], on: toe_link, "
                         "point: [-100, 400, 0]}\n"),
                 "off the axis of SS link 'toe_link'", 27},
        // The rockers.
        BadInput{
            "rocker with coincident axis points",
            WithRocker("r1", "[[0, 300, 220], [0, 300, 220]]", "lower_arm", kRodEnd, kRockerEnd),
            "rocker 'r1' has coincident axis points", 27},
        BadInput{"rocker axis of one point",
                 WithRocker("r1", "[[0, 300, 220]]", "lower_arm", kRodEnd, kRockerEnd),
                 "rockers.r1.axis: expected a list of two chassis points", 27},
        BadInput{"rocker rod ending on its axis",
                 WithRocker("r1", kAxis, "lower_arm", kRodEnd, "[10, 300, 220]"),
                 "rocker 'r1' rod ends on the rocker's axis", 27},
        BadInput{"rocker rod of zero length",
                 WithRocker("r1", kAxis, "lower_arm", kRockerEnd, kRockerEnd),
                 "rocker 'r1' rod has zero length", 27},
        BadInput{"rocker at a dead point at design",
                 WithRocker("r1", kAxis, "lower_arm", "[0, 550, 370]", kRockerEnd),
                 "rocker 'r1' rod is within 1 degree of a dead point at design", 27},
        BadInput{"rocker named as a link",
                 WithRocker("upper_arm", kAxis, "lower_arm", kRodEnd, kRockerEnd),
                 "rocker 'upper_arm' has the name of a link", 27},
        BadInput{"rocker rod on an unknown link",
                 WithRocker("r1", kAxis, "wishbone", kRodEnd, kRockerEnd),
                 "rocker 'r1' rod is on 'wishbone', which is neither 'carrier' nor a link", 27},
        BadInput{"rocker with a torsion bar of zero rate",
                 Replace(WithRocker("r1", kAxis, "lower_arm", kRodEnd, kRockerEnd), "}}\n",
                         "}, torsion_rate: 0}\n"),
                 "rocker 'r1' torsion rate 0 N·m/deg is outside (0, 1e+06] N·m/deg", 27},
        BadInput{"damper with a rocker's name",
                 WithRocker("r1", kAxis, "lower_arm", kRodEnd, kRockerEnd) +
                     "dampers:\n  - {name: r1, chassis: [0, 100, 300], on: r1, point: [0, 300, "
                     "260]}\n",
                 "damper 'r1' has the name of a rocker", -1},
        BadInput{"rocker with a NaN axis point",
                 WithRocker("r1", "[[.nan, 300, 220], [40, 300, 220]]", "lower_arm", kRodEnd,
                            kRockerEnd),
                 "rockers.r1.axis: NaN", 27},
        BadInput{"rack direction of zero length",
                 Replace(kV, "travel: {from: -80.0, to: 80.0, step: 1.0}\n",
                         "travel: {from: -80.0, to: 80.0, step: 1.0}\nsteering: {joint: "
                         "toe_link.inner, direction: [0, 0, 0], travel: "
                         "{from: -30, to: 30, step: 1}}\n"),
                 "steering direction [0, 0, 0] has zero length", 26},
        BadInput{"rack on an unknown joint",
                 Replace(kV, "travel: {from: -80.0, to: 80.0, step: 1.0}\n",
                         "travel: {from: -80.0, to: 80.0, step: 1.0}\nsteering: {joint: "
                         "tie_rod.inner, direction: [0, 1, 0], travel: "
                         "{from: -30, to: 30, step: 1}}\n"),
                 "steering joint 'tie_rod.inner' is not a chassis joint", 26},
        BadInput{"rack travel without 0",
                 Replace(kV, "travel: {from: -80.0, to: 80.0, step: 1.0}\n",
                         "travel: {from: -80.0, to: 80.0, step: 1.0}\nsteering: {joint: "
                         "toe_link.inner, direction: [0, 1, 0], travel: "
                         "{from: 5, to: 30, step: 1}}\n"),
                 "rack ", 26},
        BadInput{"vehicle with a negative wheelbase",
                 Replace(kV, "travel: {from: -80.0, to: 80.0, step: 1.0}\n",
                         "travel: {from: -80.0, to: 80.0, step: 1.0}\nvehicle: {axle: front, "
                         "wheelbase: -2600, cg_height: 500, "
                         "brake_front_fraction: 0.6, drive_front_fraction: 0}\n"),
                 "wheelbase -2600 mm is outside the plausible range [50, 100000] mm", 26},
        BadInput{"vehicle with a vanishing centre of gravity",
                 Replace(kV, "travel: {from: -80.0, to: 80.0, step: 1.0}\n",
                         "travel: {from: -80.0, to: 80.0, step: 1.0}\nvehicle: {axle: front, "
                         "wheelbase: 2600, cg_height: 1e-300, "
                         "brake_front_fraction: 0.6, drive_front_fraction: 0}\n"),
                 "vehicle.cg_height: centre-of-gravity height 1e-300 mm is outside the plausible "
                 "range [50, 100000] mm",
                 26},
        BadInput{"vehicle with an unknown axle",
                 Replace(kV, "travel: {from: -80.0, to: 80.0, step: 1.0}\n",
                         "travel: {from: -80.0, to: 80.0, step: 1.0}\nvehicle: {axle: middle, "
                         "wheelbase: 2600, cg_height: 500, "
                         "brake_front_fraction: 0.6, drive_front_fraction: 0}\n"),
                 "axle must be front or rear, got 'middle'", 26},
        BadInput{"caster scale above 1", Replace(kV, "toe: 0.05}", "toe: 0.05, caster: 1.5}"),
                 "scale coefficient caster = 1.5 is outside [0, 1]", -1},
        BadInput{"brake fraction above 1",
                 Replace(kV, "travel: {from: -80.0, to: 80.0, step: 1.0}\n",
                         "travel: {from: -80.0, to: 80.0, step: 1.0}\nvehicle: {axle: rear, "
                         "wheelbase: 2600, cg_height: 500, "
                         "brake_front_fraction: 1.5, drive_front_fraction: 0}\n"),
                 "fraction 1.5 is outside [0, 1]", 26}));

TEST(MechanismFileTest, MissingFileIsReported) {
  try {
    LoadMechanism("/nonexistent/mechanism.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open the mechanism file"), std::string::npos);
  }
}

}  // namespace
}  // namespace suspopt
