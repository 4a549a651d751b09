#include "solvers/ceres_solver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "test_problems.h"

namespace suspopt {
namespace {

TEST(CeresSolverTest, SolvesRosenbrock) {
  const SolverSummary s = CeresSolver().Solve(testing::RosenbrockProblem());
  ASSERT_EQ(s.status, SolverStatus::kConverged) << s.BriefReport();
  EXPECT_NEAR(s.parameters(0), 1.0, 1e-8);
  EXPECT_NEAR(s.parameters(1), 1.0, 1e-8);
  EXPECT_LT(s.final_cost, 1e-20);
  EXPECT_NEAR(s.initial_cost, 0.5 * (4.4 * 4.4 + 2.2 * 2.2) * 1.0, 1e-9);  // r = (−4.4, 2.2)
  EXPECT_GT(s.iterations, 1);
  EXPECT_GE(s.evaluations.function_evaluations(), s.iterations);
  EXPECT_GT(s.evaluations.derivative_evaluations(), 0);
  EXPECT_GT(s.wall_time_s, 0.0);
}

// Ceres projects its steps on the bounds. On this problem plain Ceres stops (parameter tolerance)
// at x2 = 0.2524 instead of the constrained optimum 0.25 (measured with Ceres 2.1). Holding x1 on
// its bound once it has stayed there reaches the optimum itself.
TEST(CeresSolverTest, ReachesTheOptimumOnABound) {
  const SolverSummary s = CeresSolver().Solve(testing::BoundedRosenbrockProblem());
  ASSERT_EQ(s.status, SolverStatus::kConverged) << s.BriefReport();
  EXPECT_EQ(s.parameters(0), 0.5);
  EXPECT_NEAR(s.parameters(1), 0.25, 1e-9);
  EXPECT_NEAR(s.final_cost, 0.125, 1e-12);
  EXPECT_LE(s.constraint_violation, 0.0);
  EXPECT_NE(s.message.find("(round 2, 1 parameter held on its bound)"), std::string::npos)
      << s.message;
}

TEST(CeresSolverTest, PlainBoundsStayInsideTheBox) {
  CeresOptions options;
  options.hold_active_bounds = false;
  const SolverSummary s = CeresSolver(options).Solve(testing::BoundedRosenbrockProblem());
  ASSERT_EQ(s.status, SolverStatus::kConverged) << s.BriefReport();
  EXPECT_LE(s.parameters(0), 0.5);
  EXPECT_NEAR(s.parameters(1), 0.25, 5e-3);
  EXPECT_NEAR(s.final_cost, 0.125, 0.125 * 3e-3);
  EXPECT_EQ(s.message.find("held"), std::string::npos) << s.message;
}

// r = (x0³ − 27, x1 + 2 tanh(x0 − 3)), x1 ≤ 1, from (−10, 0). Gauss–Newton takes x0 to 3 in a
// dozen steps; while x0 is below 3 the second residual pulls x1 up to 2, so it sits on its bound
// and a round holds it there. At x0 = 3 the pull is 0: the held x1's gradient points into the box,
// it is released, and the solve ends at (3, 0) with zero cost.
class BoundThePathLeaves final : public Problem {
 public:
  std::string name() const override { return "bound_the_path_leaves"; }
  int parameter_count() const override { return 2; }
  Eigen::VectorXd start() const override { return Eigen::Vector2d(-10.0, 0.0); }
  int residual_count() const override { return 2; }
  bool has_derivatives() const override { return true; }
  bool Residuals(const double* x, double* r, double* j) const override {
    const double t = std::tanh(x[0] - 3.0);
    r[0] = x[0] * x[0] * x[0] - 27.0;
    r[1] = x[1] + 2.0 * t;
    if (j != nullptr) {
      j[0] = 3.0 * x[0] * x[0];
      j[1] = 0.0;
      j[2] = 2.0 * (1.0 - t * t);
      j[3] = 1.0;
    }
    return true;
  }
  Eigen::VectorXd upper_bounds() const override {
    return Eigen::Vector2d(std::numeric_limits<double>::infinity(), 1.0);
  }
};

TEST(CeresSolverTest, ReleasesABoundTheOptimumLeaves) {
  const SolverSummary s = CeresSolver().Solve(BoundThePathLeaves());
  ASSERT_EQ(s.status, SolverStatus::kConverged) << s.BriefReport();
  EXPECT_NEAR(s.parameters(0), 3.0, 1e-10);
  EXPECT_NEAR(s.parameters(1), 0.0, 1e-10);
  EXPECT_LT(s.final_cost, 1e-20);
  // Held in round 2, released for round 3.
  EXPECT_NE(s.message.find("(round 3, 0 parameters held on their bounds)"), std::string::npos)
      << s.message;
}

// Rosenbrock with x0 fixed by equal bounds at 0.5, which Ceres itself refuses ("infeasible
// bound"): the adapter holds it throughout, with or without held active bounds, and solves x1 to
// x0² = 0.25.
TEST(CeresSolverTest, KeepsAParameterItsBoundsFix) {
  for (const bool hold : {true, false}) {
    CeresOptions options;
    options.hold_active_bounds = hold;
    const SolverSummary s = CeresSolver(options).Solve(
        testing::BoundedRosenbrockProblem(Eigen::Vector2d(0.5, -10.0), Eigen::Vector2d(0.5, 10.0)));
    ASSERT_EQ(s.status, SolverStatus::kConverged) << s.BriefReport();
    EXPECT_EQ(s.parameters(0), 0.5);
    EXPECT_NEAR(s.parameters(1), 0.25, 1e-10);
    EXPECT_NEAR(s.final_cost, 0.125, 1e-12);
  }
}

TEST(CeresSolverTest, ReportsTheIterationLimit) {
  CeresOptions options;
  options.max_iterations = 2;
  const SolverSummary s = CeresSolver(options).Solve(testing::RosenbrockProblem());
  EXPECT_EQ(s.status, SolverStatus::kIterationLimit) << s.BriefReport();
  EXPECT_FALSE(s.converged());
}

TEST(CeresSolverTest, ReportsAFailingProblem) {
  const SolverSummary s = CeresSolver().Solve(testing::FailingProblem());
  EXPECT_FALSE(s.converged()) << s.BriefReport();
  EXPECT_FALSE(s.message.empty());
}

TEST(CeresSolverTest, DeclinesConstrainedAndScalarProblems) {
  const testing::Hs071Problem hs071;
  EXPECT_NE(CeresSolver().Unsupported(hs071), "");
  const SolverSummary s = CeresSolver().Solve(hs071);
  EXPECT_EQ(s.status, SolverStatus::kUnsupported);
  EXPECT_NE(s.message.find("least-squares"), std::string::npos) << s.message;
  EXPECT_EQ(s.evaluations.function_evaluations(), 0);
}

}  // namespace
}  // namespace suspopt
