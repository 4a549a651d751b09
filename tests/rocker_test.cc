#include "core/kinematics/rocker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "core/kinematics/body_motion.h"
#include "core/kinematics/channel.h"
#include "core/kinematics/newton_sweep.h"
#include "test_support.h"

namespace suspopt {
namespace {

constexpr double kPi = 3.14159265358979323846;

SweepData SweepOf(const Mechanism& mechanism) {
  SweepData sweep(TravelGrid::FromRange(mechanism.description().travel));
  RunSweep(mechanism, NewtonOptions{}, sweep);
  return sweep;
}

// The closed form against its definition: the rod's lower end placed at rod length from the rocker
// turned by a known θ (the design rod carried along with the rocker's end) gives back that θ, on
// the design's branch, from −60° to 60°.
TEST(RockerTest, TheClosedFormGivesBackTheTurnThatPlacedTheRod) {
  const Mechanism mechanism = testing::LoadExample("pushrod_front.yaml");
  const RockerInfo& rocker = mechanism.rockers().at(0);
  const Vec3 design_end = rocker.centre + rocker.arm;
  const Vec3 p0 = BodyPointAt(mechanism, rocker.rod_end, mechanism.design_pose().g,
                              mechanism.design_pose().gs, mechanism.design_pose().gd);
  EXPECT_NEAR((p0 - design_end).norm(), rocker.rod_length, 1e-12);
  EXPECT_NEAR(rocker.Angle<double>(p0), 0.0, 1e-12);
  const Vec3 rod = (p0 - design_end).normalized();
  for (double degrees = -60.0; degrees <= 60.0; degrees += 7.5) {
    const double theta = degrees * kPi / 180.0;
    const Vec3 p = rocker.Turned<double>(design_end, theta) + rocker.rod_length * rod;
    EXPECT_NEAR(rocker.Angle<double>(p), theta, 1e-12) << degrees << " deg";
    EXPECT_LT(rocker.Reach(p), 1.0) << degrees << " deg";
  }
}

// Every solved position of the example's sweep holds the rod at its length between its lower end
// (on the lower arm) and the rocker turned by the reported angle; the reported angle grows in bump
// at design, and it is zero there.
TEST(RockerTest, EverySolvedPositionHoldsTheRodAtItsLength) {
  const Mechanism mechanism = testing::LoadExample("pushrod_front.yaml");
  const RockerInfo& rocker = mechanism.rockers().at(0);
  // The carrier's eight unknowns and the rocker's angle.
  EXPECT_EQ(mechanism.unknown_count(), 9);
  EXPECT_EQ(testing::LoadExample("double_wishbone_front.yaml").unknown_count(), 8);
  const SweepData sweep = SweepOf(mechanism);
  ASSERT_TRUE(sweep.complete()) << sweep.Describe();
  double previous = -1e9;
  for (std::size_t k = sweep.first_solved; k <= sweep.last_solved; ++k) {
    const CarrierPose& pose = sweep.poses[k];
    const double angle = RockerAngleAt(mechanism, 0, pose.g, pose.gs, pose.gd);
    const Vec3 end = rocker.Turned<double>(rocker.centre + rocker.arm, rocker.sense * angle);
    const Vec3 p = BodyPointAt(mechanism, rocker.rod_end, pose.g, pose.gs, pose.gd);
    EXPECT_NEAR((end - p).norm(), rocker.rod_length, 1e-9) << sweep.grid.travel[k] << " mm";
    // The example's rocker turns one way over the whole travel.
    EXPECT_GT(angle, previous) << sweep.grid.travel[k] << " mm";
    previous = angle;
    if (k == sweep.grid.design_index) {
      EXPECT_NEAR(angle, 0.0, 1e-12);
    }
  }
}

// The reported angle's sign is bump's, not the file's: with the axis' points given the other way
// round the angle and its rate read the same at every position.
TEST(RockerTest, TheAngleDoesNotDependOnTheAxisOrder) {
  const Mechanism mechanism = testing::LoadExample("pushrod_front.yaml");
  MechanismDescription d = mechanism.description();
  std::swap(d.rockers.at(0).axis[0], d.rockers.at(0).axis[1]);
  const Mechanism swapped(d);
  EXPECT_EQ(swapped.rockers()[0].sense, -mechanism.rockers()[0].sense);
  const SweepData sweep = SweepOf(mechanism);
  ASSERT_TRUE(sweep.complete());
  for (std::size_t k = sweep.first_solved; k <= sweep.last_solved; ++k) {
    const CarrierPose& p = sweep.poses[k];
    EXPECT_NEAR(RockerAngleAt(swapped, 0, p.g, p.gs, p.gd),
                RockerAngleAt(mechanism, 0, p.g, p.gs, p.gd), 1e-12);
  }
}

// A torsion bar on the rocker's axis: its wheel rate is its rate (N·m/deg, so 1e3 · 180/π N·mm/rad)
// times the square of the angle's rate, here against the central difference of the angle at
// positions solved 0.01 mm apart on either side.
// A planar lever with a known ratio. The parallelogram's carrier translates without turning and,
// at design (horizontal arms), straight up at 1 mm per mm of travel. A vertical rod from the
// carrier meets the rocker's arm at a = 100 mm from its axis, the arm horizontal: the rocker turns
// at 1/a rad per mm. A vertical damper on the same rocker at b = 80 mm the other side of the axis
// moves by b/a per mm, its end going down as the rod's goes up: the damper lengthens, motion ratio
// +b/a = 0.8, exactly.
TEST(RockerTest, APlanarLeverGivesItsLeverRatioExactly) {
  MechanismDescription d = testing::LoadExample("parallelogram_wishbone.yaml").description();
  d.rockers.push_back(
      RockerDescription{.name = "lever",
                        .axis = {Vec3(-50.0, 600.0, 250.0), Vec3(50.0, 600.0, 250.0)},
                        .rod = {.on = "carrier",
                                .point = Vec3(0.0, 700.0, 50.0),
                                .rocker_point = Vec3(0.0, 700.0, 250.0)}});
  d.dampers.push_back(DamperDescription{.name = "spring",
                                        .chassis = Vec3(0.0, 520.0, 450.0),
                                        .on = "lever",
                                        .point = Vec3(0.0, 520.0, 250.0),
                                        .rate = 50.0});
  const Mechanism mechanism(std::move(d));
  SweepData sweep(TravelGrid::FromRange({-10.0, 10.0, 1.0}), /*with_velocities=*/true);
  RunSweep(mechanism, testing::TightNewtonOptions(), sweep);
  ASSERT_TRUE(sweep.complete()) << sweep.Describe();
  const ChannelTable table = ComputeChannelTable(mechanism, sweep, ApplicableChannels(mechanism));
  const std::size_t design = sweep.grid.design_index - sweep.first_solved;
  EXPECT_NEAR(table.column("lever_angle_rate_deg_per_mm")[design], 0.01 * 180.0 / kPi, 1e-12);
  EXPECT_NEAR(table.column("spring_motion_ratio")[design], 0.8, 1e-12);
  EXPECT_NEAR(table.column("spring_wheel_rate_n_per_mm")[design], 50.0 * 0.64, 1e-10);
}

TEST(RockerTest, ATorsionBarsWheelRateIsItsRateTimesTheAngleRateSquared) {
  MechanismDescription d = testing::LoadExample("pushrod_front.yaml").description();
  d.rockers.at(0).torsion_rate = 25.0;
  const Mechanism mechanism(d);
  SweepData sweep(TravelGrid::FromRange(d.travel), /*with_velocities=*/true);
  RunSweep(mechanism, testing::TightNewtonOptions(), sweep);
  ASSERT_TRUE(sweep.complete());
  const ChannelTable table = ComputeChannelTable(mechanism, sweep, ApplicableChannels(mechanism));
  const std::vector<double>& wheel_rate = table.column("rocker_wheel_rate_n_per_mm");
  constexpr double h = 0.01;
  const double z0 = mechanism.design_pose().gs.z();
  for (std::size_t i = 0; i < table.size(); i += 10) {
    const std::size_t k = sweep.first_solved + i;
    CarrierPose plus = sweep.poses[k], minus = sweep.poses[k];
    ASSERT_EQ(SolvePosition(mechanism, z0 + sweep.grid.travel[k] + h, testing::TightNewtonOptions(),
                            &plus)
                  .status,
              PositionStatus::kConverged);
    ASSERT_EQ(SolvePosition(mechanism, z0 + sweep.grid.travel[k] - h, testing::TightNewtonOptions(),
                            &minus)
                  .status,
              PositionStatus::kConverged);
    const double rate = (RockerAngleAt(mechanism, 0, plus.g, plus.gs, plus.gd) -
                         RockerAngleAt(mechanism, 0, minus.g, minus.gs, minus.gd)) /
                        (2 * h);
    const double expected = 25.0 * 1e3 * 180.0 / kPi * rate * rate;
    EXPECT_NEAR(wheel_rate[i], expected, 1e-6 * expected) << table.travel[i] << " mm";
  }
}

// A rocker whose arm is 20 degrees short of falling in line with its rod at design reaches that
// dead point in rebound: the sweep ends there with kRockerDeadPoint, naming the rocker, after a
// last position within 1 % of the dead point, and the bump side is complete.
TEST(RockerTest, ADeadPointEndsTheSweepAndNamesTheRocker) {
  MechanismDescription d = testing::LoadExample("pushrod_front.yaml").description();
  // The rocker's end 76 mm from the axis at −30.5° in its plane: the rod's lower end, seen from
  // the axis, lies 160° from the arm.
  d.rockers.at(0).rod.rocker_point = Vec3(0.0, 330.0 + 65.5, 300.0 - 38.6);
  d.dampers.clear();
  const Mechanism mechanism(d);
  const SweepData sweep = SweepOf(mechanism);
  EXPECT_TRUE(sweep.bump.complete) << sweep.Describe();
  ASSERT_FALSE(sweep.rebound.complete);
  EXPECT_EQ(sweep.rebound.failure.status, PositionStatus::kRockerDeadPoint);
  EXPECT_EQ(sweep.rebound.failure.rocker, 0);
  EXPECT_NE(sweep.Describe().find("a rocker's rod fell in line with its arm"), std::string::npos);
  EXPECT_NE(sweep.Describe().find("rockers[0]"), std::string::npos) << sweep.Describe();
  const CarrierPose& last = sweep.poses[sweep.first_solved];
  const RockerInfo& rocker = mechanism.rockers()[0];
  const double reach =
      rocker.Reach(BodyPointAt(mechanism, rocker.rod_end, last.g, last.gs, last.gd));
  EXPECT_GT(reach, 0.99);
  EXPECT_LT(sweep.rebound.last_good_travel_mm, -5.0);
}

}  // namespace
}  // namespace suspopt
