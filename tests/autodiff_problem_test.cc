#include "core/opt/autodiff_problem.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "solvers/solver_registry.h"

namespace suspopt {
namespace {

// Rosenbrock as least squares, written once for every scalar type.
struct Rosenbrock {
  static constexpr int kParameters = 2;
  static constexpr int kResiduals = 2;
  template <class T>
  bool operator()(const T* x, T* r) const {
    r[0] = 10.0 * (x[1] - x[0] * x[0]);
    r[1] = 1.0 - x[0];
    return true;
  }
};

// Rosenbrock's residuals of doubles only, for central differences.
struct RosenbrockOfDoubles {
  static constexpr int kParameters = 2;
  static constexpr int kResiduals = 2;
  bool operator()(const double* x, double* r) const { return Rosenbrock{}(x, r); }
};

// HS71: a scalar objective with one inequality, one equality and bounds (Hock–Schittkowski;
// f* = 17.0140173 at (1, 4.743, 3.8211, 1.3794)).
struct Hs71 {
  static constexpr int kParameters = 4;
  static constexpr int kConstraints = 2;
  template <class T>
  bool Objective(const T* x, T* f) const {
    f[0] = x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2];
    return true;
  }
  template <class T>
  bool Constraints(const T* x, T* c) const {
    c[0] = x[0] * x[1] * x[2] * x[3];
    c[1] = x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3];
    return true;
  }
  Eigen::VectorXd lower_bounds() const { return Eigen::Vector4d::Constant(1.0); }
  Eigen::VectorXd upper_bounds() const { return Eigen::Vector4d::Constant(5.0); }
  Eigen::VectorXd constraint_lower() const { return Eigen::Vector2d(25.0, 40.0); }
  Eigen::VectorXd constraint_upper() const { return Eigen::Vector2d(INFINITY, 40.0); }
};

// A functor whose square root leaves the domain below zero.
struct SquareRoot {
  static constexpr int kParameters = 1;
  template <class T>
  bool Objective(const T* x, T* f) const {
    if (!(x[0] >= 0.0)) return false;
    using std::sqrt;
    f[0] = sqrt(x[0]);
    return true;
  }
};

struct NoObjective {
  static constexpr int kParameters = 3;
};

// The shapes the problems are built from are checked at compile time.
static_assert(ResidualFunctorOf<Rosenbrock, double>);
static_assert(!ObjectiveFunctorOf<Rosenbrock, double>);
static_assert(ObjectiveFunctorOf<Hs71, double> && ConstrainedFunctorOf<Hs71, double>);
static_assert(BoundedFunctor<Hs71> && !BoundedFunctor<Rosenbrock>);
static_assert(!ResidualFunctorOf<NoObjective, double> && !ObjectiveFunctorOf<NoObjective, double>);

TEST(AutoDiffProblemTest, JacobianIsTheClosedForm) {
  const AutoDiffProblem<Rosenbrock> problem("rosenbrock", Eigen::Vector2d(-1.2, 1.0));
  EXPECT_EQ(problem.parameter_count(), 2);
  EXPECT_EQ(problem.residual_count(), 2);
  EXPECT_TRUE(problem.has_derivatives());
  const double x[2] = {0.7, -0.3};
  double r[2], j[4];
  ASSERT_TRUE(problem.Residuals(x, r, j));
  EXPECT_DOUBLE_EQ(r[0], 10.0 * (-0.3 - 0.49));
  EXPECT_DOUBLE_EQ(r[1], 0.3);
  EXPECT_DOUBLE_EQ(j[0], -20.0 * 0.7);  // row-major: ∂r0/∂x0, ∂r0/∂x1, ∂r1/∂x0, ∂r1/∂x1
  EXPECT_DOUBLE_EQ(j[1], 10.0);
  EXPECT_DOUBLE_EQ(j[2], -1.0);
  EXPECT_DOUBLE_EQ(j[3], 0.0);
  double f, g[2];
  ASSERT_TRUE(problem.Objective(x, &f, g));  // ½‖r‖² and Jᵀr from the residuals
  EXPECT_DOUBLE_EQ(f, 0.5 * (r[0] * r[0] + r[1] * r[1]));
  EXPECT_DOUBLE_EQ(g[0], j[0] * r[0] + j[2] * r[1]);
  EXPECT_DOUBLE_EQ(g[1], j[1] * r[0] + j[3] * r[1]);
}

