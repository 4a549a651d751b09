// The axle's design problem: its targets as typed (a table of good and bad ones), its residuals at
// the start against the axle's own tables, the design it builds from parameters, and what it
// refuses.
#include "problems/axle_design_problem.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/common/error.h"
#include "core/io/mechanism_file.h"
#include "test_support.h"
#include "usecases/analyze.h"

namespace suspopt {
namespace {

AxleDesign Pushrod() { return LoadAxleDesign(testing::ExamplePath("pushrod_axle.yaml")); }

const TravelRange kRange{-30.0, 30.0, 10.0};

AxleDesignSpec SpecWith(std::vector<AxleTarget> targets) {
  return AxleDesignSpec{.targets = std::move(targets),
                        .groups = {AxlePointGroup::kRockers},
                        .ranges = {.bump = kRange, .roll = kRange, .steer = kRange}};
}

AxleTable TableOf(const AxleDesign& design, AxlePath path) {
  AxleAnalysis analysis = AnalyzeAxle(design.Build(), std::move(path), {});
  EXPECT_TRUE(analysis.complete());
  return *analysis.table;
}

TEST(AxleDesignProblemTest, ParsesEveryKindOfTarget) {
  const AxleTarget value = ParseAxleTarget("bump:coilover_motion_ratio_left=-0.6");
  EXPECT_EQ(value.sweep, AxleSweepKind::kBump);
  EXPECT_EQ(value.column, "coilover_motion_ratio_left");
  EXPECT_EQ(value.kind, AxleTargetKind::kValue);
  EXPECT_EQ(value.value, -0.6);
  EXPECT_EQ(value.tolerance, std::nullopt);
  const AxleTarget design = ParseAxleTarget("roll:toe_deg_left=design/0.05");
  EXPECT_EQ(design.sweep, AxleSweepKind::kRoll);
  EXPECT_EQ(design.kind, AxleTargetKind::kDesign);
  EXPECT_EQ(design.tolerance, 0.05);
  EXPECT_EQ(ParseAxleTarget("steer:toe_deg_right=initial").kind, AxleTargetKind::kInitial);
  const AxleTarget ratio = ParseAxleTarget("roll:arb_twist_deg=8.5*roll_deg");
  EXPECT_EQ(ratio.kind, AxleTargetKind::kProportional);
  EXPECT_EQ(ratio.value, 8.5);
  EXPECT_EQ(ratio.of, "roll_deg");
  EXPECT_EQ(ratio.offset, 0.0);
  const AxleTarget rising =
      ParseAxleTarget("bump:coilover_motion_ratio_left=-0.6-1e-3*travel_mm_left");
  EXPECT_EQ(rising.kind, AxleTargetKind::kProportional);
  EXPECT_EQ(rising.offset, -0.6);
  EXPECT_EQ(rising.value, -1e-3);
  EXPECT_EQ(rising.of, "travel_mm_left");
  const AxleTarget plus = ParseAxleTarget("roll:roll_centre_lateral_mm=2.5-20*roll_deg");
  EXPECT_EQ(plus.offset, 2.5);
  EXPECT_EQ(plus.value, -20.0);
  EXPECT_EQ(ParseAxleTarget("roll:arb_twist_deg=-8e+0*roll_deg").value, -8.0);
}

TEST(AxleDesignProblemTest, RefusesMalformedTargets) {
  struct Bad {
    const char* text;
    const char* message;
  };
  const Bad cases[] = {
      {"bump", "no SWEEP:COLUMN="},
      {"coilover_motion_ratio_left=0.6", "no SWEEP:COLUMN="},
      {"heave:toe_deg_left=0", "unknown sweep"},
      {"bump:=0", "no column"},
      {"bump:toe_deg_left=", "the aim is not a number"},
      {"bump:toe_deg_left=0x10", "the aim is not a number"},
      {"bump:toe_deg_left=nan", "the aim is not a number"},
      {"bump:toe_deg_left=1e999", "the aim is not a number"},
      {"bump:toe_deg_left=zero", "the aim is not a number"},
      {"bump:toe_deg_left=0/0", "the tolerance is not a positive number"},
      {"bump:toe_deg_left=0/-1", "the tolerance is not a positive number"},
      {"bump:toe_deg_left=0/tight", "the tolerance is not a positive number"},
      {"roll:arb_twist_deg=k*roll_deg", "the factor is not a finite number"},
      {"roll:arb_twist_deg=8*", "no column after '*'"},
      {"roll:arb_twist_deg=a+8*roll_deg", "the offset is not a finite number"},
      {"roll:arb_twist_deg=1+*roll_deg", "the factor is not a finite number"},
      {"bump:toe_deg_left=1\n2", "the aim is not a number"},
  };
  for (const Bad& bad : cases) {
    try {
      ParseAxleTarget(bad.text);
      ADD_FAILURE() << "accepted " << bad.text;
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(bad.message), std::string::npos) << bad.text << ": " << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
      EXPECT_EQ(e.key(), "target");
    }
  }
}

TEST(AxleDesignProblemTest, ResidualsAtTheStartAreTheTablesDeviations) {
  const AxleDesign design = Pushrod();
  const AxleDesignProblem problem(
      design, SpecWith({ParseAxleTarget("bump:coilover_motion_ratio_left=-0.6"),
                        ParseAxleTarget("roll:toe_deg_left=design"),
                        ParseAxleTarget("roll:camber_deg_right=initial"),
                        ParseAxleTarget("roll:arb_twist_deg=1+8*roll_deg/0.5")}));
  const AxleTable bump = TableOf(design, AxlePath::Bump(kRange));
  const AxleTable roll = TableOf(design, AxlePath::Roll(kRange));
  const std::size_t n = bump.size();
  ASSERT_EQ(n, 7u);
  ASSERT_EQ(problem.residual_count(), static_cast<int>(4 * n));
  std::vector<double> r(problem.residual_count());
  const Eigen::VectorXd x = problem.start();
  ASSERT_TRUE(problem.Residuals(x.data(), r.data(), nullptr));
  const auto& ratio = bump.column("coilover_motion_ratio_left").values;
  const auto& toe = roll.column("toe_deg_left").values;
  const auto& twist = roll.column("arb_twist_deg").values;
  const auto& angle = roll.column("roll_deg").values;
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_NEAR(r[i], (ratio[i] + 0.6) / 0.01, 1e-9);      // mm/mm: a tolerance of 0.01
    EXPECT_NEAR(r[n + i], (toe[i] - toe[3]) / 0.1, 1e-9);  // row 3 is the design's
    EXPECT_NEAR(r[2 * n + i], 0.0, 1e-12);
    EXPECT_NEAR(r[3 * n + i], (twist[i] - 1.0 - 8.0 * angle[i]) / 0.5, 1e-9);
  }
  EXPECT_EQ(r[n + 3], 0.0);
  EXPECT_EQ(problem.tolerances(), (std::vector<double>{0.01, 0.1, 0.1, 0.5}));
  EXPECT_EQ(problem.target_name(1), "roll:toe_deg_left");
}

