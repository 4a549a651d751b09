#include "core/kinematics/mechanism.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "core/common/error.h"
#include "core/kinematics/channel.h"
#include "core/kinematics/newton_sweep.h"
#include "test_support.h"

namespace suspopt {
namespace {

// Every channel that applies, over the whole travel, with the velocities the rates need.
ChannelTable TableOf(const Mechanism& mechanism) {
  SweepData sweep(TravelGrid::FromRange(mechanism.description().travel),
                  /*with_velocities=*/true);
  RunSweep(mechanism, NewtonOptions{}, sweep);
  EXPECT_TRUE(sweep.complete()) << mechanism.name();
  return ComputeChannelTable(mechanism, sweep, ApplicableChannels(mechanism));
}

void ExpectSameTables(const ChannelTable& a, const ChannelTable& b, const std::string& what) {
  ASSERT_EQ(a.columns.size(), b.columns.size()) << what;
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t c = 0; c < a.columns.size(); ++c) {
    for (std::size_t i = 0; i < a.size(); ++i) {
      const double x = a.columns[c][i], y = b.columns[c][i];
      if (std::isnan(x) && std::isnan(y)) continue;
      EXPECT_NEAR(x, y, 1e-12 * std::max(1.0, std::abs(x)))
          << what << ": " << a.channels[c].name << " at " << a.travel[i];
    }
  }
}

// Moved in place, every example (the pushrod corner's rod on a link and damper on a rocker among
// them) is the mechanism built afresh from the moved description: every channel at every
// position, to rounding. Three rounds of random moves of up to 10 mm, each from the last.
TEST(MechanismTest, JointsMovedInPlaceGiveTheRebuiltMechanism) {
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> move(-10.0, 10.0);
  for (const std::string& file : testing::AnalysisExampleFiles()) {
    const Mechanism original = testing::LoadExample(file);
    Mechanism moved = original;
    for (int round = 0; round < 3; ++round) {
      std::vector<Vec3> joints;
      for (const ChassisJointInfo& j : moved.chassis_joints()) {
        joints.push_back(j.position + Vec3(move(random), move(random), move(random)));
      }
      moved.SetChassisJoints(joints);
      const Mechanism rebuilt(WithChassisJoints(moved, joints));
      for (std::size_t j = 0; j < joints.size(); ++j) {
        EXPECT_EQ(moved.chassis_joints()[j].position, joints[j]);
        // The envelopes stay where the chassis holds them.
        EXPECT_EQ(moved.chassis_joints()[j].envelope.min,
                  original.chassis_joints()[j].envelope.min);
      }
      ExpectSameTables(TableOf(moved), TableOf(rebuilt), file + " round " + std::to_string(round));
    }
  }
}

// A move to geometry that is no mechanism throws as the constructor would and leaves the
// mechanism as it was; so does a wrong count of joints (a program's error).
TEST(MechanismTest, AMoveThatIsNoMechanismChangesNothing) {
  for (const std::string& file :
       {std::string("paper_3link_rear.yaml"), std::string("mcpherson_front.yaml"),
        std::string("pushrod_front.yaml")}) {
    Mechanism mechanism = testing::LoadExample(file);
    const ChannelTable before = TableOf(mechanism);
    std::vector<Vec3> joints;
    for (const ChassisJointInfo& j : mechanism.chassis_joints()) joints.push_back(j.position);
    const std::vector<Vec3> design = joints;
    // The first link's first joint onto its carrier point: a zero-length link or a strut
    // without an axis.
    const Link& first = mechanism.links().front();
    joints[0] = mechanism
                    .carrier_points()[static_cast<std::size_t>(
                        mechanism.FindCarrierPoint(first.carrier[0]))]
                    .position;
    EXPECT_THROW(mechanism.SetChassisJoints(joints), InputError) << file;
    joints = design;
    joints[0].x() = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(mechanism.SetChassisJoints(joints), InputError) << file;
    joints.pop_back();
    EXPECT_THROW(mechanism.SetChassisJoints(joints), std::invalid_argument) << file;
    for (std::size_t j = 0; j < design.size(); ++j) {
      EXPECT_EQ(mechanism.chassis_joints()[j].position, design[j]) << file;
    }
    ExpectSameTables(TableOf(mechanism), before, file + " after the refused moves");
  }
  // The two joints of an R pair onto each other: no revolute axis.
  Mechanism paper = testing::LoadExample("paper_3link_rear.yaml");
  std::vector<Vec3> joints;
  for (const ChassisJointInfo& j : paper.chassis_joints()) joints.push_back(j.position);
  joints[1] = joints[0];
  try {
    paper.SetChassisJoints(joints);
    ADD_FAILURE() << "coincident R-pair joints were accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("do not define a revolute axis"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace suspopt
