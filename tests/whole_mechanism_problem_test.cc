#include "problems/whole_mechanism_problem.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>

#include "cli_test_support.h"
#include "core/common/error.h"
#include "core/io/curves_output.h"
#include "problems/design_targets.h"
#include "problems/whole_mechanism_solve.h"
#include "solvers/solver_registry.h"
#include "test_support.h"

namespace suspopt {
namespace {

const ScaleCoefficients kPaperScale{0.5, 0.05, 0.3, 0.05, {}, 1.0};

// `mechanism`'s curves as `analyze --out` writes them, read back as targets.
std::vector<CriterionTarget> CurveTargetsOf(const Mechanism& mechanism, const std::string& path) {
  SweepData sweep(TravelGrid::FromRange(mechanism.description().travel), true);
  RunSweep(mechanism, {}, sweep);
  std::ostringstream out;
  WriteCurvesCsv(ComputeChannelTable(mechanism, sweep, ApplicableChannels(mechanism)), out);
  testing::WriteFile(path, out.str());
  return TargetsFromCurves(mechanism, ReadCsvTable(path));
}

// The largest deviation of `problem`'s curves at x from its targets, in each criterion's unit
// (mm or deg): the residuals times the tolerances, without loss.
double MaxCurveDeviation(const WholeMechanismProblem& problem, const Eigen::VectorXd& x) {
  Eigen::VectorXd r(problem.residual_count());
  if (!problem.Residuals(x.data(), r.data(), nullptr)) return INFINITY;
  double worst = 0.0;
  const std::size_t n = problem.positions();
  for (std::size_t c = 0; c < problem.targets().size(); ++c) {
    const double tolerance = problem.targets()[c].criterion.tolerance;
    for (std::size_t i = 0; i < n; ++i) {
      worst = std::max(worst, std::abs(r(static_cast<Eigen::Index>(c * n + i))) * tolerance);
    }
  }
  return worst;
}

// The exact Jacobian of `spec`'s problem against central differences of its residuals, every
// row, at a design moved off the start so that no residual is zero by construction. Sweeps
// solved to 1e-12 mm, h = 1e-3 mm: truncation and rounding both below 1e-8 of a residual unit.
void ExpectJacobianMatchesCentralDifferences(const Mechanism& mechanism, WholeMechanismSpec spec,
                                             const std::string& label) {
  spec.newton = testing::TightNewtonOptions();
  spec.bounded = false;
  const WholeMechanismProblem problem(mechanism, spec);
  Eigen::VectorXd x = problem.start();
  for (Eigen::Index k = 0; k < x.size(); ++k) x(k) += 3.0 * std::sin(1.0 + static_cast<double>(k));
  const int m = problem.residual_count(), n = problem.parameter_count();
  Eigen::VectorXd r(m);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> j(m, n);
  ASSERT_TRUE(problem.Residuals(x.data(), r.data(), j.data())) << label;
  constexpr double h = 1e-3;
  double worst = 0.0;
  for (int k = 0; k < n; ++k) {
    Eigen::VectorXd plus = x, minus = x;
    plus(k) += h;
    minus(k) -= h;
    Eigen::VectorXd rp(m), rm(m);
    ASSERT_TRUE(problem.Residuals(plus.data(), rp.data(), nullptr));
    ASSERT_TRUE(problem.Residuals(minus.data(), rm.data(), nullptr));
    for (int i = 0; i < m; ++i) {
      // Huber's r̃ has no second derivative at |r| = a: central differences straddling it are
      // off by O(h); those few rows are left out.
      if (spec.loss.kind == RobustLoss::Kind::kHuber) {
        const double a = spec.loss.scale, t = std::abs(r(i));
        const double raw = t <= a ? t : (t * t + a * a) / (2 * a);
        if (std::abs(raw - a) < 0.05 * a) continue;
      }
      const double difference = (rp(i) - rm(i)) / (2 * h);
      const double error = std::abs(j(i, k) - difference);
      worst = std::max(worst, error / std::max(std::abs(j(i, k)), 1e-3));
      ASSERT_LE(error, std::max(1e-6 * std::abs(j(i, k)), 1e-8))
          << label << " residual " << i << " parameter " << k;
    }
  }
  char text[32];
  std::snprintf(text, sizeof text, "%.2e", worst);
  ::testing::Test::RecordProperty(label, text);
}

// Every example, targets every criterion it has a channel for (the paper's four and, with a
// steering axis, caster, kpi and scrub radius, through a strut's top mount a parameter itself),
// with each robust loss (Cauchy everywhere, Huber on both sides of its scale: the residuals here
// reach tens of units).
TEST(WholeMechanismProblemTest, JacobianMatchesCentralDifferences) {
  for (const std::string& file : testing::ExampleFiles()) {
    const Mechanism mechanism = testing::LoadExample(file);
    for (const RobustLoss loss : {RobustLoss{}, RobustLoss{RobustLoss::Kind::kHuber, 2.0},
                                  RobustLoss{RobustLoss::Kind::kCauchy, 2.0}}) {
      WholeMechanismSpec spec;
      spec.loss = loss;
      spec.targets = CurveTargetsOf(mechanism, testing::Scratch() + "/" + file + ".csv");
      ExpectJacobianMatchesCentralDifferences(mechanism, spec,
                                              file + "_" + std::string(ToString(loss.kind)));
    }
  }
}

// Scaled steering targets are variations from design; through a strut's top mount the design
// value moves with the joint too.
TEST(WholeMechanismProblemTest, JacobianOfScaledSteeringTargetsMatchesCentralDifferences) {
  for (const std::string file : {"double_wishbone_front.yaml", "mcpherson_front.yaml"}) {
    const Mechanism mechanism = testing::LoadExample(file);
    SynthesisDescription synthesis =
        mechanism.description().synthesis.value_or(SynthesisDescription{});
    for (const char* name : {"caster", "kpi", "scrub_radius"}) {
      synthesis.scales.emplace_back(name, 0.5);
    }
    WholeMechanismSpec spec;
    spec.targets = TargetsFromSynthesis(mechanism, synthesis, testing::TightNewtonOptions());
    ASSERT_EQ(spec.targets.size(), 7u);
    ExpectJacobianMatchesCentralDifferences(mechanism, spec, file + "_scaled_steering");
  }
}

// The constraints: one row per R pair (the joints' distance), one per distance row (the link
// length at design) and one per position of an ε-bounded criterion, with exact gradients against
// central differences (h = 1e-3 mm).
TEST(WholeMechanismProblemTest, ConstraintsAndTheirGradients) {
  const Mechanism mechanism = testing::LoadExample("paper_3link_rear.yaml");
  WholeMechanismSpec spec;
  spec.targets = TargetsFromScale(mechanism, kPaperScale);
  spec.with_constraints = true;
  spec.min_link_length_mm = 100.0;
  spec.max_link_length_mm = 400.0;
  const WholeMechanismProblem problem(mechanism, spec);
  ASSERT_EQ(problem.constraint_count(), 2 + 5);  // two RS arms; 2 + 1 + 2 distance rows
  EXPECT_EQ(problem.constraint_lower()(0), 50.0);
  EXPECT_EQ(problem.constraint_upper()(6), 400.0);
  Eigen::VectorXd x = problem.start();
  for (Eigen::Index k = 0; k < x.size(); ++k) x(k) += 5.0 * std::cos(2.0 + static_cast<double>(k));
  const int m = problem.constraint_count(), n = problem.parameter_count();
  Eigen::VectorXd c(m);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> j(m, n);
  ASSERT_TRUE(problem.Constraints(x.data(), c.data(), j.data()));
  // Row 0: the lower arm's joints; their distance at the start is the design's.
  const auto& joints = mechanism.chassis_joints();
  const std::vector<Vec3> moved = problem.Joints(x.data());
  EXPECT_NEAR(c(0), (moved[0] - moved[1]).norm(), 1e-12);
  constexpr double h = 1e-3;
  for (int k = 0; k < n; ++k) {
    Eigen::VectorXd plus = x, minus = x;
    plus(k) += h;
    minus(k) -= h;
    Eigen::VectorXd cp(m), cm(m);
    ASSERT_TRUE(problem.Constraints(plus.data(), cp.data(), nullptr));
    ASSERT_TRUE(problem.Constraints(minus.data(), cm.data(), nullptr));
    for (int i = 0; i < m; ++i) {
      EXPECT_NEAR(j(i, k), (cp(i) - cm(i)) / (2 * h), 1e-8) << "row " << i << " parameter " << k;
    }
  }
  EXPECT_EQ(joints[0].link, joints[1].link);
  // ε-constraints: the toe variation at every position within ±0.5°, after the distance rows;
  // values the criterion's curve, gradients against central differences of re-solved sweeps.
  spec.max_variation = {{*FindCriterion("toe"), 0.5}};
  spec.newton = testing::TightNewtonOptions();
  const WholeMechanismProblem bounded(mechanism, spec);
  ASSERT_EQ(bounded.constraint_count(), 7 + 161);
  EXPECT_EQ(bounded.constraint_lower()(7), -0.5);
  EXPECT_EQ(bounded.constraint_upper()(7 + 160), 0.5);
  const int mv = bounded.constraint_count();
  Eigen::VectorXd cv(mv);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> jv(mv, n);
  ASSERT_TRUE(bounded.Constraints(x.data(), cv.data(), jv.data()));
  EXPECT_NEAR(cv(7 + 80), 0.0, 1e-12);                 // the design position: no variation
  EXPECT_GT(cv.tail(161).cwiseAbs().maxCoeff(), 0.5);  // this design breaks the bound
  for (int k = 0; k < n; ++k) {
    Eigen::VectorXd plus = x, minus = x;
    plus(k) += h;
    minus(k) -= h;
    Eigen::VectorXd cp(mv), cm(mv);
    ASSERT_TRUE(bounded.Constraints(plus.data(), cp.data(), nullptr));
    ASSERT_TRUE(bounded.Constraints(minus.data(), cm.data(), nullptr));
    for (int i = 7; i < mv; ++i) {
      ASSERT_NEAR(jv(i, k), (cp(i) - cm(i)) / (2 * h), std::max(1e-6 * std::abs(jv(i, k)), 1e-8))
          << "row " << i << " parameter " << k;
    }
  }
  // Without with_constraints the problem has none (Ceres takes it).
  spec.with_constraints = false;
  EXPECT_EQ(WholeMechanismProblem(mechanism, spec).constraint_count(), 0);
}

// R-pair joints lose the coordinate along their revolute axis: the paper's case (2 RS + SS) has
// 2 + 2 + 3 + 2 + 2 parameters.
TEST(WholeMechanismProblemTest, RevoluteJointsDropTheirAxialCoordinate) {
  const Mechanism mechanism = testing::LoadExample("paper_3link_rear.yaml");
  WholeMechanismSpec spec;
  spec.targets = TargetsFromScale(mechanism, kPaperScale);
  const WholeMechanismProblem problem(mechanism, spec);
  EXPECT_EQ(problem.parameter_count(), 11);
  EXPECT_EQ(problem.residual_count(), 4 * 161);
  // At the start the residuals are (q − 1) × the initial variation / tolerance.
  Eigen::VectorXd r(problem.residual_count());
  ASSERT_TRUE(problem.Residuals(problem.start().data(), r.data(), nullptr));
  EXPECT_GT(r.cwiseAbs().maxCoeff(), 10.0);
}

// Outside the domain (a design that cannot assemble, a non-finite parameter) Residuals is false.
// The Jacobian reuses the design its thread solved last only when it is this problem's and this
// design's: after another problem's residuals at the same design, or this problem's at another,
// residuals and Jacobian are those of a fresh evaluation, bit for bit.
TEST(WholeMechanismProblemTest, JacobianReusesOnlyItsOwnSolvedDesign) {
  const Mechanism mechanism = testing::LoadExample("paper_3link_rear.yaml");
  WholeMechanismSpec scaled;
  scaled.targets = TargetsFromScale(mechanism, kPaperScale);
  WholeMechanismSpec gradients;
  gradients.targets = TargetsFromGradients(mechanism, {{PaperCriteria()[2], 0.0}});
  const WholeMechanismProblem a(mechanism, scaled);
  const WholeMechanismProblem b(mechanism, gradients);
  using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const auto fresh = [](const WholeMechanismProblem& p, const Eigen::VectorXd& x) {
    // A residual evaluation elsewhere first, so that nothing of x is held.
    const Eigen::VectorXd elsewhere = x + Eigen::VectorXd::Constant(x.size(), 2.0);
    Eigen::VectorXd r(p.residual_count());
    EXPECT_TRUE(p.Residuals(elsewhere.data(), r.data(), nullptr));
    Matrix j(p.residual_count(), p.parameter_count());
    EXPECT_TRUE(p.Residuals(x.data(), r.data(), j.data()));
    return std::make_pair(r, j);
  };
  const Eigen::VectorXd x = a.start() + Eigen::VectorXd::Constant(a.parameter_count(), 1.5);
  const auto [ra, ja] = fresh(a, x);
  const auto [rb, jb] = fresh(b, x);
  EXPECT_GT((ja.topRows(b.residual_count()) - jb).norm(), 1e-3);  // the problems differ
  Eigen::VectorXd r(a.residual_count());
  Matrix j(a.residual_count(), a.parameter_count());
  // a's residuals at x, then b's Jacobian at x: b's own.
  ASSERT_TRUE(a.Residuals(x.data(), r.data(), nullptr));
  Eigen::VectorXd r_b(b.residual_count());
  Matrix j_b(b.residual_count(), b.parameter_count());
  ASSERT_TRUE(b.Residuals(x.data(), r_b.data(), j_b.data()));
  EXPECT_EQ(r_b, rb);
  EXPECT_EQ(j_b, jb);
  // a's residuals at x, then a's Jacobian at x: the held design, the same numbers.
  ASSERT_TRUE(a.Residuals(x.data(), r.data(), nullptr));
  ASSERT_TRUE(a.Residuals(x.data(), r.data(), j.data()));
  EXPECT_EQ(r, ra);
  EXPECT_EQ(j, ja);
  // a's residuals at x, then its Jacobian 1e-9 mm away: a new sweep there.
  Eigen::VectorXd near = x;
  near(0) += 1e-9;
  ASSERT_TRUE(a.Residuals(x.data(), r.data(), nullptr));
  ASSERT_TRUE(a.Residuals(near.data(), r.data(), j.data()));
  const auto [r_near, j_near] = fresh(a, near);
  EXPECT_EQ(r, r_near);
  EXPECT_EQ(j, j_near);
}

TEST(WholeMechanismProblemTest, DesignsThatCannotAssembleAreOutsideTheDomain) {
  const Mechanism mechanism = testing::LoadExample("paper_3link_rear.yaml");
  WholeMechanismSpec spec;
  spec.targets = TargetsFromScale(mechanism, kPaperScale);
  spec.bounded = false;
  const WholeMechanismProblem problem(mechanism, spec);
  Eigen::VectorXd x = problem.start();
  Eigen::VectorXd r(problem.residual_count());
  // A 5 mm toe link (its inner joint next to its outer one, parameters 4..6) locks up long before
  // ±80 mm of travel.
  x(4) = -70.0;
  x(5) = 560.0;
  x(6) = -45.0;
  EXPECT_FALSE(problem.Residuals(x.data(), r.data(), nullptr));
  x = problem.start();
  x(0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(problem.Residuals(x.data(), r.data(), nullptr));
}

TEST(WholeMechanismProblemTest, TargetsMustMatchTheGrid) {
  const Mechanism mechanism = testing::LoadExample("paper_3link_rear.yaml");
  WholeMechanismSpec spec;
  spec.targets = TargetsFromScale(mechanism, kPaperScale);
  spec.targets[1].target.pop_back();
  EXPECT_THROW(WholeMechanismProblem(mechanism, spec), InputError);
}

// `original` with every chassis joint moved by `distance` mm in a direction drawn from `rng`,
// and envelopes of ±50 mm around the moved joints: what a user who knows the joints to within
// 20 mm would fit.
Mechanism Perturbed(const Mechanism& original, double distance, std::mt19937& rng) {
  std::normal_distribution<double> normal;
  std::vector<Vec3> joints;
  for (const ChassisJointInfo& j : original.chassis_joints()) {
    const Vec3 direction(normal(rng), normal(rng), normal(rng));
    joints.push_back(j.position + distance * direction.normalized());
  }
  MechanismDescription description = WithChassisJoints(original, joints);
  description.synthesis = SynthesisDescription{};
  description.synthesis->default_half_width = Vec3::Constant(50.0);
  return Mechanism(std::move(description));
}

// Identification: every example with every chassis joint moved 20 mm, fitted inside ±50 mm
// envelopes around the moved joints to the original's `analyze --out` curves (every criterion
// column it has): Ceres, Ipopt and SLSQP all recover curves equal to the original's to 1e-4 mm /
// 1e-4° at all 161 positions (the joints need not be the original's: only the curves are
// observable).
TEST(WholeMechanismProblemTest, IdentifiesEveryExampleFromItsCurves) {
  std::mt19937 rng(20261215);
  for (const std::string& file : testing::ExampleFiles()) {
    const Mechanism original = testing::LoadExample(file);
    const Mechanism perturbed = Perturbed(original, 20.0, rng);
    WholeMechanismSpec spec;
    spec.targets = CurveTargetsOf(original, testing::Scratch() + "/" + file + ".csv");
    const WholeMechanismProblem problem(perturbed, spec);
    ASSERT_GT(MaxCurveDeviation(problem, problem.start()), 0.05) << file;
    for (const std::string name : {"ceres", "ipopt", "nlopt-slsqp"}) {
      const SolverSummary summary =
          MakeWholeMechanismSolver(name, {0, /*isolate_ipopt=*/false})->Solve(problem);
      ASSERT_EQ(summary.parameters.size(), problem.parameter_count()) << file << " " << name;
      EXPECT_LT(MaxCurveDeviation(problem, summary.parameters), 1e-4)
          << file << " " << name << ": " << summary.BriefReport();
    }
  }
}

// The largest deviation of each criterion's curve at x from the targets of `clean`, over the
// noise level of that criterion (0.05 mm for lengths, 0.01° for angles).
std::vector<double> DeviationsInNoiseLevels(const WholeMechanismProblem& clean,
                                            const Eigen::VectorXd& x) {
  Eigen::VectorXd r(clean.residual_count());
  EXPECT_TRUE(clean.Residuals(x.data(), r.data(), nullptr));
  std::vector<double> worst(clean.targets().size(), 0.0);
  const std::size_t n = clean.positions();
  for (std::size_t c = 0; c < worst.size(); ++c) {
    const Criterion& criterion = clean.targets()[c].criterion;
    const double noise = criterion.unit == "mm" ? 0.05 : 0.01;
    for (std::size_t i = 0; i < n; ++i) {
      worst[c] = std::max(worst[c], std::abs(r(static_cast<Eigen::Index>(c * n + i))) *
                                        criterion.tolerance / noise);
    }
  }
  return worst;
}

// Measured curves: the original's with Gaussian noise (σ = 0.05 mm, 0.01°) and 5 % gross outliers
// (a value off by 20 σ to 40 σ, either sign). From 20 mm off, Ceres with the Huber loss (scale
// 0.2 residual units: 4 σ of a length, 2 σ of an angle; staged after a least-squares fit)
// recovers every criterion's curve to within 3 σ at every position, on every example (measured:
// 0.29 σ to 1.08 σ), at most half as far off as the plain loss (measured: 2.5 to 8.8 times
// closer); the plain loss ends past 3 σ on at least one example (measured: the SR wishbone, 4.34 σ;
// the others 0.89 σ to 2.76 σ).
TEST(WholeMechanismProblemTest, HuberLossRecoversCurvesFromNoisyTargetsWithOutliers) {
  std::mt19937 rng(515);
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> uniform;
  int plain_failures = 0;
  for (const std::string& file : testing::ExampleFiles()) {
    const Mechanism original = testing::LoadExample(file);
    const Mechanism perturbed = Perturbed(original, 20.0, rng);
    WholeMechanismSpec clean;
    clean.targets = CurveTargetsOf(original, testing::Scratch() + "/" + file + ".csv");
    WholeMechanismSpec noisy = clean;
    for (CriterionTarget& t : noisy.targets) {
      const double sigma = t.criterion.unit == "mm" ? 0.05 : 0.01;
      for (double& v : t.target) {
        v += sigma * gauss(rng);
        if (uniform(rng) < 0.05)
          v += (uniform(rng) < 0.5 ? -1 : 1) * sigma * (20 + 20 * uniform(rng));
      }
    }
    double plain_worst = 0.0;
    for (const auto kind : {RobustLoss::Kind::kNone, RobustLoss::Kind::kHuber}) {
      noisy.loss = {kind, 0.2};
      const WholeMechanismSolve solve =
          SolveWholeMechanism(perturbed, noisy, *MakeWholeMechanismSolver("ceres"));
      ASSERT_FALSE(solve.joints.empty()) << file;
      // The fitted joints in the reference problem's parameters.
      WholeMechanismSpec at = clean;
      at.start = solve.joints;
      const WholeMechanismProblem fitted(perturbed, at);
      const std::vector<double> worst = DeviationsInNoiseLevels(fitted, fitted.start());
      const double max = *std::max_element(worst.begin(), worst.end());
      RecordProperty(file + "_" + std::string(ToString(kind)) + "_worst_sigma",
                     std::to_string(max));
      if (kind == RobustLoss::Kind::kNone) {
        plain_worst = max;
        if (max > 3.0) ++plain_failures;
      } else {
        EXPECT_EQ(solve.stages.size(), 2u);
        EXPECT_LT(max, 3.0) << file << ": " << solve.final().BriefReport();
        EXPECT_LE(max, 0.5 * plain_worst) << file;
      }
    }
  }
  EXPECT_GE(plain_failures, 1);
}

// The paper's design problem has its optimum on the ±50 mm envelope. Ceres ends there at a
// Karush–Kuhn–Tucker point: every gradient component of a free joint coordinate is zero, and every
// one of a coordinate on its bound points out of the box, to 1e-7 of the start's largest gradient
// component (3357; measured at the result: at most 3.7e-5, five coordinates on their bounds). The
// cost is SLSQP's (measured: equal to ten digits, 326.0680997). Plain Ceres crawled along the
// bounds for 85 steps to a cost of 358.42, ending with a projected gradient of 6.75.
TEST(WholeMechanismProblemTest, CeresEndsAtAKktPointOnTheEnvelope) {
  const Mechanism mechanism = testing::LoadExample("paper_3link_rear.yaml");
  WholeMechanismSpec spec;
  spec.targets = TargetsFromSynthesis(mechanism, *mechanism.description().synthesis);
  const WholeMechanismProblem problem(mechanism, spec);
  const SolverSummary s = MakeWholeMechanismSolver("ceres")->Solve(problem);
  ASSERT_TRUE(s.converged()) << s.BriefReport();
  const Eigen::Index n = problem.parameter_count();
  Eigen::VectorXd g0(n), g(n);
  double f = 0.0;
  ASSERT_TRUE(problem.Objective(problem.start().data(), &f, g0.data()));
  ASSERT_TRUE(problem.Objective(s.parameters.data(), &f, g.data()));
  const double tolerance = 1e-7 * g0.lpNorm<Eigen::Infinity>();
  const Eigen::VectorXd lower = problem.lower_bounds();
  const Eigen::VectorXd upper = problem.upper_bounds();
  int on_bounds = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    double off = std::abs(g[i]);
    if (s.parameters[i] <= lower[i]) off = std::max(0.0, -g[i]);
    if (s.parameters[i] >= upper[i]) off = std::max(0.0, g[i]);
    on_bounds += s.parameters[i] <= lower[i] || s.parameters[i] >= upper[i];
    EXPECT_LE(off, tolerance) << "parameter " << i << ": gradient " << g[i];
  }
  EXPECT_GE(on_bounds, 1);
  EXPECT_LE(s.iterations, 30) << s.BriefReport();
  const SolverSummary slsqp = MakeWholeMechanismSolver("nlopt-slsqp")->Solve(problem);
  ASSERT_TRUE(slsqp.converged()) << slsqp.BriefReport();
  EXPECT_NEAR(s.final_cost, slsqp.final_cost, 1e-8 * slsqp.final_cost);
}

// Gradient targets are rate × travel over the grid, replace a criterion's other target and name
// a criterion the mechanism has a channel for.
TEST(WholeMechanismProblemTest, GradientTargetsAreRateTimesTravel) {
  const Mechanism mechanism = testing::LoadExample("paper_3link_rear.yaml");
  const std::vector<CriterionTarget> gradients =
      TargetsFromGradients(mechanism, {{*FindCriterion("camber"), -0.02}});
  ASSERT_EQ(gradients.size(), 1u);
  const TravelGrid grid = TravelGrid::FromRange(mechanism.description().travel);
  ASSERT_EQ(gradients[0].target.size(), grid.size());
  for (std::size_t k = 0; k < grid.size(); ++k) {
    EXPECT_DOUBLE_EQ(gradients[0].target[k], -0.02 * grid.travel[k]);
  }
  EXPECT_FALSE(gradients[0].absolute);
  const std::vector<CriterionTarget> merged = ReplaceTargets(
      TargetsFromSynthesis(mechanism, *mechanism.description().synthesis), gradients);
  ASSERT_EQ(merged.size(), 4u);
  EXPECT_EQ(merged[3].criterion.name, "camber");
  EXPECT_DOUBLE_EQ(merged[3].target.front(), -0.02 * grid.travel.front());
  const Mechanism trailing = testing::LoadExample("trailing_arm_rear.yaml");
  EXPECT_THROW(TargetsFromGradients(trailing, {{*FindCriterion("caster"), 0.0}}), InputError);
}

}  // namespace
}  // namespace suspopt
