#include "benchmarks/data_profile.h"

#include <gtest/gtest.h>

#include <cmath>

namespace suspopt::bench {
namespace {

RunRecord MakeRun(const std::string& problem, const std::string& solver, int n, double f0,
                  std::vector<HistoryPoint> history) {
  RunRecord r;
  r.suite = "test";
  r.problem = problem;
  r.start = "x0";
  r.solver = solver;
  r.status = "converged";
  r.parameters = n;
  r.initial_cost = f0;
  r.history = std::move(history);
  return r;
}

// Two problems, two solvers, by hand. p1 (n = 1, f0 = 100): a reaches 10 at evaluation 4 and 0
// at 10; b reaches 1 at evaluation 2. f_L = 0. τ = 0.1 asks f ≤ 10: a at 4 (κ = 4/2 = 2), b at 2
// (κ = 1). τ = 1e-3 asks f ≤ 0.1: a at 10 (κ = 5), b never. p2 (n = 3, f0 = 8): only a ran
// (b does not apply) and reached f_L = 0 at evaluation 8: κ = 2 for every τ; b infinity.
TEST(DataProfileTest, ValuesByHand) {
  const std::vector<RunRecord> runs = {
      MakeRun("p1", "a", 1, 100.0, {{1, 100.0}, {4, 10.0}, {10, 0.0}}),
      MakeRun("p1", "b", 1, 100.0, {{1, 100.0}, {2, 1.0}}),
      MakeRun("p2", "a", 3, 8.0, {{1, 8.0}, {8, 0.0}}),
  };
  const std::vector<DataProfileCurve> curves =
      DataProfiles(runs, ProfileCost::kSimplexGradients, {1e-1, 1e-3});
  ASSERT_EQ(curves.size(), 4u);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(curves[0].solver, "a");
  EXPECT_EQ(curves[0].tau, 1e-1);
  EXPECT_EQ(curves[0].costs, (std::vector<double>{2.0, 2.0}));
  EXPECT_EQ(curves[1].solver, "b");
  EXPECT_EQ(curves[1].costs, (std::vector<double>{1.0, inf}));
  EXPECT_EQ(curves[2].costs, (std::vector<double>{2.0, 5.0}));
  EXPECT_EQ(curves[3].costs, (std::vector<double>{inf, inf}));
}

// A case where no solver improved on the start has no test to pass: it is left out; runs
// without a history give no profile at all.
TEST(DataProfileTest, VoidCasesAndMissingHistories) {
  const std::vector<RunRecord> flat = {MakeRun("p1", "a", 2, 5.0, {{1, 5.0}}),
                                       MakeRun("p2", "a", 2, 5.0, {{1, 5.0}, {3, 1.0}})};
  const std::vector<DataProfileCurve> curves =
      DataProfiles(flat, ProfileCost::kSimplexGradients, {1e-1});
  ASSERT_EQ(curves.size(), 1u);
  EXPECT_EQ(curves[0].costs, (std::vector<double>{1.0}));
  EXPECT_TRUE(DataProfiles({MakeRun("p1", "a", 2, 5.0, {})}, ProfileCost::kEvaluations).empty());
}

// A derivative-based solver g against a derivative-free d, where every evaluation of g came with a
// gradient. p1 (n = 2): d reaches f_L = 0 after 12 evaluations, g after 3 evaluations and 3
// gradients. p2 (n = 5): d after 30 evaluations, g after 4 evaluations and 6 Jacobians. In
// evaluations alone g wins both (3 and 4 against 12 and 30); in simplex gradients, a gradient
// costing n evaluations, g wins p1 ((3 + 2·3)/3 = 3 against 12/3 = 4) and d wins p2 (30/6 = 5
// against (4 + 5·6)/6 = 34/6).
TEST(DataProfileTest, SimplexGradientsChargeTheDerivatives) {
  const auto point = [](int evaluations, double cost, int derivatives) {
    return HistoryPoint{
        .evaluation = evaluations, .best_cost = cost, .derivative_evaluations = derivatives};
  };
  const std::vector<RunRecord> runs = {
      MakeRun("p1", "d", 2, 100.0, {point(1, 100.0, 0), point(12, 0.0, 0)}),
      MakeRun("p1", "g", 2, 100.0, {point(1, 100.0, 1), point(3, 0.0, 3)}),
      MakeRun("p2", "d", 5, 10.0, {point(1, 10.0, 0), point(30, 0.0, 0)}),
      MakeRun("p2", "g", 5, 10.0, {point(1, 10.0, 1), point(4, 0.0, 6)}),
  };
  const std::vector<DataProfileCurve> simplex =
      DataProfiles(runs, ProfileCost::kSimplexGradients, {1e-3});
  ASSERT_EQ(simplex.size(), 2u);
  EXPECT_EQ(simplex[0].solver, "d");
  EXPECT_EQ(simplex[0].costs, (std::vector<double>{4.0, 5.0}));
  ASSERT_EQ(simplex[1].costs.size(), 2u);
  EXPECT_DOUBLE_EQ(simplex[1].costs[0], 3.0);
  EXPECT_DOUBLE_EQ(simplex[1].costs[1], 34.0 / 6.0);
  const std::vector<DataProfileCurve> plain = DataProfiles(runs, ProfileCost::kEvaluations, {1e-3});
  EXPECT_EQ(plain[0].costs, (std::vector<double>{12.0, 30.0}));
  EXPECT_EQ(plain[1].costs, (std::vector<double>{3.0, 4.0}));
}

}  // namespace
}  // namespace suspopt::bench
