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
  const auto r = RunCli(
      "bench --suite hs --filter HS1 --solvers ipopt,nlopt-slsqp,nlopt-bobyqa --repeat 2 "
      "--out " +
          dir + "/study",
      dir);
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  // Ipopt with the exact Hessian stops short on HS13 and HS16 (tests/hs_problems_test.cc).
  EXPECT_TRUE(testing::HasRow(r.stdout_text, {"hs", "ipopt", "9", "7", "0", "0"})) << r.stdout_text;
  EXPECT_TRUE(testing::HasRow(r.stdout_text, {"hs", "nlopt-bobyqa", "1"})) << r.stdout_text;
  // A terminal gets no Markdown escapes; summary.md gets a Markdown table.
  EXPECT_EQ(r.stdout_text.find("\\|"), std::string::npos) << r.stdout_text;
  EXPECT_NE(testing::ReadFile(dir + "/study/summary.md").find("| hs | ipopt | 9 | 7 | 0 | 0 |"),
            std::string::npos);
  EXPECT_NE(r.stderr_text.find("[27/27]"), std::string::npos) << r.stderr_text;  // progress
  const nlohmann::json results =
      nlohmann::json::parse(testing::ReadFile(dir + "/study/results.json"));
  EXPECT_EQ(results["runs"].size(), 27u);  // HS1, HS10-16, HS18 × 3
  for (const char* file :
       {"results.csv", "summary.md", "profile-hs.svg", "profile-hs.png", "profile-hs.csv",
        "data-profile-hs.svg", "data-profile-hs.png", "data-profile-hs.csv"}) {
    EXPECT_TRUE(std::filesystem::exists(dir + "/study/" + file)) << file;
  }
  // Provenance: enough to reproduce the study or compare it later.
  const nlohmann::json& p = results["provenance"];
  EXPECT_EQ(p["suspopt"]["version"], "0.1.0");
  EXPECT_FALSE(p["suspopt"]["commit"].get<std::string>().empty());
  for (const char* library : {"ceres", "ipopt", "nlopt", "eigen"}) {
    EXPECT_TRUE(p["libraries"][library].is_string()) << library;
  }
  EXPECT_EQ(p["libraries"]["ipopt"], "3.11.9");
  EXPECT_GE(p["machine"]["cores"].get<int>(), 1);
  EXPECT_EQ(p["date"].get<std::string>().size(), 20u);  // 2026-12-15T07:00:00Z
  EXPECT_EQ(p["command_line"][1], "bench");
  EXPECT_EQ(p["solvers"]["ipopt"]["hessian"].get<std::string>().substr(0, 5), "exact");
  // Every run carries its counts and, with a history, what the data profiles need.
  for (const auto& run : results["runs"]) {
    if (run["status"] == "unsupported") continue;
    EXPECT_GT(run["evaluations"].get<int>(), 0) << run["problem"] << " " << run["solver"];
    EXPECT_GT(run["parameters"].get<int>(), 0);
    EXPECT_TRUE(run["initial_cost"].is_number());
  }
  const std::string data_profile = testing::ReadFile(dir + "/study/data-profile-hs.csv");
  EXPECT_EQ(data_profile.rfind("panel,solver,kappa,fraction\n", 0), 0u) << data_profile;
  EXPECT_NE(data_profile.find("\ntau = 1e-05,ipopt,"), std::string::npos) << data_profile;
}

// bench --list: every case with its metadata, nothing run.
TEST(CliBenchTest, ListShowsTheCasesAndTheirMetadata) {
  const std::string dir = Scratch();
  const auto r = RunCli("bench --list --suite hs,nist", dir);
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  EXPECT_TRUE(
      testing::HasRow(r.stdout_text, {"hs", "HS71", "x0", "4", "0", "2", "box", "f* = 17.0140173",
                                      "Hock & Schittkowski (1981), problem 71"}))
      << r.stdout_text;
  EXPECT_TRUE(testing::HasRow(r.stdout_text, {"nist", "Misra1a", "1", "2", "14", "0", "none"}))
      << r.stdout_text;
  EXPECT_NE(r.stdout_text.find("96 cases"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir + "/bench-results"));
}

