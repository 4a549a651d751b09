// End-to-end tests of `suspopt analyze`.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_test_support.h"
#include "core/io/csv_table.h"
#include "test_support.h"

namespace suspopt {
namespace {

using testing::RunCli;
using testing::Scratch;

std::size_t CountLines(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

TEST(CliAnalyzeTest, PaperCaseWritesTheTableAndTheCsv) {
  const std::string csv = Scratch() + "/paper.csv";
  const auto r = RunCli(
      "analyze " + testing::ExamplePath("paper_3link_rear.yaml") + " --out " + csv, Scratch());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  EXPECT_NE(r.stdout_text.find("paper-3link-rear: kinematic functions"), std::string::npos);
  EXPECT_NE(r.stdout_text.find("max |variation|"), std::string::npos);
  const std::string text = testing::ReadFile(csv);
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "travel_mm,toe_deg,camber_deg,d_toe_deg,d_camber_deg,d_track_mm,d_wheelbase_mm,"
            "wheel_center_x_mm,wheel_center_y_mm,wheel_center_z_mm,contact_x_mm,contact_y_mm,"
            "contact_z_mm,max_residual_mm,iterations,paper_delta_deg,paper_gamma_deg,"
            "paper_d_delta_deg,paper_d_gamma_deg,paper_dE_mm,paper_dL_mm,caster_deg,kpi_deg,"
            "caster_offset_mm,scrub_radius_mm,kingpin_offset_wc_mm,mechanical_trail_mm,"
            "normal_trail_mm,hub_trail_mm,"
            "roll_centre_height_mm,fvic_y_mm,fvic_z_mm,svic_x_mm,svic_z_mm,rc_migration_mm_per_mm,"
            "camber_gain_deg_per_mm,bump_steer_deg_per_mm,track_rate_mm_per_mm");
  EXPECT_EQ(CountLines(text), 162u);  // header + 161 positions
  EXPECT_NE(text.find("\n-80,"), std::string::npos);
  EXPECT_NE(text.find("\n80,"), std::string::npos);
}

// The McPherson example: every extended column (strut steering axis, dampers, anti-geometry).
TEST(CliAnalyzeTest, McPhersonWritesTheExtendedColumns) {
  const std::string csv = Scratch() + "/mcpherson.csv";
  const auto r = RunCli("analyze " + testing::ExamplePath("mcpherson_front.yaml") + " --out " + csv,
                        Scratch());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  const std::string text = testing::ReadFile(csv);
  const std::string header = text.substr(0, text.find('\n'));
  EXPECT_EQ(header.rfind("travel_mm,rack_mm,toe_deg,", 0), 0u) << header;
  for (const char* column :
       {"caster_deg", "kpi_deg", "scrub_radius_mm", "steer_deg", "strut_damper_length_mm",
        "arb_link_length_mm", "rc_migration_mm_per_mm", "anti_dive_pct", "anti_lift_pct",
        "strut_damper_motion_ratio", "arb_link_motion_ratio"}) {
    EXPECT_NE(header.find(std::string(",") + column), std::string::npos) << column;
  }
  EXPECT_EQ(header.find("anti_squat_pct"), std::string::npos);  // a front axle
  EXPECT_EQ(CountLines(text), 162u);
}

// --rack sweeps the rack at design travel, with --travel a grid; lock-up is the reached range,
// exit 3; a mechanism without a steering block is an input error.
TEST(CliAnalyzeTest, RackSweepsGridsAndLockUp) {
  const std::string mcpherson = testing::ExamplePath("mcpherson_front.yaml");
  const std::string csv = Scratch() + "/rack.csv";
  auto r = RunCli("analyze " + mcpherson + " --rack=-20:20:5 --out " + csv, Scratch());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  EXPECT_NE(r.stdout_text.find("steering over the rack travel"), std::string::npos);
  std::string text = testing::ReadFile(csv);
  EXPECT_EQ(CountLines(text), 10u);  // header + 9 rack positions
  EXPECT_NE(text.find(",ackermann_pct"), std::string::npos);
  r = RunCli("analyze " + mcpherson + " --rack=-20:20:10 --travel=-40:40:10 --quiet --out " + csv,
             Scratch());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  text = testing::ReadFile(csv);
  EXPECT_EQ(CountLines(text), 1u + 5u * 9u);
  r = RunCli("analyze " + mcpherson + " --rack=-200:200:5 --quiet", Scratch());
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.stderr_text.find("reached rack -110 to"), std::string::npos) << r.stderr_text;
  r = RunCli("analyze " + testing::ExamplePath("paper_3link_rear.yaml") + " --rack", Scratch());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.stderr_text.find("--rack needs a steering block"), std::string::npos);
  r = RunCli("analyze " + mcpherson + " --rack=5:3:1", Scratch());
  EXPECT_EQ(r.exit_code, 2) << r.stderr_text;
}

