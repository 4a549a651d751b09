#include "core/kinematics/kinematic_functions.h"

#include <gtest/gtest.h>

#include "test_support.h"

namespace suspopt {
namespace {

// wheel.static gives the conventional angles at design exactly back.
TEST(KinematicFunctionsTest, StaticAnglesAreReproducedAtDesign) {
  struct Case {
    std::string file;
    double camber_deg;
    double toe_deg;
  };
  for (const Case& c :
       {Case{"double_wishbone_front.yaml", 0.8, 0.0}, Case{"five_link_rear.yaml", -1.0, 0.2},
        Case{"sr_wishbone_front.yaml", -0.5, 0.1}}) {
    const Mechanism mechanism = testing::LoadExample(c.file);
    const WheelKinematics k = ComputeWheelKinematics(mechanism, mechanism.design_pose());
    EXPECT_NEAR(k.camber * kDegPerRad, c.camber_deg, 1e-12) << c.file;
    EXPECT_NEAR(k.toe_in * kDegPerRad, c.toe_deg, 1e-12) << c.file;
  }
}

TEST(KinematicFunctionsTest, ContactPointLiesInTheWheelPlaneAtRadiusBelowTheCentre) {
  const Mechanism mechanism = testing::LoadExample("five_link_rear.yaml");
  const WheelKinematics k = ComputeWheelKinematics(mechanism, mechanism.design_pose());
  const Vec3 to_contact = k.contact - k.wheel_center;
  EXPECT_NEAR(to_contact.norm(), mechanism.wheel_radius(), 1e-12);
  EXPECT_NEAR(to_contact.dot(k.spin_axis), 0.0, 1e-12);
  // The lowest point of the wheel circle: orthogonal to the horizontal direction in the wheel
  // plane.
  EXPECT_NEAR(to_contact.dot(k.spin_axis.cross(Vec3::UnitZ())), 0.0, 1e-12);
  EXPECT_LT(to_contact.z(), -0.99 * mechanism.wheel_radius());
}

// Signs: a spin axis tilted down outboard is positive camber (top leans out); an outboard axis
// pointing forward is toe-in. Left wheel of an ISO frame: outboard = +Y.
TEST(KinematicFunctionsTest, ConventionalSigns) {
  const Mechanism mechanism = testing::LoadExample("paper_3link_rear.yaml");
  CarrierPose pose = mechanism.design_pose();
  const Vec3 axis = pose.gs - pose.gd;  // outboard here
  ASSERT_GT(axis.y(), 0.0);
  pose.gd = pose.gs - Vec3(0.0, axis.norm(), 0.0) + Vec3(0.0, 0.0, 1.0);  // outboard end lower
  EXPECT_GT(ComputeWheelKinematics(mechanism, pose).camber, 0.0);
  pose.gd = pose.gs - Vec3(0.0, axis.norm(), 0.0) - Vec3(1.0, 0.0, 0.0);  // outboard end forward
  EXPECT_GT(ComputeWheelKinematics(mechanism, pose).toe_in, 0.0);
  // The paper's δ of eq. 1 for that pose: atan(ΔX/ΔY) with ΔX = −1, ΔY = −|axis|.
  EXPECT_NEAR(ComputeWheelKinematics(mechanism, pose).delta, std::atan(1.0 / axis.norm()), 1e-15);
}

}  // namespace
}  // namespace suspopt
