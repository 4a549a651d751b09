#include "benchmarks/bench_compare.h"

#include <gtest/gtest.h>

#include "core/common/error.h"

namespace suspopt::bench {
namespace {

RunRecord MakeRun(const std::string& suite, const std::string& problem, bool solved,
                  nlohmann::json quality, double time) {
  RunRecord r;
  r.suite = suite;
  r.problem = problem;
  r.start = "1";
  r.solver = "s";
  r.status = solved ? "converged" : "iteration_limit";
  r.solved = solved;
  r.quality = std::move(quality);
  r.time_median_s = r.time_min_s = r.time_max_s = time;  // a single sample
  return r;
}

RunRecord Timed(const std::string& problem, const std::string& solver, double min, double median,
                double max) {
  RunRecord r = MakeRun("hs", problem, true, {{"f_error", 0.0}}, median);
  r.solver = solver;
  r.time_min_s = min;
  r.time_max_s = max;
  return r;
}

std::map<std::string, std::vector<ChangeKind>> ByRun(const Comparison& c) {
  std::map<std::string, std::vector<ChangeKind>> by_id;
  for (const Change& change : c.changes) by_id[change.id].push_back(change.kind);
  return by_id;
}

Study Of(std::vector<RunRecord> runs) { return {"dir", {}, std::move(runs)}; }

TEST(BenchCompareTest, FindsEachKindOfChange) {
  Study before = Of({
      MakeRun("nist", "same", true, {{"lre", 9.0}}, 1.0),
      MakeRun("nist", "lost", true, {{"lre", 9.0}}, 1.0),
      MakeRun("nist", "gained", false, {{"lre", 1.0}}, 1.0),
      MakeRun("nist", "worse", true, {{"lre", 9.0}}, 1.0),
      MakeRun("nist", "noise", true, {{"lre", 9.0}}, 1.0),
      MakeRun("nist", "slower", true, {{"lre", 9.0}}, 1.0),
      MakeRun("nist", "tiny", true, {{"lre", 9.0}}, 0.001),
      MakeRun("nist", "gone", true, {{"lre", 9.0}}, 1.0),
      MakeRun("nist", "started", true, {{"lre", 9.0}}, 1.0),
  });
  Study after = Of({
      MakeRun("nist", "same", true, {{"lre", 9.0}}, 1.2),
      MakeRun("nist", "lost", false, {{"lre", 9.0}}, 1.0),
      MakeRun("nist", "gained", true, {{"lre", 9.0}}, 1.0),
      MakeRun("nist", "worse", true, {{"lre", 7.0}}, 1.0),
      MakeRun("nist", "noise", true, {{"lre", 8.7}}, 1.0),
      MakeRun("nist", "slower", true, {{"lre", 9.0}}, 2.0),
      MakeRun("nist", "tiny", true, {{"lre", 9.0}}, 0.009),  // below the 10 ms floor: noise
      MakeRun("nist", "new", true, {{"lre", 9.0}}, 1.0),
      MakeRun("nist", "started", true, {{"lre", 9.0}}, 1.0),
  });
  // Runs of problems that both studies have, from other starts.
  before.runs.push_back(MakeRun("nist", "started", true, {{"lre", 9.0}}, 1.0));
  before.runs.back().start = "2";
  after.runs.push_back(MakeRun("nist", "started", true, {{"lre", 9.0}}, 1.0));
  after.runs.back().start = "3";
  const Comparison c = CompareStudies(before, after);
  std::map<std::string, std::vector<ChangeKind>> by_problem;
  for (const Change& change : c.changes) by_problem[change.id].push_back(change.kind);
  using K = ChangeKind;
  EXPECT_EQ(by_problem["nist/lost/1 s"], (std::vector<K>{K::kLostSolved}));
  EXPECT_EQ(by_problem["nist/gained/1 s"], (std::vector<K>{K::kGainedSolved, K::kBetterQuality}));
  EXPECT_EQ(by_problem["nist/worse/1 s"], (std::vector<K>{K::kWorseQuality}));
  EXPECT_EQ(by_problem["nist/slower/1 s"], (std::vector<K>{K::kSlower}));
  EXPECT_EQ(by_problem["nist/started/3 s"], (std::vector<K>{K::kAdded}));
  EXPECT_EQ(by_problem["nist/started/2 s"], (std::vector<K>{K::kMissing}));
  // Problems only one study has: one change each, no loss.
  EXPECT_EQ(by_problem["nist/new"], (std::vector<K>{K::kProblemAdded}));
  EXPECT_EQ(by_problem["nist/gone"], (std::vector<K>{K::kProblemRemoved}));
  EXPECT_EQ(by_problem.count("nist/same/1 s"), 0u);
  EXPECT_EQ(by_problem.count("nist/noise/1 s"), 0u);
  EXPECT_EQ(by_problem.count("nist/tiny/1 s"), 0u);
  EXPECT_EQ(c.compared, 8);
  EXPECT_EQ(c.losses, 3);  // lost, worse, missing
}

TEST(BenchCompareTest, QualityThresholdsPerSuite) {
  const auto verdict = [](const std::string& suite, nlohmann::json a, nlohmann::json b) {
    const Comparison c = CompareStudies(Of({MakeRun(suite, "p", true, a, 0.0)}),
                                        Of({MakeRun(suite, "p", true, b, 0.0)}));
    return c.changes.empty() ? std::string("same") : ToString(c.changes[0].kind);
  };
  EXPECT_EQ(verdict("hs", {{"f_error", 1e-12}}, {{"f_error", 5e-10}}), "same");  // under 1e-9
  EXPECT_EQ(verdict("hs", {{"f_error", 1e-8}}, {{"f_error", 5e-8}}), "same");    // under 10×
  EXPECT_EQ(verdict("hs", {{"f_error", 1e-8}}, {{"f_error", 2e-7}}), "worse");
  EXPECT_EQ(verdict("hs", {{"f_error", 0.0}, {"constraint_violation", 0.0}},
                    {{"f_error", 0.0}, {"constraint_violation", 1e-3}}),
            "worse");
  EXPECT_EQ(verdict("hs", {{"f_error", 1e-3}}, {{"f_error", nullptr}}), "worse");
  EXPECT_EQ(
      verdict("whole", {{"weighted_rms_deviation", 1.0}}, {{"weighted_rms_deviation", 1.0005}}),
      "same");
  EXPECT_EQ(verdict("whole", {{"weighted_rms_deviation", 1.0}}, {{"weighted_rms_deviation", 1.01}}),
            "worse");
  EXPECT_EQ(verdict("suspension", {{"max_deviation", 0.5}}, {{"max_deviation", 0.2}}), "better");
}

// A median ratio is a change only when the runs' ranges of samples are apart: the x3.65 seen
// between two runs of one build had overlapping ranges.
TEST(BenchCompareTest, TimeChangesOutsideTheSpreadOnly) {
  const Study before = Of({
      Timed("overlap", "s", 0.010, 0.012, 0.060),
      Timed("apart", "s", 0.020, 0.021, 0.022),
      Timed("quicker", "s", 0.100, 0.110, 0.120),
      Timed("steady", "s", 0.050, 0.050, 0.050),
  });
  const Study after = Of({
      Timed("overlap", "s", 0.030, 0.0438, 0.070),  // x3.65, inside the spread
      Timed("apart", "s", 0.041, 0.042, 0.050),     // x2, apart
      Timed("quicker", "s", 0.040, 0.045, 0.050),
      Timed("steady", "s", 0.050, 0.051, 0.052),
  });
  const Comparison c = CompareStudies(before, after);
  const auto by_run = ByRun(c);
  using K = ChangeKind;
  EXPECT_EQ(by_run.count("hs/overlap/1 s"), 0u);
  EXPECT_EQ(by_run.at("hs/apart/1 s"), (std::vector<K>{K::kSlower}));
  EXPECT_EQ(by_run.at("hs/quicker/1 s"), (std::vector<K>{K::kFaster}));
  EXPECT_EQ(c.changes.size(), 2u);
  EXPECT_EQ(c.noise.within_spread, 1);
  // Spreads before 6, 1.1, 1.2, 1 and after 2.33, 1.22, 1.25, 1.04: the upper medians.
  EXPECT_NEAR(c.noise.spread_before, 1.2, 1e-12);
  EXPECT_NEAR(c.noise.spread_after, 1.25, 1e-12);
  const std::string report = ComparisonReport(c, true);
  EXPECT_NE(report.find("time noise: median spread of a run's samples x1.2 before, x1.25 after; "
                        "1 median ratio past the threshold within the runs' ranges"),
            std::string::npos)
      << report;
  EXPECT_EQ(ComparisonReport(c, false).find("time noise"), std::string::npos);
}

// A study that drops a solver or a problem asked another question: one change for each, no loss.
// A run missing while its solver and problem remain is still a loss.
TEST(BenchCompareTest, RemovedAndAddedSolversAndProblemsAreNotLosses) {
  const Study before = Of({
      Timed("p1", "s", 1, 1, 1),
      Timed("p1", "t", 1, 1, 1),
      Timed("p2", "s", 1, 1, 1),
      Timed("p2", "t", 1, 1, 1),
      Timed("p3", "s", 1, 1, 1),
      Timed("p4", "s", 1, 1, 1),
  });
  const Study after = Of({
      Timed("p1", "s", 1, 1, 1),
      Timed("p2", "s", 1, 1, 1),
      Timed("p4", "u", 1, 1, 1),
      Timed("p5", "s", 1, 1, 1),
  });
  const Comparison c = CompareStudies(before, after);
  const auto by_run = ByRun(c);
  using K = ChangeKind;
  EXPECT_EQ(by_run.at("t"), (std::vector<K>{K::kSolverRemoved}));
  EXPECT_EQ(by_run.at("u"), (std::vector<K>{K::kSolverAdded}));
  EXPECT_EQ(by_run.at("hs/p3"), (std::vector<K>{K::kProblemRemoved}));
  EXPECT_EQ(by_run.at("hs/p5"), (std::vector<K>{K::kProblemAdded}));
  EXPECT_EQ(by_run.at("hs/p4/1 s"), (std::vector<K>{K::kMissing}));  // p4 and s remain
  EXPECT_EQ(c.changes.size(), 5u);
  EXPECT_EQ(c.losses, 1);
  const std::string report = ComparisonReport(c, false);
  EXPECT_NE(report.find("removed solver: t: 2 runs\n"), std::string::npos) << report;
  EXPECT_NE(report.find("removed problem: hs/p3: 1 run\n"), std::string::npos) << report;
}

TEST(BenchCompareTest, DifferentSuitesAreRefused) {
  EXPECT_THROW(CompareStudies(Of({MakeRun("nist", "p", true, {}, 0.0)}),
                              Of({MakeRun("hs", "p", true, {}, 0.0)})),
               UsageError);
}

}  // namespace
}  // namespace suspopt::bench
