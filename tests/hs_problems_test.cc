#include "problems/hs_problems.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "solvers/ipopt_solver.h"
#include "solvers/nlopt_solver.h"

namespace suspopt {
namespace {

class HsProblemsTest : public ::testing::TestWithParam<std::string> {};

// The known optimum: f(x*) = f* and x* feasible (x* is given to about 8 digits).
TEST_P(HsProblemsTest, OptimumIsConsistent) {
  const auto problem = MakeHsProblem(GetParam());
  const Eigen::VectorXd x = problem->x_star();
  ASSERT_EQ(x.size(), problem->parameter_count());
  double f = 0.0;
  ASSERT_TRUE(problem->Objective(x.data(), &f, nullptr));
  EXPECT_LT(HsObjectiveError(*problem, f), 1e-6) << f;
  EXPECT_LT(ConstraintViolation(*problem, x), 1e-6);
}

TEST_P(HsProblemsTest, DerivativesMatchCentralDifferences) {
  const auto problem = MakeHsProblem(GetParam());
  const int n = problem->parameter_count(), m = problem->constraint_count();
  const Eigen::VectorXd x = problem->start() + Eigen::VectorXd::LinSpaced(n, 0.1, 0.3);
  Eigen::VectorXd g(n), c(m), cp(m), cm(m);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> j(m, n);
  double f;
  ASSERT_TRUE(problem->Objective(x.data(), &f, g.data()));
  ASSERT_TRUE(problem->Constraints(x.data(), c.data(), j.data()));
  for (int k = 0; k < n; ++k) {
    Eigen::VectorXd xp = x, xm = x;
    xp(k) += 1e-6;
    xm(k) -= 1e-6;
    double fp, fm;
    problem->Objective(xp.data(), &fp, nullptr);
    problem->Objective(xm.data(), &fm, nullptr);
    EXPECT_NEAR((fp - fm) / 2e-6, g(k), 1e-5 * std::max(1.0, std::abs(g(k))));
    if (m > 0) {
      problem->Constraints(xp.data(), cp.data(), nullptr);
      problem->Constraints(xm.data(), cm.data(), nullptr);
      EXPECT_LT(((cp - cm) / 2e-6 - j.col(k)).cwiseAbs().maxCoeff(), 1e-5);
    }
  }
}

// The bar: Ipopt and NLopt SLSQP reach f* within 1e-6 (relative, absolute where f* = 0)
// with constraint violation ≤ 1e-8 on all twelve.
TEST_P(HsProblemsTest, IpoptAndSlsqpReachTheOptimum) {
  const auto problem = MakeHsProblem(GetParam());
  const IpoptSolver ipopt;
  const NloptSolver slsqp;
  for (const Solver* solver :
       {static_cast<const Solver*>(&ipopt), static_cast<const Solver*>(&slsqp)}) {
    const SolverSummary s = solver->Solve(*problem);
    EXPECT_TRUE(s.converged()) << s.BriefReport();
    EXPECT_LE(HsObjectiveError(*problem, s.final_cost), 1e-6) << s.BriefReport();
    EXPECT_LE(s.constraint_violation, 1e-8) << s.BriefReport();
  }
}

INSTANTIATE_TEST_SUITE_P(All, HsProblemsTest, ::testing::ValuesIn(HsProblemNames()));

TEST(HsProblemsTest, UnknownNameIsAnError) { EXPECT_THROW(MakeHsProblem("HS999"), InputError); }

}  // namespace
}  // namespace suspopt
