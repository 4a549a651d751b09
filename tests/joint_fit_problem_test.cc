#include "problems/joint_fit_problem.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "core/common/error.h"

namespace suspopt {
namespace {

// Points of a sphere (centre, radius) along a bent path, so that the fit is well posed.
Eigen::Matrix3Xd SpherePath(const Vec3& centre, double radius, int count) {
  Eigen::Matrix3Xd points(3, count);
  for (int k = 0; k < count; ++k) {
    const double a = -0.4 + 0.8 * k / (count - 1);
    const double b = 0.3 * std::sin(3.0 * a);
    points.col(k) =
        centre + radius * Vec3(std::sin(b), std::cos(a) * std::cos(b), std::sin(a) * std::cos(b));
  }
  return points;
}

// Points of a circle about the axis through `centre` along `axis`.
Eigen::Matrix3Xd CirclePath(const Vec3& centre, const Vec3& axis, double radius, int count) {
  const Vec3 u = axis.unitOrthogonal(), v = axis.normalized().cross(u);
  Eigen::Matrix3Xd points(3, count);
  for (int k = 0; k < count; ++k) {
    const double a = -0.3 + 0.6 * k / (count - 1);
    points.col(k) = centre + radius * (std::cos(a) * u + std::sin(a) * v);
  }
  return points;
}

JointFitSpec SphereSpec() {
  JointFitSpec spec;
  spec.joint_id = "link.inner";
  spec.carrier_points = {"outer"};
  spec.trajectories = {SpherePath(Vec3(10.0, 300.0, -40.0), 280.0, 41)};
  spec.base_joint = Vec3(25.0, 290.0, -30.0);
  return spec;
}

TEST(JointFitProblemTest, ResidualsVanishAtTheTrueCentre) {
  const JointFitProblem problem(SphereSpec());
  EXPECT_EQ(problem.parameter_count(), 3);
  EXPECT_EQ(problem.residual_count(), 41);
  EXPECT_EQ(problem.frozen_basis().cols(), 0);
  const Eigen::VectorXd x = problem.ParametersFor(Vec3(10.0, 300.0, -40.0));
  Eigen::VectorXd r(problem.residual_count());
  ASSERT_TRUE(problem.Residuals(x.data(), r.data(), nullptr));
  EXPECT_LT(r.cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_NEAR(problem.LengthsFor(Vec3(10.0, 300.0, -40.0))[0], 280.0, 1e-10);
}

TEST(JointFitProblemTest, JacobianMatchesCentralDifferences) {
  const JointFitProblem problem(SphereSpec());
  const Eigen::VectorXd x = Eigen::Vector3d(3.0, -7.0, 2.0);
  const int m = problem.residual_count(), n = problem.parameter_count();
  Eigen::VectorXd r(m), plus(m), minus(m);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> j(m, n);
  ASSERT_TRUE(problem.Residuals(x.data(), r.data(), j.data()));
  for (int c = 0; c < n; ++c) {
    Eigen::VectorXd xp = x, xm = x;
    xp(c) += 1e-5;
    xm(c) -= 1e-5;
    problem.Residuals(xp.data(), plus.data(), nullptr);
    problem.Residuals(xm.data(), minus.data(), nullptr);
    EXPECT_LT(((plus - minus) / 2e-5 - j.col(c)).cwiseAbs().maxCoeff(), 1e-7) << c;
  }
}

TEST(JointFitProblemTest, HessianMatchesDifferencesOfTheGradient) {
  JointFitSpec spec = SphereSpec();
  spec.trajectories[0].row(0).array() += 0.5 * spec.trajectories[0].row(1).array().sin();  // r ≠ 0
  const JointFitProblem problem(spec);
  const Eigen::VectorXd x = Eigen::Vector3d(3.0, -7.0, 2.0);
  Eigen::Matrix<double, 3, 3, Eigen::RowMajor> h;
  ASSERT_TRUE(problem.has_hessian());
  ASSERT_TRUE(problem.LagrangianHessian(x.data(), 2.0, nullptr, h.data()));
  for (int c = 0; c < 3; ++c) {
    Eigen::VectorXd xp = x, xm = x;
    xp(c) += 1e-5;
    xm(c) -= 1e-5;
    Eigen::Vector3d gp, gm;
    double f;
    problem.Objective(xp.data(), &f, gp.data());
    problem.Objective(xm.data(), &f, gm.data());
    EXPECT_LT((2.0 * (gp - gm) / 2e-5 - h.col(c)).cwiseAbs().maxCoeff(), 1e-5 * h.norm()) << c;
  }
}

TEST(JointFitProblemTest, RevoluteJointFreezesTheAxisOfTheCircle) {
  JointFitSpec spec;
  spec.joint_id = "arm.front";
  spec.carrier_points = {"ball"};
  const Vec3 axis = Vec3(1.0, 0.02, 0.05).normalized();
  spec.trajectories = {CirclePath(Vec3(0.0, 300.0, -60.0), axis, 260.0, 33)};
  spec.base_joint = Vec3(150.0, 310.0, -50.0);
  spec.revolute = true;
  const JointFitProblem problem(spec);
  ASSERT_TRUE(problem.revolute_axis().has_value());
  EXPECT_GT(std::abs(problem.revolute_axis()->dot(axis)), 1.0 - 1e-12);
  EXPECT_EQ(problem.frozen_basis().cols(), 1);
  EXPECT_EQ(problem.parameter_count(), 2);
  EXPECT_LT((problem.free_basis().transpose() * axis).norm(), 1e-12);
  // A circle is exactly rank-deficient along its axis: the ratio is at rounding level.
  EXPECT_LT(problem.singular_values()(2) / problem.singular_values()(0), 1e-10);

  spec.guarded = false;
  const JointFitProblem unguarded(spec);
  EXPECT_EQ(unguarded.parameter_count(), 3);
  EXPECT_TRUE(std::isinf(unguarded.max_move_mm()));
}

TEST(JointFitProblemTest, EnvelopeBecomesLinearConstraints) {
  JointFitSpec spec = SphereSpec();
  spec.envelope = Box{spec.base_joint - Vec3::Constant(5.0), spec.base_joint + Vec3(5.0, 6.0, 7.0)};
  spec.enforce_envelope = true;
  const JointFitProblem problem(spec);
  ASSERT_EQ(problem.constraint_count(), 3);
  EXPECT_TRUE(problem.constraint_is_linear(0));
  EXPECT_EQ(problem.constraint_upper(), Eigen::Vector3d(5.0, 6.0, 7.0));
  const Eigen::VectorXd x = problem.ParametersFor(spec.base_joint + Vec3(1.0, 2.0, 3.0));
  Eigen::Vector3d c;
  Eigen::Matrix<double, 3, 3, Eigen::RowMajor> j;
  ASSERT_TRUE(problem.Constraints(x.data(), c.data(), j.data()));
  EXPECT_LT((c - Vec3(1.0, 2.0, 3.0)).norm(), 1e-12);
  EXPECT_LT((j - problem.free_basis()).norm(), 1e-15);
  EXPECT_EQ(problem.lower_bounds(), Eigen::VectorXd::Constant(3, -200.0));
}

TEST(JointFitProblemTest, RejectsDegenerateInput) {
  JointFitSpec few = SphereSpec();
  few.trajectories[0] = few.trajectories[0].leftCols(3).eval();  // eval: no aliasing
  EXPECT_THROW(JointFitProblem{few}, InputError);
  JointFitSpec still = SphereSpec();
  still.trajectories[0] = Eigen::Matrix3Xd::Constant(3, 10, 1.0);
  EXPECT_THROW(JointFitProblem{still}, InputError);
}

}  // namespace
}  // namespace suspopt
