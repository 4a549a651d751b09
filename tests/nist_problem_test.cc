#include "problems/testsets/nist_problem.h"

#include <gtest/gtest.h>

#include "core/common/error.h"

namespace suspopt {
namespace {

std::string DataPath(const std::string& name) {
  return std::string(SUSPOPT_DATA_DIR) + "/nist/" + name + ".dat";
}

class NistProblemTest : public ::testing::TestWithParam<std::string> {};

// At the certified parameters the residual sum of squares is the certified one: 1e-6 relative,
// with a floor of 1e-20 for Lanczos1, whose certified RSS (1.4e-25) is below what 11-digit
// parameters reproduce.
TEST_P(NistProblemTest, CertifiedParametersGiveTheCertifiedRss) {
  const NistDataset dataset = ReadNistDataset(DataPath(GetParam()));
  const NistProblem problem(dataset, 1);
  Eigen::VectorXd r(problem.residual_count());
  ASSERT_TRUE(problem.Residuals(dataset.certified.data(), r.data(), nullptr));
  EXPECT_NEAR(r.squaredNorm(), dataset.certified_rss, std::max(1e-6 * dataset.certified_rss, 1e-20))
      << GetParam();
}

// Automatic derivatives against central differences at start 2.
TEST_P(NistProblemTest, JacobianMatchesCentralDifferences) {
  const NistProblem problem(ReadNistDataset(DataPath(GetParam())), 2);
  const int m = problem.residual_count(), n = problem.parameter_count();
  const Eigen::VectorXd b = problem.start();
  Eigen::VectorXd r(m), plus(m), minus(m);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> j(m, n);
  ASSERT_TRUE(problem.Residuals(b.data(), r.data(), j.data()));
  for (int k = 0; k < n; ++k) {
    const double h = b(k) != 0.0 ? 1e-7 * std::abs(b(k)) : 1e-9;
    Eigen::VectorXd bp = b, bm = b;
    bp(k) += h;
    bm(k) -= h;
    ASSERT_TRUE(problem.Residuals(bp.data(), plus.data(), nullptr));
    ASSERT_TRUE(problem.Residuals(bm.data(), minus.data(), nullptr));
    const Eigen::VectorXd numeric = (plus - minus) / (2.0 * h);
    EXPECT_LT((numeric - j.col(k)).norm(), 1e-5 * std::max(1.0, j.col(k).norm()))
        << GetParam() << " parameter " << k;
  }
}

// The exact Hessian of ½‖r‖² against central differences of its exact gradient Jᵀr, at both
// starts: columns agree to 1e-6 relative to the column's size (the step's truncation error is
// O(h²) relative, far below that; the difference quotient's rounding ~1e-16/h ≈ 1e-9 relative).
TEST_P(NistProblemTest, HessianMatchesCentralDifferencesOfTheGradient) {
  for (int start : {1, 2}) {
    const NistProblem problem(ReadNistDataset(DataPath(GetParam())), start);
    const int n = problem.parameter_count();
    const Eigen::VectorXd b = problem.start();
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> h(n, n);
    ASSERT_TRUE(problem.LagrangianHessian(b.data(), 1.0, nullptr, h.data()));
    EXPECT_LT((h - h.transpose()).norm(), 1e-12 * h.norm());
    Eigen::VectorXd gp(n), gm(n);
    double f;
    for (int k = 0; k < n; ++k) {
      const double step = b(k) != 0.0 ? 1e-6 * std::abs(b(k)) : 1e-8;
      Eigen::VectorXd bp = b, bm = b;
      bp(k) += step;
      bm(k) -= step;
      ASSERT_TRUE(problem.Objective(bp.data(), &f, gp.data()));
      ASSERT_TRUE(problem.Objective(bm.data(), &f, gm.data()));
      const Eigen::VectorXd numeric = (gp - gm) / (2.0 * step);
      EXPECT_LT((numeric - h.col(k)).norm(), 1e-6 * std::max(1.0, h.col(k).norm()))
          << GetParam() << " start " << start << " parameter " << k;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(All, NistProblemTest, ::testing::ValuesIn(NistDatasetNames()));

TEST(NistDatasetTest, ReadsTheHeader) {
  const NistDataset d = ReadNistDataset(DataPath("Misra1a"));
  EXPECT_EQ(d.name, "Misra1a");
  EXPECT_EQ(d.parameter_count(), 2);
  EXPECT_EQ(d.observation_count(), 14);
  EXPECT_DOUBLE_EQ(d.starts[0](0), 500.0);
  EXPECT_DOUBLE_EQ(d.starts[1](1), 0.0005);
  EXPECT_DOUBLE_EQ(d.certified(0), 2.3894212918E+02);
  EXPECT_DOUBLE_EQ(d.certified_rss, 1.2455138894E-01);
  const NistDataset nelson = ReadNistDataset(DataPath("Nelson"));
  EXPECT_EQ(nelson.x.cols(), 2);
  EXPECT_EQ(nelson.observation_count(), 128);
}

TEST(NistDatasetTest, LogRelativeError) {
  const Eigen::Vector2d certified(100.0, 0.5);
  EXPECT_DOUBLE_EQ(LogRelativeError(certified, certified), 11.0);
  EXPECT_NEAR(LogRelativeError(Eigen::Vector2d(100.01, 0.5), certified), 4.0, 1e-9);
  EXPECT_NEAR(LogRelativeError(Eigen::Vector2d(100.0, 0.4), certified), -std::log10(0.2), 1e-12);
  EXPECT_DOUBLE_EQ(LogRelativeError(Eigen::Vector2d(1e9, 0.5), certified), 0.0);
}

TEST(NistDatasetTest, MissingFileAndUnknownModelAreErrors) {
  EXPECT_THROW(ReadNistDataset("/nonexistent/Misra1a.dat"), InputError);
  NistDataset d = ReadNistDataset(DataPath("Misra1a"));
  d.name = "Unknown";
  EXPECT_THROW(NistProblem(d, 1), InputError);
}

}  // namespace
}  // namespace suspopt
