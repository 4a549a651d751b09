#include "core/opt/parameter_covariance.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/opt/autodiff_problem.h"
#include "test_problems.h"

namespace suspopt {
namespace {

constexpr double kT[] = {0.0, 1.0, 2.0, 3.0, 4.0, 6.0};
constexpr double kY[] = {1.1, 2.9, 5.2, 6.8, 9.1, 13.2};

// A straight line y = a + b t through six points.
struct Line {
  static constexpr int kParameters = 2;
  static constexpr int kResiduals = 6;
  template <class T>
  bool operator()(const T* p, T* r) const {
    for (int k = 0; k < kResiduals; ++k) r[k] = p[0] + p[1] * kT[k] - kY[k];
    return true;
  }
};

// Only a + b is seen: (1, −1) is a direction the data cannot tell.
struct Sum {
  static constexpr int kParameters = 2;
  static constexpr int kResiduals = 6;
  template <class T>
  bool operator()(const T* p, T* r) const {
    for (int k = 0; k < kResiduals; ++k) r[k] = (p[0] + p[1]) * kT[k] - kY[k];
    return true;
  }
};

// Residuals that cannot be evaluated anywhere.
struct Refusing {
  static constexpr int kParameters = 1;
  static constexpr int kResiduals = 3;
  template <class T>
  bool operator()(const T*, T*) const {
    return false;
  }
};

// The closed form of the straight-line fit: with S_tt = Σ(t − t̄)², var b = s²/S_tt,
// var a = s² Σt² / (m S_tt), cov(a, b) = −s² t̄ / S_tt, s² = Σ r² / (m − 2) at the fit.
TEST(ParameterCovarianceTest, StraightLineMatchesTheClosedForm) {
  const int m = 6;
  double t_mean = 0.0, y_mean = 0.0, tt = 0.0;
  for (int k = 0; k < m; ++k) {
    t_mean += kT[k] / m;
    y_mean += kY[k] / m;
    tt += kT[k] * kT[k];
  }
  double s_tt = 0.0, s_ty = 0.0;
  for (int k = 0; k < m; ++k) {
    s_tt += (kT[k] - t_mean) * (kT[k] - t_mean);
    s_ty += (kT[k] - t_mean) * (kY[k] - y_mean);
  }
  const double b = s_ty / s_tt;
  const double a = y_mean - b * t_mean;
  double rss = 0.0;
  for (int k = 0; k < m; ++k) rss += std::pow(a + b * kT[k] - kY[k], 2);
  const double s2 = rss / (m - 2);

  const AutoDiffProblem<Line> problem("line", Eigen::Vector2d(0.0, 0.0));
  const auto covariance = LeastSquaresCovariance(problem, Eigen::Vector2d(a, b));
  ASSERT_TRUE(covariance.has_value());
  EXPECT_EQ(covariance->rank, 2);
  EXPECT_EQ(covariance->degrees_of_freedom, 4);
  EXPECT_NEAR(covariance->residual_variance, s2, 1e-14);
  EXPECT_NEAR(covariance->covariance(1, 1), s2 / s_tt, 1e-14);
  EXPECT_NEAR(covariance->covariance(0, 0), s2 * tt / (m * s_tt), 1e-14);
  EXPECT_NEAR(covariance->covariance(0, 1), -s2 * t_mean / s_tt, 1e-14);
  EXPECT_NEAR(covariance->covariance(1, 0), covariance->covariance(0, 1), 1e-15);
  EXPECT_NEAR(covariance->standard_errors(1), std::sqrt(s2 / s_tt), 1e-14);
  EXPECT_TRUE(std::isfinite(covariance->condition_number));
  EXPECT_GT(covariance->condition_number, 1.0);
}

// A direction the Jacobian maps to nothing makes both parameters undetermined, and is the weakest
// direction (1, −1)/√2 up to sign.
TEST(ParameterCovarianceTest, AnUnseenDirectionLeavesItsParametersUndetermined) {
  const AutoDiffProblem<Sum> problem("sum", Eigen::Vector2d(0.0, 0.0));
  const auto covariance = LeastSquaresCovariance(problem, Eigen::Vector2d(1.0, 1.0));
  ASSERT_TRUE(covariance.has_value());
  EXPECT_EQ(covariance->rank, 1);
  EXPECT_TRUE(std::isinf(covariance->standard_errors(0)));
  EXPECT_TRUE(std::isinf(covariance->standard_errors(1)));
  EXPECT_TRUE(std::isinf(covariance->condition_number));
  EXPECT_NEAR(std::abs(covariance->weakest_direction(0)), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(covariance->weakest_direction(0) + covariance->weakest_direction(1), 0.0, 1e-12);
}

// No estimate where the problem cannot give one.
TEST(ParameterCovarianceTest, NoneWithoutResidualsOrWhereTheyFail) {
  const AutoDiffProblem<Refusing> refusing("refusing", Eigen::VectorXd::Zero(1));
  EXPECT_FALSE(LeastSquaresCovariance(refusing, refusing.start()).has_value());
  const testing::FailingProblem square;  // two residuals, two parameters
  EXPECT_FALSE(LeastSquaresCovariance(square, square.start()).has_value());
  const testing::Hs071Problem hs71;  // an objective, no residuals
  EXPECT_FALSE(LeastSquaresCovariance(hs71, hs71.start()).has_value());
  const AutoDiffProblem<Line> line("line", Eigen::Vector2d(0.0, 0.0));
  EXPECT_FALSE(LeastSquaresCovariance(line, Eigen::Vector3d(0.0, 0.0, 0.0)).has_value());
}

}  // namespace
}  // namespace suspopt
