#include "core/kinematics/imposed_trajectory.h"

#include <gtest/gtest.h>

#include "core/common/error.h"
#include "core/kinematics/channel.h"
#include "core/kinematics/criterion.h"
#include "test_support.h"

namespace suspopt {
namespace {

struct Analysis {
  SweepData sweep;
  KinematicCurves curves;
};

Analysis Analyse(const Mechanism& mechanism) {
  SweepData sweep(TravelGrid::FromRange(mechanism.description().travel));
  RunSweep(mechanism, {}, sweep);
  KinematicCurves curves = ComputeKinematicCurves(mechanism, sweep);
  return {std::move(sweep), std::move(curves)};
}

class ImposedTrajectoryTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ImposedTrajectoryTest, UnitScaleGivesTheInitialPoses) {
  const Mechanism mechanism = testing::LoadExample(GetParam());
  const Analysis a = Analyse(mechanism);
  const ImposedTrajectory imposed = ImposeTrajectory(mechanism, a.sweep, a.curves, {});
  ASSERT_EQ(imposed.size(), a.curves.size());
  for (std::size_t i = 0; i < imposed.size(); ++i) {
    const CarrierPose& p = imposed.poses[i];
    const CarrierPose& q = a.sweep.poses[i];
    EXPECT_LT((p.g - q.g).norm() + (p.gs - q.gs).norm() + (p.gd - q.gd).norm(), 1e-9);
  }
}

// The imposed poses have exactly the imposed kinematic functions and a rigid carrier.
TEST_P(ImposedTrajectoryTest, PosesRealiseTheScaledTargets) {
  const Mechanism mechanism = testing::LoadExample(GetParam());
  const Analysis a = Analyse(mechanism);
  const ScaleCoefficients q{0.5, 0.05, 0.3, 0.05, {}, 1.0};
  const ImposedTrajectory imposed = ImposeTrajectory(mechanism, a.sweep, a.curves, q);
  const WheelKinematics design = ComputeWheelKinematics(mechanism, mechanism.design_pose());
  const RigidBodyDistances rigid = mechanism.rigid_distances();
  for (std::size_t i = 0; i < imposed.size(); ++i) {
    const WheelKinematics k = ComputeWheelKinematics(mechanism, imposed.poses[i]);
    EXPECT_NEAR(k.contact.y() - design.contact.y(), q.track * a.curves.dE[i], 1e-9);
    EXPECT_NEAR(k.contact.x() - design.contact.x(), q.wheelbase * a.curves.dL[i], 1e-9);
    EXPECT_NEAR(k.delta - design.delta, q.toe * a.curves.d_delta[i], 1e-12);
    EXPECT_NEAR(k.gamma - design.gamma, q.camber * a.curves.d_gamma[i], 1e-12);
    EXPECT_NEAR(imposed.poses[i].gs.z() - mechanism.design_pose().gs.z(), a.curves.travel[i],
                1e-12);
    const RigidBodyDistances d = DistancesOf(imposed.poses[i]);
    EXPECT_NEAR(d.g_gd, rigid.g_gd, 1e-9);
    EXPECT_NEAR(d.g_gs, rigid.g_gs, 1e-9);
    EXPECT_NEAR(d.gd_gs, rigid.gd_gs, 1e-9);
  }
  EXPECT_NEAR(imposed.dE.front(), q.track * a.curves.dE.front(), 1e-15);
  // The criteria's targets, in the conventional signs their channels read: q × the initial
  // conventional variation (docs/conventions.md), whatever the paper's sign is here.
  const std::pair<const char*, const std::vector<double>*> conventional[] = {
      {"track", &a.curves.d_track},
      {"wheelbase", &a.curves.d_wheelbase},
      {"toe", &a.curves.d_toe},
      {"camber", &a.curves.d_camber}};
  for (const auto& [name, initial] : conventional) {
    const std::vector<double> target = imposed.Target(name);
    const double unit = std::string_view(FindCriterion(name)->unit) == "deg" ? kDegPerRad : 1.0;
    ASSERT_EQ(target.size(), initial->size()) << name;
    for (std::size_t i = 0; i < target.size(); ++i) {
      EXPECT_NEAR(target[i], q.Of(name) * (*initial)[i] * unit, 1e-9) << name << " " << i;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Examples, ImposedTrajectoryTest,
                         ::testing::ValuesIn(testing::ExampleFiles()));

TEST(ImposedTrajectoryTest, CarrierPointTrajectoryStartsAtTheDesignPoint) {
  const Mechanism mechanism = testing::LoadExample("paper_3link_rear.yaml");
  const Analysis a = Analyse(mechanism);
  const ImposedTrajectory imposed =
      ImposeTrajectory(mechanism, a.sweep, a.curves, {0.5, 0.5, 0.5, 0.5, {}, 1.0});
  const Eigen::Matrix3Xd t = CarrierPointTrajectory(mechanism, imposed.poses, 0);
  ASSERT_EQ(t.cols(), 161);
  EXPECT_LT((t.col(80) - mechanism.carrier_points()[0].position).norm(), 1e-9);
}

// A steering criterion turns each imposed pose about its spin axis until the criterion has its
// imposed value; the paper's four, which that rotation leaves alone, keep theirs.
TEST(ImposedTrajectoryTest, SteeringCriterionIsImposedByTheSixthRotation) {
  const Mechanism mechanism = testing::LoadExample("double_wishbone_front.yaml");
  SweepData sweep(TravelGrid::FromRange(mechanism.description().travel));
  RunSweep(mechanism, NewtonOptions{}, sweep);
  ASSERT_TRUE(sweep.complete());
  const KinematicCurves curves = ComputeKinematicCurves(mechanism, sweep);
  const ChannelContext context{mechanism, ComputeWheelState(mechanism, mechanism.design_pose())};
  for (const char* name : {"caster"}) {
    const ScaleCoefficients plain{0.5, 0.5, 0.5, 0.5, {}, 1.0};
    const ScaleCoefficients steered{0.5, 0.5, 0.5, 0.5, name, 0.25};
    const ImposedTrajectory a = ImposeTrajectory(mechanism, sweep, curves, plain);
    const ImposedTrajectory b = ImposeTrajectory(mechanism, sweep, curves, steered);
    const Channel& channel = *FindChannel(FindCriterion(name)->channel);
    const auto value = [&](const CarrierPose& pose) {
      return channel.value(context, ComputeWheelState(mechanism, pose), -1);
    };
    const double design = value(mechanism.design_pose());
    double largest = 0.0;
    for (std::size_t i = 0; i < b.size(); ++i) {
      const double initial = value(sweep.poses[sweep.first_solved + i]);
      EXPECT_NEAR(value(b.poses[i]) - design, 0.25 * (initial - design), 1e-9) << name << " " << i;
      EXPECT_NEAR(b.Target(name)[i], 0.25 * (initial - design), 1e-12);
      largest = std::max(largest, std::abs(initial - design));
      const WheelKinematics wa = ComputeWheelKinematics(mechanism, a.poses[i]);
      const WheelKinematics wb = ComputeWheelKinematics(mechanism, b.poses[i]);
      EXPECT_NEAR((wa.contact - wb.contact).norm(), 0.0, 1e-9) << name;
      EXPECT_NEAR(wa.delta, wb.delta, 1e-12) << name;
      EXPECT_NEAR(wa.gamma, wb.gamma, 1e-12) << name;
    }
    EXPECT_GT(largest, 0.1) << name << ": the criterion varies over the travel";
  }
}

TEST(ImposedTrajectoryTest, KpiCannotBeImposedPerJoint) {
  const Mechanism mechanism = testing::LoadExample("double_wishbone_front.yaml");
  SweepData sweep(TravelGrid::FromRange(mechanism.description().travel));
  RunSweep(mechanism, NewtonOptions{}, sweep);
  const KinematicCurves curves = ComputeKinematicCurves(mechanism, sweep);
  EXPECT_THROW(ImposeTrajectory(mechanism, sweep, curves, {1.0, 1.0, 1.0, 1.0, "kpi", 0.5}),
               InputError);
}

TEST(ImposedTrajectoryTest, SteeringCriterionNeedsBallJoints) {
  const Mechanism mechanism = testing::LoadExample("five_link_rear.yaml");
  SweepData sweep(TravelGrid::FromRange(mechanism.description().travel));
  RunSweep(mechanism, NewtonOptions{}, sweep);
  const KinematicCurves curves = ComputeKinematicCurves(mechanism, sweep);
  try {
    ImposeTrajectory(mechanism, sweep, curves, {1.0, 1.0, 1.0, 1.0, "caster", 0.5});
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("needs a steering axis through two outer ball joints"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace suspopt
