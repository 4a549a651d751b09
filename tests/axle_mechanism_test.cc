// An axle from its file: the refusals (table-driven, one line each, naming the key), an explicit
// right corner equal to the mirror giving the mirrored axle's table, and the axle block's round
// trip through the writer.
#include "core/kinematics/axle_mechanism.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/common/error.h"
#include "core/io/input_file.h"
#include "core/kinematics/axle_quantities.h"
#include "core/kinematics/axle_sweep.h"
#include "core/kinematics/mirror.h"
#include "test_support.h"

namespace suspopt {
namespace {

namespace fs = std::filesystem;

std::string ExampleText(const std::string& file) {
  return ReadInputFile(testing::ExamplePath(file), "example");
}

std::string Replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// A scratch directory for files beside the axle's.
fs::path Scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("suspopt_axle_" + name);
  fs::create_directories(dir);
  return dir;
}

void Write(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

// The pushrod corner's mirror as a corner file of its own (the right corner).
std::string RightCornerText() {
  std::ostringstream out;
  WriteMechanismFile(Mirrored(testing::LoadExample("pushrod_front.yaml").description()), out);
  return out.str();
}

// The pushrod axle with `right: right.yaml` and the bar's right side written out.
std::string ExplicitAxleText() {
  std::string text = ExampleText("pushrod_axle.yaml");
  text = Replaced(text, "right: mirror", "right: right.yaml");
  text = Replaced(text, "    rate: 20.0",
                  "    right:\n      arm: [-40.0, -390.0, 200.0]\n"
                  "      drop_link: {on: rocker, point: [-40.0, -390.0, 300.0]}\n    rate: 20.0");
  return Replaced(text, "    left: {on: rocker, point: [30.0, 330.0, 240.0]}",
                  "    left: {on: rocker, point: [30.0, 330.0, 240.0]}\n"
                  "    right: {on: rocker, point: [30.0, -330.0, 240.0]}");
}

// `corner` (a written corner file) without its steering block.
std::string WithoutSteering(std::string corner) {
  const std::size_t from = corner.find("steering:");
  const std::size_t to = corner.find("\nrockers:");
  EXPECT_TRUE(from != std::string::npos && to != std::string::npos);
  return corner.erase(from, to - from + 1);
}

struct Refusal {
  std::string name;
  std::string text;
  std::string message;     // a part of the one line
  std::string right = {};  // the right corner file's text, when the axle names one
};

TEST(AxleMechanismTest, RefusesWhatIsNotAnAxleWithOneLineNamingTheKey) {
  const std::string axle = ExampleText("pushrod_axle.yaml");
  const std::string t_bar = ExampleText("pullrod_axle.yaml");
  const std::string right = RightCornerText();
  const std::vector<Refusal> cases = {
      {"a U-bar and a T-bar",
       Replaced(t_bar, "  heave_link:",
                "  anti_roll_bar:\n    axis: [[-140, 360, -100], [-140, -360, -100]]\n    left: "
                "{arm: [-40, 360, -100], drop_link: {on: rocker, point: [-40, 360, -40]}}\n"
                "  heave_link:"),
       "axle.t_bar: an axle has one anti-roll bar"},
      {"a T-bar pivot off the centre plane",
       Replaced(t_bar, "pivot: [-240.0, 0.0, -160.0]", "pivot: [-240.0, 5.0, -160.0]"),
       "axle.t_bar.pivot: T-bar 't_bar' pivot lies 5 mm off the car's centre plane"},
      {"a T-bar in line",
       Replaced(t_bar, "pivot: [-240.0, 0.0, -160.0]", "pivot: [-40.0, 0.0, -160.0]"),
       "axle.t_bar: T-bar 't_bar' is not a T"},
      {"a T-bar drop link of no length",
       Replaced(t_bar, "end: [-40.0, 400.0, -160.0]", "end: [-40.0, 400.0, -40.0]"),
       "axle.t_bar.left.drop_link: T-bar 't_bar' left drop link has zero length"},
      {"a T-bar drop link on no body",
       Replaced(t_bar, "drop_link: {on: rocker, point: [-40.0, 400.0",
                "drop_link: {on: crank, "
                "point: [-40.0, 400.0"),
       "axle.t_bar.left.drop_link.on: T-bar 't_bar' left drop link is on 'crank'"},
      {"a T-bar rate", Replaced(t_bar, "    rate: 400.0", "    rate: 0.0"),
       "axle.t_bar.rate: T-bar 't_bar' rate 0 N·m/deg is outside"},
      {"a T-bar's right side on a mirror",
       Replaced(t_bar, "    rate: 400.0",
                "    right: {end: [-40, -400, -160], drop_link: {on: rocker, point: [-40, -400, "
                "-40]}}\n    rate: 400.0"),
       "axle.t_bar.right: T-bar 't_bar' has a right side on a mirrored axle"},
      {"a corner", ExampleText("pushrod_front.yaml"), "no axle block"},
      {"unknown key", Replaced(axle, "  right: mirror", "  right: mirror\n  spring: 3"),
       "axle: unknown key 'spring'"},
      {"no right", Replaced(axle, "  right: mirror", "  # right: mirror"),
       "axle.right: missing required key 'right'"},
      {"right side on a mirror",
       Replaced(axle, "    rate: 20.0",
                "    right: {arm: [-40.0, -390.0, 200.0], drop_link: {point: [0, 0, 0]}}\n"
                "    rate: 20.0"),
       "axle.anti_roll_bar.right: anti-roll bar 'arb' has a right side on a mirrored axle"},
      {"asymmetric bar", Replaced(axle, "[-140.0, -390.0, 200.0]", "[-140.0, -390.0, 260.0]"),
       "axle.anti_roll_bar.axis: anti-roll bar 'arb' axis is not symmetric about y = 0"},
      {"bar named as a part", Replaced(axle, "    name: arb", "    name: rocker"),
       "axle.anti_roll_bar.name: anti-roll bar 'rocker' has the name of a part"},
      {"bar rate", Replaced(axle, "    rate: 20.0", "    rate: -2.0"),
       "axle.anti_roll_bar.rate: anti-roll bar 'arb' rate -2 N·m/deg is outside"},
      {"bar rate NaN", Replaced(axle, "    rate: 20.0", "    rate: .nan"), "NaN is not a valid"},
      {"drop link's body", Replaced(axle, "drop_link: {on: rocker", "drop_link: {on: bellcrank"),
       "axle.anti_roll_bar.left.drop_link.on: anti-roll bar 'arb', its left arm"},
      {"drop link at a dead point",
       Replaced(Replaced(axle, "arm: [-40.0, 390.0, 200.0]", "arm: [-140.0, 390.0, 250.0]"),
                "point: [-40.0, 390.0, 300.0]", "point: [-140.0, 390.0, 300.0]"),
       "axle.anti_roll_bar.left.drop_link: anti-roll bar 'arb', its left arm (a rocker of the "
       "corner about the bar's axis) rod is within 1 degree of a dead point"},
      {"heave link of zero length",
       Replaced(axle, "point: [30.0, 330.0, 240.0]", "point: [30.0, 0.0, 240.0]"),
       "heave link 'heave_link' has zero length"},
      {"heave link's body", Replaced(axle, "left: {on: rocker, point", "left: {on: upright, point"),
       "axle.heave_link.left.on: heave link 'heave_link' left end is on 'upright', which is "
       "neither"},
      {"heave link's right on a mirror",
       Replaced(axle, "    left: {on: rocker, point: [30.0, 330.0, 240.0]}",
                "    left: {on: rocker, point: [30.0, 330.0, 240.0]}\n"
                "    right: {on: rocker, point: [30.0, -330.0, 240.0]}"),
       "heave link 'heave_link' has a right end on a mirrored axle"},
      {"a heave link point beyond the limits",
       Replaced(axle, "point: [30.0, 330.0, 240.0]", "point: [30.0, 1e9, 240.0]"),
       "beyond the plausible limit"},
      {"a missing right file", Replaced(axle, "right: mirror", "right: nowhere.yaml"),
       "nowhere.yaml"},
      {"an explicit right without the bar's right side",
       Replaced(axle, "right: mirror", "right: right.yaml"),
       "axle.anti_roll_bar.right: anti-roll bar 'arb' has no right side", right},
      {"a right corner on the left", ExplicitAxleText(),
       "axle.right: the axle's right corner has its wheel centre on the car's left",
       ExampleText("pushrod_front.yaml")},
      {"a right corner file with an axle block", ExplicitAxleText(),
       "the right corner's file has an axle block", right + "axle: {right: mirror}\n"},
      {"a right corner without a rack", ExplicitAxleText(), "one corner has a steering block",
       WithoutSteering(right)},
  };
  const fs::path dir = Scratch("refusals");
  for (const Refusal& c : cases) {
    if (!c.right.empty()) Write(dir / "right.yaml", c.right);
    const std::string source = (dir / "axle.yaml").string();
    try {
      ParseAxle(c.text, source);
      ADD_FAILURE() << c.name << ": accepted";
    } catch (const InputError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(c.message), std::string::npos) << c.name << ": " << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << c.name << ": " << message;
      if (c.right.empty() && c.name != "a missing right file") {
        EXPECT_TRUE(message.starts_with(source + ":")) << c.name << ": " << message;
      }
    }
    fs::remove(dir / "right.yaml");
  }
}

// The axle's own corner must be the left one.
TEST(AxleMechanismTest, TheFilesCornerIsTheLeftOne) {
  MechanismDescription right_side =
      Mirrored(testing::LoadExample("pushrod_front.yaml").description());
  right_side.axle = AxleDescription{};
  try {
    AxleMechanism axle(right_side);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "wheel.center");
    EXPECT_NE(std::string(e.what()).find("car's left"), std::string::npos) << e.what();
  }
}

