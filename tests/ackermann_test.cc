// The steering rack as a second input: steer angles, the screw axis and the Ackermann percentage
// against a design constructed by hand (a vertical kingpin, a planar steering linkage), and the
// invariants of rack sweeps and grids on the McPherson example.
#include "core/kinematics/ackermann.h"

#include <gtest/gtest.h>

#include <cmath>
#include <variant>

#include "core/io/mechanism_file.h"
#include "core/kinematics/carrier_frame.h"
#include "core/kinematics/constraint_equations.h"
#include "test_support.h"

namespace suspopt {
namespace {

// Ball joints one above the other at (0, 700): the kingpin is vertical and, at any fixed wheel
// travel, steering turns the carrier about it. The steering arm ends at (−120, 650, 0); the tie
// rod lies in the plane z = 0 from the rack at (−110, 300 + s, 0).
constexpr const char* kVerticalKingpin = R"(name: vertical-kingpin
frame: {x: forward, y: left}
wheel: {center: [0.0, 760.0, 0.0], axis_point: [0.0, 700.0, 0.0], radius: 300.0}
carrier:
  lower_ball_joint: [0.0, 700.0, -150.0]
  upper_ball_joint: [0.0, 700.0, 150.0]
  steer_arm: [-120.0, 650.0, 0.0]
reference_point: lower_ball_joint
links:
ARMS
  - {name: tie_rod, type: SS, chassis: {inner: [-110.0, 300.0, 0.0]}, carrier: [steer_arm]}
travel: {from: -50.0, to: 50.0, step: 5.0}
steering: {joint: tie_rod.inner, direction: [0.0, 1.0, 0.0], travel: {from: -30.0, to: 30.0, step: 5.0}}
vehicle: {axle: front, wheelbase: 2600.0, cg_height: 500.0, brake_front_fraction: 0.6,
          drive_front_fraction: 0.0, track: 1520.0}
)";

std::string WithArms(const char* arms) {
  std::string text = kVerticalKingpin;
  return text.replace(text.find("ARMS"), 4, arms);
}

// Two RS wishbones: the steering axis through the ball joints.
const char* kWishbones =
    R"(  - {name: lower_arm, type: RS, chassis: {rear: [-200.0, 300.0, -150.0], front: [200.0, 300.0, -150.0]}, carrier: [lower_ball_joint]}
  - {name: upper_arm, type: RS, chassis: {rear: [-200.0, 350.0, 150.0], front: [200.0, 350.0, 150.0]}, carrier: [upper_ball_joint]})";
// The same kinematics as four SS rods: no RS arms, so the steering axis is the screw axis.
const char* kRods =
    R"(  - {name: lower_rear, type: SS, chassis: {c: [-200.0, 300.0, -150.0]}, carrier: [lower_ball_joint]}
  - {name: lower_front, type: SS, chassis: {c: [200.0, 300.0, -150.0]}, carrier: [lower_ball_joint]}
  - {name: upper_rear, type: SS, chassis: {c: [-200.0, 350.0, 150.0]}, carrier: [upper_ball_joint]}
  - {name: upper_front, type: SS, chassis: {c: [200.0, 350.0, 150.0]}, carrier: [upper_ball_joint]})";

// The planar linkage solved by hand: the arm point K + Rz(θ)(A0 − K) at the tie-rod length from
// the rack joint, by Newton on θ from 0. This is the road-wheel angle (the wheel turns with the
// carrier about the vertical kingpin; + = left).
double HandSteerDeg(double rack_mm) {
  const Eigen::Vector2d k(0.0, 700.0), a0(-120.0, 650.0), c0(-110.0, 300.0);
  const double length = (a0 - c0).norm();
  const Eigen::Vector2d c = c0 + Eigen::Vector2d(0.0, rack_mm);
  double theta = 0.0;
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector2d r = Eigen::Rotation2Dd(theta) * (a0 - k);
    const Eigen::Vector2d d = k + r - c;
    const double f = d.squaredNorm() - length * length;
    const double df = 2.0 * d.dot(Eigen::Vector2d(-r.y(), r.x()));
    theta -= f / df;
  }
  return theta * kDegPerRad;
}

ChannelTable RackTable(const Mechanism& mechanism, double travel_mm = 0.0) {
  SweepData sweep(TravelGrid::FromRange(mechanism.description().steering->travel), true);
  sweep.input = SweepInput::kDriver;
  sweep.driver = mechanism.rack_driver();
  sweep.travel_mm = travel_mm;
  RunSweep(mechanism, testing::TightNewtonOptions(), sweep);
  EXPECT_TRUE(sweep.complete()) << sweep.Describe();
  return ComputeChannelTable(mechanism, sweep, ApplicableChannels(mechanism));
}

