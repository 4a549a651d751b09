#include "problems/testsets/mgh_problems.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/common/error.h"
#include "solvers/solver_registry.h"

namespace suspopt {
namespace {

class MghProblemsTest : public ::testing::TestWithParam<std::string> {};

// The exact Jacobian against central differences at x0 and 10 x0, every function: to 1e-6
// relative plus the difference quotient's rounding, ~ε‖r‖/h (Brown's residuals are 1e6 there,
// Chebyquad's 1e11 at 10 x0).
TEST_P(MghProblemsTest, JacobianMatchesCentralDifferences) {
  for (double scale : {1.0, 10.0}) {
    const auto problem = MakeMghProblem(GetParam(), scale);
    const int n = problem->parameter_count(), m = problem->residual_count();
    const Eigen::VectorXd x = problem->start();
    Eigen::VectorXd r(m), plus(m), minus(m);
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> j(m, n);
    if (!problem->Residuals(x.data(), r.data(), j.data())) continue;  // overflow at 10 x0
    for (int k = 0; k < n; ++k) {
      const double h = 1e-6 * std::max(1.0, std::abs(x(k)));
      Eigen::VectorXd xp = x, xm = x;
      xp(k) += h;
      xm(k) -= h;
      ASSERT_TRUE(problem->Residuals(xp.data(), plus.data(), nullptr));
      ASSERT_TRUE(problem->Residuals(xm.data(), minus.data(), nullptr));
      const Eigen::VectorXd numeric = (plus - minus) / (2.0 * h);
      const double rounding = 10.0 * std::numeric_limits<double>::epsilon() * r.norm() / h;
      EXPECT_LT((numeric - j.col(k)).norm(), 1e-6 * std::max(1.0, j.col(k).norm()) + rounding)
          << problem->name() << " parameter " << k;
    }
  }
}

// The exact Hessian of ½‖r‖² (duals of duals) against central differences of its exact gradient
// Jᵀr at x0 (shifted off symmetric points by 0.1..0.3): symmetric, each column to 1e-6 of its size
// plus the quotient's rounding ~ε‖Jᵀr‖/h.
TEST_P(MghProblemsTest, HessianMatchesCentralDifferencesOfTheGradient) {
  const auto problem = MakeMghProblem(GetParam());
  ASSERT_TRUE(problem->has_hessian());
  const int n = problem->parameter_count();
  const Eigen::VectorXd x = problem->start() + Eigen::VectorXd::LinSpaced(n, 0.1, 0.3);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> h(n, n);
  ASSERT_TRUE(problem->LagrangianHessian(x.data(), 1.0, nullptr, h.data()));
  EXPECT_LE((h - h.transpose()).norm(), 1e-12 * std::max(1.0, h.norm()));
  Eigen::VectorXd g(n), gp(n), gm(n);
  double f;
  ASSERT_TRUE(problem->Objective(x.data(), &f, g.data()));
  for (int k = 0; k < n; ++k) {
    const double step = 1e-6 * std::max(1.0, std::abs(x(k)));
    Eigen::VectorXd xp = x, xm = x;
    xp(k) += step;
    xm(k) -= step;
    ASSERT_TRUE(problem->Objective(xp.data(), &f, gp.data()));
    ASSERT_TRUE(problem->Objective(xm.data(), &f, gm.data()));
    const Eigen::VectorXd numeric = (gp - gm) / (2.0 * step);
    const double rounding = 10.0 * std::numeric_limits<double>::epsilon() * g.norm() / step;
    EXPECT_LT((numeric - h.col(k)).norm(), 1e-6 * std::max(1.0, h.col(k).norm()) + rounding)
        << problem->name() << " parameter " << k;
  }
}

INSTANTIATE_TEST_SUITE_P(All, MghProblemsTest, ::testing::ValuesIn(MghProblemNames()));

// Σ r² at minimizers the paper states in closed form: its f*.
TEST(MghProblemsTest, KnownMinimizersGiveTheKnownMinimum) {
  struct Known {
    std::string name;
    std::vector<double> x;
  };
  for (const Known& k : std::vector<Known>{
           {"rosenbrock", {1, 1}},
           {"freudenstein_roth", {5, 4}},
           {"brown_badly_scaled", {1e6, 2e-6}},
           {"beale", {3, 0.5}},
           {"helical_valley", {1, 0, 0}},
           {"gulf_research", {50, 25, 1.5}},
           {"box_3d", {1, 10, 1}},
           {"powell_singular", {0, 0, 0, 0}},
           {"wood", {1, 1, 1, 1}},
           {"biggs_exp6", {1, 10, 1, 5, 4, 3}},
           {"extended_rosenbrock", std::vector<double>(10, 1.0)},
           {"variably_dimensioned", std::vector<double>(10, 1.0)},
           {"linear_full_rank", std::vector<double>(10, -1.0)},
       }) {
    const auto problem = MakeMghProblem(k.name);
    Eigen::VectorXd r(problem->residual_count());
    ASSERT_TRUE(problem->Residuals(k.x.data(), r.data(), nullptr)) << k.name;
    EXPECT_NEAR(r.squaredNorm(), problem->f_star(), 1e-12 * std::max(1.0, problem->f_star()))
        << k.name;
  }
}

// From the standard start every function's known minimum is reached by one of Ceres, Ipopt (with
// the exact Hessian, or Gauss-Newton's), SLSQP or BOBYQA (which also checks the data typed from
// the paper), except Freudenstein–Roth: there all stop at the local minimum 48.9842 the paper
// gives. (On the trigonometric function only Ipopt with Gauss-Newton reaches 0; with the exact
// Hessian it stops at the local minimum 2.79506e-5, as Ceres does.)
TEST(MghProblemsTest, EveryMinimumIsReachedFromTheStandardStart) {
  SolverSettings settings;
  settings.isolate_ipopt = false;
  std::vector<std::unique_ptr<Solver>> solvers;
  for (const char* name : {"ceres", "ipopt", "ipopt-gn", "nlopt-slsqp", "nlopt-bobyqa"}) {
    solvers.push_back(MakeSolver(name, settings));
  }
  for (const std::string& name : MghProblemNames()) {
    const auto problem = MakeMghProblem(name);
    double best = std::numeric_limits<double>::infinity();
    for (const auto& solver : solvers) {
      const SolverSummary s = solver->Solve(*problem);
      if (std::isfinite(s.final_cost)) best = std::min(best, 2.0 * s.final_cost);
    }
    const double target = name == "freudenstein_roth" ? 48.9842 : problem->f_star();
    EXPECT_LE(std::abs(best - target), 1e-4 * target + 1e-10) << name << ": best " << best;
  }
}

TEST(MghProblemsTest, BadNamesAndScalesAreErrors) {
  EXPECT_THROW(MakeMghProblem("rosenbruck"), InputError);
  EXPECT_THROW(MakeMghProblem("rosenbrock", 2.0), InputError);
  EXPECT_EQ(MghProblemNames().size(), 35u);
  EXPECT_EQ(MakeMghProblem("watson", 10.0)->name(), "mgh:watson@10x0");
}

}  // namespace
}  // namespace suspopt
