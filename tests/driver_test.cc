#include "core/kinematics/driver.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "core/kinematics/constraint_equations.h"
#include "core/kinematics/newton_sweep.h"
#include "test_support.h"

namespace suspopt {
namespace {

// Values are given up to the highest driver set; one not given is at its design position, 0.
TEST(DriverTest, ValuesNotGivenAreAtZero) {
  DriverValues values;
  EXPECT_EQ(values.size(), 0);
  EXPECT_EQ(values[0], 0.0);
  values.Set(2, 7.5);
  EXPECT_EQ(values.size(), 3);
  EXPECT_EQ(values[2], 7.5);
  EXPECT_EQ(values[1], 0.0);
  EXPECT_EQ(values[3], 0.0);
  EXPECT_EQ(values[-1], 0.0);
  EXPECT_THROW(values.Set(kMaxDrivers, 1.0), std::out_of_range);
  EXPECT_THROW(values.Set(-1, 1.0), std::out_of_range);
}

// The McPherson corner's one driver is its rack, moving the track rod's inner joint; the paper's
// rear corner has none.
TEST(DriverTest, TheSteeringRackIsADriver) {
  const Mechanism rear = testing::LoadExample("paper_3link_rear.yaml");
  EXPECT_TRUE(rear.drivers().empty());
  EXPECT_EQ(rear.rack_driver(), -1);
  EXPECT_EQ(rear.RackAt(5.0).size(), 0);
  const Mechanism front = testing::LoadExample("mcpherson_front.yaml");
  ASSERT_EQ(front.drivers().size(), 1u);
  const Driver& rack = front.drivers()[0];
  EXPECT_EQ(rack.kind, DriverKind::kRack);
  EXPECT_EQ(rack.name, "rack");
  ASSERT_EQ(rack.joints.size(), 1u);
  EXPECT_EQ(rack.joints[0], front.steering()->joint);
  EXPECT_NEAR(rack.direction.norm(), 1.0, 1e-15);
  EXPECT_EQ(front.RackAt(5.0)[front.rack_driver()], 5.0);
  int driven = 0;
  for (const PositionConstraint& c : front.constraints()) {
    if (c.driver < 0) continue;
    ++driven;
    EXPECT_EQ(c.chassis_joint, rack.joints[0]);
    EXPECT_EQ(c.driver_direction, rack.direction);
  }
  EXPECT_EQ(driven, 1);  // the track rod's one distance
}

// ∂F/∂(driver value) is the derivative of the residuals along the driver: central differences
// of the equations at a swept pose, for every driver of every example that has one.
TEST(DriverTest, DriverColumnMatchesCentralDifferences) {
  for (const std::string& file : testing::AnalysisExampleFiles()) {
    const Mechanism mechanism = testing::LoadExample(file);
    SweepData sweep(TravelGrid::FromRange(mechanism.description().travel));
    RunSweep(mechanism, NewtonOptions{}, sweep);
    const CarrierPose& pose = sweep.poses[sweep.grid.size() / 4];
    for (int driver = 0; driver < static_cast<int>(mechanism.drivers().size()); ++driver) {
      for (const double value : {-20.0, 0.0, 13.0}) {
        DriverValues at, plus, minus;
        constexpr double h = 1e-4;
        at.Set(driver, value);
        plus.Set(driver, value + h);
        minus.Set(driver, value - h);
        ConstraintResidual f_plus, f_minus;
        EvaluateConstraintEquations(mechanism, pose, &f_plus, nullptr, plus);
        EvaluateConstraintEquations(mechanism, pose, &f_minus, nullptr, minus);
        const ConstraintResidual difference = (f_plus - f_minus) / (2.0 * h);
        EXPECT_LT((DriverColumn(mechanism, pose, at, driver) - difference).cwiseAbs().maxCoeff(),
                  1e-7)
            << file << " driver " << driver << " at " << value;
      }
    }
    // A driver the mechanism does not have moves nothing.
    EXPECT_EQ(DriverColumn(mechanism, pose, {}, -1).cwiseAbs().maxCoeff(), 0.0) << file;
  }
}

}  // namespace
}  // namespace suspopt
