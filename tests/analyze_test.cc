#include "usecases/analyze.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/common/error.h"
#include "core/kinematics/geometry.h"
#include "test_support.h"

namespace suspopt {
namespace {

// Every reported position is an assembly of the mechanism: each position equation, evaluated on
// its own (PositionConstraint::ResidualAt), holds to the Newton tolerance, and the variations are
// zero at design.
TEST(AnalyzeTest, TravelSweepReportsAssembledPositions) {
  for (const std::string& file : testing::ExampleFiles()) {
    SCOPED_TRACE(file);
    const Mechanism mechanism = testing::LoadExample(file);
    const TravelAnalysis analysis = AnalyzeTravel(mechanism, {});
    ASSERT_TRUE(analysis.design_solved());
    ASSERT_TRUE(analysis.complete()) << analysis.failure();
    EXPECT_EQ(analysis.failure(), "");
    EXPECT_FALSE(analysis.channels.has_value());
    const SweepData& sweep = analysis.sweep;
    ASSERT_EQ(analysis.curves.size(), sweep.grid.travel.size());
    for (std::size_t i = sweep.first_solved; i <= sweep.last_solved; ++i) {
      for (const PositionConstraint& c : mechanism.constraints()) {
        EXPECT_LT(std::abs(c.ResidualAt(sweep.poses[i], {})), 1e-9) << "at " << i;
      }
    }
    const std::size_t design = sweep.grid.design_index;
    EXPECT_NEAR(analysis.curves.travel[design], 0.0, 1e-12);
    for (const auto* curve : {&analysis.curves.d_toe, &analysis.curves.d_camber,
                              &analysis.curves.d_track, &analysis.curves.d_wheelbase}) {
      EXPECT_NEAR((*curve)[design], 0.0, 1e-9);
    }
  }
}

TEST(AnalyzeTest, ChannelsOnRequestAgreeWithTheCurves) {
  const Mechanism mechanism = testing::LoadExample("paper_3link_rear.yaml");
  const TravelAnalysis analysis = AnalyzeTravel(mechanism, {.with_channels = true});
  ASSERT_TRUE(analysis.channels.has_value());
  const ChannelTable& table = *analysis.channels;
  ASSERT_EQ(table.size(), analysis.curves.size());
  for (std::size_t i = 0; i < table.size(); ++i) {
    EXPECT_DOUBLE_EQ(table.travel[i], analysis.curves.travel[i]);
    // The curves' angles are radians, the channels' degrees.
    EXPECT_NEAR(table.column("d_camber_deg")[i], kDegPerRad * analysis.curves.d_camber[i], 1e-12);
    EXPECT_NEAR(table.column("d_toe_deg")[i], kDegPerRad * analysis.curves.d_toe[i], 1e-12);
    EXPECT_NEAR(table.column("d_track_mm")[i], analysis.curves.d_track[i], 1e-12);
  }
}

// A travel the linkage cannot reach: the sweep keeps what it solved and says where it stopped.
TEST(AnalyzeTest, ATravelBeyondTheAssemblySaysWhereItStopped) {
  MechanismDescription description = testing::LoadExample("paper_3link_rear.yaml").description();
  description.travel = {-600.0, 600.0, 5.0};
  const Mechanism mechanism(std::move(description));
  const TravelAnalysis analysis = AnalyzeTravel(mechanism, {});
  ASSERT_TRUE(analysis.design_solved());
  EXPECT_FALSE(analysis.complete());
  EXPECT_NE(analysis.failure().find("reached travel"), std::string::npos) << analysis.failure();
  EXPECT_LT(analysis.sweep.solved_count(), analysis.sweep.grid.travel.size());
  EXPECT_GT(analysis.sweep.solved_count(), 1u);
}

TEST(AnalyzeTest, SteeringNeedsASteeringBlock) {
  const Mechanism mechanism = testing::LoadExample("paper_3link_rear.yaml");
  EXPECT_THROW(AnalyzeSteering(mechanism, {}), InputError);
}

// The rack sweep at design travel: rows only inside the requested range, no steer at rack 0, the
// steer monotonic in the rack (the tie rod pushes the wheel one way), the Ackermann column from
// the vehicle's track.
TEST(AnalyzeTest, RackSweepStaysInRangeAndSteersOneWay) {
  const Mechanism mechanism = testing::LoadExample("double_wishbone_front.yaml");
  const SteeringAnalysis analysis =
      AnalyzeSteering(mechanism, {.rack = TravelRange{-10.0, 20.0, 1.0}});
  ASSERT_TRUE(analysis.design_solved);
  ASSERT_TRUE(analysis.complete) << analysis.failure;
  const ChannelTable& rows = analysis.rows;
  ASSERT_EQ(rows.size(), 31u);
  EXPECT_DOUBLE_EQ(rows.rack.front(), -10.0);
  EXPECT_DOUBLE_EQ(rows.rack.back(), 20.0);
  const std::vector<double>& steer = rows.column("steer_deg");
  const std::size_t centre = 10;
  ASSERT_DOUBLE_EQ(rows.rack[centre], 0.0);
  EXPECT_NEAR(steer[centre], 0.0, 1e-9);
  const double sign = steer.back() > 0.0 ? 1.0 : -1.0;
  for (std::size_t i = 1; i < rows.size(); ++i) EXPECT_GT(sign * (steer[i] - steer[i - 1]), 0.0);
  ASSERT_TRUE(mechanism.vehicle() && mechanism.vehicle()->track);
  EXPECT_EQ(rows.channels.back().name, "ackermann_pct");
}

// The travel × rack grid: one travel sweep per rack position, whose design row is the rack
// sweep's position at that rack.
TEST(AnalyzeTest, TravelGridHoldsOneTravelSweepPerRackPosition) {
  const Mechanism mechanism = testing::LoadExample("double_wishbone_front.yaml");
  const TravelRange rack{-4.0, 4.0, 2.0};
  const SteeringAnalysis alone = AnalyzeSteering(mechanism, {.rack = rack});
  const SteeringAnalysis grid = AnalyzeSteering(mechanism, {.rack = rack, .travel_grid = true});
  ASSERT_TRUE(alone.complete && grid.complete) << grid.failure;
  const std::size_t travels = TravelGrid::FromRange(mechanism.description().travel).travel.size();
  ASSERT_EQ(grid.rows.size(), alone.rows.size() * travels);
  for (std::size_t k = 0; k < alone.rows.size(); ++k) {
    std::size_t found = 0;
    for (std::size_t i = 0; i < grid.rows.size(); ++i) {
      if (grid.rows.rack[i] != alone.rows.rack[k] || std::abs(grid.rows.travel[i]) > 1e-12)
        continue;
      ++found;
      EXPECT_NEAR(grid.rows.column("steer_deg")[i], alone.rows.column("steer_deg")[k], 1e-9);
      EXPECT_NEAR(grid.rows.column("camber_deg")[i], alone.rows.column("camber_deg")[k], 1e-9);
    }
    EXPECT_EQ(found, 1u) << "rack " << alone.rows.rack[k];
  }
}

}  // namespace
}  // namespace suspopt
