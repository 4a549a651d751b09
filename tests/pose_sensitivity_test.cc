#include "core/kinematics/pose_sensitivity.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "core/kinematics/channel.h"
#include "core/kinematics/newton_sweep.h"
#include "test_support.h"

namespace suspopt {
namespace {

Eigen::Matrix<double, 9, 1> AsVector(const CarrierPose& p) {
  Eigen::Matrix<double, 9, 1> v;
  v << p.g, p.gs, p.gd;
  return v;
}

// The mechanism with chassis joint `joint` moved by `delta` (its links' lengths follow, defined
// at design).
Mechanism Moved(const Mechanism& mechanism, int joint, const Vec3& delta) {
  MechanismDescription d = mechanism.description();
  const ChassisJointInfo& info = mechanism.chassis_joints()[static_cast<std::size_t>(joint)];
  d.links[static_cast<std::size_t>(info.link)]
      .chassis[static_cast<std::size_t>(info.joint)]
      .position += delta;
  d.synthesis.reset();  // the envelopes do not move with the joint
  return Mechanism(std::move(d));
}

// Solves `*plus` and `*minus` (each starting from itself) at their own Z_Gs with chassis joint
// `joint` moved by +step and −step; false when either does not converge.
bool SolveMoved(const Mechanism& mechanism, int joint, const Vec3& step, CarrierPose* plus,
                CarrierPose* minus) {
  const NewtonOptions tight = testing::TightNewtonOptions();
  return SolvePosition(Moved(mechanism, joint, step), plus->gs.z(), tight, plus).status ==
             PositionStatus::kConverged &&
         SolvePosition(Moved(mechanism, joint, -step), minus->gs.z(), tight, minus).status ==
             PositionStatus::kConverged;
}

// Against central differences of re-solved poses (the mechanism rebuilt with the joint moved by
// ± h, solved at the same travel from the same pose to 1e-12 mm): every joint of every example, at
// every tenth position. h = 1e-3 mm: truncation ~1e-9, rounding ~1e-9 relative.
TEST(PoseSensitivityTest, MatchesCentralDifferences) {
  const NewtonOptions tight = testing::TightNewtonOptions();
  constexpr double h = 1e-3;
  for (const std::string& file : testing::ExampleFiles()) {
    const Mechanism mechanism = testing::LoadExample(file);
    SweepData sweep(TravelGrid::FromRange(mechanism.description().travel));
    RunSweep(mechanism, tight, sweep);
    double worst = 0.0;
    for (int j = 0; j < static_cast<int>(mechanism.chassis_joints().size()); ++j) {
      for (std::size_t k = sweep.first_solved; k <= sweep.last_solved; k += 10) {
        const CarrierPose& pose = sweep.poses[k];
        const Eigen::Matrix<double, 9, 3> exact = PoseSensitivity(mechanism, pose, j);
        for (int axis = 0; axis < 3; ++axis) {
          CarrierPose plus = pose, minus = pose;
          ASSERT_TRUE(SolveMoved(mechanism, j, h * Vec3::Unit(axis), &plus, &minus));
          const Eigen::Matrix<double, 9, 1> difference =
              (AsVector(plus) - AsVector(minus)) / (2.0 * h);
          const double error = (exact.col(axis) - difference).cwiseAbs().maxCoeff();
          const double scale = std::max(exact.col(axis).cwiseAbs().maxCoeff(), 1e-3);
          worst = std::max(worst, error / scale);
          EXPECT_LE(error, std::max(1e-6 * scale, 1e-9))
              << file << " joint " << mechanism.chassis_joints()[static_cast<std::size_t>(j)].id
              << " axis " << axis << " at " << sweep.grid.travel[k] << " mm";
        }
      }
    }
    char text[32];
    std::snprintf(text, sizeof text, "%.2e", worst);
    RecordProperty(file, text);
  }
}

// A joint of an RS link moved along its own revolute axis changes nothing: the ball joint's circle
// stays where it is (the length is redefined at design), so the sensitivity along the axis is zero.
TEST(PoseSensitivityTest, ARevoluteJointAlongItsAxisChangesNothing) {
  const Mechanism mechanism = testing::LoadExample("paper_3link_rear.yaml");
  SweepData sweep(TravelGrid::FromRange(mechanism.description().travel));
  RunSweep(mechanism, NewtonOptions{}, sweep);
  for (const ChassisJointInfo& info : mechanism.chassis_joints()) {
    const Link& link = mechanism.links()[static_cast<std::size_t>(info.link)];
    if (link.type() != "RS") continue;
    const Vec3 axis = (link.chassis[1].position - link.chassis[0].position).normalized();
    const int j = static_cast<int>(&info - mechanism.chassis_joints().data());
    for (std::size_t k = sweep.first_solved; k <= sweep.last_solved; k += 20) {
      const Eigen::Matrix<double, 9, 1> along =
          PoseSensitivity(mechanism, sweep.poses[k], j) * axis;
      EXPECT_LT(along.cwiseAbs().maxCoeff(), 1e-9) << info.id << " at " << sweep.grid.travel[k];
    }
  }
}

// Criterion derivatives: the value channels' directional derivatives along the sensitivity
// columns, against central differences of the channels of the re-solved poses.
TEST(PoseSensitivityTest, ChannelDerivativesMatchCentralDifferences) {
  const NewtonOptions tight = testing::TightNewtonOptions();
  constexpr double h = 1e-3;
  for (const std::string& file : testing::ExampleFiles()) {
    const Mechanism mechanism = testing::LoadExample(file);
    SweepData sweep(TravelGrid::FromRange(mechanism.description().travel));
    RunSweep(mechanism, tight, sweep);
    const CarrierPose& design = mechanism.design_pose();
    const ChannelContext context{mechanism, ComputeWheelState(mechanism, design)};
    for (int j = 0; j < static_cast<int>(mechanism.chassis_joints().size()); ++j) {
      for (const std::size_t k : {sweep.first_solved, sweep.last_solved}) {
        const CarrierPose& pose = sweep.poses[k];
        const Eigen::Matrix<double, 9, 3> s = PoseSensitivity(mechanism, pose, j);
        for (int axis = 0; axis < 3; ++axis) {
          const CarrierPose direction{s.col(axis).segment<3>(0), s.col(axis).segment<3>(3),
                                      s.col(axis).segment<3>(6)};
          CarrierPose plus = pose, minus = pose;
          ASSERT_TRUE(SolveMoved(mechanism, j, h * Vec3::Unit(axis), &plus, &minus));
          const WheelState<double> wp = ComputeWheelState(mechanism, plus);
          const WheelState<double> wm = ComputeWheelState(mechanism, minus);
          for (const Channel& channel : ApplicableChannels(mechanism)) {
            if (channel.kind != Channel::Kind::kValue) continue;
            const double exact = DirectionalDerivative(mechanism, channel, pose, direction);
            const double difference = (channel.value(context, wp, channel.argument) -
                                       channel.value(context, wm, channel.argument)) /
                                      (2.0 * h);
            EXPECT_LE(std::abs(exact - difference), std::max(1e-6 * std::abs(exact), 1e-8))
                << file << " " << channel.name << " joint " << j << " axis " << axis;
          }
        }
      }
    }
  }
}

TEST(PoseSensitivityTest, IsZeroAtDesign) {
  for (const std::string& file : testing::ExampleFiles()) {
    const Mechanism mechanism = testing::LoadExample(file);
    for (int j = 0; j < static_cast<int>(mechanism.chassis_joints().size()); ++j) {
      // 1e-11: the design residual of a strut row is a few 1e-12 mm (constraint_equations_test).
      EXPECT_LT(PoseSensitivity(mechanism, mechanism.design_pose(), j).cwiseAbs().maxCoeff(), 1e-11)
          << file;
    }
  }
}

// The adjoint product (transposed solves, one per gradient row) equals the forward one (gradients
// × the sensitivities of every joint) at every tenth position of every example, for the criteria
// every example has: 1e-12 relative to the largest entry.
TEST(PoseSensitivityTest, AdjointProductEqualsGradientsTimesSensitivities) {
  std::vector<const Channel*> channels;
  for (const char* name : {"d_track_mm", "d_wheelbase_mm", "d_toe_deg", "d_camber_deg",
                           "paper_dE_mm", "paper_d_gamma_deg"}) {
    channels.push_back(FindChannel(name));
  }
  for (const std::string& file : testing::ExampleFiles()) {
    const Mechanism mechanism = testing::LoadExample(file);
    SweepData sweep(TravelGrid::FromRange(mechanism.description().travel));
    RunSweep(mechanism, {}, sweep);
    ASSERT_TRUE(sweep.complete()) << file;
    for (std::size_t i = 0; i < sweep.grid.size(); i += 10) {
      const CarrierPose& pose = sweep.poses[i];
      const Eigen::Matrix<double, Eigen::Dynamic, 9> gradients =
          ChannelGradients(mechanism, channels, pose).leftCols<9>();
      const Eigen::MatrixXd forward = gradients * PoseSensitivities(mechanism, pose);
      const Eigen::MatrixXd adjoint = PoseSensitivityProduct(mechanism, pose, gradients);
      ASSERT_EQ(adjoint.rows(), forward.rows());
      ASSERT_EQ(adjoint.cols(), forward.cols());
      EXPECT_LE((adjoint - forward).cwiseAbs().maxCoeff(),
                1e-12 * std::max(1.0, forward.cwiseAbs().maxCoeff()))
          << file << " at " << i;
    }
  }
}

}  // namespace
}  // namespace suspopt
