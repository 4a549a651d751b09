#include "solvers/ipopt_solver.h"

#include <gtest/gtest.h>

#include <fstream>

#include "test_problems.h"

namespace suspopt {
namespace {

TEST(IpoptSolverTest, SolvesHs071) {
  const SolverSummary s = IpoptSolver().Solve(testing::Hs071Problem());
  ASSERT_EQ(s.status, SolverStatus::kConverged) << s.BriefReport();
  EXPECT_NEAR(s.final_cost, 17.0140173, 1e-6);
  EXPECT_NEAR(s.parameters(0), 1.0, 1e-6);
  EXPECT_NEAR(s.parameters(1), 4.7429994, 1e-6);
  EXPECT_NEAR(s.parameters(2), 3.8211503, 1e-6);
  EXPECT_NEAR(s.parameters(3), 1.3794082, 1e-6);
  EXPECT_LE(s.constraint_violation, 1e-8);
  EXPECT_GT(s.iterations, 0);
  EXPECT_GT(s.evaluations.function_evaluations(), 0);
  EXPECT_GT(s.evaluations.derivative_evaluations(), 0);
}

TEST(IpoptSolverTest, SolvesLeastSquaresWithBounds) {
  const SolverSummary s = IpoptSolver().Solve(testing::BoundedRosenbrockProblem());
  ASSERT_EQ(s.status, SolverStatus::kConverged) << s.BriefReport();
  EXPECT_NEAR(s.parameters(0), 0.5, 1e-7);
  EXPECT_NEAR(s.final_cost, 0.125, 1e-8);
  EXPECT_LE(s.parameters(0), 0.5);  // bounds are not relaxed
}

TEST(IpoptSolverTest, ReportsTheIterationLimit) {
  IpoptOptions options;
  options.max_iterations = 2;
  const SolverSummary s = IpoptSolver(options).Solve(testing::Hs071Problem());
  EXPECT_EQ(s.status, SolverStatus::kIterationLimit) << s.BriefReport();
  EXPECT_EQ(s.iterations, 2);
}

TEST(IpoptSolverTest, ReportsAFailingProblem) {
  const SolverSummary s = IpoptSolver().Solve(testing::FailingProblem());
  EXPECT_FALSE(s.converged()) << s.BriefReport();
}

// An ipopt.opt in the working directory must not change the solve (Initialize("")).
TEST(IpoptSolverTest, IgnoresIpoptOptFiles) {
  std::ofstream("ipopt.opt") << "max_iter 1\n";
  const SolverSummary s = IpoptSolver().Solve(testing::Hs071Problem());
  std::remove("ipopt.opt");
  EXPECT_EQ(s.status, SolverStatus::kConverged) << s.BriefReport();
}

}  // namespace
}  // namespace suspopt
