#include "core/opt/first_order_error.h"

#include <gtest/gtest.h>

#include <cmath>

#include "test_problems.h"

namespace suspopt {
namespace {

// Without anything active the error is |∇f|∞; on the bounded Rosenbrock at its optimum (0.5,
// 0.25) the gradient (−0.5, 0) pushes against the bound x1 ≤ 0.5, which a multiplier of the right
// sign takes: 0. At (0.5, 0), on the same bound, ∇f = (24.5, −25) points away from it: no
// multiplier of the right sign helps, and the error is 25.
TEST(FirstOrderErrorTest, BoundsTakeOnlyTheGradientThatPushesOnThem) {
  const testing::RosenbrockProblem free;
  EXPECT_NEAR(FirstOrderError(free, Eigen::Vector2d(0.5, 0.0)), 25.0, 1e-12);
  const testing::BoundedRosenbrockProblem bounded;
  EXPECT_NEAR(FirstOrderError(bounded, Eigen::Vector2d(0.5, 0.25)), 0.0, 1e-12);
  EXPECT_NEAR(FirstOrderError(bounded, Eigen::Vector2d(0.5, 0.0)), 25.0, 1e-12);
}

// HS71 at (1, 4, 4, 1): ∇f = (10, 1, 2, 9); active are x1 ≥ 1 and x4 ≥ 1 and the equality
// Σ x² = 40 (normal (2, 8, 8, 2), violated but an equality's multiplier applies anywhere); the
// product x1 x2 x3 x4 = 16 is not at its bound 25. Rows 2 and 3 see the equality only, through 8b,
// which cannot be both 1 and 2: the best fit leaves ∓0.5 there, and the bounds' multipliers take
// rows 1 and 4 with the right sign. So the error is 0.5. (At the start (1, 5, 5, 1) x2 and x3 sit
// on their upper bounds, whose multipliers take those rows: 0 there.) At HS71's solution (from
// the source, to 9 digits) it is at the level of those digits' rounding.
TEST(FirstOrderErrorTest, HS71ByHand) {
  const testing::Hs071Problem hs71;
  EXPECT_NEAR(FirstOrderError(hs71, Eigen::Vector4d(1.0, 4.0, 4.0, 1.0)), 0.5, 1e-12);
  EXPECT_NEAR(FirstOrderError(hs71, hs71.start()), 0.0, 1e-12);
  const Eigen::Vector4d solution(1.0, 4.742999643, 3.821149978, 1.379408293);
  EXPECT_LT(FirstOrderError(hs71, solution), 1e-6);
  // Off the solution along the equality's surface the error is not small.
  EXPECT_GT(
      FirstOrderError(hs71, Eigen::Vector4d(1.0, 4.5, 3.8, std::sqrt(40.0 - 1.0 - 20.25 - 14.44))),
      1e-2);
}

// A gradient that cannot be evaluated gives no error.
TEST(FirstOrderErrorTest, IsNaNWhereTheGradientFails) {
  const testing::FailingProblem failing;
  EXPECT_TRUE(std::isnan(FirstOrderError(failing, failing.start())));
}

}  // namespace
}  // namespace suspopt
