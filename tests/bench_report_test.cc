#include "benchmarks/bench_report.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace suspopt::bench {
namespace {

RunRecord MakeRun(const std::string& problem, const std::string& solver, bool solved, double time) {
  RunRecord r;
  r.suite = "hs";
  r.problem = problem;
  r.start = "x0";
  r.solver = solver;
  r.status = solved ? "converged" : "iteration_limit";
  r.solved = solved;
  r.quality = {{"f_error", solved ? 1e-9 : 1e-2}, {"constraint_violation", 0.0}};
  r.time_median_s = r.time_min_s = r.time_max_s = time;
  return r;
}

// Two problems: a solves both (1 s, 4 s), b solves the first in 2 s and fails the second.
TEST(BenchReportTest, PerformanceProfileRatios) {
  const std::vector<RunRecord> runs = {MakeRun("p1", "a", true, 1.0), MakeRun("p1", "b", true, 2.0),
                                       MakeRun("p2", "a", true, 4.0),
                                       MakeRun("p2", "b", false, 1.0)};
  const std::vector<ProfileCurve> curves = PerformanceProfile(runs);
  ASSERT_EQ(curves.size(), 2u);
  EXPECT_EQ(curves[0].solver, "a");
  EXPECT_EQ(curves[0].ratios, (std::vector<double>{1.0, 1.0}));
  EXPECT_EQ(curves[1].ratios[0], 2.0);
  EXPECT_TRUE(std::isinf(curves[1].ratios[1]));
}

// A solver that does not apply to a suite is left out of its profile instead of failing it.
TEST(BenchReportTest, ASolverOnlyCountsOnTheSuitesItAppliesTo) {
  RunRecord unsupported = MakeRun("p1", "c", false, 0.0);
  unsupported.status = "unsupported";
  const std::vector<RunRecord> runs = {MakeRun("p1", "a", true, 1.0), unsupported};
  const std::vector<ProfileCurve> curves = PerformanceProfile(runs);
  ASSERT_EQ(curves.size(), 1u);
  EXPECT_EQ(curves[0].solver, "a");
}

TEST(BenchReportTest, WritesAllReports) {
  const std::string dir = ::testing::TempDir() + "/suspopt_bench_report";
  std::filesystem::remove_all(dir);
  const std::vector<RunRecord> runs = {MakeRun("p1", "a", true, 1.0),
                                       MakeRun("p1", "b", false, 2.0)};
  WriteReports(runs, 3.0, {{"date", "2026-12-15T00:00:00Z"}}, dir);
  for (const char* file : {"results.json", "results.csv", "summary.md", "profile-hs.svg",
                           "profile-hs.png", "profile-hs.csv"}) {
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + file)) << file;
  }
  std::ifstream json_file(dir + "/results.json");
  const nlohmann::json results = nlohmann::json::parse(json_file);
  ASSERT_EQ(results["runs"].size(), 2u);
  EXPECT_EQ(results["provenance"]["date"], "2026-12-15T00:00:00Z");
  const auto& first = results["runs"][0];
  for (const char* key : {"suite", "problem", "start", "solver", "options", "status", "solved",
                          "cost", "quality", "iterations", "evaluations", "time_s"}) {
    EXPECT_TRUE(first.contains(key)) << key;
  }
  EXPECT_EQ(first["time_s"]["median"], 1.0);
  std::ostringstream summary;
  summary << std::ifstream(dir + "/summary.md").rdbuf();
  EXPECT_NE(summary.str().find("| hs | a | 1 | 1 | 0 | 0 |"), std::string::npos) << summary.str();
  EXPECT_NE(summary.str().find("| hs | b | 1 | 0 | 0 | 0 |"), std::string::npos);
}

}  // namespace
}  // namespace suspopt::bench
