#include "core/imposed_trajectory.h"

#include <gtest/gtest.h>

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
  const ScaleCoefficients q{0.5, 0.05, 0.3, 0.05};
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
}

INSTANTIATE_TEST_SUITE_P(Examples, ImposedTrajectoryTest,
                         ::testing::ValuesIn(testing::ExampleFiles()));

TEST(ImposedTrajectoryTest, CarrierPointTrajectoryStartsAtTheDesignPoint) {
  const Mechanism mechanism = testing::LoadExample("paper_3link_rear.yaml");
  const Analysis a = Analyse(mechanism);
  const ImposedTrajectory imposed =
      ImposeTrajectory(mechanism, a.sweep, a.curves, {0.5, 0.5, 0.5, 0.5});
  const Eigen::Matrix3Xd t = CarrierPointTrajectory(mechanism, imposed.poses, 0);
  ASSERT_EQ(t.cols(), 161);
  EXPECT_LT((t.col(80) - mechanism.carrier_points()[0].position).norm(), 1e-9);
}

}  // namespace
}  // namespace suspopt
