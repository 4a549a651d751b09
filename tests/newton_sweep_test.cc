#include "core/kinematics/newton_sweep.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <variant>

#include "core/kinematics/carrier_frame.h"
#include "core/kinematics/kinematic_functions.h"
#include "test_support.h"

namespace suspopt {
namespace {

SweepData SweepOver(const Mechanism& mechanism, const TravelRange& range,
                    const NewtonOptions& options = {}) {
  SweepData sweep(TravelGrid::FromRange(range));
  RunSweep(mechanism, options, sweep);
  return sweep;
}

double MaxPoseDifference(const CarrierPose& a, const CarrierPose& b) {
  return std::max({(a.g - b.g).cwiseAbs().maxCoeff(), (a.gs - b.gs).cwiseAbs().maxCoeff(),
                   (a.gd - b.gd).cwiseAbs().maxCoeff()});
}

// Mirrors a mechanism into the {x: rearward, y: right} convention: same car, other coordinates.
MechanismDescription ToRearwardRight(MechanismDescription d) {
  const auto flip = [](Vec3& p) { p = Vec3(-p.x(), -p.y(), p.z()); };
  d.frame = FrameConvention::Parse("rearward", "right");
  flip(d.wheel.center);
  if (d.wheel.axis_point) flip(*d.wheel.axis_point);
  for (CarrierPoint& point : d.carrier) flip(point.position);
  for (Link& link : d.links) {
    for (ChassisJoint& joint : link.chassis) flip(joint.position);
  }
  d.synthesis.reset();
  return d;
}

class ExampleSweepTest : public ::testing::TestWithParam<std::string> {};

// At every position: Newton converged, the three rigid-body distances (eq. 4) and every link
// length (eq. 23, carrier points placed by the frame of eq. 5–6) equal their design values.
TEST_P(ExampleSweepTest, InvariantsHoldAtEveryPosition) {
  const Mechanism mechanism = testing::LoadExample(GetParam());
  const SweepData sweep = SweepOver(mechanism, mechanism.description().travel);
  ASSERT_TRUE(sweep.complete()) << sweep.Describe();
  ASSERT_EQ(sweep.solved_count(), sweep.grid.size());
  const RigidBodyDistances design = mechanism.rigid_distances();
  for (std::size_t i = 0; i < sweep.grid.size(); ++i) {
    const CarrierPose& pose = sweep.poses[i];
    EXPECT_LE(sweep.max_residual_mm[i], 1e-10);
    EXPECT_NEAR(pose.gs.z() - mechanism.design_pose().gs.z(), sweep.grid.travel[i], 1e-12);
    const RigidBodyDistances d = DistancesOf(pose);
    EXPECT_NEAR(d.g_gd, design.g_gd, 1e-9);
    EXPECT_NEAR(d.g_gs, design.g_gs, 1e-9);
    EXPECT_NEAR(d.gd_gs, design.gd_gs, 1e-9);
    const CarrierFrame frame(pose);
    for (const PositionConstraint& c : mechanism.constraints()) {
      const Vec3 m = frame.ToGlobal(mechanism.carrier_local(c.carrier_point));
      // A link keeps its length; a strut's top mount stays on the axis: n · (C − M) = 0 for
      // both carrier-fixed normals.
      const auto* distance = std::get_if<DistanceConstraint>(&c.kind);
      const auto* on_line = std::get_if<PointOnLineConstraint>(&c.kind);
      ASSERT_TRUE(distance != nullptr || on_line != nullptr);
      const double error =
          distance != nullptr
              ? (m - c.chassis).norm() - distance->length
              : (PointFromTriad(pose, on_line->normal_triad) - pose.gs).dot(c.chassis - m);
      EXPECT_NEAR(error, 0.0, 1e-9)
          << "travel " << sweep.grid.travel[i] << " joint "
          << mechanism.chassis_joints()[static_cast<std::size_t>(c.chassis_joint)].id;
    }
  }
}

TEST_P(ExampleSweepTest, SweepingToPlus80AndBackGivesTheSameState) {
  const Mechanism mechanism = testing::LoadExample(GetParam());
  const double top = std::min(80.0, mechanism.description().travel.to);
  const SweepData forward = SweepOver(mechanism, {0.0, top, 1.0});
  ASSERT_TRUE(forward.complete()) << forward.Describe();
  CarrierPose pose = forward.poses.back();
  const double z0 = mechanism.design_pose().gs.z();
  NewtonOptions options;
  for (std::size_t i = forward.grid.size(); i-- > 0;) {
    const PositionSolution s =
        SolvePosition(mechanism, z0 + forward.grid.travel[i], options, &pose);
    ASSERT_EQ(s.status, PositionStatus::kConverged) << "travel " << forward.grid.travel[i];
    EXPECT_LT(MaxPoseDifference(pose, forward.poses[i]), 1e-9)
        << "travel " << forward.grid.travel[i];
  }
  EXPECT_LT(MaxPoseDifference(pose, mechanism.design_pose()), 1e-9);
}

// Every predictor reaches the same poses; better guesses need fewer Newton updates. From the
// previous position (the paper) a 1 mm step leaves ~0.1 mm to correct: four quadratically
// convergent updates reach 1e-10 mm; the cubic predictor's ~1e-7 mm needs two.
TEST_P(ExampleSweepTest, AllPredictorsReachTheSamePoses) {
  const Mechanism mechanism = testing::LoadExample(GetParam());
  const TravelRange travel = mechanism.description().travel;
  NewtonOptions options;
  options.predictor = Predictor::kCubic;
  const SweepData reference = SweepOver(mechanism, travel, options);
  ASSERT_TRUE(reference.complete());
  std::vector<double> mean_iterations;
  for (Predictor predictor :
       {Predictor::kPrevious, Predictor::kSecant, Predictor::kQuadratic, Predictor::kCubic}) {
    options.predictor = predictor;
    const SweepData sweep = SweepOver(mechanism, travel, options);
    ASSERT_TRUE(sweep.complete());
    double iterations = 0.0;
    for (std::size_t i = 0; i < sweep.grid.size(); ++i) {
      EXPECT_LT(MaxPoseDifference(sweep.poses[i], reference.poses[i]), 1e-9);
      iterations += sweep.iterations[i];
    }
    mean_iterations.push_back(iterations / static_cast<double>(sweep.grid.size()));
  }
  EXPECT_LE(mean_iterations[0], 4.5);
  EXPECT_LE(mean_iterations[3], 2.5);
  EXPECT_TRUE(std::is_sorted(mean_iterations.rbegin(), mean_iterations.rend()));
}

INSTANTIATE_TEST_SUITE_P(Examples, ExampleSweepTest, ::testing::ValuesIn(testing::ExampleFiles()));

// Equal parallel arms: the carrier translates on a circle of radius L = 400 mm about the chassis
// axes, so camber and toe stay constant and Y_Gs = Y_Gs0 − L + sqrt(L² − dz²), X constant.
TEST(NewtonSweepTest, ParallelogramFollowsItsCircleExactly) {
  const Mechanism mechanism = testing::LoadExample("parallelogram_wishbone.yaml");
  const SweepData sweep = SweepOver(mechanism, {-80.0, 80.0, 5.0});
  ASSERT_TRUE(sweep.complete());
  const KinematicCurves curves = ComputeKinematicCurves(mechanism, sweep);
  constexpr double kArm = 400.0;
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const double dz = curves.travel[i];
    EXPECT_NEAR(curves.dE[i], std::sqrt(kArm * kArm - dz * dz) - kArm, 1e-9) << dz;
    EXPECT_NEAR(curves.dL[i], 0.0, 1e-9) << dz;
    EXPECT_NEAR(curves.d_gamma[i] * kDegPerRad, 0.0, 1e-9) << dz;
    EXPECT_NEAR(curves.d_delta[i] * kDegPerRad, 0.0, 1e-9) << dz;
    EXPECT_NEAR(curves.wheel[i].camber * kDegPerRad, 0.0, 1e-9) << dz;
    EXPECT_NEAR(curves.wheel[i].toe_in * kDegPerRad, 0.0, 1e-9) << dz;
  }
  EXPECT_NEAR(curves.dE.front(), std::sqrt(kArm * kArm - 80.0 * 80.0) - kArm, 1e-9);
}

TEST(NewtonSweepTest, FrameConventionDoesNotChangeTheKinematics) {
  for (const std::string& file : testing::ExampleFiles()) {
    const Mechanism iso = testing::LoadExample(file);
    const Mechanism other(ToRearwardRight(iso.description()));
    const SweepData a = SweepOver(iso, iso.description().travel);
    const SweepData b = SweepOver(other, other.description().travel);
    ASSERT_TRUE(a.complete() && b.complete()) << file;
    const KinematicCurves ca = ComputeKinematicCurves(iso, a);
    const KinematicCurves cb = ComputeKinematicCurves(other, b);
    ASSERT_EQ(ca.size(), cb.size());
    for (std::size_t i = 0; i < ca.size(); ++i) {
      EXPECT_NEAR(ca.wheel[i].camber, cb.wheel[i].camber, 1e-11) << file << " " << ca.travel[i];
      EXPECT_NEAR(ca.wheel[i].toe_in, cb.wheel[i].toe_in, 1e-11) << file << " " << ca.travel[i];
      EXPECT_NEAR(std::abs(ca.dE[i]), std::abs(cb.dE[i]), 1e-9) << file;
      EXPECT_NEAR(std::abs(ca.dL[i]), std::abs(cb.dL[i]), 1e-9) << file;
    }
  }
}

// Past dz = L the parallelogram cannot assemble; at dz = L its arms stand vertical (a toggle).
TEST(NewtonSweepTest, TravelPastAssemblyEndsWithTheReachedRange) {
  const Mechanism mechanism = testing::LoadExample("parallelogram_wishbone.yaml");
  const SweepData sweep = SweepOver(mechanism, {-50.0, 450.0, 7.0});
  EXPECT_FALSE(sweep.complete());
  EXPECT_TRUE(sweep.rebound.complete);
  EXPECT_FALSE(sweep.bump.complete);
  EXPECT_EQ(sweep.bump.last_good_travel_mm, 399.0);
  EXPECT_EQ(sweep.bump.failed_travel_mm, 406.0);
  EXPECT_NE(sweep.bump.failure.status, PositionStatus::kConverged);
  EXPECT_EQ(sweep.grid.travel[sweep.first_solved], -50.0);
  EXPECT_EQ(sweep.grid.travel[sweep.last_solved], 399.0);
  const std::string why = sweep.Describe();
  EXPECT_NE(why.find("reached travel -50 to 399 mm"), std::string::npos) << why;
  EXPECT_NE(why.find("at 406 mm"), std::string::npos) << why;
  // The solved part is still exact.
  const KinematicCurves curves = ComputeKinematicCurves(mechanism, sweep);
  EXPECT_NEAR(curves.dE.back(), std::sqrt(400.0 * 400.0 - 399.0 * 399.0) - 400.0, 1e-6);
}

TEST(NewtonSweepTest, ToggleIsNotSteppedThrough) {
  const Mechanism mechanism = testing::LoadExample("parallelogram_wishbone.yaml");
  const SweepData sweep = SweepOver(mechanism, {0.0, 450.0, 10.0});
  EXPECT_FALSE(sweep.bump.complete);
  EXPECT_EQ(sweep.bump.last_good_travel_mm, 390.0);
  EXPECT_EQ(sweep.bump.failed_travel_mm, 400.0);
}

TEST(NewtonSweepTest, SweepDataIsReusable) {
  const Mechanism mechanism = testing::LoadExample("paper_3link_rear.yaml");
  SweepData sweep(TravelGrid::FromRange(mechanism.description().travel));
  RunSweep(mechanism, {}, sweep);
  const std::vector<CarrierPose> first = sweep.poses;
  RunSweep(mechanism, {}, sweep);
  for (std::size_t i = 0; i < first.size(); ++i)
    EXPECT_EQ(MaxPoseDifference(first[i], sweep.poses[i]), 0.0);
}

TEST(NewtonSweepTest, PredictorNamesRoundTrip) {
  const std::vector<std::string> names = PredictorNames();
  ASSERT_EQ(names.size(), 4u);
  for (const std::string& name : names) {
    const std::optional<Predictor> predictor = ParsePredictor(name);
    ASSERT_TRUE(predictor.has_value()) << name;
    EXPECT_EQ(ToString(*predictor), name);
  }
  EXPECT_FALSE(ParsePredictor("Cubic").has_value());
  EXPECT_FALSE(ParsePredictor("").has_value());
}

}  // namespace
}  // namespace suspopt
