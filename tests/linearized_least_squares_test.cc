#include "solvers/linearized_least_squares.h"

#include <gtest/gtest.h>

#include "problems/joint_fit_problem.h"
#include "test_problems.h"

namespace suspopt {
namespace {

JointFitSpec Sphere(const Vec3& base) {
  JointFitSpec spec;
  spec.joint_id = "link.inner";
  spec.carrier_points = {"outer"};
  Eigen::Matrix3Xd points(3, 41);
  for (int k = 0; k < 41; ++k) {
    const double a = -0.4 + 0.02 * k, b = 0.3 * std::sin(3.0 * a);
    points.col(k) = Vec3(10.0, 300.0, -40.0) +
                    280.0 * Vec3(std::sin(b), std::cos(a) * std::cos(b), std::sin(a) * std::cos(b));
  }
  spec.trajectories = {points};
  spec.base_joint = base;
  return spec;
}

TEST(LinearizedLeastSquaresTest, RecoversASphereCentreFromAnyBase) {
  for (const Vec3& base :
       {Vec3(10.0, 300.0, -40.0), Vec3(30.0, 280.0, -20.0), Vec3(-60.0, 150.0, 50.0)}) {
    const JointFitProblem problem(Sphere(base));
    const SolverSummary s = LinearizedLeastSquares().Solve(problem);
    ASSERT_EQ(s.status, SolverStatus::kConverged) << s.BriefReport();
    EXPECT_LT((problem.Joint(s.parameters.data()) - Vec3(10.0, 300.0, -40.0)).norm(), 1e-8);
    EXPECT_LT(s.final_cost, 1e-16);
    EXPECT_EQ(s.iterations, 1);
  }
}

// Noisy data far from any sphere of moderate size: the guarded correction stops at max_move.
TEST(LinearizedLeastSquaresTest, GuardLimitsTheCorrection) {
  JointFitSpec spec = Sphere(Vec3(10.0, 300.0, -40.0));
  Eigen::Matrix3Xd& t = spec.trajectories[0];
  for (Eigen::Index k = 0; k < t.cols(); ++k) t(0, k) = 10.0 + 0.001 * static_cast<double>(k % 3);
  spec.max_move_mm = 50.0;
  const JointFitProblem guarded(spec);
  const SolverSummary s = LinearizedLeastSquares().Solve(guarded);
  ASSERT_EQ(s.status, SolverStatus::kConverged);
  EXPECT_NEAR((guarded.Joint(s.parameters.data()) - spec.base_joint).norm(), 50.0, 1e-6);
  EXPECT_NE(s.message.find("limited"), std::string::npos) << s.message;
  spec.guarded = false;
  const JointFitProblem unguarded(spec);
  const SolverSummary u = LinearizedLeastSquares().Solve(unguarded);
  EXPECT_GT((unguarded.Joint(u.parameters.data()) - spec.base_joint).norm(), 1000.0);
}

TEST(LinearizedLeastSquaresTest, DeclinesOtherProblems) {
  const testing::RosenbrockProblem rosenbrock;
  EXPECT_NE(LinearizedLeastSquares().Unsupported(rosenbrock).find("linear least-squares form"),
            std::string::npos);
  const SolverSummary s = LinearizedLeastSquares().Solve(rosenbrock);
  EXPECT_EQ(s.status, SolverStatus::kUnsupported);
}

}  // namespace
}  // namespace suspopt
