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
  r.time_median_s = time;
  return r;
}

Study Of(std::vector<RunRecord> runs) { return {"dir", {}, std::move(runs)}; }

TEST(BenchCompareTest, FindsEachKindOfChange) {
  const Study before = Of({
      MakeRun("nist", "same", true, {{"lre", 9.0}}, 1.0),
      MakeRun("nist", "lost", true, {{"lre", 9.0}}, 1.0),
      MakeRun("nist", "gained", false, {{"lre", 1.0}}, 1.0),
      MakeRun("nist", "worse", true, {{"lre", 9.0}}, 1.0),
      MakeRun("nist", "noise", true, {{"lre", 9.0}}, 1.0),
      MakeRun("nist", "slower", true, {{"lre", 9.0}}, 1.0),
      MakeRun("nist", "tiny", true, {{"lre", 9.0}}, 0.001),
      MakeRun("nist", "gone", true, {{"lre", 9.0}}, 1.0),
  });
  const Study after = Of({
      MakeRun("nist", "same", true, {{"lre", 9.0}}, 1.2),
      MakeRun("nist", "lost", false, {{"lre", 9.0}}, 1.0),
      MakeRun("nist", "gained", true, {{"lre", 9.0}}, 1.0),
      MakeRun("nist", "worse", true, {{"lre", 7.0}}, 1.0),
      MakeRun("nist", "noise", true, {{"lre", 8.7}}, 1.0),
      MakeRun("nist", "slower", true, {{"lre", 9.0}}, 2.0),
      MakeRun("nist", "tiny", true, {{"lre", 9.0}}, 0.009),  // below the 10 ms floor: noise
      MakeRun("nist", "new", true, {{"lre", 9.0}}, 1.0),
  });
  const Comparison c = CompareStudies(before, after);
  std::map<std::string, std::vector<ChangeKind>> by_problem;
  for (const Change& change : c.changes) by_problem[change.id].push_back(change.kind);
  using K = ChangeKind;
  EXPECT_EQ(by_problem["nist/lost/1 s"], (std::vector<K>{K::kLostSolved}));
  EXPECT_EQ(by_problem["nist/gained/1 s"], (std::vector<K>{K::kGainedSolved, K::kBetterQuality}));
  EXPECT_EQ(by_problem["nist/worse/1 s"], (std::vector<K>{K::kWorseQuality}));
  EXPECT_EQ(by_problem["nist/slower/1 s"], (std::vector<K>{K::kSlower}));
  EXPECT_EQ(by_problem["nist/new/1 s"], (std::vector<K>{K::kAdded}));
  EXPECT_EQ(by_problem["nist/gone/1 s"], (std::vector<K>{K::kMissing}));
  EXPECT_EQ(by_problem.count("nist/same/1 s"), 0u);
  EXPECT_EQ(by_problem.count("nist/noise/1 s"), 0u);
  EXPECT_EQ(by_problem.count("nist/tiny/1 s"), 0u);
  EXPECT_EQ(c.compared, 7);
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

TEST(BenchCompareTest, DifferentSuitesAreRefused) {
  EXPECT_THROW(CompareStudies(Of({MakeRun("nist", "p", true, {}, 0.0)}),
                              Of({MakeRun("hs", "p", true, {}, 0.0)})),
               UsageError);
}

}  // namespace
}  // namespace suspopt::bench
