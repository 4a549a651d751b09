#include "core/kinematics/travel_grid.h"

#include <gtest/gtest.h>

#include <limits>

#include "core/common/error.h"

namespace suspopt {
namespace {

TEST(TravelGridTest, PaperRangeHas161PositionsWithDesignInTheMiddle) {
  const TravelGrid grid = TravelGrid::FromRange({-80.0, 80.0, 1.0});
  ASSERT_EQ(grid.size(), 161u);
  EXPECT_EQ(grid.design_index, 80u);
  EXPECT_EQ(grid.travel[grid.design_index], 0.0);
  EXPECT_EQ(grid.travel.front(), -80.0);
  EXPECT_EQ(grid.travel.back(), 80.0);
}

TEST(TravelGridTest, EndsOffTheStepAreKept) {
  const TravelGrid grid = TravelGrid::FromRange({-25.0, 12.5, 10.0});
  const std::vector<double> expected = {-25.0, -20.0, -10.0, 0.0, 10.0, 12.5};
  EXPECT_EQ(grid.travel, expected);
  EXPECT_EQ(grid.design_index, 3u);
}

TEST(TravelGridTest, OneSidedRange) {
  const TravelGrid grid = TravelGrid::FromRange({0.0, 3.0, 1.0});
  EXPECT_EQ(grid.travel, (std::vector<double>{0.0, 1.0, 2.0, 3.0}));
  EXPECT_EQ(grid.design_index, 0u);
}

class BadTravelTest : public ::testing::TestWithParam<TravelRange> {};

TEST_P(BadTravelTest, IsRejected) { EXPECT_THROW(TravelGrid::FromRange(GetParam()), InputError); }

INSTANTIATE_TEST_SUITE_P(
    All, BadTravelTest,
    ::testing::Values(TravelRange{-80.0, 80.0, 0.0}, TravelRange{-80.0, 80.0, -1.0},
                      TravelRange{10.0, 80.0, 1.0}, TravelRange{-80.0, -10.0, 1.0},
                      TravelRange{0.0, 0.0, 1.0},
                      TravelRange{std::numeric_limits<double>::quiet_NaN(), 80.0, 1.0},
                      TravelRange{-80.0, 80.0, 1e-5}));

}  // namespace
}  // namespace suspopt
