#include "solvers/ceres_solver.h"

#include <gtest/gtest.h>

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

// Ceres projects its steps on the bounds. On this problem it stops (parameter tolerance) at
// x2 = 0.2524 instead of the constrained optimum 0.25 (measured with Ceres 2.1): the bound holds
// exactly, the cost is within 0.3 % of the optimum. Constrained fits are Ipopt's job.
TEST(CeresSolverTest, RespectsBounds) {
  const SolverSummary s = CeresSolver().Solve(testing::BoundedRosenbrockProblem());
  ASSERT_EQ(s.status, SolverStatus::kConverged) << s.BriefReport();
  EXPECT_NEAR(s.parameters(0), 0.5, 1e-12);
  EXPECT_LE(s.parameters(0), 0.5);
  EXPECT_NEAR(s.parameters(1), 0.25, 5e-3);
  EXPECT_NEAR(s.final_cost, 0.125, 0.125 * 3e-3);
  EXPECT_LE(s.constraint_violation, 0.0);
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