// Two runs of the same study compare equal in quality; with an iteration limit of 2 the study
// loses solved problems and compare says which, with exit status 6.
TEST(CliBenchTest, CompareReportsNoChangeBetweenEqualStudiesAndTheLossesOfAWorseOne) {
  const std::string dir = Scratch();
  // HS7, HS71 and HS76: enough for a loss, light enough for the sanitizer tree.
  const std::string study =
      "bench --suite hs --filter HS7 --solvers ipopt,nlopt-slsqp --quiet --out " + dir;
  ASSERT_EQ(RunCli(study + "/a", dir).exit_code, 0);
  ASSERT_EQ(RunCli(study + "/b", dir).exit_code, 0);
  ASSERT_EQ(RunCli(study + "/limited --max-iterations 2", dir).exit_code, 0);
  const auto same = RunCli("bench compare " + dir + "/a " + dir + "/b --quality-only", dir);
  EXPECT_EQ(same.exit_code, 0) << same.stdout_text << same.stderr_text;
  EXPECT_NE(same.stdout_text.find("6 runs compared, 0 changes, 0 losses"), std::string::npos)
      << same.stdout_text;
  const auto worse = RunCli("bench compare " + dir + "/a " + dir + "/limited", dir);
  EXPECT_EQ(worse.exit_code, 6) << worse.stdout_text << worse.stderr_text;
  EXPECT_NE(worse.stdout_text.find("lost: hs/HS71/x0 ipopt: converged -> iteration_limit"),
            std::string::npos)
      << worse.stdout_text;
  EXPECT_NE(worse.stderr_text.find("loss(es) of solved problems or of quality"), std::string::npos);
  // A study that leaves a solver out asked another question: reported as such, not as losses.
  ASSERT_EQ(
      RunCli("bench --suite hs --filter HS7 --solvers ipopt --quiet --out " + dir + "/one", dir)
          .exit_code,
      0);
  const auto fewer = RunCli("bench compare " + dir + "/a " + dir + "/one", dir);
  EXPECT_EQ(fewer.exit_code, 0) << fewer.stdout_text << fewer.stderr_text;
  EXPECT_NE(fewer.stdout_text.find("removed solver: nlopt-slsqp: 3 runs\n"), std::string::npos)
      << fewer.stdout_text;
  EXPECT_NE(fewer.stdout_text.find("time noise: median spread of a run's samples x1 before"),
            std::string::npos)
      << fewer.stdout_text;
  EXPECT_NE(fewer.stdout_text.find("3 runs compared"), std::string::npos) << fewer.stdout_text;
}

// --seed reaches the stochastic solvers and the provenance: the same seed repeats a run exactly,
// another seed gives another one.
TEST(CliBenchTest, SeedReachesTheStochasticSolvers) {
  const std::string dir = Scratch();
  const auto study = [&](const std::string& out, const std::string& seed) {
    const auto r = RunCli(
        "bench --suite hs --filter HS71 --solvers nlopt-isres --max-evaluations "
        "3000 --quiet --out " +
            dir + "/" + out + seed,
        dir);
    EXPECT_EQ(r.exit_code, 0) << r.stderr_text;
    return nlohmann::json::parse(testing::ReadFile(dir + "/" + out + "/results.json"));
  };
  const nlohmann::json a = study("a", " --seed 7"), b = study("b", " --seed 7"),
                       c = study("c", " --seed 8");
  EXPECT_EQ(a["provenance"]["solvers"]["nlopt-isres"]["seed"], 7);
  EXPECT_EQ(c["provenance"]["solvers"]["nlopt-isres"]["seed"], 8);
  const auto f_error = [](const nlohmann::json& s) {
    return s["runs"][0]["quality"]["f_error"].get<double>();
  };
  EXPECT_EQ(f_error(a), f_error(b));
  EXPECT_NE(f_error(a), f_error(c));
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
  EXPECT_TRUE(testing::HasRow(r.stdout_text, {"whole", "nlopt-slsqp", "2", "2"})) << r.stdout_text;
}

// Every run past a tiny time limit is killed: the study finishes and its status says so.
TEST(CliBenchTest, FailedRunsGiveAFailingStatus) {
  const std::string dir = Scratch();
  const auto r = RunCli(
      "bench --suite hs --solvers ipopt --time-limit 0.000001 --quiet --out " + dir + "/study",
      dir);
  EXPECT_EQ(r.exit_code, 5);
  EXPECT_NE(r.stderr_text.find("42 run(s) failed"), std::string::npos) << r.stderr_text;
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

// Bad input to a study or a comparison: one clear line, exit 2.
TEST(CliBenchTest, BadStudyInputIsOneLineAndExitTwo) {
  const std::string dir = Scratch();
  ASSERT_EQ(
      RunCli("bench --suite hs --filter HS7 --solvers ipopt --quiet --out " + dir + "/hs", dir)
          .exit_code,
      0);
  ASSERT_EQ(
      RunCli("bench --suite hs,nist --filter HS71 --solvers ipopt --quiet --out " + dir + "/mixed",
             dir)
          .exit_code,
      0);
  ASSERT_EQ(
      RunCli("bench --suite nist --filter Misra1a --solvers ceres --quiet --out " + dir + "/nist",
             dir)
          .exit_code,
      0);
  std::filesystem::create_directories(dir + "/empty");
  std::filesystem::create_directories(dir + "/notastudy");
  testing::WriteFile(dir + "/notastudy/results.json", "{\"rows\": []}");
  struct Case {
    std::string args, message;
  };
  for (const Case& c : std::vector<Case>{
           {"bench --suite hs --solvers ipopt-newton --out " + dir + "/x",
            "unknown solver 'ipopt-newton'"},
           {"bench --suite hs --max-evaluations 0 --out " + dir + "/x", "--max-evaluations"},
           {"bench compare " + dir + "/empty " + dir + "/hs",
            dir + "/empty is not a benchmark study: it has no results.json"},
           {"bench compare " + dir + "/hs " + dir + "/notastudy",
            "notastudy/results.json: not a benchmark study's results: no \"runs\" list"},
           {"bench compare " + dir + "/hs " + dir + "/nist",
            "the studies cover different suites: hs in " + dir + "/hs, nist in " + dir + "/nist"},
       }) {
    const auto r = RunCli(c.args, dir);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.stderr_text;
    EXPECT_NE(r.stderr_text.find(c.message), std::string::npos) << c.args << "\n" << r.stderr_text;
    EXPECT_EQ(std::count(r.stderr_text.begin(), r.stderr_text.end(), '\n'), 1) << c.args << "\n"
                                                                               << r.stderr_text;
  }
}

}  // namespace
}  // namespace suspopt
