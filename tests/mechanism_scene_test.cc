// The report's scene against the kinematics it draws: at design every point is where the file
// puts it; along the travel every link keeps its length, every rocker its rod, and every damper
// is as long as its own channel says — independent checks that the page is given the mechanism's
// real motion, not a picture of it.
#include "usecases/mechanism_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/kinematics/channel.h"
#include "test_support.h"

namespace suspopt {
namespace {

struct Swept {
  Mechanism mechanism;
  SweepData sweep;
  MechanismScene scene;
};

Swept SweepExample(const std::string& file) {
  Mechanism mechanism = testing::LoadExample(file);
  SweepData sweep(TravelGrid::FromRange(mechanism.description().travel), true);
  RunSweep(mechanism, testing::TightNewtonOptions(), sweep);
  MechanismScene scene = SceneOf(mechanism, sweep);
  return {.mechanism = std::move(mechanism), .sweep = std::move(sweep), .scene = std::move(scene)};
}

bool IsStrut(const Mechanism& mechanism, const std::string& link) {
  for (const Link& l : mechanism.links()) {
    if (l.name == link) return l.type() == "strut";
  }
  return false;
}

int PointNamed(const MechanismScene& scene, const std::string& name) {
  for (std::size_t k = 0; k < scene.points.size(); ++k) {
    if (scene.points[k].name == name) return static_cast<int>(k);
  }
  ADD_FAILURE() << "no scene point " << name;
  return 0;
}

TEST(MechanismSceneTest, AtDesignEveryPointIsWhereTheFilePutsIt) {
  for (const std::string& file : testing::AnalysisExampleFiles()) {
    const Swept s = SweepExample(file);
    ASSERT_EQ(s.scene.frames.size(), s.sweep.solved_count()) << file;
    const std::size_t design = s.sweep.grid.design_index - s.sweep.first_solved;
    ASSERT_EQ(s.scene.travel[design], 0.0) << file;
    const std::vector<Vec3>& frame = s.scene.frames[design];
    for (const ChassisJointInfo& j : s.mechanism.chassis_joints()) {
      EXPECT_LE((frame[static_cast<std::size_t>(PointNamed(s.scene, j.id))] - j.position).norm(),
                1e-12)
          << file << " " << j.id;
    }
    for (const CarrierPoint& p : s.mechanism.carrier_points()) {
      const int k = PointNamed(s.scene, "carrier." + p.name);
      EXPECT_LE((frame[static_cast<std::size_t>(k)] - p.position).norm(), 1e-9)
          << file << " " << p.name;
    }
    EXPECT_LE((s.scene.wheel[design].centre - s.mechanism.description().wheel.center).norm(), 1e-9)
        << file;
    EXPECT_LE((s.scene.wheel[design].axis - s.mechanism.outboard()).norm(), 1e-12) << file;
    EXPECT_EQ(s.scene.wheel_radius, s.mechanism.wheel_radius());
  }
}

TEST(MechanismSceneTest, LinksKeepTheirLengthsAndFixedPointsStayFixed) {
  for (const std::string& file : testing::AnalysisExampleFiles()) {
    const Swept s = SweepExample(file);
    const std::size_t design = s.sweep.grid.design_index - s.sweep.first_solved;
    for (const ScenePart& part : s.scene.parts) {
      // A strut's segment is its damper: it changes length along the travel.
      const bool rigid = part.kind == ScenePartKind::kLink && !IsStrut(s.mechanism, part.name);
      if (!rigid && part.kind != ScenePartKind::kRod) continue;
      for (const auto& [a, b] : part.segments) {
        const double length = (s.scene.frames[design][static_cast<std::size_t>(a)] -
                               s.scene.frames[design][static_cast<std::size_t>(b)])
                                  .norm();
        double worst = 0.0;
        for (const std::vector<Vec3>& frame : s.scene.frames) {
          worst = std::max(
              worst,
              std::abs(
                  (frame[static_cast<std::size_t>(a)] - frame[static_cast<std::size_t>(b)]).norm() -
                  length));
        }
        EXPECT_LE(worst, 1e-8) << file << " " << part.name;
      }
    }
    for (std::size_t k = 0; k < s.scene.points.size(); ++k) {
      if (!s.scene.points[k].fixed) continue;
      for (const std::vector<Vec3>& frame : s.scene.frames) {
        ASSERT_EQ(frame[k], s.scene.frames[design][k]) << file << " " << s.scene.points[k].name;
      }
    }
  }
}

TEST(MechanismSceneTest, DampersAreAsLongAsTheirChannelAndWheelCentresFollowTheCurves) {
  for (const std::string& file : testing::AnalysisExampleFiles()) {
    const Swept s = SweepExample(file);
    const ChannelTable table =
        ComputeChannelTable(s.mechanism, s.sweep, ApplicableChannels(s.mechanism));
    for (const DamperInfo& damper : s.mechanism.dampers()) {
      const std::vector<double>& length = table.column(damper.name + "_length_mm");
      const int top = PointNamed(s.scene, damper.name + ".chassis");
      const int end = PointNamed(s.scene, damper.name + ".end");
      for (std::size_t i = 0; i < s.scene.frames.size(); ++i) {
        const std::vector<Vec3>& f = s.scene.frames[i];
        EXPECT_NEAR((f[static_cast<std::size_t>(top)] - f[static_cast<std::size_t>(end)]).norm(),
                    length[i], 1e-9)
            << file << " " << damper.name << " at " << s.scene.travel[i];
      }
    }
    const std::vector<double>& z = table.column("wheel_center_z_mm");
    for (std::size_t i = 0; i < s.scene.frames.size(); ++i) {
      EXPECT_NEAR(s.scene.wheel[i].centre.z(), z[i], 1e-9) << file;
      EXPECT_NEAR(s.scene.wheel[i].axis.norm(), 1.0, 1e-12) << file;
    }
  }
}

TEST(MechanismSceneTest, ARockerTurnsAboutItsAxis) {
  const Swept s = SweepExample("pushrod_front.yaml");
  ASSERT_FALSE(s.mechanism.rockers().empty());
  const RockerInfo& rocker = s.mechanism.rockers()[0];
  const int end = PointNamed(s.scene, rocker.name + ".rod_rocker_end");
  const std::size_t design = s.sweep.grid.design_index - s.sweep.first_solved;
  const auto radius = [&](const Vec3& p) {
    const Vec3 r = p - rocker.pivot;
    return (r - rocker.axis * rocker.axis.dot(r)).norm();
  };
  const double r0 = radius(s.scene.frames[design][static_cast<std::size_t>(end)]);
  const double a0 =
      rocker.axis.dot(s.scene.frames[design][static_cast<std::size_t>(end)] - rocker.pivot);
  double turned = 0.0;
  for (const std::vector<Vec3>& frame : s.scene.frames) {
    const Vec3& p = frame[static_cast<std::size_t>(end)];
    EXPECT_NEAR(radius(p), r0, 1e-9);
    EXPECT_NEAR(rocker.axis.dot(p - rocker.pivot), a0, 1e-9);
    turned = std::max(turned, (p - s.scene.frames[design][static_cast<std::size_t>(end)]).norm());
  }
  EXPECT_GT(turned, 1.0);  // it does move: more than a millimetre over the travel
}

}  // namespace
}  // namespace suspopt
