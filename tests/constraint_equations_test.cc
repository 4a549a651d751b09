#include "core/kinematics/constraint_equations.h"

#include <gtest/gtest.h>

#include "test_support.h"

namespace suspopt {
namespace {

double& Coordinate(CarrierPose& pose, int k) {
  Vec3& point = k < 3 ? pose.g : (k < 6 ? pose.gs : pose.gd);
  return point[k % 3];
}

class ConstraintEquationsTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ConstraintEquationsTest, ResidualVanishesAtDesign) {
  const Mechanism mechanism = testing::LoadExample(GetParam());
  ConstraintResidual f;
  EvaluateConstraintEquations(mechanism, mechanism.design_pose(), &f, nullptr);
  // A strut row is a ~500 mm lever times a normal recovered from triad coordinates (rounding of
  // ~1e-15 relative, amplified by the triad's conditioning): a few 1e-12 mm.
  EXPECT_LT(f.cwiseAbs().maxCoeff(), 1e-11);
}

// The analytic Jacobian against central differences of the residual away from the solution
// (where all terms matter). Central differences with h = 1e-4 mm are accurate to about 1e-8.
TEST_P(ConstraintEquationsTest, JacobianMatchesCentralDifferences) {
  const Mechanism mechanism = testing::LoadExample(GetParam());
  CarrierPose pose = mechanism.design_pose();
  pose.g += Vec3(3.0, -2.0, 1.5);
  pose.gs += Vec3(-1.0, 2.5, 4.0);
  pose.gd += Vec3(2.0, 1.0, -3.0);
  ConstraintResidual f, f_plus, f_minus;
  ConstraintJacobian jacobian;
  EvaluateConstraintEquations(mechanism, pose, &f, &jacobian);
  ConstraintResidual f_check;
  EvaluateConstraintEquations(mechanism, pose, &f_check, nullptr);
  EXPECT_EQ(f, f_check);
  constexpr double h = 1e-4;
  for (int k = 0; k < kPoseCoordinates; ++k) {
    CarrierPose plus = pose, minus = pose;
    Coordinate(plus, k) += h;
    Coordinate(minus, k) -= h;
    EvaluateConstraintEquations(mechanism, plus, &f_plus, nullptr);
    EvaluateConstraintEquations(mechanism, minus, &f_minus, nullptr);
    const ConstraintResidual numeric = (f_plus - f_minus) / (2.0 * h);
    EXPECT_LT((numeric - jacobian.col(k)).cwiseAbs().maxCoeff(), 1e-7) << "column " << k;
  }
}

INSTANTIATE_TEST_SUITE_P(Examples, ConstraintEquationsTest,
                         ::testing::ValuesIn(testing::ExampleFiles()));

}  // namespace
}  // namespace suspopt