// An explicit right corner that is the mirror gives the mirrored axle's table, column by column.
TEST(AxleMechanismTest, AnExplicitMirrorImageRightCornerGivesTheMirroredAxle) {
  const fs::path dir = Scratch("explicit");
  Write(dir / "right.yaml", RightCornerText());
  const AxleMechanism explicit_axle = ParseAxle(ExplicitAxleText(), (dir / "axle.yaml").string());
  const AxleMechanism mirrored = LoadAxle(testing::ExamplePath("pushrod_axle.yaml"));
  EXPECT_FALSE(explicit_axle.mirrored());
  EXPECT_EQ(explicit_axle.rack_sign(Side::kRight), -1.0);
  for (const AxlePath& path :
       {AxlePath::Roll({-30.0, 30.0, 5.0}), AxlePath::Steer({-20.0, 20.0, 5.0})}) {
    AxleSweepData a(path, true), b(path, true);
    RunAxleSweep(explicit_axle, NewtonOptions{}, a);
    RunAxleSweep(mirrored, NewtonOptions{}, b);
    const AxleTable ta = ComputeAxleTable(explicit_axle, a);
    const AxleTable tb = ComputeAxleTable(mirrored, b);
    ASSERT_EQ(ta.columns.size(), tb.columns.size());
    for (std::size_t c = 0; c < ta.columns.size(); ++c) {
      ASSERT_EQ(ta.columns[c].name, tb.columns[c].name);
      for (std::size_t i = 0; i < ta.size(); ++i) {
        const double x = ta.columns[c].values[i], y = tb.columns[c].values[i];
        if (std::isnan(x) && std::isnan(y)) continue;
        if (std::isinf(x) && x == y) continue;
        EXPECT_NEAR(x, y, 1e-9 * std::max(1.0, std::abs(y)))
            << path.kind << " " << ta.columns[c].name << " row " << i;
      }
    }
  }
}

