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
  };
}

class CliOptimizeAxleBadInputTest : public ::testing::TestWithParam<testing::Case> {};
TEST_P(CliOptimizeAxleBadInputTest, IsOneLineAndNothingWritten) { testing::Check(GetParam()); }
INSTANTIATE_TEST_SUITE_P(Table, CliOptimizeAxleBadInputTest, ::testing::ValuesIn(BadCases()));

}  // namespace
}  // namespace suspopt
