#include "core/opt/counting_problem.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "test_problems.h"

namespace suspopt {
namespace {

TEST(CountingProblemTest, CountsForwardsAndTurnsNonFiniteOutputsIntoFailures) {
  const testing::RosenbrockProblem rosenbrock;
  const CountingProblem counted(rosenbrock, Eigen::Vector2d(0.5, 0.5), {});
  EXPECT_EQ(counted.start(), Eigen::Vector2d(0.5, 0.5));
  double r[2], j[4], f, g[2];
  const double x[2] = {2.0, 3.0};
  ASSERT_TRUE(counted.Residuals(x, r, j));
  EXPECT_DOUBLE_EQ(r[0], 10.0 * (3.0 - 4.0));
  ASSERT_TRUE(counted.Objective(x, &f, g));
  EXPECT_DOUBLE_EQ(f, 0.5 * (100.0 + 1.0));
  ASSERT_TRUE(counted.Residuals(x, r, nullptr));
  const EvaluationCounts c = counted.counts();
  EXPECT_EQ(c.residuals, 2);
  EXPECT_EQ(c.jacobians, 1);
  EXPECT_EQ(c.objectives, 1);
  EXPECT_EQ(c.gradients, 1);
  EXPECT_EQ(c.function_evaluations(), 3);
  EXPECT_EQ(c.failed, 0);
  EXPECT_EQ(EvaluationCountsFromJson(ToJson(c)), c);

  const testing::FailingProblem failing;  // returns false
  const CountingProblem counted_failing(failing, failing.start(), {});
  EXPECT_FALSE(counted_failing.Residuals(x, r, nullptr));
  EXPECT_FALSE(counted_failing.Objective(x, &f, nullptr));
  EXPECT_EQ(counted_failing.counts().failed, 2);

  class NanJacobian final : public Problem {  // returns true with a NaN in the Jacobian
   public:
    std::string name() const override { return "nan_jacobian"; }
    int parameter_count() const override { return 2; }
    Eigen::VectorXd start() const override { return Eigen::Vector2d::Zero(); }
    int residual_count() const override { return 2; }
    bool has_derivatives() const override { return true; }
    bool Residuals(const double* x, double* r, double* j) const override {
      inner_.Residuals(x, r, j);
      if (j != nullptr) j[3] = std::numeric_limits<double>::quiet_NaN();
      return true;
    }
    testing::RosenbrockProblem inner_;
  } nan_jacobian;
  const CountingProblem counted_nan(nan_jacobian, nan_jacobian.start(), {});
  EXPECT_TRUE(counted_nan.Residuals(x, r, nullptr));
  EXPECT_FALSE(counted_nan.Residuals(x, r, j));
  EXPECT_EQ(counted_nan.counts().failed, 1);
}

TEST(CountingProblemTest, TheBudgetIsSpentByFunctionEvaluations) {
  const testing::RosenbrockProblem rosenbrock;
  SolveLimits limits;
  limits.max_evaluations = 2;
  const CountingProblem counted(rosenbrock, rosenbrock.start(), limits);
  double r[2], f;
  const double x[2] = {0.0, 0.0};
  EXPECT_FALSE(counted.budget_exhausted());
  counted.Residuals(x, r, nullptr);
  EXPECT_FALSE(counted.budget_exhausted());
  counted.Objective(x, &f, nullptr);
  EXPECT_TRUE(counted.budget_exhausted());
  const CountingProblem unlimited(rosenbrock, rosenbrock.start(), {});
  for (int k = 0; k < 100; ++k) unlimited.Residuals(x, r, nullptr);
  EXPECT_FALSE(unlimited.budget_exhausted());
}

// The history keeps the best feasible cost: on HS 71 an infeasible point with a lower objective
// does not enter it.
TEST(CountingProblemTest, TheHistoryKeepsImprovingFeasiblePointsOnly) {
  const testing::Hs071Problem hs071;
  SolveLimits limits;
  limits.record_history = true;
  const CountingProblem counted(hs071, hs071.start(), limits);
  double f;
  // Feasible: x1 x2 x3 x4 ≥ 25 and Σ x² = 40 (HS 71's solution, rounded: violation < 1e-6).
  const double solution[4] = {1.0, 4.742999643, 3.821149978, 1.379408293};
  const double infeasible[4] = {1.0, 1.0, 1.0, 1.0};  // f = 4, far below f* = 17.014
  const double worse[4] = {1.0, 5.0, 5.0, 1.0};       // inside the bounds, Σ x² = 52: infeasible
  counted.Objective(solution, &f, nullptr);
  counted.Objective(infeasible, &f, nullptr);
  counted.Objective(worse, &f, nullptr);
  const std::vector<HistoryPoint> history = counted.history();
  ASSERT_EQ(history.size(), 1u);
  EXPECT_EQ(history[0].evaluation, 1);
  EXPECT_NEAR(history[0].best_cost, 17.0140173, 1e-6);
  EXPECT_EQ(counted.counts().constraints, 0);  // the history's feasibility checks are not counted
}

// A history point carries the derivative evaluations spent until it (the data profiles charge
// them): two gradient evaluations, then an improving value alone.
TEST(CountingProblemTest, TheHistoryCountsTheDerivativesSpent) {
  const testing::Hs071Problem hs071;
  SolveLimits limits;
  limits.record_history = true;
  const CountingProblem counted(hs071, hs071.start(), limits);
  double f, g[4];
  const double start[4] = {1.0, 5.0, 5.0, 1.0};  // infeasible: not recorded
  const double solution[4] = {1.0, 4.742999643, 3.821149978, 1.379408293};
  counted.Objective(start, &f, g);
  counted.Objective(start, &f, g);
  counted.Objective(solution, &f, nullptr);
  const std::vector<HistoryPoint> history = counted.history();
  ASSERT_EQ(history.size(), 1u);
  EXPECT_EQ(history[0].evaluation, 3);
  EXPECT_EQ(history[0].derivative_evaluations, 2);
}

TEST(CountingProblemTest, ProjectIntoBoundsClipsFiniteBoundsOnly) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(ProjectIntoBounds(Eigen::Vector3d(-5.0, 5.0, 0.5), Eigen::Vector3d(-1.0, -inf, 0.0),
                              Eigen::Vector3d(1.0, inf, 1.0)),
            Eigen::Vector3d(-1.0, 5.0, 0.5));
}

}  // namespace
}  // namespace suspopt
