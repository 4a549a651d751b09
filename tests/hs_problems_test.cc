#include "problems/testsets/hs_problems.h"

#include <gtest/gtest.h>

#include "core/common/error.h"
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

// Ipopt reaches f* within 1e-6 (relative, absolute where f* = 0) with constraint violation ≤ 1e-8
// on all 42, and NLopt SLSQP on all but four. Where SLSQP stops instead (measured, NLopt 2.7.1):
// HS2 at the other local minimum on the bound x2 = 1.5 (f = 4.941), HS16 at a local minimum
// (f = 23.14), HS13 short of the degenerate optimum (f = 1.00067: the constraint
// qualification fails there) and HS8 "converged" with violation 0.31 (a constant objective).
TEST_P(HsProblemsTest, IpoptAndSlsqpReachTheOptimum) {
  const auto problem = MakeHsProblem(GetParam());
  const IpoptSolver ipopt;
  const NloptSolver slsqp;
  const bool slsqp_stops_short =
      GetParam() == "HS2" || GetParam() == "HS8" || GetParam() == "HS13" || GetParam() == "HS16";
  if (slsqp_stops_short) {
    const SolverSummary s = slsqp.Solve(*problem);
    EXPECT_TRUE(HsObjectiveError(*problem, s.final_cost) > 1e-4 || s.constraint_violation > 0.1)
        << "SLSQP now solves " << GetParam() << ": update the comment and the list. "
        << s.BriefReport();
  }
  for (const Solver* solver : {static_cast<const Solver*>(&ipopt),
                               static_cast<const Solver*>(slsqp_stops_short ? nullptr : &slsqp)}) {
    if (solver == nullptr) continue;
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
