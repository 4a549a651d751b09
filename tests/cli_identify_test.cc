// End-to-end tests of `suspopt identify`.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "cli_case_table.h"
#include "cli_test_support.h"
#include "test_support.h"

namespace suspopt {
namespace {

using testing::Case;
using testing::RunCli;
using testing::Scratch;

const std::string kShifted =
    testing::ReadFile(testing::ExamplePath("identification/paper_3link_rear_shifted.yaml"));

// The README's identification: the shifted paper case fitted to the noisy curves with Huber's
// loss and compared with the true curves. The fit's table, the estimate and the written files.
TEST(CliIdentifyTest, FitsNoisyCurvesAndSaysHowWellEachJointIsKnown) {
  const std::string dir = Scratch();
  ASSERT_EQ(RunCli("analyze " + testing::ExamplePath("paper_3link_rear.yaml") + " --quiet --out " +
                       dir + "/truth.csv",
                   dir)
                .exit_code,
            0);
  const auto r =
      RunCli("identify " + testing::ExamplePath("identification/paper_3link_rear_shifted.yaml") +
                 " --curves " + testing::ExamplePath("identification/paper_3link_rear_noisy.csv") +
                 " --loss huber --loss-scale 0.2 --reference " + dir + "/truth.csv --report " +
                 dir + "/id.json --out " + dir + "/id.yaml --plot " + dir + "/fit.svg",
             dir);
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  EXPECT_NE(r.stdout_text.find("identified from"), std::string::npos) << r.stdout_text;
  EXPECT_NE(r.stdout_text.find("rank 11 of 11"), std::string::npos) << r.stdout_text;
  EXPECT_NE(r.stdout_text.find("ref_max"), std::string::npos) << r.stdout_text;
  // The run's lines: the least-squares stage, then the robust one.
  EXPECT_NE(r.stderr_text.find("suspopt identify: ceres from the design start (robust)"),
            std::string::npos)
      << r.stderr_text;
  const nlohmann::json report = nlohmann::json::parse(testing::ReadFile(dir + "/id.json"));
  EXPECT_EQ(report["loss"]["kind"], "huber");
  EXPECT_EQ(report["identification"]["rank"], 11);
  // Through the noise of the file (σ 0.05 mm, 0.01°, outliers of up to 40 σ), the fitted curves
  // come within a fraction of σ of the true ones (measured: 0.027 mm track, 0.0015° toe).
  EXPECT_LT(report["criteria"]["track"]["reference_max_abs_deviation"].get<double>(), 0.05);
  EXPECT_LT(report["criteria"]["toe"]["reference_max_abs_deviation"].get<double>(), 0.01);
  // The plot draws the measured curves as points, one series per criterion.
  const std::string script = testing::ReadFile(dir + "/fit.gp");
  EXPECT_NE(script.find("identification (ceres)"), std::string::npos);
  std::size_t points = 0;
  for (std::size_t at = script.find("with points"); at != std::string::npos;
       at = script.find("with points", at + 1)) {
    ++points;
  }
  EXPECT_EQ(points, 7u);  // the paper's four and the three steering criteria
  const auto again = RunCli("analyze " + dir + "/id.yaml --quiet", dir);
  EXPECT_EQ(again.exit_code, 0) << again.stderr_text;
  EXPECT_NE(testing::ReadFile(dir + "/id.yaml").find("identified by suspopt identify"),
            std::string::npos);
}

// Curves on the shifted case's grid (-80 to 80 mm, step 1): the header, then every row's travel
// and `value` in each further column.
std::string Curves(const std::string& header, const std::string& value) {
  std::string csv = header + "\n";
  const auto columns = std::count(header.begin(), header.end(), ',');
  for (int t = -80; t <= 80; ++t) {
    csv += std::to_string(t);
    for (int c = 0; c < columns; ++c) csv += "," + value;
    csv += "\n";
  }
  return csv;
}

Case Identify(const char* label, const std::string& options, int exit_code,
              const std::string& message, std::map<std::string, std::string> inputs = {}) {
  return {.label = label,
          .input = kShifted,
          .command = "$S identify mech.yaml --quiet " + options,
          .exit_code = exit_code,
          .message = message,
          .files = {},
          .other_inputs = std::move(inputs)};
}

class IdentifyInputTest : public ::testing::TestWithParam<Case> {};
TEST_P(IdentifyInputTest, IsRefusedWithOneLine) { testing::Check(GetParam()); }

INSTANTIATE_TEST_SUITE_P(
    Table, IdentifyInputTest,
    ::testing::Values(
        Identify("no curves", "", 2, "--curves is required"),
        Identify("curves off the grid", "--curves c.csv", 1,
                 "c.csv: 2 rows where the travel grid of paper-3link-rear-shifted (-80 to 80 mm, "
                 "step 1) has 161 positions",
                 {{"c.csv", "travel_mm,d_toe_deg\n0,0\n1,0\n"}}),
        Identify("a NaN curve", "--curves c.csv", 1, "c.csv:2: d_toe_deg: nan is not a finite",
                 {{"c.csv", Curves("travel_mm,d_toe_deg", "nan")}}),
        Identify("no criterion column", "--curves c.csv", 1, "c.csv",
                 {{"c.csv", Curves("travel_mm,iterations", "1")}}),
        Identify("the mechanism as curves", "--curves mech.yaml", 1, "mech.yaml:"),
        Identify("the result over the curves", "--curves c.csv --out c.csv", 2,
                 "output 'c.csv' is the input file",
                 {{"c.csv", Curves("travel_mm,d_toe_deg", "0")}}),
        Identify("a solver that is not a whole-mechanism one", "--curves c.csv --solver lls", 2,
                 "--solver: 'lls' is not one of", {{"c.csv", Curves("travel_mm,d_toe_deg", "0")}}),
        Identify("an iteration limit too short", "--curves c.csv --max-iterations 1", 4,
                 "suspopt identify: mech.yaml: the best design (ceres from the design start) did "
                 "not converge: iteration_limit",
                 {{"c.csv", Curves("travel_mm,d_toe_deg,d_camber_deg", "0.5")}})));

}  // namespace
}  // namespace suspopt
