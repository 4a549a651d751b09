// The scalable sparse problems and the sparse path they take: each problem's sparse Jacobian
// against central differences and against its own dense form, the known solutions, Ceres' sparse
// solve against its dense one at n = 10² (the same point, the same cost), and a problem too large
// for dense derivatives solved sparsely while dense solvers refuse it with one line.
#include "problems/testsets/large_problems.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/common/error.h"
#include "core/opt/dense_view.h"
#include "core/opt/first_order_error.h"
#include "solvers/solver_registry.h"

namespace suspopt {
namespace {

using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

std::unique_ptr<Solver> Make(const std::string& name) {
  return SolverRegistry::Global().Make(name, {}, SolverUse::kGeneral);
}

TEST(LargeProblemsTest, SparseJacobiansAreExactAndAgreeWithTheDenseForm) {
  for (const std::string& name : LargeProblemNames()) {
    const std::unique_ptr<Problem> problem = MakeLargeProblem(name, 100);
    if (!problem->is_least_squares()) continue;  // the minimal surface: its own tests below
    const int n = problem->parameter_count(), m = problem->residual_count();
    const SparsityPattern* pattern = problem->residual_sparsity();
    ASSERT_NE(pattern, nullptr) << name;
    EXPECT_EQ(pattern->Problem(m, n), "") << name;
    // Away from the start, where every term of every element is alive.
    const Eigen::VectorXd x = problem->start() + Eigen::VectorXd::LinSpaced(n, 0.1, 0.3);
    Eigen::VectorXd r(m), r_dense(m);
    std::vector<double> values(pattern->nonzeros());
    ASSERT_TRUE(problem->SparseResiduals(x.data(), r.data(), values.data())) << name;
    RowMajorMatrix dense(m, n);
    ASSERT_TRUE(problem->Residuals(x.data(), r_dense.data(), dense.data())) << name;
    EXPECT_EQ(r, r_dense) << name;
    RowMajorMatrix scattered = RowMajorMatrix::Zero(m, n);
    for (std::size_t k = 0; k < values.size(); ++k) {
      scattered(pattern->rows[k], pattern->cols[k]) = values[k];
    }
    EXPECT_EQ(scattered, dense) << name;
    // Central differences, step 1e-6: truncation ~1e-12 times the third derivatives.
    RowMajorMatrix differences(m, n);
    Eigen::VectorXd up(m), down(m);
    for (int j = 0; j < n; ++j) {
      Eigen::VectorXd xp = x, xm = x;
      xp[j] += 1e-6;
      xm[j] -= 1e-6;
      ASSERT_TRUE(problem->Residuals(xp.data(), up.data(), nullptr));
      ASSERT_TRUE(problem->Residuals(xm.data(), down.data(), nullptr));
      differences.col(j) = (up - down) / 2e-6;
    }
    const double scale = std::max(1.0, dense.cwiseAbs().maxCoeff());
    EXPECT_LE((differences - dense).cwiseAbs().maxCoeff(), 1e-6 * scale) << name;
  }
}

TEST(LargeProblemsTest, SizesNamesAndKnownSolutions) {
  EXPECT_EQ(MakeLargeProblem("extended_rosenbrock", 101)->name(), "extended_rosenbrock_n100");
  EXPECT_EQ(MakeLargeProblem("bratu", 1000)->name(), "bratu_n961");  // a 31 × 31 grid
  EXPECT_EQ(MakeLargeProblem("broyden_banded", 1000)->parameter_count(), 1000);
  EXPECT_THROW(MakeLargeProblem("chebyquad", 100), InputError);
  EXPECT_THROW(MakeLargeProblem("bratu", 3), InputError);
  // The extended Rosenbrock function is zero at x = 1, and its start is (−1.2, 1, ...).
  const std::unique_ptr<Problem> rosenbrock = MakeLargeProblem("extended_rosenbrock", 100);
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(100);
  Eigen::VectorXd r(100);
  ASSERT_TRUE(rosenbrock->Residuals(ones.data(), r.data(), nullptr));
  EXPECT_EQ(r.squaredNorm(), 0.0);
  EXPECT_EQ(rosenbrock->start()[0], -1.2);
  EXPECT_EQ(rosenbrock->start()[1], 1.0);
}

// Ceres from the same start, sparse (a parameter block per unknown, SuiteSparse) and dense (one
// block, dense QR): both reach f ≤ 1e-20 at the same point.
TEST(LargeProblemsTest, CeresSolvesEachProblemSparselyAsItDoesDensely) {
  const std::unique_ptr<Solver> ceres = Make("ceres");
  for (const std::string& name : LargeProblemNames()) {
    const std::shared_ptr<const Problem> problem = MakeLargeProblem(name, 100);
    if (!problem->is_least_squares()) continue;
    const SolverSummary sparse = ceres->Solve(*problem);
    const SolverSummary dense = ceres->Solve(DenseView(problem));
    ASSERT_EQ(sparse.status, SolverStatus::kConverged) << name << ": " << sparse.message;
    ASSERT_EQ(dense.status, SolverStatus::kConverged) << name << ": " << dense.message;
    EXPECT_LE(sparse.final_cost, 1e-20) << name;
    EXPECT_LE(dense.final_cost, 1e-20) << name;
    EXPECT_LE((sparse.parameters - dense.parameters).cwiseAbs().maxCoeff(), 1e-8) << name;
    EXPECT_GT(sparse.evaluations.jacobians, 0) << name;
  }
}

// Ipopt, sparse (the sparse Gauss–Newton Hessian) and dense (Gauss–Newton from the dense
// Jacobian), reaches the same point; with L-BFGS, sparsely too.
TEST(LargeProblemsTest, IpoptSolvesEachProblemSparselyAsItDoesDensely) {
  const std::unique_ptr<Solver> ipopt = Make("ipopt");
  for (const std::string& name : LargeProblemNames()) {
    const std::shared_ptr<const Problem> problem = MakeLargeProblem(name, 100);
    if (!problem->is_least_squares()) continue;
    const SolverSummary sparse = ipopt->Solve(*problem);
    const SolverSummary dense = ipopt->Solve(DenseView(problem));
    ASSERT_EQ(sparse.status, SolverStatus::kConverged) << name << ": " << sparse.message;
    ASSERT_EQ(dense.status, SolverStatus::kConverged) << name << ": " << dense.message;
    EXPECT_NE(sparse.message.find("gauss-newton Hessian"), std::string::npos) << sparse.message;
    EXPECT_LE(sparse.final_cost, 1e-16) << name;
    EXPECT_LE((sparse.parameters - dense.parameters).cwiseAbs().maxCoeff(), 1e-6) << name;
    EXPECT_EQ(sparse.iterations, dense.iterations) << name;
  }
}

// 20 000 unknowns and residuals: a dense Jacobian of 4·10⁸ doubles (3 GiB). Ceres and Ipopt
// solve it sparsely; a dense solver refuses it before evaluating anything.
TEST(LargeProblemsTest, AProblemTooLargeForDenseDerivativesIsSolvedSparsely) {
  const std::unique_ptr<Problem> problem = MakeLargeProblem("extended_rosenbrock", 20000);
  for (const char* sparse_solver : {"ceres", "ipopt"}) {
    const SolverSummary sparse = Make(sparse_solver)->Solve(*problem);
    ASSERT_EQ(sparse.status, SolverStatus::kConverged) << sparse_solver << ": " << sparse.message;
    EXPECT_LE(sparse.final_cost, 1e-16) << sparse_solver;
    EXPECT_LE((sparse.parameters - Eigen::VectorXd::Ones(20000)).cwiseAbs().maxCoeff(), 1e-6)
        << sparse_solver;
  }
  const SolverSummary refused = Make("nlopt-slsqp")->Solve(*problem);
  EXPECT_EQ(refused.status, SolverStatus::kUnsupported);
  EXPECT_NE(refused.message.find("its dense derivatives would hold"), std::string::npos)
      << refused.message;
  EXPECT_EQ(refused.evaluations.function_evaluations(), 0);
}

// MGH 29 in its own form: every residual a sum over all the unknowns.
Eigen::VectorXd MghIntegralEquation(const Eigen::VectorXd& x) {
  const Eigen::Index n = x.size();
  const double h = 1.0 / static_cast<double>(n + 1);
  Eigen::VectorXd r(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double ti = static_cast<double>(i + 1) * h;
    double below = 0.0, above = 0.0;
    for (Eigen::Index j = 0; j < n; ++j) {
      const double tj = static_cast<double>(j + 1) * h, c = x[j] + tj + 1.0;
      (j <= i ? below : above) += (j <= i ? tj : 1.0 - tj) * c * c * c;
    }
    r[i] = x[i] + h * ((1.0 - ti) * below + ti * above) / 2.0;
  }
  return r;
}

// The lifted integral equation is MGH's: at the start its first residual of each triple is MGH's
// residual at MGH's start, and Ceres' zero of the lifted system zeroes MGH's own.
TEST(LargeProblemsTest, TheLiftedIntegralEquationSolvesMghsOwn) {
  const std::unique_ptr<Problem> problem = MakeLargeProblem("discrete_integral_equation", 100);
  ASSERT_EQ(problem->name(), "discrete_integral_equation_n99");
  const auto x_of = [](const Eigen::VectorXd& z) {
    Eigen::VectorXd x(z.size() / 3);
    for (Eigen::Index i = 0; i < x.size(); ++i) x[i] = z[3 * i];
    return x;
  };
  const Eigen::VectorXd z0 = problem->start();
  Eigen::VectorXd r(problem->residual_count());
  ASSERT_TRUE(problem->Residuals(z0.data(), r.data(), nullptr));
  const Eigen::VectorXd mgh0 = MghIntegralEquation(x_of(z0));
  EXPECT_GT(mgh0.cwiseAbs().maxCoeff(), 1e-2);
  for (Eigen::Index i = 0; i < mgh0.size(); ++i) EXPECT_NEAR(r[3 * i], mgh0[i], 1e-14) << i;
  const SolverSummary s = Make("ceres")->Solve(*problem);
  ASSERT_EQ(s.status, SolverStatus::kConverged) << s.message;
  EXPECT_LE(s.final_cost, 1e-20);
  EXPECT_LE(MghIntegralEquation(x_of(s.parameters)).cwiseAbs().maxCoeff(), 1e-10);
}

// The minimal surface's gradient against central differences of its objective, and its sparse
// Hessian (lower triangle) against central differences of the gradient, both triangles of the
// dense form and the sparse values agreeing. h = 1e-5: the area is smooth, its third
// derivatives of order 1/h_grid² = 121, so truncation is below 1e-8.
TEST(LargeProblemsTest, MinimalSurfaceDerivativesAreExact) {
  const std::unique_ptr<Problem> problem = MakeLargeProblem("minimal_surface", 100);
  ASSERT_EQ(problem->name(), "minimal_surface_n100");
  ASSERT_FALSE(problem->is_least_squares());
  const int n = problem->parameter_count();
  const SparsityPattern* pattern = problem->hessian_sparsity();
  ASSERT_NE(pattern, nullptr);
  EXPECT_EQ(pattern->LowerTriangleProblem(n), "");
  // A 10 × 10 grid: each unknown couples to itself and its four neighbours and two diagonal ones.
  EXPECT_EQ(pattern->nonzeros(), 100u + 90u + 90u + 81u);
  const Eigen::VectorXd x = problem->start() + Eigen::VectorXd::LinSpaced(n, 0.1, 0.4);
  double f = 0.0;
  Eigen::VectorXd g(n);
  ASSERT_TRUE(problem->Objective(x.data(), &f, g.data()));
  std::vector<double> values(pattern->nonzeros());
  ASSERT_TRUE(problem->SparseLagrangianHessian(x.data(), 2.0, nullptr, values.data()));
  RowMajorMatrix dense(n, n);
  ASSERT_TRUE(problem->LagrangianHessian(x.data(), 2.0, nullptr, dense.data()));
  EXPECT_EQ(dense, dense.transpose());
  RowMajorMatrix scattered = RowMajorMatrix::Zero(n, n);
  for (std::size_t k = 0; k < values.size(); ++k) {
    scattered(pattern->rows[k], pattern->cols[k]) = values[k];
  }
  EXPECT_EQ(RowMajorMatrix(dense.triangularView<Eigen::Lower>()), scattered);
  constexpr double h = 1e-5;
  for (int j = 0; j < n; ++j) {
    Eigen::VectorXd xp = x, xm = x, gp(n), gm(n);
    xp[j] += h;
    xm[j] -= h;
    double fp = 0.0, fm = 0.0;
    ASSERT_TRUE(problem->Objective(xp.data(), &fp, gp.data()));
    ASSERT_TRUE(problem->Objective(xm.data(), &fm, gm.data()));
    EXPECT_NEAR(g[j], (fp - fm) / (2 * h), 1e-8) << j;
    const Eigen::VectorXd column = 2.0 * (gp - gm) / (2 * h);
    EXPECT_LE((column - dense.col(j)).cwiseAbs().maxCoeff(), 1e-6) << j;
  }
}

// Ipopt with the exact sparse Hessian solves the minimal surface on a 20 × 20 grid to a first-order
// point lying on the obstacle, as it does with the dense Hessian (the same iterations, the same
// area).
TEST(LargeProblemsTest, IpoptSolvesTheMinimalSurfaceWithItsExactSparseHessian) {
  const std::shared_ptr<const Problem> problem = MakeLargeProblem("minimal_surface", 400);
  const std::unique_ptr<Solver> ipopt = Make("ipopt");
  const SolverSummary sparse = ipopt->Solve(*problem);
  const SolverSummary dense = ipopt->Solve(DenseView(problem));
  ASSERT_EQ(sparse.status, SolverStatus::kConverged) << sparse.message;
  ASSERT_EQ(dense.status, SolverStatus::kConverged) << dense.message;
  EXPECT_NE(sparse.message.find("exact Hessian"), std::string::npos) << sparse.message;
  EXPECT_EQ(sparse.iterations, dense.iterations);
  EXPECT_NEAR(sparse.final_cost, dense.final_cost, 1e-12);
  // Ipopt ends inside the box, the coordinates it puts on the obstacle up to 1e-4 above it; moved
  // onto it, the point is a KKT point (measured: a projected gradient of 3.9e-10, where Ipopt's
  // own point, with those coordinates off their bounds, shows 1.2e-5 and the start 1.7e-2).
  const Eigen::VectorXd lower = problem->lower_bounds();
  Eigen::VectorXd snapped = sparse.parameters;
  for (Eigen::Index i = 0; i < snapped.size(); ++i) {
    if (snapped[i] - lower[i] <= 1e-4) snapped[i] = lower[i];
  }
  EXPECT_LE(FirstOrderError(*problem, snapped), 1e-8);
  EXPECT_GE(FirstOrderError(*problem, problem->start()), 1e-2);
  int on_obstacle = 0;
  for (Eigen::Index i = 0; i < lower.size(); ++i) {
    EXPECT_GE(sparse.parameters[i], lower[i] - 1e-9);
    on_obstacle += lower[i] == 1.0 && snapped[i] == 1.0;
  }
  EXPECT_GT(on_obstacle, 0);
  // The area exceeds the unit square's and is less than the start's.
  EXPECT_GT(sparse.final_cost, 1.0);
  EXPECT_LT(sparse.final_cost, sparse.initial_cost);
}

// A problem whose pattern breaks its contract (an entry repeated) fails its sparse solve with the
// reason, and one that leaves Jacobian values unwritten fails as the dense contract does.
TEST(LargeProblemsTest, ASparseContractBrokenIsTheSolvesFailure) {
  class Broken final : public Problem {
   public:
    explicit Broken(bool repeated) : repeated_(repeated) {
      pattern_ = {.row_count = 2, .col_count = 2, .rows = {0, 1}, .cols = {0, 1}};
      if (repeated_) pattern_ = {.row_count = 2, .col_count = 2, .rows = {0, 0}, .cols = {1, 1}};
    }
    std::string name() const override { return "broken"; }
    int parameter_count() const override { return 2; }
    int residual_count() const override { return 2; }
    Eigen::VectorXd start() const override { return Eigen::Vector2d(1.0, 2.0); }
    bool has_derivatives() const override { return true; }
    const SparsityPattern* residual_sparsity() const override { return &pattern_; }
    bool SparseResiduals(const double* x, double* r, double* values) const override {
      r[0] = x[0] - 3.0;
      r[1] = x[1];
      if (values != nullptr) values[0] = 1.0;  // values[1] left unwritten
      return true;
    }
    bool Residuals(const double* x, double* r, double* j) const override {
      return SparseResiduals(x, r, j);
    }

   private:
    bool repeated_;
    SparsityPattern pattern_;
  };
  const std::unique_ptr<Solver> ceres = Make("ceres");
  const SolverSummary repeated = ceres->Solve(Broken(true));
  EXPECT_EQ(repeated.status, SolverStatus::kFailed);
  EXPECT_NE(repeated.message.find("out of order or repeated"), std::string::npos)
      << repeated.message;
  const SolverSummary unwritten = ceres->Solve(Broken(false));
  EXPECT_EQ(unwritten.status, SolverStatus::kFailed);
  EXPECT_NE(unwritten.message.find("left Jacobian value entry 1 of 2 unwritten"), std::string::npos)
      << unwritten.message;
}

}  // namespace
}  // namespace suspopt
