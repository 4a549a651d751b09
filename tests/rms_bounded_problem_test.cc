#include "problems/rms_bounded_problem.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/common/error.h"
#include "problems/design_objectives.h"
#include "problems/design_targets.h"
#include "test_support.h"

namespace suspopt {
namespace {

struct PaperTargets {
  Mechanism mechanism = testing::LoadExample("paper_3link_rear.yaml");
  std::vector<CriterionTarget> targets =
      TargetsFromSynthesis(mechanism, *mechanism.description().synthesis);
  WholeMechanismSpec Spec(std::vector<CriterionTarget> t) const {
    WholeMechanismSpec spec;
    spec.targets = std::move(t);
    spec.newton = testing::TightNewtonOptions();
    spec.bounded = false;
    return spec;
  }
};

// The constraint is the mean square of the bounded target's deviations (the square of its RMS
// objective, an independent path through DesignObjectives), whatever its weight, and its gradient
// matches central differences (h = 1e-3 mm, sweeps solved to 1e-12 mm).
TEST(RmsBoundedProblemTest, ConstraintIsTheMeanSquareWithItsExactGradient) {
  const PaperTargets s;
  std::vector<CriterionTarget> others(s.targets.begin(), s.targets.begin() + 3);
  CriterionTarget camber = s.targets[3];
  camber.weight = 3.0;
  const WholeMechanismProblem objective(s.mechanism, s.Spec(others));
  const WholeMechanismProblem bounded(s.mechanism, s.Spec({camber}));
  const RmsBoundedProblem problem(objective, bounded, 0.5);
  EXPECT_EQ(problem.constraint_count(), 1);
  EXPECT_EQ(problem.constraint_upper()(0), 0.25);
  EXPECT_EQ(problem.residual_count(), 3 * 161);
  Eigen::VectorXd x = problem.start();
  for (Eigen::Index k = 0; k < x.size(); ++k) x(k) += 3.0 * std::sin(1.0 + static_cast<double>(k));
  double value = 0.0;
  Eigen::RowVectorXd gradient(x.size());
  ASSERT_TRUE(problem.Constraints(x.data(), &value, gradient.data()));
  const DesignObjectives rms(s.mechanism, s.Spec(s.targets), DeviationMeasure::kRms);
  std::vector<double> f(4);
  ASSERT_TRUE(rms.Objectives(x.data(), f.data()));
  EXPECT_NEAR(value, f[3] * f[3], 1e-10 * f[3] * f[3]);
  const double h = 1e-3;
  for (Eigen::Index k = 0; k < x.size(); ++k) {
    Eigen::VectorXd plus = x, minus = x;
    plus(k) += h;
    minus(k) -= h;
    double up = 0.0, down = 0.0;
    ASSERT_TRUE(problem.Constraints(plus.data(), &up, nullptr));
    ASSERT_TRUE(problem.Constraints(minus.data(), &down, nullptr));
    const double central = (up - down) / (2.0 * h);
    EXPECT_NEAR(gradient(k), central, 1e-6 * std::abs(central) + 1e-9) << k;
  }
  // Outside the domain the constraint is false, as the residuals are.
  x(0) = std::nan("");
  EXPECT_FALSE(problem.Constraints(x.data(), &value, nullptr));
}

TEST(RmsBoundedProblemTest, RefusesMismatchedProblemsAndBadBounds) {
  const PaperTargets s;
  const WholeMechanismProblem objective(s.mechanism, s.Spec({s.targets[0]}));
  const WholeMechanismProblem two(s.mechanism, s.Spec({s.targets[1], s.targets[2]}));
  const WholeMechanismProblem one(s.mechanism, s.Spec({s.targets[1]}));
  WholeMechanismSpec moved = s.Spec({s.targets[1]});
  for (const ChassisJointInfo& j : s.mechanism.chassis_joints()) {
    moved.start.push_back(j.position + Vec3(1.0, 2.0, 3.0));
  }
  const WholeMechanismProblem elsewhere(s.mechanism, moved);
  EXPECT_THROW(RmsBoundedProblem(objective, two, 1.0), InputError);
  EXPECT_THROW(RmsBoundedProblem(objective, elsewhere, 1.0), InputError);
  EXPECT_THROW(RmsBoundedProblem(objective, one, -1.0), InputError);
  EXPECT_THROW(RmsBoundedProblem(objective, one, std::nan("")), InputError);
  EXPECT_THROW(RmsBoundedProblem(objective, one, INFINITY), InputError);
  EXPECT_NO_THROW(RmsBoundedProblem(objective, one, 0.0));
}

}  // namespace
}  // namespace suspopt