TEST(AutoDiffProblemTest, ConstraintJacobianAndGradientAreTheClosedForms) {
  const AutoDiffProblem<Hs71> problem("hs71", Eigen::Vector4d(1.0, 5.0, 5.0, 1.0));
  EXPECT_EQ(problem.residual_count(), 0);
  EXPECT_EQ(problem.constraint_count(), 2);
  EXPECT_EQ(problem.lower_bounds(), Eigen::Vector4d::Constant(1.0));
  const double x[4] = {1.5, 2.0, 3.0, 4.0};
  double f, g[4];
  ASSERT_TRUE(problem.Objective(x, &f, g));
  EXPECT_DOUBLE_EQ(f, 1.5 * 4.0 * 6.5 + 3.0);
  EXPECT_DOUBLE_EQ(g[0], 4.0 * 6.5 + 1.5 * 4.0);
  EXPECT_DOUBLE_EQ(g[1], 1.5 * 4.0);
  EXPECT_DOUBLE_EQ(g[2], 1.5 * 4.0 + 1.0);
  EXPECT_DOUBLE_EQ(g[3], 1.5 * 6.5);
  double c[2], jc[8];
  ASSERT_TRUE(problem.Constraints(x, c, jc));
  EXPECT_DOUBLE_EQ(c[0], 36.0);
  EXPECT_DOUBLE_EQ(c[1], 2.25 + 4.0 + 9.0 + 16.0);
  EXPECT_DOUBLE_EQ(jc[0], 2.0 * 3.0 * 4.0);
  EXPECT_DOUBLE_EQ(jc[3], 1.5 * 2.0 * 3.0);
  EXPECT_DOUBLE_EQ(jc[4], 3.0);
  EXPECT_DOUBLE_EQ(jc[7], 8.0);
}

TEST(AutoDiffProblemTest, NumericDifferencesAgreeWithAutomaticOnes) {
  const AutoDiffProblem<Rosenbrock> exact("rosenbrock", Eigen::Vector2d(-1.2, 1.0));
  const NumericDiffProblem<RosenbrockOfDoubles> numeric("rosenbrock", Eigen::Vector2d(-1.2, 1.0));
  for (const Eigen::Vector2d& at :
       {Eigen::Vector2d(-1.2, 1.0), Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(3.0, -7.5)}) {
    double r[2], j[4], rn[2], jn[4];
    ASSERT_TRUE(exact.Residuals(at.data(), r, j));
    ASSERT_TRUE(numeric.Residuals(at.data(), rn, jn));
    for (int k = 0; k < 4; ++k) {
      // A central difference with h ≈ ε^(1/3)|x| is exact for the quadratic residual up to
      // rounding, ε |r| / h ≈ 1e-10 relative.
      EXPECT_NEAR(jn[k], j[k], 1e-8 * std::max(1.0, std::abs(j[k]))) << k;
    }
  }
}

TEST(AutoDiffProblemTest, OutsideTheDomainIsAFailedEvaluation) {
  const AutoDiffProblem<SquareRoot> problem("sqrt", Eigen::VectorXd::Constant(1, 4.0));
  double f, g;
  const double inside = 4.0, outside = -1.0;
  ASSERT_TRUE(problem.Objective(&inside, &f, &g));
  EXPECT_DOUBLE_EQ(f, 2.0);
  EXPECT_DOUBLE_EQ(g, 0.25);
  EXPECT_FALSE(problem.Objective(&outside, &f, &g));
}

TEST(AutoDiffProblemTest, AStartOfTheWrongSizeIsRefused) {
  EXPECT_THROW(AutoDiffProblem<Rosenbrock>("rosenbrock", Eigen::Vector3d::Zero()),
               std::invalid_argument);
  EXPECT_THROW(NumericDiffProblem<RosenbrockOfDoubles>("rosenbrock", Eigen::VectorXd()),
               std::invalid_argument);
}

