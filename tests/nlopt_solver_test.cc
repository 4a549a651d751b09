#include "solvers/nlopt_solver.h"

#include <gtest/gtest.h>

#include "core/common/error.h"
#include "test_problems.h"

namespace suspopt {
namespace {

NloptSolver Nlopt(const std::string& algorithm, int max_evaluations = 0) {
  NloptOptions options;
  options.algorithm = algorithm;
  options.max_evaluations = max_evaluations;
  return NloptSolver(options);
}

TEST(NloptSolverTest, SlsqpSolvesHs071) {
  const SolverSummary s = Nlopt("slsqp").Solve(testing::Hs071Problem());
  ASSERT_TRUE(s.converged()) << s.BriefReport();
  EXPECT_NEAR(s.final_cost, 17.0140173, 1e-6);
  EXPECT_LE(s.constraint_violation, 1e-8);
  EXPECT_GT(s.evaluations.derivative_evaluations(), 0);
}

TEST(NloptSolverTest, CobylaSolvesHs071WithoutDerivatives) {
  const SolverSummary s = Nlopt("cobyla").Solve(testing::Hs071Problem());
  EXPECT_NEAR(s.final_cost, 17.0140173, 1e-4) << s.BriefReport();
  EXPECT_LE(s.constraint_violation, 1e-8);
  EXPECT_EQ(s.evaluations.derivative_evaluations(), 0);
}

TEST(NloptSolverTest, BobyqaSolvesBoundedLeastSquares) {
  const SolverSummary s = Nlopt("bobyqa").Solve(testing::BoundedRosenbrockProblem());
  EXPECT_NEAR(s.parameters(0), 0.5, 1e-6) << s.BriefReport();
  EXPECT_NEAR(s.final_cost, 0.125, 1e-8);
}

TEST(NloptSolverTest, GlobalMethodFindsTheBoundedOptimum) {
  const SolverSummary s = Nlopt("isres", 60000).Solve(testing::Hs071Problem());
  EXPECT_NEAR(s.final_cost, 17.0140173, 0.05) << s.BriefReport();  // stochastic: near, not exact
  EXPECT_LE(s.constraint_violation, 1e-6);
}

TEST(NloptSolverTest, DeclinesWhatAnAlgorithmCannotDo) {
  EXPECT_NE(Nlopt("bobyqa").Unsupported(testing::Hs071Problem()).find("bounds only"),
            std::string::npos);
  EXPECT_NE(Nlopt("isres").Unsupported(testing::RosenbrockProblem()).find("finite bounds"),
            std::string::npos);
  EXPECT_EQ(Nlopt("crs2").Solve(testing::RosenbrockProblem()).status, SolverStatus::kUnsupported);
  EXPECT_THROW(Nlopt("simplex"), InputError);
}

TEST(NloptSolverTest, ReportsTheEvaluationLimitAndFailures) {
  EXPECT_EQ(Nlopt("cobyla", 5).Solve(testing::Hs071Problem()).status,
            SolverStatus::kIterationLimit);
  const SolverSummary failed = Nlopt("slsqp").Solve(testing::FailingProblem());
  EXPECT_FALSE(failed.converged()) << failed.BriefReport();
}

}  // namespace
}  // namespace suspopt
