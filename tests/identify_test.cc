#include "usecases/identify.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/common/error.h"
#include "core/io/curves_output.h"
#include "test_support.h"
#include "usecases/analyze.h"

namespace suspopt {
namespace {

// The curves of examples/paper_3link_rear.yaml, the design the shifted one was moved from,
// written as `analyze --out` writes them.
std::string TrueCurves() {
  const std::string path = ::testing::TempDir() + "/identify_test_truth.csv";
  const Mechanism original = testing::LoadExample("paper_3link_rear.yaml");
  const TravelAnalysis analysis = AnalyzeTravel(original, {.with_channels = true});
  WriteCurvesFile(path, original, &analysis.sweep, *analysis.channels);
  return path;
}

IdentifyResult IdentifyShifted(const std::string& curves, RobustLoss loss = {}) {
  return Identify(testing::LoadExample("identification/paper_3link_rear_shifted.yaml"),
                  {.curves_csv = curves, .mechanism_path = "shifted.yaml", .loss = loss});
}

// From its own curves the shifted paper case comes back to every curve within 1e-4 mm / 1e-4°,
// with a residual scale at rounding level; every coordinate but the R pairs' held ones (one per
// joint of the two wishbones) is a parameter and determined. The toe link's inner joint along
// the link hardly moves the wheel (a link length set at design keeps the carrier point on the
// same sphere to first order), and the data say so: it is the weakest direction.
TEST(IdentifyTest, OwnCurvesDetermineEveryJoint) {
  const IdentifyResult result = IdentifyShifted(TrueCurves());
  ASSERT_EQ(result.fit.status, OptimizeStatus::kConverged);
  for (std::size_t c = 0; c < result.fit.targets.targets.size(); ++c) {
    EXPECT_LT(result.fit.deviation.max_abs[c], 1e-4)
        << result.fit.targets.targets[c].criterion.name;
  }
  EXPECT_TRUE(result.fit.targets.held.empty());  // an identification holds no criterion
  ASSERT_TRUE(result.covariance.has_value());
  EXPECT_EQ(result.parameter_count, 11);  // 5 joints × 3, less the 4 held
  EXPECT_EQ(result.residual_count, 7 * 161);
  EXPECT_EQ(result.covariance->rank, 11);
  EXPECT_LT(std::sqrt(result.covariance->residual_variance), 1e-8);
  int held = 0;
  for (const JointEstimate& joint : result.joints) {
    for (int axis = 0; axis < 3; ++axis) {
      if (joint.status[static_cast<std::size_t>(axis)] == EstimateStatus::kHeld) {
        ++held;
        EXPECT_EQ(joint.standard_error(axis), 0.0);
      } else {
        EXPECT_EQ(joint.status[static_cast<std::size_t>(axis)], EstimateStatus::kDetermined)
            << joint.id << " " << axis;
      }
    }
  }
  EXPECT_EQ(held, 4);
  ASSERT_FALSE(result.weakest_direction.empty());
  EXPECT_EQ(result.weakest_direction.front().first, "toe_link.inner.x");
  EXPECT_GT(std::abs(result.weakest_direction.front().second), 0.99);
}

// The statistical claim: fitted to the noisy curves of examples/identification (σ = 0.05 mm and
// 0.01°, 5 % gross outliers), each coordinate lands within three of its standard errors of the
// noise-free fit's (measured: at most 0.80 with Huber at 0.2, 1.13 with plain least squares,
// whose s the outliers inflate along with the error).
TEST(IdentifyTest, NoisyEstimatesLieWithinTheirStandardErrors) {
  const IdentifyResult exact = IdentifyShifted(TrueCurves());
  for (const RobustLoss loss :
       {RobustLoss{}, RobustLoss{.kind = RobustLoss::Kind::kHuber, .scale = 0.2}}) {
    const IdentifyResult noisy =
        IdentifyShifted(testing::ExamplePath("identification/paper_3link_rear_noisy.csv"), loss);
    ASSERT_EQ(noisy.fit.status, OptimizeStatus::kConverged);
    ASSERT_TRUE(noisy.covariance.has_value());
    EXPECT_GT(std::sqrt(noisy.covariance->residual_variance), 0.05);
    for (std::size_t j = 0; j < noisy.joints.size(); ++j) {
      for (int axis = 0; axis < 3; ++axis) {
        if (noisy.joints[j].status[static_cast<std::size_t>(axis)] == EstimateStatus::kHeld) {
          continue;
        }
        const double error = noisy.joints[j].position(axis) - exact.joints[j].position(axis);
        EXPECT_LT(std::abs(error), 3.0 * noisy.joints[j].standard_error(axis))
            << ToString(loss.kind) << " " << noisy.joints[j].id << " " << axis;
      }
    }
  }
}

// The report carries the optimisation's and the estimate's, in the same numbers.
TEST(IdentifyTest, ReportAndTableSayTheSame) {
  const IdentifySpec spec{.curves_csv = TrueCurves(), .mechanism_path = "shifted.yaml"};
  const IdentifyResult result =
      Identify(testing::LoadExample("identification/paper_3link_rear_shifted.yaml"), spec);
  const nlohmann::json report = ToJson(result, spec);
  EXPECT_EQ(report["solver"], "ceres");
  EXPECT_EQ(report["held"].size(), 0u);
  const nlohmann::json& identification = report["identification"];
  EXPECT_EQ(identification["rank"], 11);
  EXPECT_EQ(identification["parameters"], 11);
  EXPECT_EQ(identification["residuals"], 1127);
  ASSERT_EQ(identification["joints"].size(), 5u);
  const nlohmann::json& toe = identification["joints"][2];
  EXPECT_EQ(toe["id"], "toe_link.inner");
  EXPECT_EQ(toe["coordinates"]["x"]["status"], "determined");
  EXPECT_DOUBLE_EQ(toe["coordinates"]["y"]["standard_error_mm"].get<double>(),
                   result.joints[2].standard_error.y());
  EXPECT_EQ(identification["joints"][0]["coordinates"]["x"]["status"], "held");
  const std::string table = IdentifyTable(result, spec);
  EXPECT_NE(table.find("rank 11 of 11"), std::string::npos) << table;
  EXPECT_NE(table.find("worst: +1.00 toe_link.inner.x"), std::string::npos) << table;
  EXPECT_EQ(FailureLine(result, spec), "");
}

// Curves that do not fit the mechanism's grid are refused before any solve.
TEST(IdentifyTest, CurvesOffTheGridAreRefused) {
  const std::string path = ::testing::TempDir() + "/identify_test_short.csv";
  std::ofstream(path) << "travel_mm,d_toe_deg\n0,0\n1,0\n";
  EXPECT_THROW(IdentifyShifted(path), InputError);
}

}  // namespace
}  // namespace suspopt
