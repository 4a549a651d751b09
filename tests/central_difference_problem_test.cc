// CentralDifferenceProblem against exact derivatives: the Jacobian of a problem whose own is known
// in closed form, the domain passed through, and the refusals.
#include "problems/central_difference_problem.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>

#include "solvers/solver_registry.h"

namespace suspopt {
namespace {

// r(x) = (10 (x1 − x0²), 1 − x0, sin(x0 x1)): its Jacobian in closed form below; outside the
// domain where x0 > 5.
class Curved final : public Problem {
 public:
  std::string name() const override { return "curved"; }
  int parameter_count() const override { return 2; }
  Eigen::VectorXd start() const override { return Eigen::Vector2d(-1.2, 1.0); }
  int residual_count() const override { return 3; }
  bool Residuals(const double* x, double* r, double* jacobian) const override {
    if (jacobian != nullptr) throw std::logic_error("no derivatives here");
    if (x[0] > 5.0) return false;
    r[0] = 10.0 * (x[1] - x[0] * x[0]);
    r[1] = 1.0 - x[0];
    r[2] = std::sin(x[0] * x[1]);
    return true;
  }
  static Eigen::Matrix<double, 3, 2, Eigen::RowMajor> Exact(const Eigen::Vector2d& x) {
    Eigen::Matrix<double, 3, 2, Eigen::RowMajor> j;
    j << -20.0 * x[0], 10.0, -1.0, 0.0, x[1] * std::cos(x[0] * x[1]), x[0] * std::cos(x[0] * x[1]);
    return j;
  }
};

TEST(CentralDifferenceProblemTest, MatchesTheExactJacobian) {
  const CentralDifferenceProblem problem(std::make_shared<Curved>());
  EXPECT_TRUE(problem.has_derivatives());
  for (const Eigen::Vector2d& x : {Eigen::Vector2d(-1.2, 1.0), Eigen::Vector2d(0.3, -2.5),
                                   Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(4.0, 0.7)}) {
    Eigen::Vector3d r;
    Eigen::Matrix<double, 3, 2, Eigen::RowMajor> j;
    ASSERT_TRUE(problem.Residuals(x.data(), r.data(), j.data()));
    Eigen::Vector3d direct;
    ASSERT_TRUE(problem.inner().Residuals(x.data(), direct.data(), nullptr));
    EXPECT_EQ(r, direct);
    // Central differences with h = 1e-6 |x| (√ε at 0): truncation h² |r'''|, rounding ε |r| / h.
    EXPECT_LT((j - Curved::Exact(x)).cwiseAbs().maxCoeff(), 1e-7) << x.transpose();
  }
}

TEST(CentralDifferenceProblemTest, ADifferenceOutsideTheDomainFailsTheJacobian) {
  const CentralDifferenceProblem problem(std::make_shared<Curved>());
  const Eigen::Vector2d edge(5.0, 1.0);  // x0 + h leaves the domain
  Eigen::Vector3d r;
  Eigen::Matrix<double, 3, 2, Eigen::RowMajor> j;
  EXPECT_TRUE(problem.Residuals(edge.data(), r.data(), nullptr));
  EXPECT_FALSE(problem.Residuals(edge.data(), r.data(), j.data()));
}

TEST(CentralDifferenceProblemTest, CeresSolvesItToTheKnownMinimum) {
  const CentralDifferenceProblem problem(std::make_shared<Curved>());
  const SolverSummary summary = MakeSolver("ceres")->Solve(problem);
  ASSERT_TRUE(summary.converged()) << summary.message;
  // r0 = r1 = 0 at (1, 1), where r2 = sin 1: the minimum of the three lies near it; its
  // gradient Jᵀr vanishes there, checked with the exact Jacobian.
  Eigen::Vector3d r;
  ASSERT_TRUE(problem.inner().Residuals(summary.parameters.data(), r.data(), nullptr));
  const Eigen::Vector2d gradient =
      Curved::Exact(Eigen::Vector2d(summary.parameters)).transpose() * r;
  EXPECT_LT(gradient.norm(), 1e-6) << summary.parameters.transpose();
}

TEST(CentralDifferenceProblemTest, RefusesWhatItCannotWrap) {
  EXPECT_THROW(CentralDifferenceProblem(nullptr), std::invalid_argument);
  EXPECT_THROW(CentralDifferenceProblem(
                   std::make_shared<CentralDifferenceProblem>(std::make_shared<Curved>())),
               std::invalid_argument);  // it has derivatives already
}

}  // namespace
}  // namespace suspopt
