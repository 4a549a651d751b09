// The simultaneous formulation against independent references: its Jacobian against central
// differences and its own sparse values, its criteria at the start against the nested problem's
// residuals (computed through a Newton sweep), and its solution, analysed by the Newton sweep,
// against the nested optimum; sparse and dense Ceres reach the same cost.
#include "problems/simultaneous_mechanism_problem.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/common/error.h"
#include "core/opt/dense_view.h"
#include "problems/design_targets.h"
#include "problems/whole_mechanism_solve.h"
#include "solvers/solver_registry.h"
#include "test_support.h"

namespace suspopt {
namespace {

using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// `file` on a coarser travel grid (every `step` mm): the same mechanism, fewer positions.
Mechanism Coarse(const std::string& file, double step) {
  MechanismDescription description = testing::LoadExample(file).description();
  description.travel.step = step;
  return Mechanism(description);
}

// The synthesis block's targets and, for a mechanism with a steering axis, its three steering
// criteria held (through a strut's top mount, which is then a parameter of every row).
WholeMechanismSpec AllCriteria(const Mechanism& mechanism) {
  SynthesisDescription synthesis = *mechanism.description().synthesis;
  if (SteeringAxisOf(mechanism) != SteeringAxisKind::kNone) {
    for (const char* name : {"caster", "kpi", "scrub_radius"})
      synthesis.scales.emplace_back(name, 0.5);
  }
  WholeMechanismSpec spec;
  spec.targets = TargetsFromSynthesis(mechanism, synthesis, testing::TightNewtonOptions());
  spec.newton = testing::TightNewtonOptions();
  return spec;
}

// Off the start, joints by up to 3 mm and poses by up to 0.5 mm, so that no residual is zero by
// construction; the exact Jacobian against central differences, and its sparse values scattered
// equal to the dense form. The differences are extrapolated from h = 0.1 and 0.05 mm: the
// rounding of the position equations times their weight, 10⁴, is some 4e-8 of a residual
// (measured), which plain differences at h = 1e-4 mm magnify to 1e-6 of an entry.
TEST(SimultaneousMechanismProblemTest, JacobianMatchesCentralDifferences) {
  for (const std::string file : {"paper_3link_rear.yaml", "mcpherson_front.yaml"}) {
    const Mechanism mechanism = Coarse(file, 20.0);
    const SimultaneousMechanismProblem problem(mechanism, AllCriteria(mechanism));
    const int m = problem.residual_count(), n = problem.parameter_count();
    ASSERT_EQ(problem.residual_sparsity()->Problem(m, n), "") << file;
    Eigen::VectorXd x = problem.start();
    const int joints = problem.nested().parameter_count();
    for (int k = 0; k < n; ++k) x(k) += (k < joints ? 3.0 : 0.5) * std::sin(1.0 + k);
    Eigen::VectorXd r(m), r_sparse(m);
    RowMajorMatrix dense(m, n);
    ASSERT_TRUE(problem.Residuals(x.data(), r.data(), dense.data())) << file;
    std::vector<double> values(problem.residual_sparsity()->nonzeros());
    ASSERT_TRUE(problem.SparseResiduals(x.data(), r_sparse.data(), values.data()));
    EXPECT_EQ(r, r_sparse) << file;
    // Central differences at h and h/2, extrapolated (Richardson): truncation O(h⁴).
    const auto central = [&](int k, double h) {
      Eigen::VectorXd plus = x, minus = x, rp(m), rm(m);
      plus(k) += h;
      minus(k) -= h;
      EXPECT_TRUE(problem.Residuals(plus.data(), rp.data(), nullptr));
      EXPECT_TRUE(problem.Residuals(minus.data(), rm.data(), nullptr));
      return Eigen::VectorXd((rp - rm) / (2 * h));
    };
    constexpr double h = 0.1;
    for (int k = 0; k < n; ++k) {
      const Eigen::VectorXd difference = (4.0 * central(k, h / 2) - central(k, h)) / 3.0;
      for (int i = 0; i < m; ++i) {
        ASSERT_LE(std::abs(dense(i, k) - difference(i)),
                  std::max(1e-6 * std::abs(dense(i, k)), 1e-6))
            << file << " residual " << i << " parameter " << k;
      }
    }
  }
}

// At the start the poses are the start's Newton sweep: the position equations hold to the
// sweep's tolerance and the criteria's residuals are the nested problem's, position by position.
TEST(SimultaneousMechanismProblemTest, AtTheStartItsCriteriaAreTheNestedProblems) {
  for (const std::string file : {"five_link_rear.yaml", "mcpherson_front.yaml"}) {
    const Mechanism mechanism = Coarse(file, 10.0);
    const SimultaneousMechanismProblem problem(mechanism, AllCriteria(mechanism));
    const WholeMechanismProblem& nested = problem.nested();
    const Eigen::VectorXd x = problem.start();
    EXPECT_LE(problem.MaxPositionError(x.data()), 1e-11) << file;
    Eigen::VectorXd r(problem.residual_count()), r_nested(nested.residual_count());
    ASSERT_TRUE(problem.Residuals(x.data(), r.data(), nullptr));
    ASSERT_TRUE(nested.Residuals(x.data(), r_nested.data(), nullptr));
    const std::size_t positions = nested.positions(), targets = nested.targets().size();
    const std::size_t design = TravelGrid::FromRange(mechanism.description().travel).design_index;
    Eigen::Index row = 0;
    for (std::size_t i = 0; i < positions; ++i) {
      if (i != design) row += kUnknowns;
      for (std::size_t c = 0; c < targets; ++c, ++row) {
        EXPECT_NEAR(r(row), r_nested(static_cast<Eigen::Index>(c * positions + i)), 1e-9)
            << file << " position " << i << " criterion " << c;
      }
    }
    EXPECT_EQ(row, problem.residual_count());
  }
}

// The paper's case at 161 positions: 1 291 unknowns and 1 924 residuals. Solved by Ceres in
// stages, it reaches the nested optimum: the same cost (measured: 326.068 both, to 1e-9), and its
// joints, analysed by the Newton sweep, meet the targets as the nested optimum's do, with poses
// that assemble them to 1e-6 mm (measured: 6e-8).
TEST(SimultaneousMechanismProblemTest, CeresInStagesReachesTheNestedOptimum) {
  const Mechanism mechanism = testing::LoadExample("paper_3link_rear.yaml");
  WholeMechanismSpec spec;
  spec.targets = TargetsFromSynthesis(mechanism, *mechanism.description().synthesis);
  const std::unique_ptr<Solver> ceres = MakeWholeMechanismSolver("ceres");
  const WholeMechanismSolve solve = SolveSimultaneous(mechanism, spec, *ceres);
  const WholeMechanismProblem nested(mechanism, spec);
  const SolverSummary optimum = ceres->Solve(nested);
  ASSERT_EQ(solve.stages.size(), 5u);
  ASSERT_TRUE(optimum.converged()) << optimum.BriefReport();
  for (const SolverSummary& stage : solve.stages)
    ASSERT_TRUE(stage.converged()) << stage.BriefReport();
  EXPECT_EQ(solve.stage_names.back(), "position_tolerance_1e-04_mm");
  const SimultaneousMechanismProblem last(mechanism, spec, 1e-4, solve.final().parameters);
  EXPECT_EQ(last.parameter_count(), last.nested().parameter_count() + 8 * 160);
  EXPECT_EQ(last.residual_count(), 8 * 160 + 4 * 161);
  EXPECT_LE(last.MaxPositionError(solve.final().parameters.data()), 1e-6);
  EXPECT_NEAR(solve.final().final_cost, optimum.final_cost, 1e-6 * optimum.final_cost);
  const auto deviation = [&](const std::vector<Vec3>& joints) {
    return WeightedRmsDeviation(Mechanism(WithChassisJoints(mechanism, joints)), spec.targets)
        .total;
  };
  EXPECT_NEAR(deviation(solve.joints), deviation(nested.Joints(optimum.parameters.data())), 1e-6);
}

// Sparse (SuiteSparse) and dense (dense QR) Ceres, stage by stage from the same start, end at the
// same cost; on 17 positions, where the dense Jacobian is small.
TEST(SimultaneousMechanismProblemTest, SparseAndDenseCeresAgree) {
  const Mechanism mechanism = Coarse("five_link_rear.yaml", 10.0);
  WholeMechanismSpec spec;
  spec.targets = TargetsFromSynthesis(mechanism, *mechanism.description().synthesis);
  const std::unique_ptr<Solver> ceres = MakeWholeMechanismSolver("ceres");
  const WholeMechanismSolve sparse = SolveSimultaneous(mechanism, spec, *ceres);
  const WholeMechanismSolve dense = SolveSimultaneous(mechanism, spec, *ceres, {.dense = true});
  ASSERT_EQ(sparse.stages.size(), dense.stages.size());
  for (std::size_t k = 0; k < sparse.stages.size(); ++k) {
    ASSERT_TRUE(sparse.stages[k].converged()) << sparse.stages[k].BriefReport();
    ASSERT_TRUE(dense.stages[k].converged()) << dense.stages[k].BriefReport();
    EXPECT_NEAR(sparse.stages[k].final_cost, dense.stages[k].final_cost,
                1e-6 * dense.stages[k].final_cost)
        << sparse.stage_names[k];
  }
}

TEST(SimultaneousMechanismProblemTest, RefusesWhatItCannotFormulate) {
  const Mechanism mechanism = Coarse("paper_3link_rear.yaml", 20.0);
  const WholeMechanismSpec base = AllCriteria(mechanism);
  const Criterion camber_gain{.name = "camber_gain",
                              .channel = "camber_gain_deg_per_mm",
                              .unit = "deg/mm",
                              .tolerance = 0.01,
                              .sign = "",
                              .group = CriterionGroup::kOther};
  struct Case {
    const char* label;
    WholeMechanismSpec spec;
    double tolerance;
    const char* message;
  };
  std::vector<Case> cases;
  cases.push_back({"constraints", base, 1e-4, "takes no constraints"});
  cases.back().spec.with_constraints = true;
  cases.push_back({"loss", base, 1e-4, "takes no robust loss"});
  cases.back().spec.loss = RobustLoss{RobustLoss::Kind::kHuber, 1.0};
  cases.push_back({"zero tolerance", base, 0.0, "positive number of mm"});
  cases.push_back({"NaN tolerance", base, NAN, "positive number of mm"});
  cases.push_back({"rate channel", base, 1e-4, "a derivative of the motion"});
  cases.back().spec.targets.push_back({camber_gain, base.targets[0].target, 1.0});
  for (const Case& c : cases) {
    try {
      const SimultaneousMechanismProblem problem(mechanism, c.spec, c.tolerance);
      ADD_FAILURE() << c.label << ": accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos)
          << c.label << ": " << e.what();
    }
  }
}

}  // namespace
}  // namespace suspopt
