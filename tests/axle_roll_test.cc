// Body roll as an input: the travels RollPath finds give the asked roll at the design heave, and
// the mirrored axle's two travels are mirror images; bad ranges are refused.
#include "core/kinematics/axle_roll.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/common/error.h"
#include "core/kinematics/axle_quantities.h"
#include "test_support.h"

namespace suspopt {
namespace {

TEST(AxleRollTest, TheTravelsRollTheBodyByTheAngleAtTheDesignHeave) {
  for (const std::string& file : testing::AxleExampleFiles()) {
    const AxleMechanism axle = LoadAxle(testing::ExamplePath(file));
    AxleSweepData data(RollPath(axle, {-3.0, 3.0, 0.5}), true);
    RunAxleSweep(axle, {}, data);
    ASSERT_TRUE(data.complete()) << file << ": " << data.Describe();
    const AxleTable table = ComputeAxleTable(axle, data);
    ASSERT_EQ(table.size(), 13u);
    for (std::size_t i = 0; i < table.size(); ++i) {
      const double asked = -3.0 + 0.5 * static_cast<double>(i);
      EXPECT_NEAR(table.column("roll_deg").values[i], asked, 1e-9) << file << " row " << i;
      EXPECT_NEAR(table.column("heave_mm").values[i], 0.0, 1e-8) << file << " row " << i;
      // A positive roll lifts the body's left side: the left wheel drops.
      if (asked > 0.0) {
        EXPECT_LT(data.path.positions[i].travel_left_mm, 0.0);
      }
      // Mirrored corners: the travels of +φ are those of −φ swapped.
      const AxleInput& p = data.path.positions[i];
      const AxleInput& q = data.path.positions[table.size() - 1 - i];
      EXPECT_NEAR(p.travel_left_mm, q.travel_right_mm, 1e-9) << file << " row " << i;
    }
  }
}

// Steps of 3° (some 40 mm of travel each): the corners' sweeps start from the poses the roll's
// Newton solved, so coarse steps solve too, to the same values as fine ones.
TEST(AxleRollTest, CoarseStepsGiveTheFineStepsValues) {
  const AxleMechanism axle = LoadAxle(testing::ExamplePath("pushrod_axle.yaml"));
  const auto table_of = [&](const TravelRange& range) {
    AxleSweepData data(RollPath(axle, range), true);
    RunAxleSweep(axle, {}, data);
    EXPECT_TRUE(data.complete()) << data.Describe();
    return ComputeAxleTable(axle, data);
  };
  const AxleTable coarse = table_of({-3.0, 3.0, 3.0});
  const AxleTable fine = table_of({-3.0, 3.0, 0.25});
  ASSERT_EQ(coarse.size(), 3u);
  ASSERT_EQ(fine.size(), 25u);
  for (const char* name : {"arb_twist_deg", "camber_deg_left", "roll_centre_lateral_mm"}) {
    EXPECT_NEAR(coarse.column(name).values[0], fine.column(name).values[0], 1e-8) << name;
    EXPECT_NEAR(coarse.column(name).values[2], fine.column(name).values[24], 1e-8) << name;
  }
}

TEST(AxleRollTest, RefusesAnglesItCannotReach) {
  const AxleMechanism axle = LoadAxle(testing::ExamplePath("pushrod_axle.yaml"));
  EXPECT_THROW(RollPath(axle, {-50.0, 3.0, 1.0}), InputError);
  EXPECT_THROW(RollPath(axle, {1.0, 3.0, 1.0}), InputError);  // no design position
  try {
    RollPath(axle, {-40.0, 40.0, 1.0});
    ADD_FAILURE() << "a 40 degree roll was reached";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a roll of"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace suspopt