TEST(AxleDesignProblemTest, ParametersAreTheGroupsFreeCoordinatesInsideTheirEnvelopes) {
  AxleDesignSpec spec = SpecWith({ParseAxleTarget("bump:coilover_motion_ratio_left=-0.6")});
  spec.groups = {AxlePointGroup::kJoints, AxlePointGroup::kRockers};
  spec.half_width_mm = 12.5;
  const AxleDesignProblem problem(Pushrod(), spec);
  // Four R-pair joints with two coordinates each, the rack's three, the rocker's four points.
  ASSERT_EQ(problem.parameter_count(), 4 * 2 + 3 + 4 * 3);
  const Eigen::VectorXd x = problem.start();
  EXPECT_EQ((problem.upper_bounds() - x).maxCoeff(), 12.5);
  EXPECT_EQ((x - problem.lower_bounds()).minCoeff(), 12.5);
  // A parameter vector gives the design with those coordinates and nothing else moved.
  Eigen::VectorXd moved = x;
  moved[problem.parameter_count() - 1] += 5.0;  // rocker.rod.point's z
  const AxleDesign design = problem.DesignAt(moved);
  EXPECT_EQ(design.left.rockers[0].rod.point, Vec3(0.0, 680.0, -120.0));
  EXPECT_EQ(design.left.links[0].chassis[0].position, Pushrod().left.links[0].chassis[0].position);
}

TEST(AxleDesignProblemTest, ADesignThatCannotBeBuiltOrSweptIsOutsideTheDomain) {
  const AxleDesignProblem problem(
      Pushrod(), SpecWith({ParseAxleTarget("bump:coilover_motion_ratio_left=-0.6")}));
  std::vector<double> r(problem.residual_count());
  Eigen::VectorXd x = problem.start();
  // The rocker's axis points on each other: no axis, no rocker.
  x.segment<3>(3) = x.segment<3>(0);
  EXPECT_FALSE(problem.Residuals(x.data(), r.data(), nullptr));
  // The pushrod's rocker end on the rocker's axis.
  x = problem.start();
  x.segment<3>(6) = Vec3(0.0, 330.0, 300.0);
  EXPECT_FALSE(problem.Residuals(x.data(), r.data(), nullptr));
}