TEST(CliAnalyzeTest, JsonHasTheSameColumns) {
  const std::string out = Scratch() + "/paper.json";
  const auto r = RunCli("analyze " + testing::ExamplePath("paper_3link_rear.yaml") +
                            " --travel=-20:20:5 --quiet --out " + out,
                        Scratch());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  EXPECT_TRUE(r.stdout_text.empty());
  const nlohmann::json j = nlohmann::json::parse(testing::ReadFile(out));
  EXPECT_EQ(j["mechanism"], "paper-3link-rear");
  EXPECT_EQ(j["positions"], 9);
  EXPECT_TRUE(j["complete"].get<bool>());
  ASSERT_EQ(j["columns"]["d_track_mm"].size(), 9u);
  EXPECT_EQ(j["columns"]["travel_mm"][0], -20.0);
  EXPECT_EQ(j["columns"]["d_track_mm"][4], 0.0);  // the design position
}

// --plot draws the four criteria over the travel, in the conventional signs, titled with what a
// positive value means.
TEST(CliAnalyzeTest, PlotDrawsTheFourCriteria) {
  const std::string stem = Scratch() + "/curves";
  const auto r = RunCli("analyze " + testing::ExamplePath("double_wishbone_front.yaml") +
                            " --quiet --plot " + stem + ".svg",
                        Scratch());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  const std::string script = testing::ReadFile(stem + ".gp");
  for (const char* text : {"track variation (+ = the contact point moves outboard)",
                           "camber variation (+ = the top of the wheel leans further outboard)",
                           "wheel travel dz [mm] (+ = bump)", "[deg]"}) {
    EXPECT_NE(script.find(text), std::string::npos) << text;
  }
  EXPECT_NE(testing::ReadFile(stem + ".svg").find("<svg"), std::string::npos);
  EXPECT_FALSE(testing::ReadFile(stem + ".png").empty());
  const auto rack = RunCli("analyze " + testing::ExamplePath("double_wishbone_front.yaml") +
                               " --rack --plot " + stem + ".svg",
                           Scratch());
  EXPECT_EQ(rack.exit_code, 2);
}

TEST(CliAnalyzeTest, HelpListsTheOptions) {
  const auto r = RunCli("analyze --help", Scratch());
  EXPECT_EQ(r.exit_code, 0);
  for (const char* option : {"--travel", "--out", "--predictor", "--tolerance", "--every"}) {
    EXPECT_NE(r.stdout_text.find(option), std::string::npos) << option;
  }
}

TEST(CliAnalyzeTest, NoCommandIsAUsageError) {
  const auto r = RunCli("", Scratch());
  EXPECT_EQ(r.exit_code, 2);
}

TEST(CliAnalyzeTest, TravelPastAssemblyReportsTheReachedRange) {
  const std::string csv = Scratch() + "/lockup.csv";
  const auto r = RunCli("analyze " + testing::ExamplePath("parallelogram_wishbone.yaml") +
                            " --travel=0:450:10 --quiet --out " + csv,
                        Scratch());
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.stderr_text.find("reached travel 0 to 390 mm of 0 to 450 mm; at 400 mm"),
            std::string::npos)
      << r.stderr_text;
  EXPECT_EQ(CountLines(r.stderr_text), 1u);
  EXPECT_EQ(CountLines(testing::ReadFile(csv)), 1u + 40u);  // the reached part is written
}

