#include "solvers/pareto_search.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <pagmo/utils/multi_objective.hpp>
#include <random>

#include "core/common/error.h"
#include "core/io/internal/memory_limit.h"
#include "problems/design_objectives.h"
#include "problems/design_targets.h"
#include "problems/whole_mechanism_solve.h"
#include "solvers/solver_registry.h"
#include "test_support.h"

namespace suspopt {
namespace {

TEST(ParetoSearchTest, DominanceAndTheNonDominatedPoints) {
  struct Case {
    std::vector<double> a, b;
    bool a_dominates_b;
  };
  const std::vector<Case> cases = {
      {{1, 1}, {2, 2}, true},        {{1, 2}, {2, 2}, true},  {{2, 2}, {2, 2}, false},
      {{1, 3}, {2, 2}, false},       {{3, 3}, {2, 2}, false}, {{0, 0, 1}, {0, 0, 2}, true},
      {{0, 1, 0}, {1, 0, 0}, false},
  };
  for (const Case& c : cases) EXPECT_EQ(Dominates(c.a, c.b), c.a_dominates_b);
  const std::vector<std::vector<double>> points = {{1, 3}, {2, 2}, {2, 3}, {3, 1}, {4, 4}, {2, 2}};
  // (2, 3) and (4, 4) are dominated; the two equal (2, 2) do not dominate each other.
  EXPECT_EQ(NonDominated(points), (std::vector<std::size_t>{0, 1, 3, 5}));
}

// Against an independent reference, pagmo's fast non-dominated sorting (whose first front is the
// same set, found with memory quadratic in the points): random clouds in 2 to 5 objectives, with
// duplicated points and points on a common front.
TEST(ParetoSearchTest, NonDominatedIsPagmosFirstFront) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (int objectives = 2; objectives <= 5; ++objectives) {
    for (const int count : {2, 50, 800}) {
      std::vector<std::vector<double>> points(static_cast<std::size_t>(count));
      for (std::vector<double>& p : points) {
        for (int k = 0; k < objectives; ++k) p.push_back(std::round(8.0 * uniform(random)) / 8.0);
      }
      points.push_back(points.front());
      const auto reference = std::get<0>(pagmo::fast_non_dominated_sorting(points)).front();
      EXPECT_EQ(NonDominated(points), std::vector<std::size_t>(reference.begin(), reference.end()))
          << objectives << " objectives, " << count << " points";
    }
  }
  EXPECT_EQ(NonDominated({}), std::vector<std::size_t>{});
  EXPECT_EQ(NonDominated({{1.0}}), std::vector<std::size_t>{0});
}

// The estimate grows with the square of the population, and a population past the memory this
// process may use is refused before anything runs, naming the largest that fits.
TEST(ParetoSearchTest, APopulationThatCannotFitIsRefusedUpFront) {
  EXPECT_EQ(ParetoMemoryEstimate(1000, 15, 4), 16'000'000u + 8'000u * 19u * 8u);
  EXPECT_GT(ParetoMemoryEstimate(100000, 15, 4), std::size_t{160'000'000'000});
  const Mechanism mechanism = testing::LoadExample("paper_3link_rear.yaml");
  WholeMechanismSpec spec;
  spec.targets = TargetsFromSynthesis(mechanism, *mechanism.description().synthesis);
  const DesignObjectives objectives(mechanism, spec, DeviationMeasure::kRms);
  ParetoOptions options;
  EXPECT_EQ(ParetoOptionsProblem(objectives, options), "");
  options.population = 100000;
  const std::string problem = ParetoOptionsProblem(objectives, options);
  EXPECT_NE(problem.find("NSGA-II population 100000 may need 160 GB"), std::string::npos)
      << problem;
  const std::size_t at = problem.find("at most ");
  ASSERT_NE(at, std::string::npos) << problem;
  const int fits = std::stoi(problem.substr(at + 8));
  EXPECT_LE(ParetoMemoryEstimate(fits, objectives.parameter_count(), 4), MemoryLimitBytes());
  EXPECT_GT(ParetoMemoryEstimate(fits + 4, objectives.parameter_count(), 4), MemoryLimitBytes());
  EXPECT_THROW(ParetoSearch(objectives, options), InputError);
}

// The staircase of (1, 3), (2, 2), (3, 1) under (4, 4) covers 3 + 2 + 1 = 6; a point outside
// the reference box does not count.
TEST(ParetoSearchTest, HypervolumeOfAStaircase) {
  int counted = 0;
  EXPECT_NEAR(Hypervolume({{1, 3}, {2, 2}, {3, 1}, {5, 0}}, {4, 4}, &counted), 6.0, 1e-12);
  EXPECT_EQ(counted, 3);
  EXPECT_NEAR(Hypervolume({{0, 0, 0}}, {1, 2, 3}), 6.0, 1e-12);
  EXPECT_EQ(Hypervolume({{5, 5}}, {4, 4}, &counted), 0.0);
  EXPECT_EQ(counted, 0);
}

// The paper's case with its scaled targets, and their RMS objectives.
struct PaperCase {
  Mechanism mechanism = testing::LoadExample("paper_3link_rear.yaml");
  std::vector<CriterionTarget> targets =
      TargetsFromSynthesis(mechanism, *mechanism.description().synthesis);
  WholeMechanismSpec spec = [this] {
    WholeMechanismSpec s;
    s.targets = targets;
    return s;
  }();
  DesignObjectives objectives{mechanism, spec, DeviationMeasure::kRms};
};

TEST(ParetoSearchTest, BadOptionsAreInputErrors) {
  const PaperCase paper;
  const DesignObjectives& objectives = paper.objectives;
  for (const auto& [population, generations, threads] :
       std::vector<std::tuple<int, int, int>>{{10, 1, 1}, {4, 1, 1}, {16, -1, 1}, {16, 1, 0}}) {
    ParetoOptions options;
    options.population = population;
    options.generations = generations;
    options.threads = threads;
    EXPECT_THROW(ParetoSearch(objectives, options), InputError)
        << population << " " << generations << " " << threads;
  }
}

// The same seed gives the same front, on one thread and on two (the batch evaluations and the
// polish write their results by index); another seed gives another.
TEST(ParetoSearchTest, AFixedSeedGivesTheSameFrontOnAnyNumberOfThreads) {
  const PaperCase paper;
  const DesignObjectives& objectives = paper.objectives;
  const std::unique_ptr<Solver> ceres = MakeWholeMechanismSolver("ceres", {10, false});
  const auto run = [&](std::uint64_t seed, int threads, bool polish) {
    ParetoOptions options;
    options.population = 8;
    options.generations = 3;
    options.seed = seed;
    options.threads = threads;
    options.polisher = polish ? ceres.get() : nullptr;
    return ParetoSearch(objectives, options);
  };
  const ParetoResult one = run(7, 1, true);
  const ParetoResult two = run(7, 2, true);
  const ParetoResult other = run(8, 2, false);
  ASSERT_FALSE(one.front.empty());
  EXPECT_GT(one.front_from_polish, 0);
  EXPECT_EQ(one.evaluations, 8 + 3 * 8);
  ASSERT_EQ(one.front.size(), two.front.size());
  for (std::size_t d = 0; d < one.front.size(); ++d) {
    EXPECT_EQ(one.front[d].objectives, two.front[d].objectives) << d;
    EXPECT_EQ(one.front[d].parameters, two.front[d].parameters) << d;
  }
  // Another seed evolves other designs (compared without the polish, which can end in the same
  // optima from different starts).
  const ParetoResult same_seed = run(7, 2, false);
  bool differs = same_seed.front.size() != other.front.size();
  for (std::size_t d = 0; !differs && d < same_seed.front.size(); ++d) {
    differs = same_seed.front[d].objectives != other.front[d].objectives;
  }
  EXPECT_TRUE(differs);
}

// On the paper's case: no design of the front dominates another, every one assembles and lies
// inside the envelopes, and for each single-criterion optimum that a gradient solver finds from
// the design (Ceres, Ipopt, SLSQP):
// - the front reaches its criterion: a design at most 0.01 of a tolerance (0.01 mm, 0.001 deg
//   RMS) or 1 % worse in it;
// - a design of the front dominates it or is within tolerance of it: no objective worse by more
//   than 0.05 of a tolerance (0.05 mm, 0.005 deg RMS; half the measurement noise of the
//   identification study, 0.05 mm and 0.01 deg) or 1 %. Most single-criterion optima are
//   degenerate (toe or camber 1e-7 with the other criteria anywhere), so a finite front can hold
//   them only this closely: measured over seeds 1 to 6, the worst excess over the optimum (plus 1
//   %) was 0.037 of a tolerance of toe: Ipopt's camber optimum at (2.72, 0.93, 1.23, 4e-7) against
//   the front's (2.35, 0.005, 1.28, 0.005).
TEST(ParetoSearchTest, FrontHoldsTheSingleCriterionOptimaOfTheGradientSolvers) {
  const PaperCase paper;
  const WholeMechanismSpec& spec = paper.spec;
  const DesignObjectives& objectives = paper.objectives;
  const std::unique_ptr<Solver> ceres = MakeWholeMechanismSolver("ceres", {1000, false});
  const std::unique_ptr<Solver> slsqp = MakeWholeMechanismSolver("nlopt-slsqp", {200, false});
  ParetoOptions options;
  options.constrained_polisher = slsqp.get();
  options.population = 32;
  options.generations = 20;
  options.threads = 2;
  options.polisher = ceres.get();
  const ParetoResult result = ParetoSearch(objectives, options);
  ASSERT_GE(result.front.size(), 4u);
  std::vector<std::vector<double>> points;
  for (const ParetoDesign& d : result.front) points.push_back(d.objectives);
  EXPECT_EQ(NonDominated(points).size(), points.size());
  for (const ParetoDesign& d : result.front) {
    for (double f : d.objectives) EXPECT_LT(f, kUnassembledObjective);
    const std::vector<Vec3> joints = objectives.Joints(d.parameters.data());
    for (std::size_t j = 0; j < joints.size(); ++j) {
      EXPECT_LE(paper.mechanism.chassis_joints()[j].envelope.Violation(joints[j]), 1e-6);
    }
  }
  for (const char* name : {"ceres", "ipopt", "nlopt-slsqp"}) {
    const std::unique_ptr<Solver> solver = MakeWholeMechanismSolver(name, {1000, true});
    for (std::size_t c = 0; c < paper.targets.size(); ++c) {
      SCOPED_TRACE(std::string(name) + " on " + std::string(paper.targets[c].criterion.name));
      WholeMechanismSpec single = spec;
      single.targets = {paper.targets[c]};
      const WholeMechanismSolve solve = SolveWholeMechanism(paper.mechanism, single, *solver);
      ASSERT_FALSE(solve.joints.empty());
      std::vector<double> optimum(paper.targets.size());
      ASSERT_TRUE(
          objectives.Objectives(objectives.Parameters(solve.joints).data(), optimum.data()));
      double best_in_criterion = INFINITY;
      for (const std::vector<double>& p : points) {
        best_in_criterion = std::min(best_in_criterion, p[c]);
      }
      EXPECT_LE(best_in_criterion, optimum[c] + 0.01 + 0.01 * optimum[c]);
      // The front's closest design: the least, over the designs, of the largest excess of an
      // objective over the optimum's.
      double least_excess = INFINITY;
      std::vector<double> closest;
      for (const std::vector<double>& p : points) {
        double excess = -INFINITY;
        for (std::size_t k = 0; k < p.size(); ++k) {
          excess = std::max(excess, p[k] - optimum[k] - 0.01 * optimum[k]);
        }
        if (excess < least_excess) {
          least_excess = excess;
          closest = p;
        }
      }
      EXPECT_LE(least_excess, 0.05) << "optimum " << ::testing::PrintToString(optimum)
                                    << ", closest design " << ::testing::PrintToString(closest);
    }
  }
}

// Schaffer's first problem, f = (x², (x − 2)²) on [−10, 10]: its Pareto set is [0, 2] and its
// front f2 = (√f1 − 2)² dominates 40/3 of the box up to (4, 4) (∫₀⁴ 4√f − f df). A problem
// that is not a mechanism: the search takes any multi-objective Problem.
class Schaffer final : public Problem {
 public:
  explicit Schaffer(ThreadSafety safety = ThreadSafety::kConstant) : safety_(safety) {}
  std::string name() const override { return "schaffer"; }
  int parameter_count() const override { return 1; }
  Eigen::VectorXd start() const override { return Eigen::VectorXd::Constant(1, 5.0); }
  Eigen::VectorXd lower_bounds() const override { return Eigen::VectorXd::Constant(1, -10.0); }
  Eigen::VectorXd upper_bounds() const override { return Eigen::VectorXd::Constant(1, 10.0); }
  int objective_count() const override { return 2; }
  bool Objectives(const double* x, double* f) const override {
    const int now = ++in_flight_;
    int seen = most_in_flight_.load();
    while (now > seen && !most_in_flight_.compare_exchange_weak(seen, now)) {
    }
    f[0] = x[0] * x[0];
    f[1] = (x[0] - 2.0) * (x[0] - 2.0);
    --in_flight_;
    return true;
  }
  ThreadSafety thread_safety() const override { return safety_; }
  int most_in_flight() const { return most_in_flight_; }

 private:
  ThreadSafety safety_;
  mutable std::atomic<int> in_flight_{0}, most_in_flight_{0};
};

TEST(ParetoSearchTest, FindsTheFrontOfAnyMultiObjectiveProblem) {
  const Schaffer problem;
  ParetoOptions options;
  options.population = 32;
  options.generations = 60;
  options.threads = 2;
  const ParetoResult result = ParetoSearch(problem, options);
  ASSERT_GE(result.front.size(), 20u);
  std::vector<std::vector<double>> points;
  for (const ParetoDesign& d : result.front) {
    EXPECT_GE(d.parameters[0], -0.05);
    EXPECT_LE(d.parameters[0], 2.05);
    points.push_back(d.objectives);
  }
  // 32 points on the front miss the slivers between them: about 1/(2 · 32) of the area each side.
  const double hypervolume = Hypervolume(points, {4.0, 4.0});
  EXPECT_LE(hypervolume, 40.0 / 3.0 + 1e-9);
  EXPECT_GE(hypervolume, 0.95 * 40.0 / 3.0);
  EXPECT_EQ(result.polish_solves, 0);  // it offers no scalarised solves
}

TEST(ParetoSearchTest, AProblemThatIsNotThreadSafeIsEvaluatedOnOneThread) {
  const Schaffer problem(ThreadSafety::kNone);
  ParetoOptions options;
  options.population = 64;
  options.generations = 20;
  options.threads = 4;
  ParetoSearch(problem, options);
  EXPECT_EQ(problem.most_in_flight(), 1);
}

TEST(ParetoSearchTest, RefusesWhatItCannotSearch) {
  const Schaffer problem;
  ParetoOptions options;
  const std::unique_ptr<Solver> ceres = MakeSolver("ceres");
  options.polisher = ceres.get();
  EXPECT_EQ(ParetoOptionsProblem(problem, options),
            "'schaffer' offers no scalarised solves for the polish");
  EXPECT_THROW(ParetoSearch(problem, options), InputError);

  class Unbounded final : public Problem {
   public:
    std::string name() const override { return "unbounded"; }
    int parameter_count() const override { return 1; }
    Eigen::VectorXd start() const override { return Eigen::VectorXd::Zero(1); }
    int objective_count() const override { return 2; }
    bool Objectives(const double* x, double* f) const override {
      f[0] = x[0];
      f[1] = -x[0];
      return true;
    }
  };
  EXPECT_EQ(ParetoOptionsProblem(Unbounded(), ParetoOptions{}),
            "'unbounded' has an unbounded parameter; NSGA-II samples its designs inside finite "
            "bounds");
}

}  // namespace
}  // namespace suspopt
