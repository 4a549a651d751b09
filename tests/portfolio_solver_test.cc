#include "solvers/portfolio_solver.h"

#include <gtest/gtest.h>

#include "solvers/solver_registry.h"
#include "test_problems.h"

namespace suspopt {
namespace {

TEST(PortfolioSolverTest, KeepsTheLowestConvergedCost) {
  const auto portfolio = MakeSolver("ceres+nlopt-bobyqa");
  EXPECT_EQ(portfolio->name(), "ceres+nlopt-bobyqa");
  const SolverSummary s = portfolio->Solve(testing::RosenbrockProblem());
  ASSERT_TRUE(s.converged()) << s.BriefReport();
  EXPECT_LT(s.final_cost, 1e-14);
  EXPECT_NE(s.message.find("chose "), std::string::npos);
  EXPECT_NE(s.message.find("nlopt-bobyqa: "), std::string::npos) << s.message;
  const SolverSummary alone = MakeSolver("ceres")->Solve(testing::RosenbrockProblem());
  EXPECT_GT(s.evaluations.function_evaluations(),
            alone.evaluations.function_evaluations());  // both ran
}

TEST(PortfolioSolverTest, SkipsUnsupportedMembersAndDeclinesWhenAllDo) {
  const auto portfolio = MakeSolver("ceres+nlopt-slsqp");
  const SolverSummary s = portfolio->Solve(testing::Hs071Problem());  // ceres declines
  EXPECT_NEAR(s.final_cost, 17.0140173, 1e-6) << s.BriefReport();
  EXPECT_NE(s.message.find("chose nlopt-slsqp"), std::string::npos) << s.message;
  EXPECT_EQ(MakeSolver("lls+ceres")->Solve(testing::Hs071Problem()).status,
            SolverStatus::kUnsupported);
}

}  // namespace
}  // namespace suspopt
