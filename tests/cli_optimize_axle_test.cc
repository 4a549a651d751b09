// An axle's optimisation, identification and Pareto front end to end: what they write is what
// `analyze` reads back, and bad input is one line with an exit status and nothing written.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_case_table.h"
#include "cli_test_support.h"
#include "core/io/csv_table.h"
#include "test_support.h"

namespace suspopt {
namespace {

using testing::RunCli;

const std::string kAxle = testing::ExamplePath("pushrod_axle.yaml");
const std::string kSweeps = " --bump=-40:40:10 --roll=-40:40:10";

TEST(CliOptimizeAxleTest, AMotionRatioWithNoRollSteerIsWhatAnalyzeReads) {
  const std::string dir = testing::Scratch();
  const auto r = RunCli("optimize " + kAxle +
                            " --target bump:coilover_motion_ratio_left=-0.6,roll:toe_deg_left="
                            "design --vary joints,rockers --move-tolerance 100" +
                            kSweeps + " --out " + dir + "/axle.yaml --report " + dir + "/axle.json",
                        dir);
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  EXPECT_NE(r.stdout_text.find("pushrod-axle optimized with ceres (from the design): converged"),
            std::string::npos)
      << r.stdout_text;
  const nlohmann::json json = nlohmann::json::parse(testing::ReadFile(dir + "/axle.json"));
  EXPECT_EQ(json["status"], "converged");
  EXPECT_EQ(json["targets"].size(), 2u);
  const auto a =
      RunCli("analyze " + dir + "/axle.yaml --sweep bump --travel=-40:40:5 --quiet --out " + dir +
                 "/bump.csv",
             dir);
  ASSERT_EQ(a.exit_code, 0) << a.stderr_text;
  const CsvTable bump = ReadCsvTable(dir + "/bump.csv");
  for (const char* side : {"coilover_motion_ratio_left", "coilover_motion_ratio_right"}) {
    for (double ratio : *bump.Find(side)) EXPECT_NEAR(ratio, -0.6, 3e-3) << side;
  }
}

TEST(CliOptimizeAxleTest, IdentifiesAnAxleFromTwoMeasuredTables) {
  const std::string dir = testing::Scratch();
  testing::WriteFile(dir + "/truth.yaml",
                     testing::Replaced(testing::ReadFile(kAxle), "rear: [-251.0, 320.0, -80.0]",
                                       "rear: [-251.0, 322.0, -77.0]"));
  for (const char* sweep : {"bump", "roll"}) {
    const auto a = RunCli("analyze " + dir + "/truth.yaml --sweep " + std::string(sweep) +
                              " --travel=-40:40:10 --quiet --out " + dir + "/" + sweep + ".csv",
                          dir);
    ASSERT_EQ(a.exit_code, 0) << a.stderr_text;
  }
  const auto r = RunCli("identify " + kAxle + " --curves " + dir + "/bump.csv," + dir +
                            "/roll.csv --vary joints --quiet --report " + dir + "/id.json",
                        dir);
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  const nlohmann::json json = nlohmann::json::parse(testing::ReadFile(dir + "/id.json"));
  EXPECT_LT(json["result_rms"].get<double>(), 1e-3);
  for (const auto& c : json["coordinates"]) {
    EXPECT_TRUE(c["standard_error"].is_number()) << c["point"];
  }
}

TEST(CliOptimizeAxleTest, AParetoFrontWritesItsFiles) {
  const std::string dir = testing::Scratch();
  const auto r = RunCli("pareto " + kAxle +
                            " --target bump:coilover_motion_ratio_left=-0.6,bump:rocker_angle_deg_"
                            "left=initial --vary rockers --bump=-40:40:10 --population 8 "
                            "--generations 2 --polish-iterations 30 --threads 1 --reference 14,40 "
                            "--export 0 --out " +
                            dir + "/front",
                        dir);
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  const CsvTable front = ReadCsvTable(dir + "/front/front.csv");
  ASSERT_GE(front.rows(), 3u);
  EXPECT_NE(front.Find("rms_bump:coilover_motion_ratio_left"), nullptr);
  EXPECT_NE(front.Find("rocker.rod.rocker_point_y_mm"), nullptr);
  const auto a = RunCli("analyze " + dir + "/front/design_0.yaml --sweep bump --quiet", dir);
  EXPECT_EQ(a.exit_code, 0) << a.stderr_text;
}

std::vector<testing::Case> BadCases() {
  const std::string axle = testing::ReadFile(kAxle);
  const std::string corner = testing::ReadFile(testing::ExamplePath("pushrod_front.yaml"));
  const auto c = [](const char* label, std::string input, std::string command, int exit_code,
                    std::string message, std::map<std::string, std::string> others = {}) {
    return testing::Case{.label = label,
                         .input = std::move(input),
                         .command = std::move(command),
                         .exit_code = exit_code,
                         .message = std::move(message),
                         .files = {},
                         .other_inputs = std::move(others)};
  };
  const std::string run = "$S optimize mech.yaml --out out.yaml --target ";
  const std::string fixed =
      testing::Replaced(axle,
                        "steering:\n  joint: drag_link.rack\n  direction: [0.0, 1.0, 0.0]\n"
                        "  travel: {from: -40.0, to: 40.0, step: 1.0}\n",
                        "");
  const std::string curves = "travel_mm_left,travel_mm_right,toe_deg_left\n0,0,0\n10,10,";
  return {
      c("an axle's option alone", axle, "$S optimize mech.yaml --vary rockers", 2,
        "--vary is an axle's option: it needs --target"),
      c("a move tolerance alone", axle, "$S optimize mech.yaml --move-tolerance 100", 2,
        "--move-tolerance is an axle's option: it needs --target"),
      c("a corner's option with targets", axle, run + "bump:toe_deg_left=0 --loss huber", 2,
        "--loss does not apply to an axle's optimisation"),
      c("a malformed target", axle, run + "bump:toe_deg_left", 2,
        "--target: target 'bump:toe_deg_left': no SWEEP:COLUMN="),
      c("a target in hexadecimal", axle, run + "bump:toe_deg_left=0x1", 2,
        "the aim is not a number"),
      c("an unknown column", axle, run + "bump:toe_left=0", 1,
        "mech.yaml: 'bump:toe_left': the axle's table has no such column"),
      c("a corner file", corner, run + "bump:toe_deg_left=0", 1, "no axle block"),
      c("the output over the input", axle,
        "$S optimize mech.yaml --out mech.yaml --target bump:toe_deg_left=0", 2, "mech.yaml"),
      c("a measured value that is not a number", axle,
        "$S identify mech.yaml --curves m.csv --quiet", 1,
        "m.csv:3: 'toe_deg_left': not a finite number", {{"m.csv", curves + "nan\n"}}),
      c("measured inputs without curves", axle, "$S identify mech.yaml --curves m.csv", 1,
        "m.csv: no curve to fit", {{"m.csv", "travel_mm_left,travel_mm_right\n0,0\n10,10\n"}}),
      c("an axle's option on corner curves", corner,
        "$S identify mech.yaml --curves m.csv --vary joints", 2, "--vary is an axle's option",
        {{"m.csv", "travel_mm,d_toe_deg\n0,0\n10,0.1\n"}}),
      c("a front of one target", axle,
        "$S pareto mech.yaml --out front --target bump:toe_deg_left=0", 2,
        "a Pareto front needs two targets or more"),
      // What no coordinate can move, and what is not a quantity.
      c("a target the varied points do not move", axle,
        run + "bump:camber_deg_left=2 --vary rockers", 1,
        "mech.yaml: bump:camber_deg_left: no point of the groups varied (rockers) moves it"),
      c("a front's target the varied points do not move", axle,
        "$S pareto mech.yaml --out front --vary rockers --target "
        "bump:camber_deg_left=2,bump:coilover_motion_ratio_left=-0.6",
        1, "bump:camber_deg_left: no point of the groups varied (rockers) moves it"),
      c("the sweep's input as a target", axle, run + "bump:travel_mm_left=5", 1,
        "'bump:travel_mm_left': not a quantity to aim at (an input of the sweep or the "
        "solver's record)"),
      c("the solver's record as a target", axle, run + "bump:max_residual_mm_left=0.5", 1,
        "'bump:max_residual_mm_left': not a quantity to aim at"),
      // Plausibility limits.
      c("an aim of 1e308 deg", axle, run + "bump:camber_deg_left=1e308", 1,
        "'bump:camber_deg_left': the aim 1e+308 is outside [-360, 360] deg"),
      c("a subnormal tolerance", axle, run + "bump:camber_deg_left=initial/1e-320", 1,
        "'bump:camber_deg_left': the tolerance 9.99989e-321 is outside [1e-09, 360] deg"),
      c("a factor of 1e308", axle, run + "bump:camber_deg_left=1e308*travel_mm_left", 1,
        "'bump:camber_deg_left': the factor 1e+308 is outside [-100000, 100000]"),
      c("a subnormal move tolerance", axle,
        run + "bump:camber_deg_left=initial --move-tolerance 1e-320", 2,
        "--move-tolerance: the value 9.99989e-321 is neither 0 (off) nor in [1e-09, 100000] mm"),
      c("a measured value of 1e300", axle, "$S identify mech.yaml --curves m.csv --quiet", 1,
        "m.csv:3: 'toe_deg_left': not a finite number within ±360 deg (1e+300)",
        {{"m.csv", curves + "1e300\n"}}),
      // Tables.
      c("a rack in the sweep of an axle without one", fixed,
        "$S analyze mech.yaml --sweep m.csv --quiet", 1, "m.csv:3: rack_mm: the axle has no rack",
        {{"m.csv", "travel_mm_left,rack_mm\n0,0\n0,20\n0,40\n"}}),
      c("a rack in measured curves of an axle without one", fixed,
        "$S identify mech.yaml --curves m.csv --quiet", 1, "m.csv:3: rack_mm: the axle has no rack",
        {{"m.csv", "travel_mm_left,rack_mm,toe_deg_left\n0,0,0\n0,20,0.1\n"}}),
      c("a sweep table of a million and one rows", axle,
        "$S analyze mech.yaml --sweep m.csv --quiet", 1,
        "m.csv: sweep: 1000001 rows, more than the 1000000 positions a sweep may have",
        {{"m.csv", testing::DesignRows(1000001)}}),
      c("where a table's sweep stops", axle, "$S analyze mech.yaml --sweep m.csv --quiet", 3,
        "the left corner reached rows 1 to 2 of 3; at row 3 (travel_mm_left 150, "
        "travel_mm_right 150, rack_mm 0): Newton diverged",
        {{"m.csv", "travel_mm_left,travel_mm_right\n-10,-10\n0,0\n150,150\n"}}),
  };
}

class CliOptimizeAxleBadInputTest : public ::testing::TestWithParam<testing::Case> {};
TEST_P(CliOptimizeAxleBadInputTest, IsOneLineAndNothingWritten) { testing::Check(GetParam()); }
INSTANTIATE_TEST_SUITE_P(Table, CliOptimizeAxleBadInputTest, ::testing::ValuesIn(BadCases()));

}  // namespace
}  // namespace suspopt