// An axle's sweeps: the axle's columns and each corner's with its suffix, one row per position;
// its own output read back as a --sweep table gives the same rows; the roll in degrees is met.
TEST(CliAnalyzeTest, AnAxleSweepWritesTheAxleTableAndReadsItBack) {
  const std::string axle = testing::ExamplePath("pushrod_axle.yaml");
  const std::string csv = Scratch() + "/roll.csv";
  auto r = RunCli("analyze " + axle + " --sweep roll --travel=-40:40:2 --out " + csv, Scratch());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  EXPECT_NE(r.stdout_text.find("roll_stiffness_nm_per_deg"), std::string::npos) << r.stdout_text;
  const std::string text = testing::ReadFile(csv);
  const std::string header = text.substr(0, text.find('\n')) + ",";
  EXPECT_EQ(header.rfind("travel_mm_left,travel_mm_right,rack_mm,roll_deg,heave_mm,track_mm,", 0),
            0u)
      << header;
  for (const char* column :
       {",arb_twist_deg,", ",arb_twist_rate_deg_per_mm_left,", ",heave_link_length_mm,",
        ",roll_stiffness_nm_per_deg,", ",camber_deg_left,", ",camber_deg_right,",
        ",coilover_motion_ratio_left,", ",rocker_angle_deg_right,", ",arb_angle_deg_left,",
        ",coilover_wheel_rate_n_per_mm_right,"}) {
    EXPECT_NE(header.find(column), std::string::npos) << column;
  }
  EXPECT_EQ(CountLines(text), 42u);  // header + 41 positions
  const std::string back = Scratch() + "/back.csv";
  r = RunCli("analyze " + axle + " --sweep " + csv + " --quiet --out " + back, Scratch());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  EXPECT_EQ(testing::ReadFile(back), text);
  r = RunCli("analyze " + axle + " --sweep roll --roll=-2:2:1 --out " + csv + " --quiet",
             Scratch());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  const CsvTable rolled = ReadCsvTable(csv);
  ASSERT_EQ(rolled.rows(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_NEAR((*rolled.Find("roll_deg"))[i], -2.0 + static_cast<double>(i), 1e-9);
    EXPECT_NEAR((*rolled.Find("heave_mm"))[i], 0.0, 1e-8);
  }
  r = RunCli("analyze " + axle + " --sweep steer --rack=-20:20:10 --out " + Scratch() +
                 "/steer.json --quiet",
             Scratch());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  const nlohmann::json json = nlohmann::json::parse(testing::ReadFile(Scratch() + "/steer.json"));
  EXPECT_EQ(json["sweep"], "steer");
  EXPECT_EQ(json["columns"]["rack_mm"].size(), 5u);
  EXPECT_EQ(json["units"]["roll_stiffness_nm_per_deg"], "N·m/deg");
  r = RunCli(
      "analyze " + axle + " --sweep roll --roll=-2:2:0.5 --quiet --plot " + Scratch() + "/roll",
      Scratch());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  const std::string svg = testing::ReadFile(Scratch() + "/roll.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("anti-roll bar twist"), std::string::npos);
  EXPECT_NE(testing::ReadFile(Scratch() + "/roll.gp").find("body roll [deg]"), std::string::npos);
}

struct BadCommand {
  const char* label;
  std::string args;
  std::string file_text;  // written to bad.yaml and passed first when not empty
  const char* message;
  int exit_code;
};

void PrintTo(const BadCommand& c, std::ostream* os) { *os << c.label; }

class CliAnalyzeBadInputTest : public ::testing::TestWithParam<BadCommand> {};

TEST_P(CliAnalyzeBadInputTest, FailsWithOneLineAndStatus) {
  const BadCommand& c = GetParam();
  std::string args = c.args;
  if (!c.file_text.empty()) {
    const std::string path = Scratch() + "/bad.yaml";
    testing::WriteFile(path, c.file_text);
    args = path + " " + args;
  }
  const auto r = RunCli("analyze " + args, Scratch());
  EXPECT_EQ(r.exit_code, c.exit_code) << r.stderr_text;
  EXPECT_NE(r.stderr_text.find(c.message), std::string::npos) << r.stderr_text;
  EXPECT_EQ(CountLines(r.stderr_text), 1u) << r.stderr_text;
}

const std::string kExample = testing::ExamplePath("paper_3link_rear.yaml");

INSTANTIATE_TEST_SUITE_P(
    Table, CliAnalyzeBadInputTest,
    ::testing::Values(
        BadCommand{"missing file", "/nonexistent.yaml", "", "cannot open the mechanism file", 1},
        BadCommand{"bad travel option", kExample + " --travel=a:b", "", "expected FROM:TO:STEP", 2},
        BadCommand{"travel without design", kExample + " --travel=10:20:1", "",
                   "travel must run from a value ≤ 0", 2},
        BadCommand{"bad predictor", kExample + " --predictor newton", "", "predictor", 2},
        BadCommand{"empty file", "", " \n", "bad.yaml: the file is empty", 1},
        BadCommand{"binary file", "", std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16),
                   "binary data", 1},
        BadCommand{"NaN coordinate", "",
                   "name: x\nframe: {x: forward, y: left}\nwheel: {center: [0, .nan, 0], "
                   "axis_point: [0, 1, 0], radius: 1}\n",
                   "bad.yaml:3: wheel.center: NaN", 1},
        BadCommand{"an axle sweep of a corner", kExample + " --sweep roll", "", "no axle block", 1},
        BadCommand{"--roll without a roll sweep",
                   testing::ExamplePath("pushrod_axle.yaml") + " --sweep bump --roll=-1:1:1", "",
                   "--roll gives the angles of --sweep roll", 2},
        BadCommand{"a roll the axle cannot reach",
                   testing::ExamplePath("pushrod_axle.yaml") + " --sweep roll --roll=-30:30:1", "",
                   "pushrod_axle.yaml: a roll of", 1},
        BadCommand{"a sweep table without a design row",
                   testing::ExamplePath("pushrod_axle.yaml") + " --sweep " +
                       std::string(SUSPOPT_TEST_DATA_DIR) + "/no_design_sweep.csv",
                   "", "no_design_sweep.csv: sweep: no position is the design position", 1},
        BadCommand{"a sweep table with NaN",
                   testing::ExamplePath("pushrod_axle.yaml") + " --sweep " +
                       std::string(SUSPOPT_TEST_DATA_DIR) + "/nan_sweep.csv",
                   "", "nan_sweep.csv:3: travel_mm_right: nan is not a finite input", 1}));

}  // namespace
}  // namespace suspopt
