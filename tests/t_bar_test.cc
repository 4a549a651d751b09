// The T-bar's pose (core/kinematics/t_bar.h) against what defines it: a pose recovered from the
// drop points it places, the rigid T kept, the exact derivatives against central differences,
// and a refusal where the drop links cannot reach.
#include "core/kinematics/t_bar.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>

namespace suspopt {
namespace {

// The pullrod example's T, its drop links 120 mm up to points of the rockers.
TBarInfo Bar() {
  TBarInfo bar{.name = "t_bar",
               .pivot = Vec3(-240.0, 0.0, -160.0),
               .ends = {Vec3(-40.0, 360.0, -160.0), Vec3(-40.0, -360.0, -160.0)},
               .drop_length = {120.0, 120.0}};
  bar.stem = (0.5 * (bar.ends[0] + bar.ends[1]) - bar.pivot).normalized();
  return bar;
}

// Drop points that put the T at `pose`: each the end moved by its drop link's length along a
// fixed direction.
std::array<Vec3, 2> DropsAt(const TBarInfo& bar, const TBarPose& pose, double lift = 0.0) {
  const auto ends = TBarEnds<double>(bar, pose.heave_rad, pose.twist_rad);
  const Vec3 up = Vec3(0.1, 0.05, 1.0).normalized();
  return {ends[0] + bar.drop_length[0] * up + Vec3(0.0, 0.0, lift),
          ends[1] + bar.drop_length[1] * up};
}

TEST(TBarTest, RecoversThePoseItsDropPointsGive) {
  const TBarInfo bar = Bar();
  const TBarPose target{.heave_rad = 0.08, .twist_rad = -0.15};
  const auto pose = SolveTBar(bar, DropsAt(bar, target), TBarPose{});
  ASSERT_TRUE(pose.has_value());
  EXPECT_NEAR(pose->heave_rad, target.heave_rad, 1e-10);
  EXPECT_NEAR(pose->twist_rad, target.twist_rad, 1e-10);
  // The T stays rigid: both ends keep their distances from the pivot and from each other.
  const auto ends = TBarEnds<double>(bar, pose->heave_rad, pose->twist_rad);
  EXPECT_NEAR((ends[0] - ends[1]).norm(), 720.0, 1e-9);
  EXPECT_NEAR((ends[0] - bar.pivot).norm(), (bar.ends[0] - bar.pivot).norm(), 1e-9);
  // The crossbar's midpoint stays on the centre plane.
  EXPECT_NEAR((0.5 * (ends[0] + ends[1])).y(), 0.0, 1e-12);
}

TEST(TBarTest, ThePoseJetsAreTheImplicitDerivatives) {
  using Jet = ceres::Jet<double, 2>;
  const TBarInfo bar = Bar();
  const TBarPose at{.heave_rad = 0.05, .twist_rad = 0.1};
  const std::array<Vec3, 2> drops = DropsAt(bar, at);
  // The left drop point moves along (0, 0, 1) with the first slot, the right along (1, 0, 1)
  // with the second.
  const std::array<Vec3, 2> moves = {Vec3(0.0, 0.0, 1.0), Vec3(1.0, 0.0, 1.0)};
  std::array<Vec3Of<Jet>, 2> jets;
  for (int i = 0; i < 2; ++i) {
    for (int c = 0; c < 3; ++c) {
      jets[i](c) = Jet(drops[i](c));
      jets[i](c).v(i) = moves[i](c);
    }
  }
  const auto pose = SolveTBar(bar, drops, TBarPose{});
  ASSERT_TRUE(pose.has_value());
  const std::array<Jet, 2> q = TBarPoseJets<Jet>(bar, jets, *pose);
  const double h = 1e-5;
  for (int i = 0; i < 2; ++i) {
    std::array<Vec3, 2> plus = drops, minus = drops;
    plus[i] += h * moves[i];
    minus[i] -= h * moves[i];
    const auto p = SolveTBar(bar, plus, *pose);
    const auto m = SolveTBar(bar, minus, *pose);
    ASSERT_TRUE(p && m);
    EXPECT_NEAR(q[0].v(i), (p->heave_rad - m->heave_rad) / (2.0 * h), 1e-8);
    EXPECT_NEAR(q[1].v(i), (p->twist_rad - m->twist_rad) / (2.0 * h), 1e-8);
  }
  EXPECT_NEAR(q[0].a, pose->heave_rad, 1e-14);
}

TEST(TBarTest, DropPointsOutOfReachGiveNoPose) {
  const TBarInfo bar = Bar();
  // The left drop point 2 m above its end: no turn of the T brings the end within 120 mm.
  EXPECT_FALSE(SolveTBar(bar, DropsAt(bar, TBarPose{}, 2000.0), TBarPose{}).has_value());
}

}  // namespace
}  // namespace suspopt
