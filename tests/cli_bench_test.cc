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
