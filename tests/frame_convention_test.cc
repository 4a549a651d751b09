#include "core/kinematics/frame_convention.h"

#include <gtest/gtest.h>

#include "core/common/error.h"

namespace suspopt {
namespace {

TEST(FrameConventionTest, IsoFrameIsRightHanded) {
  const FrameConvention frame = FrameConvention::Parse("forward", "left");
  EXPECT_EQ(frame.Forward(), Vec3::UnitX());
  EXPECT_EQ(frame.Left(), Vec3::UnitY());
  EXPECT_DOUBLE_EQ(frame.Forward().cross(frame.Left()).dot(FrameConvention::Up()), 1.0);
}

TEST(FrameConventionTest, RearwardRightIsRightHanded) {
  const FrameConvention frame = FrameConvention::Parse("rearward", "right");
  EXPECT_EQ(frame.Forward(), -Vec3::UnitX());
  EXPECT_EQ(frame.Left(), -Vec3::UnitY());
  EXPECT_DOUBLE_EQ(frame.Forward().cross(frame.Left()).dot(FrameConvention::Up()), 1.0);
}

struct BadFrame {
  const char* x;
  const char* y;
  const char* message;
};

class BadFrameTest : public ::testing::TestWithParam<BadFrame> {};

TEST_P(BadFrameTest, IsRejectedWithReason) {
  try {
    FrameConvention::Parse(GetParam().x, GetParam().y);
    FAIL() << "accepted {x: " << GetParam().x << ", y: " << GetParam().y << "}";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(GetParam().message), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(All, BadFrameTest,
                         ::testing::Values(BadFrame{"forward", "right", "left-handed"},
                                           BadFrame{"rearward", "left", "left-handed"},
                                           BadFrame{"up", "left", "'forward' or 'rearward'"},
                                           BadFrame{"forward", "down", "'left' or 'right'"}));

}  // namespace
}  // namespace suspopt