// Every solver that takes the problem improves on the start, and the gradient-based ones, which
// use the automatic derivatives, reach the known minimum (the derivative-free and global ones
// stop at their evaluation limits near it).
TEST(AutoDiffProblemTest, IsSolvedByEverySolverThatTakesIt) {
  const AutoDiffProblem<Rosenbrock> rosenbrock("rosenbrock", Eigen::Vector2d(-1.2, 1.0));
  const AutoDiffProblem<Hs71> hs71("hs71", Eigen::Vector4d(1.0, 5.0, 5.0, 1.0));
  const std::vector<std::string> gradient_based = {"ceres", "ipopt", "ipopt-gn", "ipopt-lbfgs",
                                                   "nlopt-slsqp"};
  int solved_rosenbrock = 0, solved_hs71 = 0;
  for (const std::string& name : SolverNames()) {
    const std::unique_ptr<Solver> solver = MakeSolver(name);
    const bool exact =
        std::find(gradient_based.begin(), gradient_based.end(), name) != gradient_based.end();
    if (solver->Unsupported(rosenbrock).empty()) {
      const SolverSummary s = solver->Solve(rosenbrock);
      EXPECT_LT(s.final_cost, s.initial_cost) << name;
      if (exact) {
        EXPECT_EQ(s.status, SolverStatus::kConverged) << name << ": " << s.message;
        EXPECT_NEAR(s.final_cost, 0.0, 1e-10) << name;
        ++solved_rosenbrock;
      }
    }
    if (solver->Unsupported(hs71).empty()) {
      const SolverSummary s = solver->Solve(hs71);
      if (exact) {
        EXPECT_EQ(s.status, SolverStatus::kConverged) << name << ": " << s.message;
        EXPECT_NEAR(s.final_cost, 17.0140173, 1e-6) << name;
        EXPECT_LT(s.constraint_violation, 1e-6) << name;
        ++solved_hs71;
      } else {
        // From an infeasible start (Σ x² = 52, f = 16) to near the feasible optimum.
        EXPECT_NEAR(s.final_cost, 17.0140173, 0.01) << name;
        EXPECT_LT(s.constraint_violation, 1e-3) << name;
      }
    }
  }
  EXPECT_EQ(solved_rosenbrock, 5);
  EXPECT_EQ(solved_hs71, 4);  // ipopt's three and SLSQP (Ceres takes no constraints)
}

// --- Sizes known at run time (kDynamic) --------------------------------------------------------

// y = a exp(−b t) through measurements whose count is known only when they are read: the
// residuals' count at run time, the parameters' fixed.
struct DecayData {
  static constexpr int kParameters = 2;
  static constexpr int kResiduals = kDynamic;
  std::vector<double> t, y;
  int residual_count() const { return static_cast<int>(t.size()); }
  template <class T>
  bool operator()(const T* p, T* r) const {
    using std::exp;
    for (std::size_t k = 0; k < t.size(); ++k) r[k] = p[0] * exp(-p[1] * t[k]) - y[k];
    return true;
  }
};

// The same six points at compile time.
struct DecaySix {
  static constexpr int kParameters = 2;
  static constexpr int kResiduals = 6;
  template <class T>
  bool operator()(const T* p, T* r) const {
    const DecayData data{{0.0, 1.0, 2.0, 3.0, 4.0, 5.0}, {2.01, 1.21, 0.74, 0.44, 0.27, 0.17}};
    return data(p, r);
  }
};

// Rosenbrock extended to n parameters (n even), n given at run time, with n residuals:
// r_{2i} = 10 (x_{2i+1} − x_{2i}²), r_{2i+1} = 1 − x_{2i}.
struct ExtendedRosenbrock {
  static constexpr int kParameters = kDynamic;
  static constexpr int kResiduals = kDynamic;
  int n = 0;
  int parameter_count() const { return n; }
  int residual_count() const { return n; }
  template <class T>
  bool operator()(const T* x, T* r) const {
    for (int i = 0; i < n / 2; ++i) {
      r[2 * i] = 10.0 * (x[2 * i + 1] - x[2 * i] * x[2 * i]);
      r[2 * i + 1] = 1.0 - x[2 * i];
    }
    return true;
  }
};

// The same at compile time, for 22 parameters (not a multiple of kJetStride: the last pass is
// partial).
struct ExtendedRosenbrock22 {
  static constexpr int kParameters = 22;
  static constexpr int kResiduals = 22;
  template <class T>
  bool operator()(const T* x, T* r) const {
    return ExtendedRosenbrock{.n = 22}(x, r);
  }
};

struct ExtendedRosenbrockOfDoubles {
  static constexpr int kParameters = kDynamic;
  static constexpr int kResiduals = kDynamic;
  int n = 0;
  int parameter_count() const { return n; }
  int residual_count() const { return n; }
  bool operator()(const double* x, double* r) const { return ExtendedRosenbrock{.n = n}(x, r); }
};

static_assert(ResidualFunctorOf<DecayData, double> &&
              ResidualFunctorOf<ExtendedRosenbrock, double>);

