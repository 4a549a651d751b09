#include "problems/design_objectives.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/common/error.h"
#include "problems/design_targets.h"
#include "test_support.h"

namespace suspopt {
namespace {

// Every example with a synthesis block: the objectives at the design are the weighted RMS
// deviations and the largest deviations that WeightedRmsDeviation computes from the criterion
// curves (an independent path: curves, not residuals), and the bounds are finite and hold the
// design.
TEST(DesignObjectivesTest, AreTheDeviationsFromTheTargetsOnEveryExample) {
  for (const std::string& file : testing::ExampleFiles()) {
    SCOPED_TRACE(file);
    const Mechanism mechanism = testing::LoadExample(file);
    if (!mechanism.description().synthesis) continue;
    WholeMechanismSpec spec;
    spec.targets = TargetsFromSynthesis(mechanism, *mechanism.description().synthesis);
    const WeightedDeviation reference = WeightedRmsDeviation(mechanism, spec.targets);
    for (const DeviationMeasure measure : {DeviationMeasure::kRms, DeviationMeasure::kMax}) {
      const DesignObjectives objectives(mechanism, spec, measure);
      ASSERT_EQ(objectives.objective_count(), static_cast<int>(spec.targets.size()));
      const Eigen::VectorXd x = objectives.start();
      std::vector<double> f(spec.targets.size());
      ASSERT_TRUE(objectives.Objectives(x.data(), f.data()));
      for (std::size_t c = 0; c < f.size(); ++c) {
        const double expected =
            measure == DeviationMeasure::kRms ? reference.per_criterion[c] : reference.max_abs[c];
        EXPECT_NEAR(f[c], expected, 1e-9 * (1.0 + expected)) << objectives.names()[c];
        EXPECT_EQ(objectives.names()[c], std::string(ToString(measure)) + "_" +
                                             std::string(spec.targets[c].criterion.name));
      }
      EXPECT_TRUE(objectives.lower_bounds().allFinite());
      EXPECT_TRUE(objectives.upper_bounds().allFinite());
      EXPECT_TRUE((objectives.lower_bounds().array() <= x.array()).all());
      EXPECT_TRUE((x.array() <= objectives.upper_bounds().array()).all());
      // Parameters and Joints are inverse on the parameters.
      EXPECT_LT((objectives.Parameters(objectives.Joints(x.data())) - x).norm(), 1e-12);
    }
  }
}

// A design that cannot assemble is worse than every one that can, in every objective, and
// finite.
TEST(DesignObjectivesTest, AnUnassembledDesignIsDominatedByEveryOther) {
  const Mechanism mechanism = testing::LoadExample("paper_3link_rear.yaml");
  WholeMechanismSpec spec;
  spec.targets = TargetsFromSynthesis(mechanism, *mechanism.description().synthesis);
  const DesignObjectives objectives(mechanism, spec, DeviationMeasure::kRms);
  Eigen::VectorXd x = objectives.start();
  // A 5 mm toe link (its inner joint next to its outer one, parameters 4..6) locks up long before
  // ±80 mm of travel; and a NaN joint.
  x(4) = -70.0;
  x(5) = 560.0;
  x(6) = -45.0;
  std::vector<double> f(spec.targets.size(), 0.0);
  EXPECT_FALSE(objectives.Objectives(x.data(), f.data()));
  for (double v : f) EXPECT_EQ(v, kUnassembledObjective);
  x = objectives.start();
  x(0) = std::nan("");
  std::fill(f.begin(), f.end(), 0.0);
  EXPECT_FALSE(objectives.Objectives(x.data(), f.data()));
  for (double v : f) EXPECT_EQ(v, kUnassembledObjective);
  EXPECT_THROW(DesignObjectives(mechanism, WholeMechanismSpec{}, DeviationMeasure::kRms),
               InputError);
}

}  // namespace
}  // namespace suspopt
