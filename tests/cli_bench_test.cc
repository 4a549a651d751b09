// End-to-end tests of `suspopt bench`.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_test_support.h"

namespace suspopt {
namespace {

using testing::RunCli;
using testing::Scratch;

TEST(CliBenchTest, HsStudyWritesTheReports) {
  const std::string dir = Scratch();
  const auto r =
      RunCli("bench --suite hs --solvers ipopt,nlopt-slsqp,nlopt-bobyqa --repeat 2 --out " + dir +
                 "/study",
             dir);
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  EXPECT_NE(r.stdout_text.find("| hs | ipopt | 12 | 12 | 0 | 0 |"), std::string::npos)
      << r.stdout_text;
  EXPECT_NE(r.stdout_text.find("| hs | nlopt-bobyqa | 1 |"), std::string::npos) << r.stdout_text;
  EXPECT_NE(r.stderr_text.find("[36/36]"), std::string::npos) << r.stderr_text;  // progress
  const nlohmann::json results =
      nlohmann::json::parse(testing::ReadFile(dir + "/study/results.json"));
  EXPECT_EQ(results["runs"].size(), 36u);
  for (const char* file : {"results.csv", "summary.md", "profile.svg", "profile.png"}) {
    EXPECT_TRUE(std::filesystem::exists(dir + "/study/" + file)) << file;
  }
}

// The whole suite: per-joint synthesis and the whole-mechanism problem on the same targets and
// envelopes. On the paper's case with SLSQP both are solved (inside the envelopes) and the whole
// mechanism comes closer to the targets (1.48 per-joint; measured 1.006 whole).
TEST(CliBenchTest, WholeSuiteComparesPerJointAndWholeMechanism) {
  const std::string dir = Scratch();
  const auto r = RunCli(
      "bench --suite whole --solvers nlopt-slsqp --filter paper --quiet --out " + dir + "/whole",
      dir);
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  const nlohmann::json results =
      nlohmann::json::parse(testing::ReadFile(dir + "/whole/results.json"));
  ASSERT_EQ(results["runs"].size(), 2u);
  double per_joint = 0.0, whole = 0.0;
  for (const auto& run : results["runs"]) {
    EXPECT_TRUE(run["solved"].get<bool>()) << run["problem"];
    EXPECT_LE(run["quality"]["envelope_violation_mm"].get<double>(), 1e-6) << run["problem"];
    const double d = run["quality"]["weighted_rms_deviation"];
    (run["problem"] == "paper-3link-rear/whole" ? whole : per_joint) = d;
  }
  EXPECT_NEAR(per_joint, 1.48, 0.01);
  EXPECT_LT(whole, 0.75 * per_joint);
  EXPECT_NE(r.stdout_text.find("| whole | nlopt-slsqp | 2 | 2 |"), std::string::npos)
      << r.stdout_text;
}

// Every run past a tiny time limit is killed: the study finishes and its status says so.
TEST(CliBenchTest, FailedRunsGiveAFailingStatus) {
  const std::string dir = Scratch();
  const auto r = RunCli(
      "bench --suite hs --solvers ipopt --time-limit 0.000001 --quiet --out " + dir + "/study",
      dir);
  EXPECT_EQ(r.exit_code, 5);
  EXPECT_NE(r.stderr_text.find("12 run(s) failed"), std::string::npos) << r.stderr_text;
  const std::string csv = testing::ReadFile(dir + "/study/results.csv");
  EXPECT_NE(csv.find(",timeout,"), std::string::npos);
}

TEST(CliBenchTest, BadOptions) {
  const std::string dir = Scratch();
  EXPECT_EQ(RunCli("bench --suite everything", dir).exit_code, 2);
  const auto unknown = RunCli("bench --suite hs --solvers simplex --quiet --out " + dir, dir);
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.stderr_text.find("unknown solver 'simplex'"), std::string::npos);
  const auto data = RunCli("bench --data /nonexistent --quiet --out " + dir, dir);
  EXPECT_EQ(data.exit_code, 1);
  EXPECT_NE(data.stderr_text.find("no NIST data"), std::string::npos);
}

}  // namespace
}  // namespace suspopt
