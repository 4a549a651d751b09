// The solve protocol (Solver::Solve), checked the same way on every adapter the factory makes.
#include "core/opt/solver.h"

#include <gtest/gtest.h>

#include <atomic>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <vector>

#include "solvers/solver_registry.h"
#include "test_problems.h"

namespace suspopt {
namespace {

// Counts every call made to the problem it wraps, independently of CountingProblem, and records
// the points at which the objective was evaluated.
class TallyProblem final : public Problem {
 public:
  explicit TallyProblem(const Problem& inner) : inner_(inner) {}
  std::string name() const override { return inner_.name(); }
  int parameter_count() const override { return inner_.parameter_count(); }
  Eigen::VectorXd start() const override { return inner_.start(); }
  int residual_count() const override { return inner_.residual_count(); }
  bool Residuals(const double* x, double* r, double* j) const override {
    ++residuals;
    if (j != nullptr) ++jacobians;
    Remember(x);
    return inner_.Residuals(x, r, j);
  }
  bool Objective(const double* x, double* f, double* g) const override {
    ++objectives;
    if (g != nullptr) ++gradients;
    Remember(x);
    return inner_.Objective(x, f, g);
  }
  bool has_derivatives() const override { return inner_.has_derivatives(); }
  Eigen::VectorXd lower_bounds() const override { return inner_.lower_bounds(); }
  Eigen::VectorXd upper_bounds() const override { return inner_.upper_bounds(); }
  int constraint_count() const override { return inner_.constraint_count(); }
  Eigen::VectorXd constraint_lower() const override { return inner_.constraint_lower(); }
  Eigen::VectorXd constraint_upper() const override { return inner_.constraint_upper(); }
  bool Constraints(const double* x, double* c, double* j) const override {
    ++constraints;
    if (j != nullptr) ++constraint_jacobians;
    return inner_.Constraints(x, c, j);
  }
  bool has_hessian() const override { return inner_.has_hessian(); }
  bool LagrangianHessian(const double* x, double sigma, const double* lambda,
                         double* h) const override {
    ++hessians;
    return inner_.LagrangianHessian(x, sigma, lambda, h);
  }

  std::vector<Eigen::VectorXd> points() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return points_;
  }

  mutable std::atomic<int> residuals{0}, jacobians{0}, objectives{0}, gradients{0}, constraints{0},
      constraint_jacobians{0}, hessians{0};

 private:
  void Remember(const double* x) const {
    const std::lock_guard<std::mutex> lock(mutex_);
    points_.emplace_back(Eigen::Map<const Eigen::VectorXd>(x, parameter_count()));
  }
  const Problem& inner_;
  mutable std::mutex mutex_;
  mutable std::vector<Eigen::VectorXd> points_;
};

// Rosenbrock whose start lies outside its bounds [-1, 2] × [-1, 2]: every solver must start from
// the projection (-1, 2) and never evaluate outside the box.
class OutsideStartRosenbrock final : public Problem {
 public:
  std::string name() const override { return "rosenbrock_outside_start"; }
  int parameter_count() const override { return 2; }
  Eigen::VectorXd start() const override { return Eigen::Vector2d(-3.0, 5.0); }
  int residual_count() const override { return 2; }
  bool has_derivatives() const override { return true; }
  bool Residuals(const double* x, double* r, double* j) const override {
    return inner_.Residuals(x, r, j);
  }
  Eigen::VectorXd lower_bounds() const override { return Eigen::Vector2d(-1.0, -1.0); }
  Eigen::VectorXd upper_bounds() const override { return Eigen::Vector2d(2.0, 2.0); }

 private:
  testing::RosenbrockProblem inner_;
};

// Rosenbrock defined only inside the disk |x| < 2 (NaN residuals outside, returned as success):
// the Gauss–Newton step from the standard start lands at (1, -3.84), outside.
class DiskRosenbrock final : public Problem {
 public:
  std::string name() const override { return "rosenbrock_disk"; }
  int parameter_count() const override { return 2; }
  Eigen::VectorXd start() const override { return Eigen::Vector2d(-1.2, 1.0); }
  int residual_count() const override { return 2; }
  bool has_derivatives() const override { return true; }
  bool Residuals(const double* x, double* r, double* j) const override {
    inner_.Residuals(x, r, j);
    if (x[0] * x[0] + x[1] * x[1] >= 4.0) r[0] = std::numeric_limits<double>::quiet_NaN();
    return true;
  }

