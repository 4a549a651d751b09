#include "problems/testsets/hs_problems.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <utility>
#include <vector>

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

// The exact Hessian of the Lagrangian σ f + Σ λ_i c_i (nested automatic differentiation) against
// central differences of its exact gradient σ ∇f + Jᵀλ, with σ = 0.7 and λ_i = 1 + i/2, at a point
// off the start: symmetric, and each column within 1e-6 of its size (h = 1e-6 relative: truncation
// O(h²), rounding ~1e-10 relative).
TEST_P(HsProblemsTest, HessianMatchesCentralDifferencesOfTheGradient) {
  const auto problem = MakeHsProblem(GetParam());
  ASSERT_TRUE(problem->has_hessian());
  const int n = problem->parameter_count(), m = problem->constraint_count();
  const Eigen::VectorXd x = problem->start() + Eigen::VectorXd::LinSpaced(n, 0.1, 0.3);
  const double sigma = 0.7;
  const Eigen::VectorXd lambda = Eigen::VectorXd::LinSpaced(m, 1.0, 1.0 + 0.5 * (m - 1));
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  RowMajor h(n, n);
  ASSERT_TRUE(problem->LagrangianHessian(x.data(), sigma, lambda.data(), h.data()));
  EXPECT_LE((h - h.transpose()).norm(), 1e-12 * std::max(1.0, h.norm()));
  const auto lagrangian_gradient = [&](const Eigen::VectorXd& at) {
    Eigen::VectorXd g(n), c(m);
    RowMajor j(m, n);
    double f;
    EXPECT_TRUE(problem->Objective(at.data(), &f, g.data()));
    EXPECT_TRUE(problem->Constraints(at.data(), c.data(), j.data()));
    return Eigen::VectorXd(
        sigma * g + (m > 0 ? Eigen::VectorXd(j.transpose() * lambda) : Eigen::VectorXd::Zero(n)));
  };
  for (int k = 0; k < n; ++k) {
    const double step = 1e-6 * std::max(1.0, std::abs(x(k)));
    Eigen::VectorXd xp = x, xm = x;
    xp(k) += step;
    xm(k) -= step;
    const Eigen::VectorXd numeric =
        (lagrangian_gradient(xp) - lagrangian_gradient(xm)) / (2 * step);
    EXPECT_LT((numeric - h.col(k)).norm(), 1e-6 * std::max(1.0, h.col(k).norm()))
        << GetParam() << " parameter " << k << ": exact " << h.col(k).transpose() << ", numeric "
        << numeric.transpose();
  }
}

// Where a solver stops at another KKT point instead of f* (measured, Ipopt 3.11.9, NLopt 2.7.1):
// HS2 at the other local minimum on the bound x2 = 1.5 (f = 4.941), HS16 at a local minimum
// (f = 23.14), HS13 short of the degenerate optimum (the constraint qualification fails there),
// and for SLSQP HS8 "converged" with violation 0.31 (a constant objective). Ipopt with the exact
// Hessian goes to the local minima of HS2 and HS16, with L-BFGS to f*.
struct LocalStop {
  const char* problem;
  double f;  // where the solver stops, to 1e-3 relative; 0: anywhere short of f*
};
const std::map<std::string, std::vector<LocalStop>> kStopsShort = {
    {"ipopt", {{"HS2", 4.941}, {"HS13", 0.0}, {"HS16", 23.14}}},
    {"ipopt-lbfgs", {}},
    {"nlopt-slsqp", {{"HS2", 4.941}, {"HS8", 0.0}, {"HS13", 0.0}, {"HS16", 23.14}}},
};

// Every other problem: f* within 1e-6 (relative, absolute where f* = 0), constraint violation at
// most 1e-8.
TEST_P(HsProblemsTest, IpoptAndSlsqpReachTheOptimum) {
  const auto problem = MakeHsProblem(GetParam());
  const IpoptSolver ipopt;
  const IpoptSolver ipopt_lbfgs({.hessian = IpoptHessian::kLimitedMemory});
  const NloptSolver slsqp;
  const std::pair<const char*, const Solver*> solvers[] = {
      {"ipopt", &ipopt}, {"ipopt-lbfgs", &ipopt_lbfgs}, {"nlopt-slsqp", &slsqp}};
  for (const auto& [name, solver] : solvers) {
    const SolverSummary s = solver->Solve(*problem);
    const std::vector<LocalStop>& stops = kStopsShort.at(name);
    const auto stop = std::find_if(stops.begin(), stops.end(),
                                   [&](const LocalStop& l) { return GetParam() == l.problem; });
    if (stop != stops.end()) {
      EXPECT_TRUE(HsObjectiveError(*problem, s.final_cost) > 1e-6 || s.constraint_violation > 0.1)
          << name << " now solves " << GetParam() << ": update the list. " << s.BriefReport();
      if (stop->f != 0.0) {
        EXPECT_NEAR(s.final_cost, stop->f, 1e-3 * stop->f) << s.BriefReport();
      }
      continue;
    }
    EXPECT_TRUE(s.converged()) << name << ": " << s.BriefReport();
    EXPECT_LE(HsObjectiveError(*problem, s.final_cost), 1e-6) << name << ": " << s.BriefReport();
    EXPECT_LE(s.constraint_violation, 1e-8) << name << ": " << s.BriefReport();
  }
}

INSTANTIATE_TEST_SUITE_P(All, HsProblemsTest, ::testing::ValuesIn(HsProblemNames()));

TEST(HsProblemsTest, UnknownNameIsAnError) { EXPECT_THROW(MakeHsProblem("HS999"), InputError); }

}  // namespace
}  // namespace suspopt
