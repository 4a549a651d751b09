// An axle's sweeps against what they must hold: every corner's equations and rods along bump, roll
// and steer; the mirrored axle's right corner equal to its left mirrored; the exact rate columns
// against central differences of their own value columns; the roll stiffness against its
// definition from differences of the roll and the bar's twist.
#include "core/kinematics/axle_sweep.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/common/error.h"
#include "core/kinematics/axle_quantities.h"
#include "core/kinematics/body_motion.h"
#include "core/kinematics/geometry.h"
#include "test_support.h"

namespace suspopt {
namespace {

AxleMechanism LoadAxleExample(const std::string& file) {
  return LoadAxle(testing::ExamplePath(file));
}

AxleSweepData Sweep(const AxleMechanism& axle, AxlePath path,
                    const NewtonOptions& options = NewtonOptions{}) {
  AxleSweepData data(std::move(path), /*with_velocities=*/true);
  RunAxleSweep(axle, options, data);
  return data;
}

std::vector<AxlePath> PathsOf(const AxleMechanism& axle) {
  const TravelRange travel{-40.0, 40.0, 2.0};
  std::vector<AxlePath> paths{AxlePath::Bump(travel), AxlePath::Roll(travel)};
  if (axle.steers()) paths.push_back(AxlePath::Steer({-30.0, 30.0, 2.0}));
  return paths;
}

// The largest error of any rocker's rod (and so of a bar's drop link) at `pose`: its two ends'
// distance against its length.
double WorstRod(const Mechanism& m, const CarrierPose& pose) {
  double worst = 0.0;
  for (std::size_t r = 0; r < m.rockers().size(); ++r) {
    const RockerInfo& rocker = m.rockers()[r];
    const double angle = RockerAngleAt(m, static_cast<int>(r), pose.g, pose.gs, pose.gd);
    const Vec3 end = rocker.Turned<double>(rocker.centre + rocker.arm, rocker.sense * angle);
    const Vec3 p = BodyPointAt(m, rocker.rod_end, pose.g, pose.gs, pose.gd);
    worst = std::max(worst, std::abs((end - p).norm() - rocker.rod_length));
  }
  return worst;
}

TEST(AxleSweepTest, EveryConstraintHoldsAlongBumpRollAndSteer) {
  for (const std::string& file : testing::AxleExampleFiles()) {
    const AxleMechanism axle = LoadAxleExample(file);
    for (AxlePath& path : PathsOf(axle)) {
      const std::string kind = path.kind;
      const AxleSweepData data = Sweep(axle, std::move(path));
      ASSERT_TRUE(data.complete()) << file << " " << kind << ": " << data.Describe();
      for (Side side : kSides) {
        const SweepData& sweep = data.corners[IndexOf(side)];
        for (std::size_t i = 0; i < data.path.size(); ++i) {
          EXPECT_LE(sweep.max_residual_mm[i], 1e-9) << file << " " << kind << " " << i;
          EXPECT_LE(WorstRod(axle.corner(side), sweep.poses[i]), 1e-9) << file << " " << kind;
          const AxleInput& input = data.path.positions[i];
          const double travel = side == Side::kLeft ? input.travel_left_mm : input.travel_right_mm;
          EXPECT_NEAR(sweep.poses[i].gs.z() - axle.corner(side).design_pose().gs.z(), travel, 1e-9);
        }
      }
    }
  }
}

// Channels the mirror negates (as tests/mirror_test.cc): lateral coordinates, steer, the paper's
// own quantities, and the rack's own value (a mirrored lateral rack reads the other sign).
bool IsNegated(const std::string& name) {
  return name.find("_y_mm") != std::string::npos || name.starts_with("steer_deg") ||
         name.starts_with("paper_delta_deg") || name.starts_with("paper_gamma_deg") ||
         name.starts_with("paper_d_delta_deg") || name.starts_with("paper_d_gamma_deg") ||
         name.starts_with("paper_dE_mm") || name.starts_with("rack_mm_");
}

// In bump both corners see the same travel, so the right's columns are the left's mirrored; in
// roll the right corner's row i is the left's row n−1−i (the roll grid is symmetric).
TEST(AxleSweepTest, TheMirroredRightCornerIsTheLeftMirrored) {
  for (const std::string& file : testing::AxleExampleFiles()) {
    const AxleMechanism axle = LoadAxleExample(file);
    ASSERT_TRUE(axle.mirrored()) << file;
    for (AxlePath& path : PathsOf(axle)) {
      if (path.kind == "steer") continue;  // the rack steers both wheels the same way
      const bool roll = path.kind == "roll";
      const AxleSweepData data = Sweep(axle, std::move(path));
      const AxleTable table = ComputeAxleTable(axle, data);
      const std::size_t n = table.size();
      int compared = 0;
      for (const AxleColumn& left : table.columns) {
        if (!left.name.ends_with("_left") || left.name.starts_with("travel_mm")) continue;
        const std::string stem = left.name.substr(0, left.name.size() - 5);
        if (stem.ends_with("_twist_rate_deg_per_mm") || stem.ends_with("_length_rate_mm_per_mm"))
          continue;  // the axle's per-side derivatives: checked below
        const AxleColumn& right = table.column(stem + "_right");
        const double sign = IsNegated(left.name) ? -1.0 : 1.0;
        for (std::size_t i = 0; i < n; ++i) {
          const double x = left.values[roll ? n - 1 - i : i], y = right.values[i];
          if (std::isnan(x) && std::isnan(y)) continue;
          if (std::isinf(x) && x == y) continue;
          EXPECT_NEAR(sign * x, y, 1e-9 * std::max(1.0, std::abs(x)))
              << file << " " << data.path.kind << " " << stem << " row " << i;
        }
        ++compared;
      }
      EXPECT_GT(compared, 40) << file;
      if (const auto& bar = axle.anti_roll_bar()) {
        // The bar's per-side rates are mirror images: d twist/dz_right = −d twist/dz_left in bump.
        const auto& l = table.column(bar->name + "_twist_rate_deg_per_mm_left").values;
        const auto& r = table.column(bar->name + "_twist_rate_deg_per_mm_right").values;
        for (std::size_t i = 0; i < n; ++i) {
          EXPECT_NEAR(l[roll ? n - 1 - i : i], -r[i], 1e-9) << file << " row " << i;
        }
      }
    }
  }
}

// A table of one corner's travel around (left, right) by ±h, with the design row first.
AxlePath AroundTravel(Side side, double left, double right, double h) {
  std::vector<AxleInput> rows{{0.0, 0.0, 0.0}};
  for (double d : {-h, 0.0, h}) {
    rows.push_back(side == Side::kLeft ? AxleInput{left + d, right, 0.0}
                                       : AxleInput{left, right + d, 0.0});
  }
  return AxlePath::Of("table", std::move(rows));
}

// Every rate column of the axle's own, and each corner's motion ratios and rocker rates, against
// the central difference of its value column over that side's travel, at design and in roll.
TEST(AxleSweepTest, TheRateColumnsMatchCentralDifferences) {
  const double h = 1e-3;
  for (const std::string& file : testing::AxleExampleFiles()) {
    const AxleMechanism axle = LoadAxleExample(file);
    for (const auto& [left, right] : {std::pair{0.0, 0.0}, std::pair{25.0, -20.0}}) {
      for (Side side : kSides) {
        const AxleSweepData data =
            Sweep(axle, AroundTravel(side, left, right, h), testing::TightNewtonOptions());
        ASSERT_TRUE(data.complete()) << data.Describe();
        const AxleTable table = ComputeAxleTable(axle, data);
        const std::string suffix(SuffixOf(side));
        std::vector<std::pair<std::string, std::string>> pairs;  // rate, value
        if (const auto& bar = axle.anti_roll_bar()) {
          pairs.emplace_back(bar->name + "_twist_rate_deg_per_mm" + suffix,
                             bar->name + "_twist_deg");
        }
        if (const auto& bar = axle.t_bar()) {
          pairs.emplace_back(bar->name + "_twist_rate_deg_per_mm" + suffix,
                             bar->name + "_twist_deg");
          pairs.emplace_back(bar->name + "_heave_angle_rate_deg_per_mm" + suffix,
                             bar->name + "_heave_angle_deg");
        }
        if (const auto& link = axle.heave_link()) {
          pairs.emplace_back(link->name + "_length_rate_mm_per_mm" + suffix,
                             link->name + "_length_mm");
        }
        for (const DamperInfo& d : axle.corner(side).dampers()) {
          pairs.emplace_back(d.name + "_motion_ratio" + suffix, d.name + "_length_mm" + suffix);
        }
        for (const RockerInfo& r : axle.corner(side).rockers()) {
          pairs.emplace_back(r.name + "_angle_rate_deg_per_mm" + suffix,
                             r.name + "_angle_deg" + suffix);
        }
        ASSERT_GE(pairs.size(), 3u) << file;
        for (const auto& [rate, value] : pairs) {
          const auto& v = table.column(value).values;
          const double difference = (v[3] - v[1]) / (2.0 * h);
          EXPECT_NEAR(table.column(rate).values[2], difference,
                      1e-6 * std::max(1.0, std::abs(difference)))
              << file << " " << rate << " at " << left << ", " << right;
        }
      }
    }
  }
}

// At design a mirrored axle's millimetre roll is pure roll to first order (heave is even in it),
// so the roll stiffness is Σ k_wheel (dz/dφ)² · 180/π / 1000 + k_bar (d twist/dφ)², the rates of
// roll and twist by central differences along the roll sweep.
// The same for the pullrod axle's T-bar, whose twist is its turn about its stem.
TEST(AxleSweepTest, TheRollStiffnessFollowsFromTheRollAndTwistRates) {
  for (const auto& [file, bar] :
       {std::pair{"pushrod_axle.yaml", "arb"}, std::pair{"pullrod_axle.yaml", "t_bar"}}) {
    const AxleMechanism axle = LoadAxleExample(file);
    const double h = 1e-3;
    const AxleSweepData data =
        Sweep(axle, AxlePath::Roll({-h, h, h}), testing::TightNewtonOptions());
    const AxleTable table = ComputeAxleTable(axle, data);
    ASSERT_EQ(table.size(), 3u);
    const auto& roll = table.column("roll_deg").values;
    const auto& twist = table.column(std::string(bar) + "_twist_deg").values;
    const double roll_per_mm = (roll[2] - roll[0]) / (2.0 * h);  // deg per mm of left travel
    const double twist_per_deg = (twist[2] - twist[0]) / (roll[2] - roll[0]);
    const double dz = 1.0 / roll_per_mm;  // mm of each wheel's travel per degree
    double wheel_rate = 0.0;
    for (Side side : kSides) {
      wheel_rate +=
          table.column("coilover_wheel_rate_n_per_mm" + std::string(SuffixOf(side))).values[1];
    }
    const double bar_rate =
        axle.anti_roll_bar() ? *axle.anti_roll_bar()->rate : *axle.t_bar()->rate;
    const double expected =
        wheel_rate * dz * dz * kDegPerRad * 1e-3 + bar_rate * twist_per_deg * twist_per_deg;
    EXPECT_NEAR(table.column("roll_stiffness_nm_per_deg").values[1], expected, 1e-6 * expected)
        << file;
    EXPECT_GT(bar_rate * twist_per_deg * twist_per_deg, 100.0) << file;  // the bar counts
  }
}

// The T-bar along bump, roll and steer: both drop links keep their lengths, the crossbar's
// midpoint stays on the car's centre plane; bump turns it about the lateral axis without
// twisting it, and roll twists it.
TEST(AxleSweepTest, TheTBarHoldsItsDropLinksAndFollowsBumpAndRoll) {
  const AxleMechanism axle = LoadAxleExample("pullrod_axle.yaml");
  const TBarInfo& bar = *axle.t_bar();
  for (AxlePath& path : PathsOf(axle)) {
    const std::string kind = path.kind;
    const AxleSweepData data = Sweep(axle, std::move(path));
    ASSERT_TRUE(data.complete()) << kind << ": " << data.Describe();
    for (std::size_t i = data.first_solved; i <= data.last_solved; ++i) {
      const auto ends = TBarEnds<double>(bar, data.t_bar[i].heave_rad, data.t_bar[i].twist_rad);
      for (Side side : kSides) {
        const CarrierPose& pose = data.corners[IndexOf(side)].poses[i];
        const Vec3 drop = BodyPointAt<double>(axle.corner(side), bar.drops[IndexOf(side)], pose.g,
                                              pose.gs, pose.gd);
        EXPECT_NEAR((ends[IndexOf(side)] - drop).norm(), bar.drop_length[IndexOf(side)], 1e-9)
            << kind << " " << i;
      }
      EXPECT_NEAR(0.5 * (ends[0] + ends[1]).y(), 0.0, 1e-9) << kind << " " << i;
    }
    const AxleTable table = ComputeAxleTable(axle, data);
    const auto& twist = table.column("t_bar_twist_deg").values;
    const auto& heave = table.column("t_bar_heave_angle_deg").values;
    const std::size_t last = table.size() - 1;
    if (kind == "bump") {
      EXPECT_NEAR(twist[last], 0.0, 1e-9);
      EXPECT_GT(heave[last], 1.0);  // + in bump
    } else if (kind == "roll") {
      EXPECT_GT(twist[last], 1.0);               // the left wheel up: +
      EXPECT_NEAR(heave[last], heave[0], 1e-7);  // the mirror: the same either way
    }
  }
}

// At design the mirrored axle's two lines from the contact points meet on the centre plane: the
// axle's roll centre is the corner's symmetric-axle estimate, and the roll is zero.
TEST(AxleSweepTest, AtDesignTheRollCentreIsTheCornersOwn) {
  for (const std::string& file : testing::AxleExampleFiles()) {
    const AxleMechanism axle = LoadAxleExample(file);
    const AxleTable table = ComputeAxleTable(axle, Sweep(axle, AxlePath::Bump({-2.0, 2.0, 1.0})));
    const std::size_t design = 2;
    EXPECT_NEAR(table.column("roll_centre_height_mm").values[design],
                table.column("roll_centre_height_mm_left").values[design], 1e-9)
        << file;
    EXPECT_NEAR(table.column("roll_centre_lateral_mm").values[design], 0.0, 1e-9) << file;
    EXPECT_NEAR(table.column("roll_deg").values[design], 0.0, 1e-12) << file;
    EXPECT_NEAR(table.column("heave_mm").values[design], 0.0, 1e-12) << file;
    // In bump the body does not roll and the heave follows the travel to first order.
    EXPECT_NEAR(table.column("roll_deg").values[4], 0.0, 1e-9) << file;
    EXPECT_NEAR(table.column("heave_mm").values[4], 2.0, 0.05) << file;
  }
}

TEST(AxleSweepTest, APathWithoutTheDesignPositionIsRefused) {
  EXPECT_THROW(AxlePath::Of("table", {{1.0, 0.0, 0.0}, {2.0, 0.0, 0.0}}), InputError);
  EXPECT_THROW(AxlePath::Of("table", {{0.0, 0.0, 0.0}, {std::nan(""), 0.0, 0.0}}), InputError);
  const AxlePath path =
      AxlePath::Of("table", {{-1.0, 1.0, 0.0}, {0.0, 0.0, 0.0}, {1.0, -1.0, 0.0}});
  EXPECT_EQ(path.design_index, 1u);
}

// A path may go out and back (a table, the peer's sweeps): each run is predicted from its own
// steps, so the way back solves and meets the way out.
TEST(AxleSweepTest, AnOutAndBackPathMeetsItselfOnTheWayBack) {
  const AxleMechanism axle = LoadAxleExample("pushrod_axle.yaml");
  std::vector<AxleInput> positions;
  for (double t : {0.0, 10.0, 20.0, 30.0, 40.0, 30.0, 20.0, 10.0, 0.0, -10.0, -20.0, -10.0, 0.0}) {
    positions.push_back({.travel_left_mm = t, .travel_right_mm = -t, .rack_mm = 0.0});
  }
  const AxleSweepData data = Sweep(axle, AxlePath::Of("table", positions));
  ASSERT_TRUE(data.complete()) << data.Describe();
  for (const auto& [out, back] :
       std::vector<std::pair<int, int>>{{3, 5}, {0, 8}, {9, 11}, {0, 12}}) {
    for (const SweepData& corner : data.corners) {
      EXPECT_LT((corner.poses[out].g - corner.poses[back].g).norm(), 1e-9) << out << " " << back;
      EXPECT_LT((corner.poses[out].gd - corner.poses[back].gd).norm(), 1e-9);
    }
  }
}

// A corner that cannot reach a position ends the axle's rows there, and says which corner.
TEST(AxleSweepTest, ACornerThatStopsEndsTheAxlesRows) {
  const AxleMechanism axle = LoadAxleExample("pushrod_axle.yaml");
  const AxleSweepData data = Sweep(axle, AxlePath::Roll({-400.0, 400.0, 10.0}));
  EXPECT_FALSE(data.complete());
  EXPECT_LT(data.solved_count(), data.path.size());
  EXPECT_NE(data.Describe().find("corner"), std::string::npos) << data.Describe();
  const AxleTable table = ComputeAxleTable(axle, data);
  EXPECT_EQ(table.size(), data.solved_count());
}

}  // namespace
}  // namespace suspopt
