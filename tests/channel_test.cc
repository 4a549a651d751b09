#include "core/kinematics/channel.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "cli_test_support.h"
#include "core/io/mechanism_file.h"
#include "core/kinematics/carrier_frame.h"
#include "core/kinematics/constraint_equations.h"
#include "core/kinematics/kinematic_functions.h"
#include "core/kinematics/mirror.h"
#include "test_support.h"

namespace suspopt {
namespace {

SweepData Sweep(const Mechanism& mechanism, const NewtonOptions& options) {
  SweepData sweep(TravelGrid::FromRange(mechanism.description().travel), true);
  RunSweep(mechanism, options, sweep);
  return sweep;
}

// The poses at travel ± h around solved position k of `sweep`, solved tightly from it; false when
// either does not converge.
bool SolveAround(const Mechanism& mechanism, const SweepData& sweep, std::size_t k, double h,
                 CarrierPose* plus, CarrierPose* minus) {
  const NewtonOptions tight = testing::TightNewtonOptions();
  const double z = mechanism.design_pose().gs.z() + sweep.grid.travel[k];
  *plus = *minus = sweep.poses[k];
  return SolvePosition(mechanism, z + h, tight, plus).status == PositionStatus::kConverged &&
         SolvePosition(mechanism, z - h, tight, minus).status == PositionStatus::kConverged;
}

// The value channels are the kinematic functions of kinematic_functions.h, to rounding.
TEST(ChannelTest, ValuesAreTheKinematicFunctions) {
  for (const std::string& file : testing::AnalysisExampleFiles()) {
    const Mechanism mechanism = testing::LoadExample(file);
    const SweepData sweep = Sweep(mechanism, NewtonOptions{});
    const KinematicCurves curves = ComputeKinematicCurves(mechanism, sweep);
    const ChannelTable table = ComputeChannelTable(mechanism, sweep, ApplicableChannels(mechanism));
    ASSERT_EQ(table.size(), curves.size()) << file;
    for (std::size_t i = 0; i < curves.size(); ++i) {
      const WheelKinematics& w = curves.wheel[i];
      EXPECT_NEAR(table.column("paper_dE_mm")[i], curves.dE[i], 1e-9) << file;
      EXPECT_NEAR(table.column("paper_dL_mm")[i], curves.dL[i], 1e-9) << file;
      EXPECT_NEAR(table.column("paper_d_delta_deg")[i], curves.d_delta[i] * kDegPerRad, 1e-11)
          << file;
      EXPECT_NEAR(table.column("paper_d_gamma_deg")[i], curves.d_gamma[i] * kDegPerRad, 1e-11)
          << file;
      EXPECT_NEAR(table.column("toe_deg")[i], w.toe_in * kDegPerRad, 1e-11) << file;
      EXPECT_NEAR(table.column("camber_deg")[i], w.camber * kDegPerRad, 1e-11) << file;
      EXPECT_NEAR(table.column("d_toe_deg")[i], curves.d_toe[i] * kDegPerRad, 1e-11) << file;
      EXPECT_NEAR(table.column("d_camber_deg")[i], curves.d_camber[i] * kDegPerRad, 1e-11) << file;
      EXPECT_NEAR(table.column("d_track_mm")[i], curves.d_track[i], 1e-9) << file;
      EXPECT_NEAR(table.column("d_wheelbase_mm")[i], curves.d_wheelbase[i], 1e-9) << file;
      EXPECT_NEAR(table.column("contact_z_mm")[i], w.contact.z(), 1e-9) << file;
    }
  }
}

// Every rate channel of every example (camber gain, bump steer, track rate, the dampers' motion
// ratios, the rockers' angle rates) against central differences of its own value, a spring's
// wheel rate against its rate times the square of its length's central difference, and the
// roll-centre migration (from the pose's second derivative) against central differences of the
// roll-centre height, at every position. The positions at z ± h are solved to 1e-12 mm; with h =
// 0.01 mm the truncation error is below 1e-9 and the rounding error about 1e-10 (the migration
// differences a first-order channel, whose rounding is ten times that).
TEST(ChannelTest, EveryRateAndTheMigrationMatchCentralDifferences) {
  constexpr double h = 0.01;
  const Channel* height = FindChannel("roll_centre_height_mm");
  int wheel_rates = 0;
  for (const std::string& file : testing::AnalysisExampleFiles()) {
    const Mechanism mechanism = testing::LoadExample(file);
    const SweepData sweep = Sweep(mechanism, testing::TightNewtonOptions());
    const std::vector<Channel> channels = ApplicableChannels(mechanism);
    const ChannelTable table = ComputeChannelTable(mechanism, sweep, channels);
    const ChannelContext context{mechanism, ComputeWheelState(mechanism, mechanism.design_pose())};
    int checked = 0;
    double worst = 0.0;  // over the rates
    for (std::size_t i = 0; i < table.size(); ++i) {
      const std::size_t k = sweep.first_solved + i;
      CarrierPose plus, minus;
      ASSERT_TRUE(SolveAround(mechanism, sweep, k, h, &plus, &minus));
      const WheelState<double> wp = ComputeWheelState(mechanism, plus);
      const WheelState<double> wm = ComputeWheelState(mechanism, minus);
      for (const Channel& c : channels) {
        double difference;
        double floor = 1e-9;
        if (c.kind == Channel::Kind::kRate) {
          difference =
              (c.value(context, wp, c.argument) - c.value(context, wm, c.argument)) / (2 * h);
        } else if (c.name == "rc_migration_mm_per_mm") {
          const auto at = [&](const CarrierPose& pose) {
            const WheelState<Dual> w =
                ComputeWheelState(mechanism, pose, ComputePoseDerivatives(mechanism, pose));
            return ValueOf(height->dual(context, w, -1));
          };
          difference = (at(plus) - at(minus)) / (2 * h);
          floor = 1e-8;
        } else if (c.name.ends_with("_wheel_rate_n_per_mm")) {
          // The spring's rate times the square of its length's central difference.
          const DamperInfo& damper = mechanism.dampers()[static_cast<std::size_t>(c.argument)];
          const Channel& length = *std::find_if(channels.begin(), channels.end(), [&](auto& l) {
            return l.name == damper.name + "_length_mm";
          });
          const double ratio =
              (length.value(context, wp, c.argument) - length.value(context, wm, c.argument)) /
              (2 * h);
          difference = *damper.rate * ratio * ratio;
          floor = 1e-7;
          ++wheel_rates;
        } else {
          continue;
        }
        const double exact = table.column(c.name)[i];
        const double error = std::abs(exact - difference);
        if (c.kind == Channel::Kind::kRate) {
          worst = std::max(worst, error / std::max(std::abs(exact), 1e-3));
        }
        EXPECT_LE(error, std::max(1e-6 * std::abs(exact), floor))
            << file << " " << c.name << " at " << table.travel[i] << " mm";
        ++checked;
      }
    }
    EXPECT_GE(checked, 4 * static_cast<int>(table.size())) << file;
    char text[32];
    std::snprintf(text, sizeof text, "%.2e", worst);
    RecordProperty(file, text);  // the worst relative error of the rates, for the record
  }
  EXPECT_GT(wheel_rates, 100);  // pushrod_front.yaml's coil-over has a spring rate
}

// The sweep's derivatives solve the implicit-function systems at every solved position of every
// example, to rounding: ∂F/∂pose · ṗ = 0 (the velocity, with ż_Gs = 1), ∂F/∂pose · p̈ = −D²F[ṗ,
// ṗ] (the acceleration) and ∂F/∂pose · ṗ_r = −∂F/∂rack (the rack velocity). Checked on the
// residual of each system with the exact Jacobian and curvature, whatever factorisation solved it.
TEST(ChannelTest, SweepDerivativesSolveTheirLinearSystems) {
  const auto coordinates = [](const CarrierPose& p) {
    Eigen::Matrix<double, kPoseCoordinates, 1> x;
    x << p.g, p.gs, p.gd;
    return x;
  };
  for (const std::string& file : testing::AnalysisExampleFiles()) {
    const Mechanism mechanism = testing::LoadExample(file);
    const SweepData sweep = Sweep(mechanism, NewtonOptions{});
    for (std::size_t k = sweep.first_solved; k <= sweep.last_solved; ++k) {
      const CarrierPose& pose = sweep.poses[k];
      const PoseDerivatives& d = sweep.derivatives[k];
      ConstraintResidual residual;
      ConstraintJacobian jacobian;
      EvaluateConstraintEquations(mechanism, pose, &residual, &jacobian);
      // Rounding of a product J · x: |J| |x| ε, with 1e3 ε for the eight-term sums and the
      // factorisation's backward error.
      const auto bound = [&](const CarrierPose& x) {
        return 1e3 * std::numeric_limits<double>::epsilon() *
               (jacobian.cwiseAbs() * coordinates(x).cwiseAbs()).maxCoeff();
      };
      EXPECT_EQ(d.velocity.gs.z(), 1.0);
      EXPECT_LT((jacobian * coordinates(d.velocity)).cwiseAbs().maxCoeff(), bound(d.velocity))
          << file << " at " << k;
      EXPECT_LT((jacobian * coordinates(d.acceleration) +
                 ConstraintCurvature(mechanism, pose, d.velocity))
                    .cwiseAbs()
                    .maxCoeff(),
                bound(d.acceleration) + 1e-12)
          << file << " at " << k;
      for (int driver = 0; driver < static_cast<int>(mechanism.drivers().size()); ++driver) {
        const CarrierPose& v = d.driver_velocity[static_cast<std::size_t>(driver)];
        EXPECT_LT((jacobian * coordinates(v) + DriverColumn(mechanism, pose, {}, driver))
                      .cwiseAbs()
                      .maxCoeff(),
                  bound(v) + 1e-12)
            << file << " at " << k;
      }
    }
  }
}

TEST(ChannelTest, EveryChannelIsDescribed) {
  for (const Channel& c : KinematicChannels()) {
    EXPECT_FALSE(c.name.empty());
    EXPECT_FALSE(c.unit.empty()) << c.name;
    EXPECT_GT(c.definition.size(), 10u) << c.name;
    ASSERT_NE(FindChannel(c.name), nullptr) << c.name;
    EXPECT_EQ(FindChannel(c.name)->definition, c.definition);
    EXPECT_EQ(FindChannel(c.name)->unit, c.unit);
  }
  EXPECT_EQ(FindChannel("no_such_channel"), nullptr);
}

TEST(ChannelTest, RatesNeedVelocities) {
  const Mechanism mechanism = testing::LoadExample("paper_3link_rear.yaml");
  SweepData sweep(TravelGrid::FromRange(mechanism.description().travel));
  RunSweep(mechanism, NewtonOptions{}, sweep);
  EXPECT_THROW(ComputeChannelTable(mechanism, sweep, ApplicableChannels(mechanism)),
               std::logic_error);
}

// The parallelogram: the carrier translates, so camber and toe do not change and their rates are
// zero; the wheel centre moves on a circle y = 350 + sqrt(400² − dz²) about the arms' pivots, so
// the track rate is −dz / sqrt(400² − dz²) (toward the car in bump and in rebound).
TEST(ChannelTest, ParallelogramRatesInClosedForm) {
  const Mechanism mechanism = testing::LoadExample("parallelogram_wishbone.yaml");
  const SweepData sweep = Sweep(mechanism, NewtonOptions{});
  const ChannelTable table = ComputeChannelTable(mechanism, sweep, ApplicableChannels(mechanism));
  for (std::size_t i = 0; i < table.size(); ++i) {
    const double dz = table.travel[i];
    EXPECT_NEAR(table.column("camber_gain_deg_per_mm")[i], 0.0, 1e-9);
    EXPECT_NEAR(table.column("bump_steer_deg_per_mm")[i], 0.0, 1e-9);
    EXPECT_NEAR(table.column("track_rate_mm_per_mm")[i], -dz / std::sqrt(400.0 * 400.0 - dz * dz),
                1e-9)
        << dz;
  }
}

// A steering axis built by hand: the parallelogram with its upper ball joint moved 20 mm back and
// 20 mm in, so that the axis from (0, 700, −100) runs along (−20, −20, 200). Caster and kingpin
// inclination are atan(0.1); the axis meets the ground (z = −300, the contact point K =
// (0, 750, −300)) at P = (20, 720, −300) and the wheel-centre height at Q = (−10, 690, 0).
TEST(ChannelTest, SteeringAxisInClosedForm) {
  std::string text = testing::ReadFile(testing::ExamplePath("parallelogram_wishbone.yaml"));
  text = testing::Replaced(text, "upper_ball: [0.0, 700.0, 100.0]",
                           "upper_ball: [-20.0, 680.0, 100.0]");
  const Mechanism mechanism = ParseMechanism(text, "steering.yaml");
  ASSERT_TRUE(FindSteeringBallJoints(mechanism).found());
  const SweepData sweep = Sweep(mechanism, NewtonOptions{});
  const ChannelTable table = ComputeChannelTable(mechanism, sweep, ApplicableChannels(mechanism));
  const std::size_t design = sweep.grid.design_index - sweep.first_solved;
  const double angle = std::atan(0.1) * kDegPerRad;
  EXPECT_NEAR(table.column("caster_deg")[design], angle, 1e-9);
  EXPECT_NEAR(table.column("kpi_deg")[design], angle, 1e-9);
  EXPECT_NEAR(table.column("caster_offset_mm")[design], 20.0, 1e-9);
  EXPECT_NEAR(table.column("mechanical_trail_mm")[design], 20.0, 1e-9);  // the wheel points ahead
  // 20 mm of caster offset at a caster of atan(0.1): 20 cos(atan 0.1) from the axis.
  EXPECT_NEAR(table.column("normal_trail_mm")[design], 20.0 / std::sqrt(1.01), 1e-9);
  EXPECT_NEAR(table.column("scrub_radius_mm")[design], 30.0, 1e-9);
  EXPECT_NEAR(table.column("kingpin_offset_wc_mm")[design], 60.0, 1e-9);
  EXPECT_NEAR(table.column("hub_trail_mm")[design], -10.0, 1e-9);
}

// The same axis mirrored to the right-hand side and written in the other frame convention gives
// the same values: the definitions are frame-independent.
// Every example, the McPherson's strut, rack, dampers and vehicle included, described in the frame
// {x: rearward, y: right} (x → −x, y → −y: the same physical points) gives the same physical
// channels at every position.
TEST(ChannelTest, PhysicalChannelsOfEveryExampleAreFrameIndependent) {
  const Vec3 flip(-1.0, -1.0, 1.0);  // the same points in the frame {x: rearward, y: right}
  for (const std::string& file : testing::AnalysisExampleFiles()) {
    const Mechanism a = testing::LoadExample(file);
    MechanismDescription d = Reflected(a.description(), flip);
    d.frame = FrameConvention::Parse("rearward", "right");
    d.synthesis.reset();
    const Mechanism b(d);
    const SweepData sa = Sweep(a, NewtonOptions{}), sb = Sweep(b, NewtonOptions{});
    const ChannelTable ta = ComputeChannelTable(a, sa, ApplicableChannels(a));
    const ChannelTable tb = ComputeChannelTable(b, sb, ApplicableChannels(b));
    ASSERT_EQ(ta.size(), tb.size()) << file;
    int compared = 0;
    for (const Channel& c : ApplicableChannels(a)) {
      const std::string& n = c.name;
      const bool frame_bound = n.starts_with("paper_") || n.find("_x_mm") != std::string::npos ||
                               n.find("_y_mm") != std::string::npos;
      if (frame_bound) continue;
      for (std::size_t i = 0; i < ta.size(); ++i) {
        const double x = ta.column(n)[i], y = tb.column(n)[i];
        if (std::isinf(x) && std::isinf(y)) continue;
        EXPECT_NEAR(x, y, 1e-8 * std::max(1.0, std::abs(x)))
            << file << " " << n << " at " << ta.travel[i];
      }
      ++compared;
    }
    EXPECT_GE(compared, 8) << file;
  }
}

TEST(ChannelTest, SteeringChannelsAreFrameIndependent) {
  std::string left = testing::ReadFile(testing::ExamplePath("double_wishbone_front.yaml"));
  const Mechanism a = ParseMechanism(left, "left.yaml");
  // {x: rearward, y: right}: x → −x, y → −y keeps the same physical points.
  std::string right =
      testing::Replaced(left, "frame: {x: forward, y: left}", "frame: {x: rearward, y: right}");
  const auto flip = [&](const std::string& from, const std::string& to) {
    right = testing::Replaced(right, from, to);
  };
  flip("center: [0.0, 768.0, 0.0]", "center: [0.0, -768.0, 0.0]");
  flip("[13.0, 737.0, -145.0]", "[-13.0, -737.0, -145.0]");
  flip("[-25.0, 680.0, 162.0]", "[25.0, -680.0, 162.0]");
  flip("[-137.0, 690.0, -88.0]", "[137.0, -690.0, -88.0]");
  flip("rear: [-251.0, 320.0, -80.0], front: [148.0, 320.0, -94.0]",
       "rear: [251.0, -320.0, -80.0], front: [-148.0, -320.0, -94.0]");
  flip("rear: [-105.0, 435.0, 196.0], front: [122.0, 435.0, 230.0]",
       "rear: [105.0, -435.0, 196.0], front: [-122.0, -435.0, 230.0]");
  flip("rack: [-150.0, 380.0, -38.0]", "rack: [150.0, -380.0, -38.0]");
  const Mechanism b = ParseMechanism(right, "right.yaml");
  const SweepData sa = Sweep(a, NewtonOptions{});
  const SweepData sb = Sweep(b, NewtonOptions{});
  const ChannelTable ta = ComputeChannelTable(a, sa, ApplicableChannels(a));
  const ChannelTable tb = ComputeChannelTable(b, sb, ApplicableChannels(b));
  ASSERT_EQ(ta.size(), tb.size());
  for (const char* name :
       {"caster_deg", "kpi_deg", "caster_offset_mm", "scrub_radius_mm", "kingpin_offset_wc_mm",
        "mechanical_trail_mm", "normal_trail_mm", "hub_trail_mm", "camber_deg", "toe_deg",
        "d_camber_deg", "d_toe_deg", "d_track_mm", "d_wheelbase_mm", "camber_gain_deg_per_mm",
        "bump_steer_deg_per_mm", "track_rate_mm_per_mm"}) {
    for (std::size_t i = 0; i < ta.size(); ++i) {
      EXPECT_NEAR(ta.column(name)[i], tb.column(name)[i], 1e-9) << name << " at " << ta.travel[i];
    }
  }
}

// The instant centres against an independent reference: the carrier point that sits at the
// instant centre has, by central differences of its positions at z ± h (its triad coordinates
// held), no velocity in that view. Every position of every example where the centre is finite.
TEST(ChannelTest, InstantCentresHaveNoVelocityInTheirView) {
  const NewtonOptions tight = testing::TightNewtonOptions();
  constexpr double h = 0.01;
  for (const std::string& file : testing::AnalysisExampleFiles()) {
    const Mechanism mechanism = testing::LoadExample(file);
    const SweepData sweep = Sweep(mechanism, tight);
    const ChannelTable table = ComputeChannelTable(mechanism, sweep, ApplicableChannels(mechanism));
    int checked = 0;
    for (std::size_t i = 0; i < table.size(); i += 10) {
      const std::size_t k = sweep.first_solved + i;
      CarrierPose plus, minus;
      ASSERT_TRUE(SolveAround(mechanism, sweep, k, h, &plus, &minus));
      const auto velocity_of = [&](const Vec3& point) {
        const Vec3 triad = TriadCoordinates(sweep.poses[k], point);
        return Vec3((PointFromTriad(plus, triad) - PointFromTriad(minus, triad)) / (2 * h));
      };
      const Vec3 front(table.column("wheel_center_x_mm")[i], table.column("fvic_y_mm")[i],
                       table.column("fvic_z_mm")[i]);
      if (front.allFinite() && front.norm() < 1e5) {
        const Vec3 v = velocity_of(front);
        EXPECT_LT(std::hypot(v.y(), v.z()), 1e-6) << file << " front view at " << table.travel[i];
        ++checked;
      }
      const Vec3 side(table.column("svic_x_mm")[i], table.column("wheel_center_y_mm")[i],
                      table.column("svic_z_mm")[i]);
      if (side.allFinite() && side.norm() < 1e5) {
        const Vec3 v = velocity_of(side);
        EXPECT_LT(std::hypot(v.x(), v.z()), 1e-6) << file << " side view at " << table.travel[i];
        ++checked;
      }
    }
    if (file != "parallelogram_wishbone.yaml") {
      EXPECT_GT(checked, 0) << file;
    }
  }
}

// The parallelogram translates: both instant centres are at infinity and the roll centre follows
// from the wheel centre's circle, h = K_y · v_y / v_z = −(350 + s) dz / s with s = sqrt(400² −
// dz²).
TEST(ChannelTest, ParallelogramRollCentreInClosedForm) {
  const Mechanism mechanism = testing::LoadExample("parallelogram_wishbone.yaml");
  const SweepData sweep = Sweep(mechanism, NewtonOptions{});
  const ChannelTable table = ComputeChannelTable(mechanism, sweep, ApplicableChannels(mechanism));
  for (std::size_t i = 0; i < table.size(); ++i) {
    const double dz = table.travel[i];
    const double s = std::sqrt(400.0 * 400.0 - dz * dz);
    EXPECT_NEAR(table.column("roll_centre_height_mm")[i], -(350.0 + s) * dz / s, 1e-8) << dz;
    EXPECT_TRUE(std::isinf(table.column("fvic_y_mm")[i]) &&
                std::isinf(table.column("fvic_z_mm")[i]));
    EXPECT_TRUE(std::isinf(table.column("svic_x_mm")[i]) &&
                std::isinf(table.column("svic_z_mm")[i]));
  }
}

// A swing axle: the carrier turns about the longitudinal axis through the origin (an RR link on
// that axis, the toe link's inner joint on it too). The front-view instant centre is the pivot
// (0, 0) at every position, and the roll centre lies on the line from K through it, at the
// pivot's height: h = 0 − K_z.
TEST(ChannelTest, SwingAxleInClosedForm) {
  const Mechanism mechanism = ParseMechanism(R"(name: swing-axle
frame: {x: forward, y: left}
wheel: {center: [0.0, 700.0, 0.0], axis_point: [0.0, 650.0, 0.0], radius: 300.0}
carrier:
  axle_upper: [0.0, 600.0, 90.0]
  axle_lower: [0.0, 600.0, -90.0]
  toe_outer: [-120.0, 600.0, 0.0]
reference_point: axle_lower
links:
  - {name: axle, type: RR, chassis: {front: [150.0, 0.0, 0.0], rear: [-150.0, 0.0, 0.0]}, carrier: [axle_upper, axle_lower]}
  - {name: toe_link, type: SS, chassis: {inner: [-120.0, 0.0, 0.0]}, carrier: [toe_outer]}
travel: {from: -60.0, to: 60.0, step: 5.0}
)",
                                             "swing.yaml");
  const SweepData sweep = Sweep(mechanism, NewtonOptions{});
  ASSERT_TRUE(sweep.complete()) << sweep.Describe();
  const ChannelTable table = ComputeChannelTable(mechanism, sweep, ApplicableChannels(mechanism));
  for (std::size_t i = 0; i < table.size(); ++i) {
    EXPECT_NEAR(table.column("fvic_y_mm")[i], 0.0, 1e-8) << table.travel[i];
    EXPECT_NEAR(table.column("fvic_z_mm")[i], 0.0, 1e-8) << table.travel[i];
    EXPECT_NEAR(table.column("roll_centre_height_mm")[i], -table.column("contact_z_mm")[i], 1e-8)
        << table.travel[i];
    EXPECT_TRUE(std::isinf(table.column("svic_x_mm")[i]));  // no pitch
  }
}

// The trailing arm turns about its fixed pivot axis A + t d, so the point of the axis in any plane
// y = const has no velocity: the side-view instant centre is where the axis meets y = Y_Gs, and the
// force line of a point P of the carrier is normal to P's path through the axis point at y = Y_P.
// Anti-squat (the wheel centre) and anti-lift (the contact point, braking) by hand from it.
TEST(ChannelTest, TrailingArmAntiGeometryInClosedForm) {
  std::string text = testing::ReadFile(testing::ExamplePath("trailing_arm_rear.yaml"));
  text +=
      "vehicle: {axle: rear, wheelbase: 2600.0, cg_height: 500.0, brake_front_fraction: 0.7, "
      "drive_front_fraction: 0.0}\n";
  const Mechanism mechanism = ParseMechanism(text, "trailing.yaml");
  const SweepData sweep = Sweep(mechanism, NewtonOptions{});
  ASSERT_TRUE(sweep.complete());
  const ChannelTable table = ComputeChannelTable(mechanism, sweep, ApplicableChannels(mechanism));
  const Vec3 a(450.0, 380.0, 10.0), d = Vec3(430.0, 560.0, 15.0) - a;
  const auto axis_at = [&](double y) -> Vec3 { return a + d * ((y - a.y()) / d.y()); };
  const double factor = 100.0 * 2600.0 / 500.0;
  for (std::size_t i = 0; i < table.size(); ++i) {
    const Vec3 c(table.column("wheel_center_x_mm")[i], table.column("wheel_center_y_mm")[i],
                 table.column("wheel_center_z_mm")[i]);
    const Vec3 k(table.column("contact_x_mm")[i], table.column("contact_y_mm")[i],
                 table.column("contact_z_mm")[i]);
    const Vec3 s = axis_at(c.y());
    EXPECT_NEAR(table.column("svic_x_mm")[i], s.x(), 1e-8) << table.travel[i];
    EXPECT_NEAR(table.column("svic_z_mm")[i], s.z(), 1e-8) << table.travel[i];
    // Rear axle: s = forward; the instant centre ahead of and above P gives θ > 0.
    const double squat = factor * (s.z() - c.z()) / (s.x() - c.x()) * 1.0;
    const Vec3 sk = axis_at(k.y());
    const double lift = factor * (sk.z() - k.z()) / (sk.x() - k.x()) * (1.0 - 0.7);
    EXPECT_NEAR(table.column("anti_squat_pct")[i], squat, 1e-8) << table.travel[i];
    EXPECT_NEAR(table.column("anti_lift_pct")[i], lift, 1e-8) << table.travel[i];
  }
  EXPECT_THROW(table.column("anti_dive_pct"), std::out_of_range);  // a rear axle
}

TEST(ChannelTest, SteeringChannelsApplyOnlyWithTwoBallJoints) {
  const Mechanism five = testing::LoadExample("five_link_rear.yaml");
  EXPECT_FALSE(FindSteeringBallJoints(five).found());
  for (const Channel& c : ApplicableChannels(five)) {
    EXPECT_FALSE(c.needs & Channel::kSteeringAxis) << c.name;
  }
  SweepData sweep(TravelGrid::FromRange(five.description().travel), true);
  RunSweep(five, NewtonOptions{}, sweep);
  EXPECT_THROW(ComputeChannelTable(five, sweep, KinematicChannels()), std::logic_error);
}

}  // namespace
}  // namespace suspopt