TEST(AxleDesignProblemTest, MeasuredCurvesAreTargetsRowByRow) {
  const AxleDesign design = Pushrod();
  const AxleTable roll = TableOf(design, AxlePath::Roll(kRange));
  CsvTable table{.path = "measured.csv",
                 .names = {"travel_mm_left", "travel_mm_right", "toe_deg_left", "track_mm"}};
  for (const char* name : {"travel_mm_left", "travel_mm_right", "toe_deg_left", "track_mm"}) {
    table.columns.push_back(roll.column(name).values);
  }
  for (std::size_t i = 0; i < roll.size(); ++i) {
    table.columns[2][i] += 0.01;  // 0.1 of toe's tolerance
    table.lines.push_back(static_cast<int>(i) + 2);
  }
  AxleDesignSpec spec = SpecWith({});
  spec.measured.push_back(MeasuredCurvesOf(table));
  spec.targets = MeasuredTargets(spec.measured[0], 0);
  ASSERT_EQ(spec.targets.size(), 2u);
  const AxleDesignProblem problem(design, spec);
  EXPECT_EQ(problem.target_name(0), "measured.csv:toe_deg_left");
  std::vector<double> r(problem.residual_count());
  const Eigen::VectorXd x = problem.start();
  ASSERT_TRUE(problem.Residuals(x.data(), r.data(), nullptr));
  for (std::size_t i = 0; i < roll.size(); ++i) {
    EXPECT_NEAR(r[i], -0.1, 1e-9);
    EXPECT_NEAR(r[roll.size() + i], 0.0, 1e-9);
  }
}

TEST(AxleDesignProblemTest, RefusesWhatItCannotAimAt) {
  struct Bad {
    const char* label;
    std::vector<std::string> targets;
    std::vector<AxlePointGroup> groups;
    const char* message;
  };
  const std::vector<Bad> cases = {
      {"no target", {}, {AxlePointGroup::kRockers}, "needs a target"},
      {"an unknown column",
       {"bump:motion_ratio_left=0.6"},
       {AxlePointGroup::kRockers},
       "'bump:motion_ratio_left': the axle's table has no such column"},
      {"a solver's record",
       {"bump:iterations_left=1"},
       {AxlePointGroup::kRockers},
       "not a quantity to aim at"},
      {"a ratio to nothing",
       {"roll:arb_twist_deg=8*roll"},
       {AxlePointGroup::kRockers},
       "has no column 'roll'"},
  };
  for (const Bad& bad : cases) {
    std::vector<AxleTarget> targets;
    for (const std::string& t : bad.targets) targets.push_back(ParseAxleTarget(t));
    AxleDesignSpec spec = SpecWith(targets);
    spec.groups = bad.groups;
    try {
      AxleDesignProblem(Pushrod(), spec);
      ADD_FAILURE() << "accepted " << bad.label;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(bad.message), std::string::npos)
          << bad.label << ": " << e.what();
    }
  }
  // A steer target on an axle without a rack; a negative move tolerance.
  AxleDesign fixed = Pushrod();
  fixed.left.steering.reset();
  EXPECT_THROW(AxleDesignProblem(fixed, SpecWith({ParseAxleTarget("steer:toe_deg_left=0")})),
               InputError);
  AxleDesignSpec spec = SpecWith({ParseAxleTarget("bump:toe_deg_left=0")});
  spec.move_tolerance_mm = -1.0;
  EXPECT_THROW(AxleDesignProblem(Pushrod(), spec), InputError);
}

TEST(AxleDesignProblemTest, AMoveToleranceAddsEachCoordinatesMove) {
  AxleDesignSpec spec = SpecWith({ParseAxleTarget("bump:toe_deg_left=initial")});
  spec.move_tolerance_mm = 4.0;
  const AxleDesignProblem problem(Pushrod(), spec);
  const int n = problem.parameter_count();
  ASSERT_EQ(problem.residual_count(), 7 + n);
  Eigen::VectorXd x = problem.start();
  x[2] += 2.0;  // rocker.axis[0]'s z
  std::vector<double> r(problem.residual_count());
  ASSERT_TRUE(problem.Residuals(x.data(), r.data(), nullptr));
  EXPECT_EQ(r[7 + 2], 0.5);
  EXPECT_EQ(r[7 + 3], 0.0);
}

}  // namespace
}  // namespace suspopt
