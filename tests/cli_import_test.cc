// `suspopt import suspension-explorer` end to end: the written files are suspopt's own (analyze
// runs them, the axle's sweep table included), its notes go to stderr, and bad input is one line
// with nothing written.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "cli_case_table.h"
#include "cli_test_support.h"

namespace suspopt {
namespace {

using testing::RunCli;

std::string DataPath(const std::string& file) {
  return std::string(SUSPOPT_TEST_DATA_DIR) + "/suspension_explorer/" + file;
}

TEST(CliImportTest, AnAxleAndItsSweepAnalyzeAsWritten) {
  const std::string dir = testing::Scratch();
  const auto r =
      RunCli("import suspension-explorer " + DataPath("raised_pushrod_axle.yaml") + " --sweep " +
                 DataPath("axle_roll_sweep.yaml") + " --out " + dir + "/axle.yaml",
             dir);
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  EXPECT_NE(r.stdout_text.find("wrote " + dir + "/axle.yaml (an axle)"), std::string::npos);
  EXPECT_NE(r.stdout_text.find("wrote " + dir +
                               "/axle.sweep.csv (the sweep: 17 positions; "
                               "suspopt analyze " +
                               dir + "/axle.yaml --sweep " + dir + "/axle.sweep.csv)"),
            std::string::npos)
      << r.stdout_text;
  // The other axle's pitch pivot is left out, and said so.
  EXPECT_NE(r.stderr_text.find("suspopt import: note: vehicle_config.opposite_axle_axis_height"),
            std::string::npos)
      << r.stderr_text;
  const auto a =
      RunCli("analyze " + dir + "/axle.yaml --sweep " + dir + "/axle.sweep.csv --every 4", dir);
  ASSERT_EQ(a.exit_code, 0) << a.stderr_text;
  // The bar twists one way out to 40 mm of opposite travel and the other way back past 0.
  EXPECT_NE(a.stdout_text.find("arb_twist_deg"), std::string::npos);
  EXPECT_TRUE(testing::HasRow(a.stdout_text, {"40.000", "-40.000", "0.000"})) << a.stdout_text;
}

TEST(CliImportTest, AnExplicitRightCornerGoesToItsOwnFile) {
  const std::string dir = testing::Scratch();
  const auto r = RunCli("import suspension-explorer " + DataPath("explicit_axle.yaml") + " --out " +
                            dir + "/axle.yaml --brake-front 0.6 --drive-front 0 --quiet",
                        dir);
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  EXPECT_EQ(r.stdout_text, "");
  EXPECT_TRUE(std::filesystem::exists(dir + "/axle.right.yaml"));
  EXPECT_NE(testing::ReadFile(dir + "/axle.yaml").find("right: axle.right.yaml"),
            std::string::npos);
  const auto a = RunCli("analyze " + dir + "/axle.yaml --sweep roll --travel=-30:30:10", dir);
  EXPECT_EQ(a.exit_code, 0) << a.stderr_text;
}

TEST(CliImportTest, ACornerSweepBecomesItsTravel) {
  const std::string dir = testing::Scratch();
  ASSERT_EQ(
      RunCli("import suspension-explorer " + DataPath("macpherson_corner.yaml") + " --sweep " +
                 DataPath("corner_bump_sweep.yaml") + " --out " + dir + "/c.yaml --quiet",
             dir)
          .exit_code,
      0);
  const auto a = RunCli("analyze " + dir + "/c.yaml --every 20", dir);
  ASSERT_EQ(a.exit_code, 0) << a.stderr_text;
  EXPECT_TRUE(testing::HasRow(a.stdout_text, {"-40.00"})) << a.stdout_text;
  EXPECT_TRUE(testing::HasRow(a.stdout_text, {"60.00"})) << a.stdout_text;
}

std::vector<testing::Case> BadCases() {
  const std::string corner = testing::ReadFile(DataPath("double_wishbone_corner.yaml"));
  const auto c = [](const char* label, std::string input, std::string command, int exit_code,
                    std::string message) {
    return testing::Case{.label = label,
                         .input = std::move(input),
                         .command = std::move(command),
                         .exit_code = exit_code,
                         .message = std::move(message),
                         .files = {},
                         .other_inputs = {}};
  };
  const std::string run = "$S import suspension-explorer mech.yaml --out out.yaml";
  return {
      c("a missing file", "", run, 1, "mech.yaml: cannot open the suspension-explorer geometry"),
      c("a multi-link",
        testing::Replaced(testing::ReadFile(DataPath("raised_pushrod_axle.yaml")),
                          "type: double_wishbone", "type: multi_link"),
        run, 1, "type: 'multi_link' is not imported"),
      c("a rocker point on its axis",
        testing::Replaced(testing::ReadFile(DataPath("raised_pushrod_axle.yaml")),
                          "pushrod_inboard: {x: 0, y: 400, z: 647}",
                          "pushrod_inboard: {x: 0, y: 330, z: 617}"),
        run, 1, "mech.yaml: as a suspopt mechanism: rockers"),
      c("the output over the input", corner,
        "$S import suspension-explorer mech.yaml --out mech.yaml", 2, "mech.yaml"),
      c("a brake split beyond 1", corner, run + " --brake-front 1.5", 2, "--brake-front"),
      c("a brake split in hexadecimal", corner, run + " --brake-front 0x1", 2,
        "--brake-front: expected a finite number, got '0x1'"),
      c("no tool named", corner, "$S import mech.yaml --out out.yaml", 2, "suspopt: "),
  };
}

class CliImportBadInputTest : public ::testing::TestWithParam<testing::Case> {};
TEST_P(CliImportBadInputTest, IsOneLineAndNothingWritten) { testing::Check(GetParam()); }
INSTANTIATE_TEST_SUITE_P(Table, CliImportBadInputTest, ::testing::ValuesIn(BadCases()));

}  // namespace
}  // namespace suspopt
