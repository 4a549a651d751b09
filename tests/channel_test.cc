#include "core/channel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/kinematic_functions.h"
#include "test_support.h"

namespace suspopt {
namespace {

SweepData Sweep(const Mechanism& mechanism, const NewtonOptions& options) {
  SweepData sweep(TravelGrid::FromRange(mechanism.description().travel), true);
  RunSweep(mechanism, options, sweep);
  return sweep;
}

// The value channels are the kinematic functions of kinematic_functions.h, to rounding.
TEST(ChannelTest, ValuesAreTheKinematicFunctions) {
  for (const std::string& file : testing::ExampleFiles()) {
    const Mechanism mechanism = testing::LoadExample(file);
    const SweepData sweep = Sweep(mechanism, NewtonOptions{});
    const KinematicCurves curves = ComputeKinematicCurves(mechanism, sweep);
    const ChannelTable table = ComputeChannelTable(mechanism, sweep, KinematicChannels());
    ASSERT_EQ(table.size(), curves.size()) << file;
    for (std::size_t i = 0; i < curves.size(); ++i) {
      const WheelKinematics& w = curves.wheel[i];
      EXPECT_NEAR(table.column("dE_mm")[i], curves.dE[i], 1e-9) << file;
      EXPECT_NEAR(table.column("dL_mm")[i], curves.dL[i], 1e-9) << file;
      EXPECT_NEAR(table.column("d_toe_deg")[i], curves.d_delta[i] * kDegPerRad, 1e-11) << file;
      EXPECT_NEAR(table.column("d_camber_deg")[i], curves.d_gamma[i] * kDegPerRad, 1e-11) << file;
      EXPECT_NEAR(table.column("toe_in_deg")[i], w.toe_in * kDegPerRad, 1e-11) << file;
      EXPECT_NEAR(table.column("camber_conv_deg")[i], w.camber * kDegPerRad, 1e-11) << file;
      EXPECT_NEAR(table.column("contact_z_mm")[i], w.contact.z(), 1e-9) << file;
    }
  }
}

// Every rate channel against central differences of its function over the travel, at every
// position of every example. The positions at z ± h are solved to 1e-12 mm; with h = 0.01 mm the
// truncation error is below 1e-9 and the rounding error about 1e-10.
TEST(ChannelTest, RatesMatchCentralDifferences) {
  NewtonOptions tight;
  tight.tolerance_mm = 1e-12;
  tight.refactor_above_mm = 0.0;
  const std::pair<const char*, const char*> rates[] = {
      {"camber_gain_deg_per_mm", "camber_conv_deg"},
      {"bump_steer_deg_per_mm", "toe_in_deg"},
      {"track_rate_mm_per_mm", nullptr}};
  constexpr double h = 0.01;
  for (const std::string& file : testing::ExampleFiles()) {
    const Mechanism mechanism = testing::LoadExample(file);
    const SweepData sweep = Sweep(mechanism, tight);
    const ChannelTable table = ComputeChannelTable(mechanism, sweep, KinematicChannels());
    double worst = 0.0;
    for (std::size_t i = 0; i < table.size(); ++i) {
      const std::size_t k = sweep.first_solved + i;
      const double z = mechanism.design_pose().gs.z() + sweep.grid.travel[k];
      CarrierPose plus = sweep.poses[k], minus = sweep.poses[k];
      ASSERT_EQ(SolvePosition(mechanism, z + h, tight, &plus).status, PositionStatus::kConverged);
      ASSERT_EQ(SolvePosition(mechanism, z - h, tight, &minus).status, PositionStatus::kConverged);
      const WheelState<double> wp = ComputeWheelState(mechanism, plus);
      const WheelState<double> wm = ComputeWheelState(mechanism, minus);
      const ChannelContext context{mechanism, ComputeWheelState(mechanism, sweep.poses[k])};
      for (const auto& [rate, of] : rates) {
        double difference;
        if (of == nullptr) {
          difference = (wp.lateral_contact - wm.lateral_contact) / (2 * h);
        } else {
          const Channel* base = FindChannel(of);
          difference = (base->value(context, wp) - base->value(context, wm)) / (2 * h);
        }
        const double exact = table.column(rate)[i];
        const double error = std::abs(exact - difference);
        worst = std::max(worst, error / std::max(std::abs(exact), 1e-3));
        EXPECT_LE(error, std::max(1e-6 * std::abs(exact), 1e-9))
            << file << " " << rate << " at " << table.travel[i] << " mm";
      }
    }
    char text[32];
    std::snprintf(text, sizeof text, "%.2e", worst);
    RecordProperty(file, text);  // the worst relative error, for the record
  }
}

TEST(ChannelTest, EveryChannelIsDescribed) {
  for (const Channel& c : KinematicChannels()) {
    EXPECT_FALSE(c.name.empty());
    EXPECT_FALSE(c.unit.empty()) << c.name;
    EXPECT_GT(c.definition.size(), 10u) << c.name;
    EXPECT_EQ(FindChannel(c.name), &c);
  }
  EXPECT_EQ(FindChannel("no_such_channel"), nullptr);
}

TEST(ChannelTest, RatesNeedVelocities) {
  const Mechanism mechanism = testing::LoadExample("paper_3link_rear.yaml");
  SweepData sweep(TravelGrid::FromRange(mechanism.description().travel));
  RunSweep(mechanism, NewtonOptions{}, sweep);
  EXPECT_THROW(ComputeChannelTable(mechanism, sweep, KinematicChannels()), std::logic_error);
}

// The parallelogram: the carrier translates, so camber and toe do not change and their rates are
// zero; the wheel centre moves on a circle y = 350 + sqrt(400² − dz²) about the arms' pivots, so
// the track rate is −dz / sqrt(400² − dz²) (toward the car in bump and in rebound).
TEST(ChannelTest, ParallelogramRatesInClosedForm) {
  const Mechanism mechanism = testing::LoadExample("parallelogram_wishbone.yaml");
  const SweepData sweep = Sweep(mechanism, NewtonOptions{});
  const ChannelTable table = ComputeChannelTable(mechanism, sweep, KinematicChannels());
  for (std::size_t i = 0; i < table.size(); ++i) {
    const double dz = table.travel[i];
    EXPECT_NEAR(table.column("camber_gain_deg_per_mm")[i], 0.0, 1e-9);
    EXPECT_NEAR(table.column("bump_steer_deg_per_mm")[i], 0.0, 1e-9);
    EXPECT_NEAR(table.column("track_rate_mm_per_mm")[i], -dz / std::sqrt(400.0 * 400.0 - dz * dz),
                1e-9)
        << dz;
  }
}

}  // namespace
}  // namespace suspopt