TEST(AckermannTest, SteerAnglesAndAckermannOfAHandBuiltLinkage) {
  const Mechanism mechanism = ParseMechanism(WithArms(kWishbones), "vertical.yaml");
  const ChannelTable all = RackTable(mechanism);
  ChannelTable rows = all;
  AddAckermannColumn(mechanism, all, rows);
  const std::vector<double>& ackermann = rows.columns.back();
  int checked = 0;
  for (std::size_t i = 0; i < all.size(); ++i) {
    const double s = all.rack[i];
    EXPECT_NEAR(all.column("steer_deg")[i], HandSteerDeg(s), 1e-9) << s;
    EXPECT_NEAR(all.column("caster_deg")[i], 0.0, 1e-9) << s;
    EXPECT_NEAR(all.column("kpi_deg")[i], 0.0, 1e-9) << s;
    if (s == 0.0) {
      EXPECT_TRUE(std::isnan(ackermann[i]));
      continue;
    }
    // By hand: the other wheel at rack s steers −δ(−s); cot δ_o,ideal = cot δ_i + T/L.
    const double a = std::abs(HandSteerDeg(s)) * kRadPerDeg;
    const double b = std::abs(HandSteerDeg(-s)) * kRadPerDeg;
    const double inner = std::max(a, b), outer = std::min(a, b);
    const double ideal = std::atan(1.0 / (1.0 / std::tan(inner) + 1520.0 / 2600.0));
    EXPECT_NEAR(ackermann[i], 100.0 * (inner - outer) / (inner - ideal), 1e-6) << s;
    ++checked;
  }
  EXPECT_EQ(checked, 12);
}

TEST(AckermannTest, PercentOfKnownAngles) {
  // Ackermann exactly: δ_o from cot δ_o = cot δ_i + T/L.
  const double inner = 30.0 * kRadPerDeg;
  const double outer = std::atan(1.0 / (1.0 / std::tan(inner) + 0.5));
  EXPECT_NEAR(AckermannPercent(30.0, outer * kDegPerRad, 1300.0, 2600.0), 100.0, 1e-9);
  EXPECT_NEAR(AckermannPercent(-20.0, -20.0, 1300.0, 2600.0), 0.0, 1e-12);  // parallel steer
  EXPECT_TRUE(std::isnan(AckermannPercent(10.0, -10.0, 1300.0, 2600.0)));
  EXPECT_TRUE(std::isnan(AckermannPercent(0.001, 0.001, 1300.0, 2600.0)));
}

// Without RS arms the steering axis is the screw axis of the rack motion at fixed wheel-centre
// height. At design the kingpin is vertical, so steering about it keeps the wheel centre's
// height and the ball joints in place: the screw axis is the ball-joint line and every steering
// channel of the rod model equals the wishbone model's. (Away from design the arms' unequal
// lengths tilt the kingpin, steering then lifts the wheel centre, and the two axes differ.)
TEST(AckermannTest, ScrewAxisIsTheBallJointAxisWhenTheKingpinTurnsInPlace) {
  const Mechanism wishbones = ParseMechanism(WithArms(kWishbones), "wishbones.yaml");
  const Mechanism rods = ParseMechanism(WithArms(kRods), "rods.yaml");
  ASSERT_EQ(SteeringAxisOf(wishbones), SteeringAxisKind::kBallJoints);
  ASSERT_EQ(SteeringAxisOf(rods), SteeringAxisKind::kScrewAxis);
  const auto table = [](const Mechanism& m) {
    SweepData sweep(TravelGrid::FromRange(m.description().travel), true);
    RunSweep(m, testing::TightNewtonOptions(), sweep);
    return ComputeChannelTable(m, sweep, ApplicableChannels(m));
  };
  const ChannelTable a = table(wishbones), b = table(rods);
  ASSERT_EQ(a.size(), b.size());
  const std::size_t design = 10;
  ASSERT_EQ(b.travel[design], 0.0);
  for (const char* name :
       {"caster_deg", "kpi_deg", "caster_offset_mm", "scrub_radius_mm", "kingpin_offset_wc_mm",
        "mechanical_trail_mm", "normal_trail_mm", "hub_trail_mm"}) {
    EXPECT_NEAR(a.column(name)[design], b.column(name)[design], 1e-9) << name;
  }
  // By hand: scrub radius and kingpin offset 60 mm (760 − 700), no caster offset.
  EXPECT_NEAR(b.column("scrub_radius_mm")[design], 60.0, 1e-9);
  EXPECT_NEAR(b.column("kingpin_offset_wc_mm")[design], 60.0, 1e-9);
  EXPECT_NEAR(b.column("caster_offset_mm")[design], 0.0, 1e-9);
}

