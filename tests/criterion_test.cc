#include "core/kinematics/criterion.h"

#include <gtest/gtest.h>

#include "core/kinematics/channel.h"
#include "core/kinematics/imposed_trajectory.h"

namespace suspopt {
namespace {

// Each criterion reads a value channel that exists, in that channel's unit.
TEST(CriterionTest, EveryCriterionReadsAValueChannel) {
  ASSERT_EQ(PaperCriteria().size(), 4u);
  ASSERT_EQ(SteeringCriteria().size(), 3u);
  for (const Criterion& c : CriterionRegistry::Global().All()) {
    const Channel* channel = FindChannel(c.channel);
    ASSERT_NE(channel, nullptr) << c.name;
    EXPECT_EQ(channel->kind, Channel::Kind::kValue) << c.name;
    EXPECT_EQ(channel->unit, c.unit) << c.name;
    EXPECT_GT(c.tolerance, 0.0);
    ASSERT_NE(FindCriterion(c.name), nullptr);
    EXPECT_EQ(FindCriterion(c.name)->channel, c.channel);
    EXPECT_FALSE(c.sign.empty()) << c.name;
    // The paper's channels are variations already; the steering ones are absolute.
    EXPECT_EQ(c.from_design, c.group == CriterionGroup::kSteering) << c.name;
  }
  EXPECT_EQ(FindCriterion("no_such_criterion"), nullptr);
}

TEST(CriterionTest, ScaleCoefficientsAndTargetsByName) {
  const ScaleCoefficients q{0.5, 0.05, 0.3, 0.1, {}, 1.0};
  EXPECT_EQ(q.Of("track"), 0.5);
  EXPECT_EQ(q.Of("wheelbase"), 0.05);
  EXPECT_EQ(q.Of("camber"), 0.3);
  EXPECT_EQ(q.Of("toe"), 0.1);
  EXPECT_THROW(q.Of("caster"), std::out_of_range);
  ImposedTrajectory imposed;
  imposed.criterion_targets = {{"toe", {0.5}}};
  EXPECT_EQ(imposed.Target("toe"), std::vector<double>{0.5});
  EXPECT_THROW(imposed.Target("caster"), std::out_of_range);
}

}  // namespace
}  // namespace suspopt
