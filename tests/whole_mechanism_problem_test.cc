#include "problems/whole_mechanism_problem.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "test_support.h"

namespace suspopt {
namespace {

const ScaleCoefficients kPaperScale{0.5, 0.05, 0.3, 0.05, {}, 1.0};

// The exact Jacobian (criteria gradients × pose sensitivities) against central differences of
// the residuals, every row (every criterion at every position) of every example, at a design
// moved off the initial one so that no residual is zero by construction. Sweeps solved to
// 1e-12 mm, h = 1e-3 mm: truncation and rounding both below 1e-8 of a residual unit.
TEST(WholeMechanismProblemTest, JacobianMatchesCentralDifferences) {
  for (const std::string& file : testing::ExampleFiles()) {
    const Mechanism mechanism = testing::LoadExample(file);
    WholeMechanismSpec spec;
    spec.newton = testing::TightNewtonOptions();
    spec.targets = TargetsFromScale(mechanism, kPaperScale, spec.newton);
    spec.bounded = false;
    const WholeMechanismProblem problem(mechanism, spec);
    Eigen::VectorXd x = problem.start();
    for (Eigen::Index k = 0; k < x.size(); ++k)
      x(k) += 3.0 * std::sin(1.0 + static_cast<double>(k));
    const int m = problem.residual_count(), n = problem.parameter_count();
    Eigen::VectorXd r(m);
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> j(m, n);
    ASSERT_TRUE(problem.Residuals(x.data(), r.data(), j.data())) << file;
    constexpr double h = 1e-3;
    double worst = 0.0;
    for (int k = 0; k < n; ++k) {
      Eigen::VectorXd plus = x, minus = x;
      plus(k) += h;
      minus(k) -= h;
      Eigen::VectorXd rp(m), rm(m);
      ASSERT_TRUE(problem.Residuals(plus.data(), rp.data(), nullptr));
      ASSERT_TRUE(problem.Residuals(minus.data(), rm.data(), nullptr));
      for (int i = 0; i < m; ++i) {
        const double difference = (rp(i) - rm(i)) / (2 * h);
        const double error = std::abs(j(i, k) - difference);
        worst = std::max(worst, error / std::max(std::abs(j(i, k)), 1e-3));
        ASSERT_LE(error, std::max(1e-6 * std::abs(j(i, k)), 1e-8))
            << file << " residual " << i << " parameter " << k;
      }
    }
    char text[32];
    std::snprintf(text, sizeof text, "%.2e", worst);
    RecordProperty(file, text);
  }
}

// R-pair joints lose the coordinate along their revolute axis: the paper's case (2 RS + SS) has
// 2 + 2 + 3 + 2 + 2 parameters.
TEST(WholeMechanismProblemTest, RevoluteJointsDropTheirAxialCoordinate) {
  const Mechanism mechanism = testing::LoadExample("paper_3link_rear.yaml");
  WholeMechanismSpec spec;
  spec.targets = TargetsFromScale(mechanism, kPaperScale);
  const WholeMechanismProblem problem(mechanism, spec);
  EXPECT_EQ(problem.parameter_count(), 11);
  EXPECT_EQ(problem.residual_count(), 4 * 161);
  // At the start the residuals are (q − 1) × the initial variation / tolerance.
  Eigen::VectorXd r(problem.residual_count());
  ASSERT_TRUE(problem.Residuals(problem.start().data(), r.data(), nullptr));
  EXPECT_GT(r.cwiseAbs().maxCoeff(), 10.0);
}

// Outside the domain (a design that cannot assemble, a non-finite parameter) Residuals is false.
TEST(WholeMechanismProblemTest, DesignsThatCannotAssembleAreOutsideTheDomain) {
  const Mechanism mechanism = testing::LoadExample("paper_3link_rear.yaml");
  WholeMechanismSpec spec;
  spec.targets = TargetsFromScale(mechanism, kPaperScale);
  spec.bounded = false;
  const WholeMechanismProblem problem(mechanism, spec);
  Eigen::VectorXd x = problem.start();
  Eigen::VectorXd r(problem.residual_count());
  // A 5 mm toe link (its inner joint next to its outer one, parameters 4..6) locks up long before
  // ±80 mm of travel.
  x(4) = -70.0;
  x(5) = 560.0;
  x(6) = -45.0;
  EXPECT_FALSE(problem.Residuals(x.data(), r.data(), nullptr));
  x = problem.start();
  x(0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(problem.Residuals(x.data(), r.data(), nullptr));
}

TEST(WholeMechanismProblemTest, TargetsMustMatchTheGrid) {
  const Mechanism mechanism = testing::LoadExample("paper_3link_rear.yaml");
  WholeMechanismSpec spec;
  spec.targets = TargetsFromScale(mechanism, kPaperScale);
  spec.targets[1].target.pop_back();
  EXPECT_THROW(WholeMechanismProblem(mechanism, spec), InputError);
}

}  // namespace
}  // namespace suspopt