// The writer keeps the axle block: written and read back, the description is the same axle.
TEST(AxleMechanismTest, TheAxleBlockRoundTripsThroughTheWriter) {
  const MechanismDescription d =
      ParseMechanismDescription(ExplicitAxleText(), "explicit_axle.yaml");
  const MechanismDescription back = ParseMechanismDescription(MechanismFileText(d), "back.yaml");
  ASSERT_TRUE(back.axle);
  EXPECT_EQ(back.axle->right_file, d.axle->right_file);
  const AntiRollBarDescription& a = *d.axle->anti_roll_bar;
  const AntiRollBarDescription& b = *back.axle->anti_roll_bar;
  EXPECT_EQ(b.name, a.name);
  EXPECT_EQ(b.axis[1], a.axis[1]);
  EXPECT_EQ(b.right->arm, a.right->arm);
  EXPECT_EQ(b.right->drop.on, a.right->drop.on);
  EXPECT_EQ(b.right->drop.point, a.right->drop.point);
  EXPECT_EQ(b.rate, a.rate);
  EXPECT_EQ(back.axle->heave_link->right->point, d.axle->heave_link->right->point);
  EXPECT_EQ(back.axle->heave_link->left.on, d.axle->heave_link->left.on);
  // The T-bar of the pullrod example, written and read back.
  const MechanismDescription p =
      ParseMechanismDescription(ExampleText("pullrod_axle.yaml"), "pullrod_axle.yaml");
  const MechanismDescription q = ParseMechanismDescription(MechanismFileText(p), "back.yaml");
  ASSERT_TRUE(q.axle && q.axle->t_bar);
  const TBarDescription& t = *p.axle->t_bar;
  const TBarDescription& u = *q.axle->t_bar;
  EXPECT_EQ(u.name, t.name);
  EXPECT_EQ(u.pivot, t.pivot);
  EXPECT_EQ(u.left.end, t.left.end);
  EXPECT_EQ(u.left.drop.on, t.left.drop.on);
  EXPECT_EQ(u.left.drop.point, t.left.drop.point);
  EXPECT_EQ(u.rate, t.rate);
  EXPECT_FALSE(u.right.has_value());
}

}  // namespace
}  // namespace suspopt
