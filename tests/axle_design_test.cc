// An axle as a design: the points ForEachAxlePoint visits (and the coordinates it keeps), a
// design read back from its file, an explicit right corner that is the mirror's every column, and
// the mirrored bar's bearings kept one bar.
#include "core/kinematics/axle_design.h"

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "core/io/mechanism_file.h"
#include "core/kinematics/mirror.h"
#include "test_support.h"
#include "usecases/analyze.h"

namespace suspopt {
namespace {

AxleDesign Example(const std::string& file) { return LoadAxleDesign(testing::ExamplePath(file)); }

std::map<std::string, AxlePointRef> Visited(AxleDesign design,
                                            const std::vector<AxlePointGroup>& groups) {
  std::map<std::string, AxlePointRef> refs;
  ForEachAxlePoint(design, groups, [&](const AxlePointRef& ref, Vec3&) {
    refs.emplace(std::string(NameOf(ref.side)) + ":" + ref.name, ref);
  });
  return refs;
}

TEST(AxleDesignTest, VisitsEveryPointOfTheGroupsOnce) {
  const AxleDesign design = Example("pushrod_axle.yaml");
  const std::map<std::string, AxlePointRef> all =
      Visited(design, {kAxlePointGroups.begin(), kAxlePointGroups.end()});
  // Five chassis joints, the rocker's four points, the coil-over's two, the bar's bearing, arm
  // and drop link, the heave link's end: the left corner's only, the axle being mirrored.
  EXPECT_EQ(all.size(), 5u + 4u + 2u + 3u + 1u);
  for (const auto& [name, ref] : all) EXPECT_EQ(ref.side, Side::kLeft) << name;
  EXPECT_EQ(Visited(design, {AxlePointGroup::kJoints}).size(), 5u);
  EXPECT_EQ(Visited(design, {AxlePointGroup::kBars}).size(), 4u);
  // The lower arm's axis runs along x: its joints keep x; the rack's inner joint moves freely.
  const AxlePointRef& rear = all.at("left:lower_arm.rear");
  EXPECT_FALSE(rear.free[0]);
  EXPECT_TRUE(rear.free[1] && rear.free[2]);
  const AxlePointRef& rack = all.at("left:drag_link.rack");
  EXPECT_TRUE(rack.free[0] && rack.free[1] && rack.free[2]);
}

TEST(AxleDesignTest, ATBarPivotStaysOnTheCentrePlane) {
  const std::map<std::string, AxlePointRef> bars =
      Visited(Example("pullrod_axle.yaml"), {AxlePointGroup::kBars});
  const AxlePointRef& pivot = bars.at("left:t_bar.pivot");
  EXPECT_TRUE(pivot.free[0] && pivot.free[2]);
  EXPECT_FALSE(pivot.free[1]);
}

TEST(AxleDesignTest, AssignedPointsAreTheDesignsAndReconcileKeepsOneBar) {
  AxleDesign design = Example("pushrod_axle.yaml");
  const Vec3 shift(3.0, -2.0, 1.5);
  ForEachAxlePoint(design, {AxlePointGroup::kBars},
                   [&](const AxlePointRef&, Vec3& point) { point += shift; });
  Reconcile(design);
  const AntiRollBarDescription& bar = *design.left.axle->anti_roll_bar;
  EXPECT_EQ(bar.axis[0], Vec3(-140.0, 390.0, 200.0) + shift);
  EXPECT_EQ(bar.axis[1], MirroredPoint(bar.axis[0]));
  EXPECT_EQ(bar.left.arm, Vec3(-40.0, 390.0, 200.0) + shift);
  EXPECT_NO_THROW(design.Build());  // the bearings' mirror is still the bar's own line
}

TEST(AxleDesignTest, AnExplicitRightCornerIsTheMirrorsEveryColumn) {
  for (const std::string& file : testing::AxleExampleFiles()) {
    SCOPED_TRACE(file);
    const AxleDesign mirrored = Example(file);
    const AxleDesign explicit_right = WithExplicitRight(mirrored, "right.yaml");
    ASSERT_FALSE(explicit_right.mirrored());
    EXPECT_EQ(*explicit_right.left.axle->right_file, "right.yaml");
    const AxleMechanism a = mirrored.Build();
    const AxleMechanism b = explicit_right.Build();
    EXPECT_FALSE(b.mirrored());
    for (AxlePath path :
         {AxlePath::Bump({-30.0, 30.0, 10.0}), AxlePath::Roll({-30.0, 30.0, 10.0})}) {
      const AxleAnalysis x = AnalyzeAxle(a, path, {});
      const AxleAnalysis y = AnalyzeAxle(b, path, {});
      ASSERT_TRUE(x.complete() && y.complete());
      ASSERT_EQ(x.table->columns.size(), y.table->columns.size());
      for (std::size_t c = 0; c < x.table->columns.size(); ++c) {
        const AxleColumn& u = x.table->columns[c];
        const AxleColumn& v = y.table->columns[c];
        ASSERT_EQ(u.name, v.name);
        if (u.name.starts_with("iterations") || u.name.starts_with("max_residual")) continue;
        for (std::size_t i = 0; i < u.values.size(); ++i) {
          EXPECT_NEAR(u.values[i], v.values[i], 1e-9) << path.kind << " " << u.name << " " << i;
        }
      }
    }
    // Its right corner's points are visited too, after the left's.
    const std::map<std::string, AxlePointRef> joints =
        Visited(explicit_right, {AxlePointGroup::kJoints});
    EXPECT_EQ(joints.size(), 2 * Visited(mirrored, {AxlePointGroup::kJoints}).size());
    EXPECT_EQ(WithExplicitRight(explicit_right, "other.yaml").left.axle->right_file, "right.yaml");
  }
}

TEST(AxleDesignTest, GroupsHaveOneNameEach) {
  for (AxlePointGroup group : kAxlePointGroups) {
    EXPECT_EQ(AxlePointGroupNamed(NameOf(group)), group);
  }
  EXPECT_EQ(AxlePointGroupNamed("wishbones"), std::nullopt);
}

}  // namespace
}  // namespace suspopt