// McPherson: the steer angle falls monotonically as the rack moves outboard, and every position
// of a travel × rack grid keeps the link lengths, the rigid distances and the top mount on the
// strut axis to 1e-9 mm (the rack joint moved with the rack).
TEST(AckermannTest, McPhersonRackSweepAndGridKeepTheInvariants) {
  const Mechanism mechanism = testing::LoadExample("mcpherson_front.yaml");
  const ChannelTable rack = RackTable(mechanism);
  for (std::size_t i = 1; i < rack.size(); ++i) {
    EXPECT_LT(rack.column("steer_deg")[i], rack.column("steer_deg")[i - 1]) << rack.rack[i];
  }
  SweepData steer(TravelGrid::FromRange(mechanism.description().steering->travel), false);
  steer.input = SweepInput::kDriver;
  steer.driver = mechanism.rack_driver();
  RunSweep(mechanism, NewtonOptions{}, steer);
  ASSERT_TRUE(steer.complete());
  int positions = 0;
  for (std::size_t k = 0; k < steer.grid.size(); k += 10) {
    SweepData sweep(TravelGrid::FromRange(mechanism.description().travel));
    sweep.inputs = mechanism.RackAt(steer.grid.travel[k]);
    sweep.start = steer.poses[k];
    RunSweep(mechanism, NewtonOptions{}, sweep);
    ASSERT_TRUE(sweep.complete()) << sweep.Describe();
    for (std::size_t i = 0; i < sweep.grid.size(); ++i) {
      const CarrierPose& pose = sweep.poses[i];
      const RigidBodyDistances d = DistancesOf(pose);
      EXPECT_NEAR(d.g_gs, mechanism.rigid_distances().g_gs, 1e-9);
      for (const PositionConstraint& c : mechanism.constraints()) {
        const Vec3 m = PointFromTriad(pose, c.triad);
        const Vec3 chassis = c.driver < 0
                                 ? c.chassis
                                 : Vec3(c.chassis + sweep.inputs[c.driver] * c.driver_direction);
        const auto* distance = std::get_if<DistanceConstraint>(&c.kind);
        const auto* on_line = std::get_if<PointOnLineConstraint>(&c.kind);
        ASSERT_TRUE(distance != nullptr || on_line != nullptr);
        const double error =
            distance != nullptr
                ? (m - chassis).norm() - distance->length
                : (PointFromTriad(pose, on_line->normal_triad) - pose.gs).dot(chassis - m);
        EXPECT_NEAR(error, 0.0, 1e-9)
            << "rack " << steer.grid.travel[k] << " travel " << sweep.grid.travel[i];
      }
      ++positions;
    }
  }
  EXPECT_EQ(positions, 9 * 161);
}

// The rack velocity (the implicit-function tangent) against central differences over the rack.
TEST(AckermannTest, RackVelocityMatchesCentralDifferences) {
  const Mechanism mechanism = testing::LoadExample("mcpherson_front.yaml");
  const NewtonOptions tight = testing::TightNewtonOptions();
  const double z = mechanism.design_pose().gs.z() + 30.0;
  for (const double s : {-25.0, 0.0, 17.0}) {
    CarrierPose pose = mechanism.design_pose();
    ASSERT_EQ(SolvePosition(mechanism, z, tight, &pose, nullptr, mechanism.RackAt(s)).status,
              PositionStatus::kConverged);
    const PoseDerivatives d = ComputePoseDerivatives(mechanism, pose, mechanism.RackAt(s));
    constexpr double h = 1e-3;
    CarrierPose plus = pose, minus = pose;
    ASSERT_EQ(SolvePosition(mechanism, z, tight, &plus, nullptr, mechanism.RackAt(s + h)).status,
              PositionStatus::kConverged);
    ASSERT_EQ(SolvePosition(mechanism, z, tight, &minus, nullptr, mechanism.RackAt(s - h)).status,
              PositionStatus::kConverged);
    const Vec3 difference = (plus.gd - minus.gd) / (2 * h);
    const CarrierPose& rack_velocity =
        d.driver_velocity[static_cast<std::size_t>(mechanism.rack_driver())];
    EXPECT_LT((difference - rack_velocity.gd).cwiseAbs().maxCoeff(), 1e-7) << s;
    EXPECT_EQ(rack_velocity.gs.z(), 0.0);
  }
}

}  // namespace
}  // namespace suspopt
