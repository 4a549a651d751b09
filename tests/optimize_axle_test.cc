// The axle's optimisation, identification and Pareto front, each checked against the axle's own
// analysis of the design it returns: a motion ratio reached with no roll steer, two sides aimed
// apart, a perturbed axle found from its curves, a front whose objectives are its designs'.
#include "usecases/optimize_axle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/io/mechanism_file.h"
#include "test_support.h"
#include "usecases/analyze.h"
#include "usecases/axle_pareto_study.h"

namespace suspopt {
namespace {

const TravelRange kRange{-40.0, 40.0, 10.0};

AxleDesign Pushrod() { return LoadAxleDesign(testing::ExamplePath("pushrod_axle.yaml")); }

AxleTable TableOf(const AxleDesign& design, AxlePath path) {
  AxleAnalysis analysis = AnalyzeAxle(design.Build(), std::move(path), {});
  EXPECT_TRUE(analysis.complete()) << analysis.failure();
  return *analysis.table;
}

double LargestDeviation(const std::vector<double>& values, double target) {
  double worst = 0.0;
  for (double v : values) worst = std::max(worst, std::abs(v - target));
  return worst;
}

AxleDesignSpec SpecWith(const std::vector<std::string>& targets,
                        std::vector<AxlePointGroup> groups) {
  AxleDesignSpec spec{.groups = std::move(groups),
                      .move_tolerance_mm = 100.0,
                      .ranges = {.bump = kRange, .roll = kRange}};
  for (const std::string& t : targets) spec.targets.push_back(ParseAxleTarget(t));
  return spec;
}

TEST(OptimizeAxleTest, AMotionRatioWithNoRollSteer) {
  const AxleOptimizeSpec spec{
      .design = SpecWith({"bump:coilover_motion_ratio_left=-0.6", "roll:toe_deg_left=design"},
                         {AxlePointGroup::kJoints, AxlePointGroup::kRockers})};
  const AxleOptimizeResult result = OptimizeAxle(Pushrod(), spec);
  ASSERT_EQ(result.status, AxleOptimizeStatus::kConverged) << AxleFailureLine(result, "pushrod");
  ASSERT_TRUE(result.result && result.result->mirrored());
  // The design's own tables, analysed afresh: the ratio on both sides within 0.002 of −0.6 (the
  // initial one is −0.74) and the toe in roll within 0.002° of its design value.
  const AxleTable bump = TableOf(*result.result, AxlePath::Bump(kRange));
  const AxleTable roll = TableOf(*result.result, AxlePath::Roll(kRange));
  EXPECT_LT(LargestDeviation(bump.column("coilover_motion_ratio_left").values, -0.6), 2e-3);
  EXPECT_LT(LargestDeviation(bump.column("coilover_motion_ratio_right").values, -0.6), 2e-3);
  EXPECT_LT(LargestDeviation(roll.column("toe_deg_left").values, 0.0), 2e-3);
  EXPECT_LT(LargestDeviation(roll.column("toe_deg_right").values, 0.0), 2e-3);
  EXPECT_GT(result.initial_deviation[0].max_abs, 0.13);
  EXPECT_NEAR(result.deviation[0].max_abs,
              LargestDeviation(bump.column("coilover_motion_ratio_left").values, -0.6), 1e-9);
  // The table names both targets and a point it moved.
  const std::string table = AxleOptimizeTable(result);
  EXPECT_NE(table.find("bump:coilover_motion_ratio_left"), std::string::npos) << table;
  EXPECT_NE(table.find("rocker.rod.rocker_point"), std::string::npos) << table;
}

TEST(OptimizeAxleTest, FreeSidesReachDifferentTargets) {
  const AxleOptimizeSpec spec{.design = SpecWith({"bump:coilover_motion_ratio_left=-0.6",
                                                  "bump:coilover_motion_ratio_right=-0.7"},
                                                 {AxlePointGroup::kRockers}),
                              .free_sides = true};
  const AxleOptimizeResult result = OptimizeAxle(Pushrod(), spec);
  ASSERT_EQ(result.status, AxleOptimizeStatus::kConverged) << AxleFailureLine(result, "pushrod");
  ASSERT_FALSE(result.result->mirrored());
  EXPECT_EQ(result.problem->parameter_count(), 2 * 4 * 3);
  const AxleTable bump = TableOf(*result.result, AxlePath::Bump(kRange));
  EXPECT_LT(LargestDeviation(bump.column("coilover_motion_ratio_left").values, -0.6), 2e-3);
  EXPECT_LT(LargestDeviation(bump.column("coilover_motion_ratio_right").values, -0.7), 2e-3);
}

TEST(OptimizeAxleTest, IdentifiesAPerturbedAxleFromItsCurves) {
  // The truth: three chassis joints moved by 1.5 to 3 mm.
  AxleDesign truth = Pushrod();
  truth.left.links[0].chassis[0].position += Vec3(0.0, 2.0, 3.0);
  truth.left.links[1].chassis[1].position += Vec3(0.0, -2.0, 2.5);
  truth.left.links[2].chassis[0].position += Vec3(-1.5, 1.0, 2.0);
  AxleDesignSpec design{.groups = {AxlePointGroup::kJoints}};
  const char* columns[] = {"travel_mm_left", "travel_mm_right", "toe_deg_left", "camber_deg_left",
                           "track_mm"};
  for (AxlePath path : {AxlePath::Bump(kRange), AxlePath::Roll(kRange)}) {
    const AxleTable measured = TableOf(truth, path);
    CsvTable table{.path = path.kind + ".csv"};
    for (const char* name : columns) {
      table.names.push_back(name);
      table.columns.push_back(measured.column(name).values);
    }
    for (std::size_t i = 0; i < measured.size(); ++i) table.lines.push_back(int(i) + 2);
    design.measured.push_back(MeasuredCurvesOf(table));
    for (AxleTarget& t : MeasuredTargets(design.measured.back(), int(design.measured.size()) - 1)) {
      design.targets.push_back(t);
    }
  }
  const AxleOptimizeResult result = OptimizeAxle(Pushrod(), {.design = design, .estimate = true});
  ASSERT_EQ(result.status, AxleOptimizeStatus::kConverged) << AxleFailureLine(result, "pushrod");
  EXPECT_GT(result.initial_rms, 0.1);
  // The curves met to a thousandth of their tolerances (the joints themselves are not unique:
  // compare what the curves see).
  EXPECT_LT(result.result_rms, 1e-3);
  for (std::size_t t = 0; t < result.deviation.size(); ++t) {
    EXPECT_LT(result.deviation[t].rms, 1e-3) << result.problem->target_name(t);
  }
  ASSERT_TRUE(result.covariance);
  EXPECT_EQ(result.covariance->rank, result.problem->parameter_count());
  EXPECT_TRUE(result.covariance->standard_errors.allFinite());
}

TEST(OptimizeAxleTest, AParetoFrontsObjectivesAreItsDesigns) {
  AxleParetoSpec spec{// The rocker gives the ratio by turning further: the two conflict.
                      .design = SpecWith({"bump:coilover_motion_ratio_left=-0.6",
                                          "bump:rocker_angle_deg_left=initial"},
                                         {AxlePointGroup::kRockers}),
                      .population = 8,
                      .generations = 2,
                      .polish_iterations = 30,
                      .reference = {14.0, 40.0}};
  spec.design.move_tolerance_mm = 0.0;
  const AxleParetoReport report = AxleParetoFront(Pushrod(), spec);
  ASSERT_FALSE(report.search.front.empty());
  ASSERT_EQ(report.names, (std::vector<std::string>{"rms_bump:coilover_motion_ratio_left",
                                                    "rms_bump:rocker_angle_deg_left"}));
  EXPECT_GE(report.search.front.size(), 3u);
  const AxleDesignProblem& problem = report.objectives->problem();
  for (std::size_t d = 0; d < report.search.front.size(); ++d) {
    const ParetoDesign& design = report.search.front[d];
    // Each objective is the RMS of its target's residuals, from the design's own table.
    const std::optional<std::vector<AxleTargetCurve>> curves = problem.Curves(design.parameters);
    ASSERT_TRUE(curves);
    for (std::size_t k = 0; k < curves->size(); ++k) {
      double sum = 0.0;
      const AxleTargetCurve& c = (*curves)[k];
      for (std::size_t i = 0; i < c.achieved.size(); ++i) {
        sum += std::pow((c.achieved[i] - c.target[i]) / problem.tolerances()[k], 2);
      }
      EXPECT_NEAR(design.objectives[k], std::sqrt(sum / c.achieved.size()), 1e-12);
    }
    for (const ParetoDesign& other : report.search.front) {
      EXPECT_FALSE(Dominates(other.objectives, design.objectives));
    }
  }
  // The polish's anchor reaches the ratio (the initial design is 13.7 tolerances off it).
  EXPECT_EQ(report.reference_kind, "given");
  EXPECT_GT(report.search.polish_solves, 0);
  EXPECT_LT(report.search.front.front().objectives[0], 0.1);
  EXPECT_EQ(report.designs_counted, static_cast<int>(report.search.front.size()));
  EXPECT_GT(report.hypervolume, 0.0);
}

}  // namespace
}  // namespace suspopt
