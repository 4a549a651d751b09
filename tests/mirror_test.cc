// A corner mirrored through the centre plane is the same corner on the other side: every channel
// of every example agrees with the original's, a lateral coordinate negated (an independent check
// of the per-side sign conventions of docs/conventions.md), and mirroring twice gives the file
// back.
#include "core/kinematics/mirror.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/kinematics/channel.h"
#include "core/kinematics/mechanism.h"
#include "core/kinematics/newton_sweep.h"
#include "test_support.h"

namespace suspopt {
namespace {

// Channels the mirror negates (docs/conventions.md): a lateral coordinate in the file's frame
// (y), the steer angle (a left turn is positive on either side), and the paper's own quantities,
// which read the frame's y directly (δ and γ divide by Y_Gd − Y_Gs; E is Y_K). Every other
// channel is a per-side quantity the mirror keeps.
bool IsNegated(const std::string& name) {
  return name.find("_y_mm") != std::string::npos || name == "steer_deg" ||
         name == "paper_delta_deg" || name == "paper_gamma_deg" || name == "paper_d_delta_deg" ||
         name == "paper_d_gamma_deg" || name == "paper_dE_mm";
}

TEST(MirrorTest, TheMirroredCornerHasTheSameCurves) {
  for (const std::string& file : testing::AnalysisExampleFiles()) {
    const Mechanism original = testing::LoadExample(file);
    const Mechanism mirrored(Mirrored(original.description()));
    const std::vector<Channel> channels = ApplicableChannels(original);
    ASSERT_EQ(ApplicableChannels(mirrored).size(), channels.size()) << file;
    SweepData a(TravelGrid::FromRange(original.description().travel), true);
    SweepData b(TravelGrid::FromRange(mirrored.description().travel), true);
    RunSweep(original, testing::TightNewtonOptions(), a);
    RunSweep(mirrored, testing::TightNewtonOptions(), b);
    ASSERT_TRUE(a.complete() && b.complete()) << file;
    const ChannelTable ta = ComputeChannelTable(original, a, channels);
    const ChannelTable tb = ComputeChannelTable(mirrored, b, channels);
    for (std::size_t c = 0; c < channels.size(); ++c) {
      const std::string name(channels[c].name);
      const double sign = IsNegated(name) ? -1.0 : 1.0;
      double worst = 0.0, scale = 0.0;
      for (std::size_t i = 0; i < ta.size(); ++i) {
        const double x = ta.columns[c][i], y = tb.columns[c][i];
        if (std::isnan(x) && std::isnan(y)) continue;
        worst = std::max(worst, std::abs(sign * x - y));
        scale = std::max(scale, std::abs(x));
      }
      EXPECT_LE(worst, 1e-9 * std::max(1.0, scale)) << file << " " << name;
    }
  }
}

TEST(MirrorTest, MirroringTwiceGivesTheCornerBack) {
  for (const std::string& file : testing::ExampleFiles()) {
    const MechanismDescription d = testing::LoadExample(file).description();
    const MechanismDescription twice = Mirrored(Mirrored(d));
    const Mechanism m(twice);
    ASSERT_EQ(m.chassis_joints().size(), testing::LoadExample(file).chassis_joints().size());
    for (std::size_t j = 0; j < m.chassis_joints().size(); ++j) {
      EXPECT_EQ(m.chassis_joints()[j].position,
                testing::LoadExample(file).chassis_joints()[j].position)
          << file;
    }
    EXPECT_EQ(twice.wheel.center, d.wheel.center) << file;
    const Mechanism once(Mirrored(d));
    EXPECT_DOUBLE_EQ(once.description().wheel.center.y(), -d.wheel.center.y()) << file;
  }
}

// An axle file's corner carries its axle block through the mirror: the T-bar's points reflect with
// the corner's.
TEST(MirrorTest, TheAxleBlockIsReflectedWithTheCorner) {
  const MechanismDescription d = testing::LoadExample("pullrod_axle.yaml").description();
  const MechanismDescription m = Mirrored(d);
  const TBarDescription& a = *d.axle->t_bar;
  const TBarDescription& b = *m.axle->t_bar;
  EXPECT_EQ(b.pivot, Vec3(a.pivot.x(), -a.pivot.y(), a.pivot.z()));
  EXPECT_EQ(b.left.end, Vec3(a.left.end.x(), -a.left.end.y(), a.left.end.z()));
  EXPECT_EQ(b.left.drop.point,
            Vec3(a.left.drop.point.x(), -a.left.drop.point.y(), a.left.drop.point.z()));
  EXPECT_EQ(Mirrored(m).axle->t_bar->left.end, a.left.end);
}

}  // namespace
}  // namespace suspopt
