#include "usecases/optimize.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/common/error.h"
#include "core/kinematics/criterion.h"
#include "test_support.h"

namespace suspopt {
namespace {

// The library call `suspopt optimize` makes: a camber gain asked of the double wishbone, the
// other criteria held at their initial curves, every joint kept in its (default) envelope.
TEST(OptimizeTest, ReachesAGradientTargetWithTheOthersHeld) {
  const Mechanism mechanism = testing::LoadExample("double_wishbone_front.yaml");
  OptimizeSpec spec;
  spec.solvers = {"ceres"};
  spec.targets.gradients = {{*FindCriterion("camber"), -0.02}};
  spec.mechanism_path = "double_wishbone_front.yaml";
  int solves = 0, runs = 0;
  spec.on_solve = [&](std::size_t k, std::size_t total, const std::string& solver,
                      const std::string&) {
    ++solves;
    EXPECT_EQ(k, static_cast<std::size_t>(solves));
    EXPECT_EQ(total, 1u);  // from the design (without a synthesis block, no per-joint start)
    EXPECT_EQ(solver, "ceres");
  };
  spec.on_run = [&](const OptimizeRun&) { ++runs; };
  const OptimizeResult result = Optimize(mechanism, spec);
  EXPECT_EQ(solves, 1);
  EXPECT_EQ(runs, 1);
  ASSERT_EQ(result.status, OptimizeStatus::kConverged);
  ASSERT_TRUE(result.result.has_value());
  EXPECT_TRUE(result.constraints_met());
  EXPECT_EQ(FailureLine(result, spec), "");
  // The targeted camber curve is met far better than by the design (RMS 0.89 of a tolerance from
  // 11.1, measured), and the held ones stay within a tolerance RMS of their initial curves (the
  // track gives most: 1.0; toe and wheelbase 0.05 and 0.02).
  const std::vector<CriterionTarget>& targets = result.targets.targets;
  for (std::size_t c = 0; c < targets.size(); ++c) {
    const std::string name(targets[c].criterion.name);
    if (name == "camber") {
      EXPECT_LT(result.deviation.per_criterion[c], 0.1 * result.initial_deviation.per_criterion[c]);
    } else {
      EXPECT_TRUE(result.targets.IsHeld(name)) << name;
      EXPECT_LT(result.deviation.per_criterion[c], 1.05) << name;
    }
  }
  EXPECT_EQ(result.initial.defaulted.size(), mechanism.chassis_joints().size());
  for (std::size_t j = 0; j < mechanism.chassis_joints().size(); ++j) {
    const Box& box = result.initial.mechanism.chassis_joints()[j].envelope;
    EXPECT_LE(box.Violation(result.result->chassis_joints()[j].position), Box::kTolerance) << j;
  }
  // The writers say the same.
  const nlohmann::json report = ToJson(result, spec);
  EXPECT_EQ(report["solver"], "ceres");
  EXPECT_EQ(report["constraints"]["satisfied"], true);
  EXPECT_DOUBLE_EQ(report["weighted_rms_deviation"].get<double>(), result.deviation.total);
  EXPECT_EQ(report["runs"].size(), 1u);
  EXPECT_EQ(OptimizeTable(result, spec).rfind("double-wishbone-front optimized with ceres", 0), 0u);
}

TEST(OptimizeTest, RefusesWhatItCannotRun) {
  const Mechanism mechanism = testing::LoadExample("double_wishbone_front.yaml");
  OptimizeSpec unknown;
  unknown.solvers = {"no-such-solver"};
  EXPECT_THROW(Optimize(mechanism, unknown), InputError);
  OptimizeSpec no_targets;  // no curves, no gradient, and the file has no synthesis block
  no_targets.solvers = {"ceres"};
  ASSERT_FALSE(mechanism.description().synthesis.has_value());
  EXPECT_THROW(Optimize(mechanism, no_targets), InputError);
}

}  // namespace
}  // namespace suspopt