// The Jacobian of a dynamic-size problem is the fixed-size one's, exactly (the same Jet
// arithmetic), and both are the closed form: ∂r/∂a = exp(−b t), ∂r/∂b = −a t exp(−b t).
TEST(AutoDiffProblemTest, RunTimeResidualsGiveTheFixedSizeJacobian) {
  const DecayData data{{0.0, 1.0, 2.0, 3.0, 4.0, 5.0}, {2.01, 1.21, 0.74, 0.44, 0.27, 0.17}};
  const AutoDiffProblem<DecayData> dynamic("decay", Eigen::Vector2d(1.5, 0.7), data);
  const AutoDiffProblem<DecaySix> fixed("decay", Eigen::Vector2d(1.5, 0.7));
  ASSERT_EQ(dynamic.residual_count(), 6);
  const double x[2] = {1.5, 0.7};
  double r[6], j[12], rf[6], jf[12];
  ASSERT_TRUE(dynamic.Residuals(x, r, j));
  ASSERT_TRUE(fixed.Residuals(x, rf, jf));
  for (int k = 0; k < 6; ++k) {
    const double e = std::exp(-0.7 * data.t[k]);
    EXPECT_EQ(r[k], rf[k]);
    EXPECT_EQ(j[2 * k], jf[2 * k]);
    EXPECT_EQ(j[2 * k + 1], jf[2 * k + 1]);
    EXPECT_NEAR(j[2 * k], e, 1e-15);
    EXPECT_NEAR(j[2 * k + 1], -1.5 * data.t[k] * e, 1e-15);
  }
}

TEST(AutoDiffProblemTest, RunTimeParametersGiveTheFixedSizeJacobianInStrides) {
  Eigen::VectorXd start(22);
  for (int i = 0; i < 22; ++i) start[i] = i % 2 == 0 ? -1.2 + 0.01 * i : 1.0 - 0.02 * i;
  const AutoDiffProblem<ExtendedRosenbrock> dynamic("rosenbrock", start, {.n = 22});
  const AutoDiffProblem<ExtendedRosenbrock22> fixed("rosenbrock", start);
  const NumericDiffProblem<ExtendedRosenbrockOfDoubles> numeric("rosenbrock", start, {.n = 22});
  ASSERT_EQ(dynamic.parameter_count(), 22);
  std::vector<double> r(22), j(22 * 22), rf(22), jf(22 * 22), rn(22), jn(22 * 22);
  ASSERT_TRUE(dynamic.Residuals(start.data(), r.data(), j.data()));
  ASSERT_TRUE(fixed.Residuals(start.data(), rf.data(), jf.data()));
  ASSERT_TRUE(numeric.Residuals(start.data(), rn.data(), jn.data()));
  EXPECT_EQ(r, rf);
  EXPECT_EQ(j, jf);
  for (std::size_t k = 0; k < j.size(); ++k) {
    EXPECT_NEAR(jn[k], j[k], 1e-8 * std::max(1.0, std::abs(j[k]))) << k;
  }
}

// A fit of data read at run time is solved by Ceres and Ipopt through the registry, to the
// minimum an independent Gauss–Newton iteration gives (a = 2.00804, b = 0.502228).
TEST(AutoDiffProblemTest, ARunTimeSizedFitIsSolvedByCeresAndIpopt) {
  const DecayData data{{0.0, 1.0, 2.0, 3.0, 4.0, 5.0}, {2.01, 1.21, 0.74, 0.44, 0.27, 0.17}};
  const AutoDiffProblem<DecayData> problem("decay", Eigen::Vector2d(1.0, 1.0), data);
  for (const char* name : {"ceres", "ipopt"}) {
    const SolverSummary s = MakeSolver(name)->Solve(problem);
    EXPECT_EQ(s.status, SolverStatus::kConverged) << name << ": " << s.message;
    EXPECT_NEAR(s.parameters[0], 2.00804, 1e-5) << name;
    EXPECT_NEAR(s.parameters[1], 0.502228, 1e-6) << name;
    EXPECT_NEAR(s.final_cost, 6.35503e-05, 1e-9) << name;
  }
}

TEST(AutoDiffProblemTest, ARunTimeSizeBelowOneIsRefused) {
  EXPECT_THROW(AutoDiffProblem<DecayData>("decay", Eigen::Vector2d(1.0, 1.0), DecayData{}),
               std::invalid_argument);
  EXPECT_THROW(AutoDiffProblem<ExtendedRosenbrock>("rosenbrock", Eigen::VectorXd(), {.n = 0}),
               std::invalid_argument);
  EXPECT_THROW(AutoDiffProblem<ExtendedRosenbrock>("rosenbrock", Eigen::VectorXd(4), {.n = 6}),
               std::invalid_argument);
}

}  // namespace
}  // namespace suspopt