 private:
  testing::RosenbrockProblem inner_;
};

std::vector<std::unique_ptr<Solver>> EveryAdapter() {
  std::vector<std::unique_ptr<Solver>> solvers;
  SolverSettings settings;
  settings.isolate_ipopt = false;  // the tally must see the calls: same process
  for (const std::string& name : SolverNames()) solvers.push_back(MakeSolver(name, settings));
  return solvers;
}

// The protocol's own evaluations on a problem: the start's and the result's cost (Objective) and
// the result's constraint violation (Constraints), per Solve; a portfolio's members each add
// theirs.
struct ProtocolCalls {
  int objectives;
  int constraints;
};

ProtocolCalls ProtocolCallsOf(const Solver& solver, const Problem& problem) {
  int solves = 1;
  if (solver.name().find('+') != std::string::npos) {
    // Members that support the problem each run a full protocol.
    for (const std::string& member : {std::string("ceres"), std::string("nlopt-bobyqa")}) {
      if (MakeSolver(member)->Unsupported(problem).empty()) ++solves;
    }
  }
  return {2 * solves, problem.has_constraints() ? solves : 0};
}

// The result's first-order optimality: on the bounded Rosenbrock the optimum (0.5, 0.25) sits on
// the bound x1 <= 0.5 with ∂f/∂x1 = -(1 - x1) = -0.5 pushing outward, which does not count; on a
// constrained problem it is the KKT error (core/opt/first_order_error.h). Only asked for: a solve
// evaluates no gradient for it otherwise.
TEST(SolveProtocolTest, TheResultsProjectedGradientIsRecorded) {
  const std::unique_ptr<Solver> ceres = MakeSolver("ceres");
  EXPECT_TRUE(std::isnan(ceres->Solve(testing::RosenbrockProblem()).gradient_norm));
  SolveLimits limits;
  limits.record_gradient_norm = true;
  const SolverSummary free = ceres->Solve(testing::RosenbrockProblem(), limits);
  EXPECT_LT(free.gradient_norm, 1e-8) << free.BriefReport();
  const testing::BoundedRosenbrockProblem bounded;
  const SolverSummary held = ceres->Solve(bounded, limits);
  ASSERT_TRUE(held.converged()) << held.BriefReport();
  EXPECT_NEAR(held.parameters(0), 0.5, 1e-12);
  Eigen::Vector2d g;
  double f;
  ASSERT_TRUE(bounded.Objective(held.parameters.data(), &f, g.data()));
  EXPECT_NEAR(g(0), -0.5, 1e-6);
  EXPECT_LT(held.gradient_norm, 1e-6);
  const SolverSummary constrained =
      MakeSolver("ipopt", {.isolate_ipopt = false})->Solve(testing::Hs071Problem(), limits);
  ASSERT_TRUE(constrained.converged()) << constrained.BriefReport();
  EXPECT_LT(constrained.gradient_norm, 1e-6);  // the KKT error, with fitted multipliers
  EXPECT_EQ(SolverSummaryFromJson(ToJson(held)).gradient_norm, held.gradient_norm);
}

TEST(SolveProtocolTest, EveryAdapterReportsExactlyTheCallsItMade) {
  const testing::RosenbrockProblem rosenbrock;
  const testing::BoundedRosenbrockProblem bounded;
  const testing::Hs071Problem hs071;
  const std::vector<const Problem*> problems = {&rosenbrock, &bounded, &hs071};
  int checked = 0;
  for (const auto& solver : EveryAdapter()) {
    for (const Problem* problem : problems) {
      if (!solver->Unsupported(*problem).empty()) continue;
      const TallyProblem tally(*problem);
      const SolverSummary s = solver->Solve(tally);
      SCOPED_TRACE(s.BriefReport());
      EXPECT_NE(s.status, SolverStatus::kUnsupported);
      const ProtocolCalls own = ProtocolCallsOf(*solver, *problem);
      EXPECT_EQ(s.evaluations.residuals, tally.residuals);
      EXPECT_EQ(s.evaluations.jacobians, tally.jacobians);
      EXPECT_EQ(s.evaluations.objectives, tally.objectives - own.objectives);
      EXPECT_EQ(s.evaluations.gradients, tally.gradients);
      EXPECT_EQ(s.evaluations.constraints, tally.constraints - own.constraints);
      EXPECT_EQ(s.evaluations.constraint_jacobians, tally.constraint_jacobians);
      EXPECT_EQ(s.evaluations.hessians, tally.hessians);
      EXPECT_EQ(s.evaluations.failed, 0);
      if (solver->name() != "lls") {
        EXPECT_GT(s.evaluations.function_evaluations(), 0);
      }
      // The record round-trips through JSON (the isolated solver and the harness rely on it).
      const SolverSummary back = SolverSummaryFromJson(ToJson(s));
      EXPECT_EQ(back.evaluations, s.evaluations);
      EXPECT_EQ(back.iterations, s.iterations);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 22);  // 12 adapters (lls declines all three), 22 supported pairs
}

TEST(SolveProtocolTest, EverySolverStartsFromTheProjectedStartAndStaysInTheBounds) {
  const OutsideStartRosenbrock problem;
  for (const auto& solver : EveryAdapter()) {
    if (!solver->Unsupported(problem).empty()) continue;
    const TallyProblem tally(problem);
    const SolverSummary s = solver->Solve(tally);
    SCOPED_TRACE(s.BriefReport());
    // The protocol's first evaluation is the projected start.
    const std::vector<Eigen::VectorXd> points = tally.points();
    ASSERT_FALSE(points.empty());
    EXPECT_EQ(points.front(), Eigen::Vector2d(-1.0, 2.0));
    EXPECT_NEAR(s.initial_cost, 0.5 * (100.0 * 1.0 + 4.0), 1e-12);  // r = (10, 2)
    for (const Eigen::VectorXd& x : points) {
      EXPECT_TRUE((x.array() >= -1.0).all() && (x.array() <= 2.0).all()) << x.transpose();
    }
    EXPECT_EQ(s.constraint_violation, 0.0);
  }
}

// NaN from a problem is a failed evaluation for every solver: those that can reject a step (Ceres'
// trust region, Ipopt's line search) do and converge; the others stop with kNumericalFailure at
// a finite point. None converges to NaN, none throws.
TEST(SolveProtocolTest, AFailedEvaluationMeansTheSameForEverySolver) {
  const DiskRosenbrock disk;
  const testing::FailingProblem failing;
  for (const auto& solver : EveryAdapter()) {
    for (const Problem* problem :
         {static_cast<const Problem*>(&disk), static_cast<const Problem*>(&failing)}) {
      if (!solver->Unsupported(*problem).empty()) continue;
      const SolverSummary s = solver->Solve(*problem);
      SCOPED_TRACE(s.BriefReport());
      EXPECT_GT(s.evaluations.failed, 0);
      if (s.converged()) {
        EXPECT_TRUE(std::isfinite(s.final_cost));
        EXPECT_LT(s.parameters.squaredNorm(), 4.0);
      } else {
        EXPECT_TRUE(s.status == SolverStatus::kNumericalFailure ||
                    s.status == SolverStatus::kIterationLimit);
        EXPECT_FALSE(s.message.empty());
      }
      EXPECT_TRUE(s.parameters.allFinite());
      if (problem == &disk && (s.solver == "ceres" || s.solver.rfind("ipopt", 0) == 0)) {
        EXPECT_TRUE(s.converged());
        EXPECT_NEAR(s.parameters(0), 1.0, 1e-6);
      }
      if (problem == &failing) {
        EXPECT_FALSE(s.converged());
      }
    }
  }
}

// Finite at its start only, NaN everywhere else: no solver may call the start a minimum. Ceres,
// whose every step is then rejected until its trust region reaches the minimum radius, reports a
// numerical failure as Ipopt and NLopt do.
TEST(SolveProtocolTest, AStartSurroundedByNaNIsNoMinimum) {
  class Island final : public Problem {
   public:
    std::string name() const override { return "nan_island"; }
    int parameter_count() const override { return 2; }
    Eigen::VectorXd start() const override { return Eigen::Vector2d(1.0, 2.0); }
    int residual_count() const override { return 2; }
    bool has_derivatives() const override { return true; }
    bool Residuals(const double* x, double* r, double* j) const override {
      const bool at_start = x[0] == 1.0 && x[1] == 2.0;
      const double nan = std::numeric_limits<double>::quiet_NaN();
      r[0] = at_start ? 3.0 : nan;
      r[1] = at_start ? 4.0 : nan;
      if (j != nullptr) {
        for (int k = 0; k < 4; ++k) j[k] = at_start ? 1.0 + k : nan;
      }
      return true;
    }
  };
  const Island island;
  for (const auto& solver : EveryAdapter()) {
    if (!solver->Unsupported(island).empty()) continue;
    const SolverSummary s = solver->Solve(island);
    SCOPED_TRACE(s.BriefReport());
    EXPECT_FALSE(s.converged());
    if (s.solver == "ceres") {
      EXPECT_EQ(s.status, SolverStatus::kNumericalFailure);
      EXPECT_NE(s.message.find("every step away from the start failed to evaluate"),
                std::string::npos);
    }
  }
}

// A budget of 12 function evaluations: every iterative solver stops with kIterationLimit within
// one iteration of it (Ceres' and Ipopt's checks come after an iteration, whose line search may
// evaluate a few more points), and the history is the best cost after each improving evaluation.
TEST(SolveProtocolTest, AnEvaluationBudgetStopsEverySolverAndTheHistoryRecordsProgress) {
  const testing::RosenbrockProblem rosenbrock;
  SolveLimits limits;
  limits.max_evaluations = 12;
  limits.record_history = true;
  for (const auto& solver : EveryAdapter()) {
    if (!solver->Unsupported(rosenbrock).empty()) continue;
    const SolverSummary s = solver->Solve(rosenbrock, limits);
    SCOPED_TRACE(s.BriefReport());
    EXPECT_EQ(s.status, SolverStatus::kIterationLimit);
    EXPECT_GE(s.evaluations.function_evaluations(), 12);
    EXPECT_LE(s.evaluations.function_evaluations(), 12 + 8);
    ASSERT_FALSE(s.history.empty());
    for (std::size_t k = 1; k < s.history.size(); ++k) {
      EXPECT_GT(s.history[k].evaluation, s.history[k - 1].evaluation);
      EXPECT_LT(s.history[k].best_cost, s.history[k - 1].best_cost);
    }
    EXPECT_LE(s.history.back().evaluation, s.evaluations.function_evaluations());
    EXPECT_LE(s.history.front().best_cost, s.initial_cost);
  }
}

// An exception thrown by the problem inside any solver becomes a failed record, not a crash.
TEST(SolveProtocolTest, AnExceptionInsideASolveIsAFailedRecord) {
  class Throwing final : public Problem {
   public:
    std::string name() const override { return "throwing"; }
    int parameter_count() const override { return 2; }
    Eigen::VectorXd start() const override { return Eigen::Vector2d(-1.2, 1.0); }
    int residual_count() const override { return 2; }
    bool has_derivatives() const override { return true; }
    bool Residuals(const double* x, double* r, double* j) const override {
      if (++calls_ > 3) throw std::runtime_error("model exploded");
      return inner_.Residuals(x, r, j);
    }

   private:
    testing::RosenbrockProblem inner_;
    mutable std::atomic<int> calls_{0};
  };
  for (const char* name : {"ceres", "nlopt-slsqp", "nlopt-bobyqa"}) {
    const Throwing problem;
    const SolverSummary s = MakeSolver(name)->Solve(problem);
    SCOPED_TRACE(s.BriefReport());
    EXPECT_FALSE(s.converged());
    EXPECT_EQ(s.status, SolverStatus::kFailed);
    // The evaluation's exception, caught before it crosses the solver library's callback (NLopt
    // meets it in the objective of the residuals).
    EXPECT_TRUE(s.message == "problem 'throwing': Residuals threw: model exploded" ||
                s.message == "problem 'throwing': Objective threw: model exploded")
        << s.message;
  }
}

// A problem whose sizes disagree with what it writes fails its solve with a message that says
// which output was short, instead of the solver reading garbage.
TEST(SolveProtocolTest, AProblemThatWritesLessThanItsSizesFailsTheSolve) {
  class Short final : public Problem {
   public:
    explicit Short(bool short_jacobian) : short_jacobian_(short_jacobian) {}
    std::string name() const override { return "short"; }
    int parameter_count() const override { return 2; }
    Eigen::VectorXd start() const override { return Eigen::Vector2d(-1.2, 1.0); }
    int residual_count() const override { return 3; }  // writes 2
    bool has_derivatives() const override { return true; }
    bool Residuals(const double* x, double* r, double* j) const override {
      inner_.Residuals(x, r, j);
      if (!short_jacobian_) return true;
      r[2] = 0.0;
      if (j != nullptr) j[4] = 0.0;  // j[5] unwritten
      return true;
    }

   private:
    bool short_jacobian_;
    testing::RosenbrockProblem inner_;
  };
  const SolverSummary residuals = MakeSolver("ceres")->Solve(Short(false));
  EXPECT_EQ(residuals.status, SolverStatus::kFailed);
  EXPECT_EQ(residuals.message,
            "problem 'short': Residuals returned true but left residual entry 2 of 3 unwritten");
  const SolverSummary jacobian = MakeSolver("ceres")->Solve(Short(true));
  EXPECT_EQ(jacobian.status, SolverStatus::kFailed);
  EXPECT_EQ(jacobian.message,
            "problem 'short': Residuals returned true but left Jacobian entry 5 of 6 unwritten");
  // Through the objective of the residuals (NLopt asks for ½‖r‖²): the short write is a NaN, so
  // a failed evaluation, never a value read from uninitialised memory.
  const testing::RosenbrockProblem rosenbrock;
  const Short short_problem(false);
  double f = 0.0;
  const double x[2] = {0.5, 0.5};
  EXPECT_FALSE(CountingProblem(short_problem, rosenbrock.start(), {}).Objective(x, &f, nullptr));
  EXPECT_FALSE(MakeSolver("nlopt-slsqp")->Solve(short_problem).converged());
}

// A problem that overrides no objective compiles (a virtual interface cannot refuse it), and its
// first evaluation says what is missing.
TEST(SolveProtocolTest, AProblemWithoutAnObjectiveSaysSo) {
  class Empty final : public Problem {
   public:
    std::string name() const override { return "empty"; }
    int parameter_count() const override { return 2; }
    Eigen::VectorXd start() const override { return Eigen::Vector2d::Zero(); }
  };
  const SolverSummary s = MakeSolver("nlopt-bobyqa")->Solve(Empty());
  EXPECT_EQ(s.status, SolverStatus::kFailed);
  EXPECT_EQ(s.message,
            "problem 'empty': Objective threw: problem 'empty' overrides none of Residuals, "
            "Objective and Objectives");
}

// A solver minimises one objective: a problem with several is refused before anything runs.
TEST(SolveProtocolTest, AMultiObjectiveProblemIsRefused) {
  class TwoObjectives final : public Problem {
   public:
    std::string name() const override { return "two"; }
    int parameter_count() const override { return 1; }
    Eigen::VectorXd start() const override { return Eigen::VectorXd::Zero(1); }
    int objective_count() const override { return 2; }
    bool Objectives(const double* x, double* f) const override {
      f[0] = x[0] * x[0];
      f[1] = (x[0] - 2.0) * (x[0] - 2.0);
      return true;
    }
  };
  for (const std::string& name : SolverNames()) {
    const SolverSummary s = MakeSolver(name)->Solve(TwoObjectives());
    EXPECT_EQ(s.status, SolverStatus::kUnsupported) << name;
    EXPECT_EQ(s.message,
              "'two' has 2 objectives; a solver minimises one (ParetoSearch takes several)");
    EXPECT_EQ(s.evaluations.problem_calls(), 0) << name;
  }
}

// Every solver holds its derivatives densely: a problem whose Jacobian would not fit in 1 GiB is
// refused with one line before anything is evaluated or allocated (an extended Rosenbrock of
// 10⁵ variables, whose 2 × 10⁵ residuals would need 2 × 10¹⁰ doubles); one just under the limit
// is not refused for its size.
TEST(SolveProtocolTest, AProblemTooLargeForDenseDerivativesIsRefused) {
  class Rosenbrock final : public Problem {
   public:
    explicit Rosenbrock(int n) : n_(n) {}
    std::string name() const override { return "rosenbrock-" + std::to_string(n_); }
    int parameter_count() const override { return n_; }
    Eigen::VectorXd start() const override { return Eigen::VectorXd::Constant(n_, -1.2); }
    int residual_count() const override { return 2 * n_; }
    bool Residuals(const double* x, double* r, double*) const override {
      for (int i = 0; i + 1 < n_; i += 2) {
        r[2 * i] = 10.0 * (x[i + 1] - x[i] * x[i]);
        r[2 * i + 1] = 1.0 - x[i];
      }
      return true;
    }

   private:
    int n_;
  };
  const Rosenbrock large(100000);
  for (const std::string& name : SolverNames()) {
    const SolverSummary s = MakeSolver(name)->Solve(large);
    EXPECT_EQ(s.status, SolverStatus::kUnsupported) << name;
    EXPECT_EQ(s.message,
              "'rosenbrock-100000' has 100000 parameters, 200000 residuals and 0 constraints: "
              "its dense derivatives would hold 2e+10 doubles (149.012 GiB), beyond the "
              "1.34218e+08 (1 GiB) a solve holds")
        << name;
    EXPECT_EQ(s.evaluations.problem_calls(), 0) << name;
  }
  // 8192 parameters and 16384 residuals: 2^27 doubles, at the limit, are refused for another
  // reason by the solver that takes joint fits only, and not for their size.
  const SolverSummary at_limit = MakeSolver("lls")->Solve(Rosenbrock(8192));
  EXPECT_EQ(at_limit.status, SolverStatus::kUnsupported);
  EXPECT_EQ(at_limit.message.find("dense derivatives"), std::string::npos) << at_limit.message;
}

}  // namespace
}  // namespace suspopt
