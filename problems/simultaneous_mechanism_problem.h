// The whole mechanism in the simultaneous formulation (docs/optimisation.md "The simultaneous
// formulation"): the chassis joints and the carrier's pose at every position are the unknowns,
// and the position equations are residuals beside the criteria. Where WholeMechanismProblem
// sweeps every design it evaluates (the nested formulation: few unknowns, a dense Jacobian),
// this one sweeps nothing: each residual reads one position's pose, so the Jacobian is sparse —
// a block per position and the joint columns — and the sparse solvers (ceres, ipopt) solve a
// problem of some 2 000 residuals and 1 300 unknowns in the time of a few nested evaluations.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/common/error.h"
#include "core/kinematics/constraint_equations.h"
#include "core/kinematics/mechanism.h"
#include "core/opt/problem.h"
#include "core/opt/solver.h"
#include "core/opt/sparsity_pattern.h"
#include "problems/whole_mechanism_problem.h"
#include "problems/whole_mechanism_solve.h"

namespace suspopt {

// Parameters: the nested problem's chassis-joint coordinates (WholeMechanismProblem's layout,
// bounds and start), then the 8 pose unknowns (X_G Y_G Z_G X_Gs Y_Gs X_Gd Y_Gd Z_Gd; Z_Gs is the
// travel) of every position of the travel grid but the design's, whose pose is the design pose
// whatever the joints. Residuals, position by position:
//   F_k(pose_i, joints) / constraint_tolerance_mm   (k = 1..8, the position equations in mm;
//                                                    none at the design position),
//   w_c (achieved_ci − target_ci) / tolerance_c     (every target c, as the nested problem's).
// A penalty formulation: at a solution the position equations hold to about
// constraint_tolerance_mm² times the criteria's pull, so the result is the nested optimum up to
// that (measured on the examples: docs/optimisation.md); its joints are then analysed by the
// Newton sweep like any design. The start: the spec's joints, and the poses of their sweep.
// Exact Jacobian: ∂F/∂pose (EvaluateConstraintEquations), ∂F/∂joints
// (ConstraintJointDerivatives) and the criteria's pose gradients (ChannelGradients).
// Evaluations are const and per thread (ThreadSafety::kConstant).
class SimultaneousMechanismProblem final : public Problem {
 public:
  // Throws InputError for what the nested problem refuses, for a spec with constraints or a
  // robust loss (this formulation has neither), for a target on a rate or first-order channel
  // (its value needs the pose's derivatives, which are not unknowns here), for a tolerance that
  // is not positive and finite, and when the start cannot assemble over the travel.
  // `start`: parameter_count() values (the joints, then the poses), to start elsewhere (a
  // previous stage's result); empty: the spec's joints and the poses of their sweep. Throws
  // InputError too for a start of another size or not finite.
  SimultaneousMechanismProblem(const Mechanism& mechanism, WholeMechanismSpec spec,
                               double constraint_tolerance_mm = 1e-4,
                               const Eigen::VectorXd& start = {});

  std::string name() const override { return "simultaneous:" + nested_.mechanism().name(); }
  int parameter_count() const override;
  Eigen::VectorXd start() const override { return start_; }
  int residual_count() const override { return pattern_.row_count; }
  // The dense form of SparseResiduals (for the solvers of dense derivatives).
  bool Residuals(const double* x, double* residuals, double* jacobian) const override;
  const SparsityPattern* residual_sparsity() const override { return &pattern_; }
  // False when the joints at x do not make a valid mechanism (coincident joints, a zero-length
  // link) or x is not finite.
  bool SparseResiduals(const double* x, double* residuals, double* values) const override;
  bool has_derivatives() const override { return true; }
  Eigen::VectorXd lower_bounds() const override;
  Eigen::VectorXd upper_bounds() const override;

  // The nested problem of the same mechanism and spec: its parameters are the first
  // nested().parameter_count() of this one's (Joints, DescriptionAt, the result's analysis).
  const WholeMechanismProblem& nested() const { return nested_; }
  // The largest |F_k| over the positions at x, in mm (how far the poses are from assembling the
  // joints' mechanism); infinity where SparseResiduals returns false.
  double MaxPositionError(const double* x) const;

 private:
  struct Evaluation;
  const Evaluation* Evaluate(const double* x) const;
  // The joints' start, then each position's pose but the design's, from a sweep of the start
  // (or `start` when given): start_, slot_, joint_columns_. Returns the design's position.
  std::size_t PlaceStart(const Mechanism& mechanism, const Eigen::VectorXd& start);
  // The Jacobian's pattern from slot_ and joint_columns_; `design` the design's position.
  void BuildPattern(const Mechanism& mechanism, std::size_t design);
  WholeMechanismProblem nested_;
  double tolerance_ = 1e-4;
  int top_mount_ = -1;
  std::vector<std::size_t> slot_;  // per position: its pose unknowns' first parameter, or 0
  std::vector<std::vector<int>> joint_columns_;  // per chassis joint: its parameters
  SparsityPattern pattern_;
  Eigen::VectorXd start_;
  std::uint64_t id_ = 0;
};

// A solve of the simultaneous formulation by continuation: one stage per tolerance, each from the
// last one's result, the position equations' weight growing tenfold per stage. One stage at the
// final weight crawls: the valley of assembled poses is then so narrow that Levenberg–Marquardt's
// steps stay tiny (measured on the paper's case with ceres: from the start at 1e-3 mm, 1 000
// iterations lowered the cost from 49 169 to 30 485, where the stages reach the nested optimum,
// 326.068, in 145).
struct SimultaneousSolveOptions {
  std::vector<double> tolerances_mm = {1.0, 0.1, 0.01, 1e-3, 1e-4};
  // Hide the sparsity from the solver (DenseView): the dense path, for comparisons.
  bool dense = false;
  SolveLimits limits = {};  // each stage's
};
// Stages named "position_tolerance_1e-04_mm" and so on; `joints` the last stage's (empty when a
// stage returned no usable parameters, which ends the solve). Throws what the problem's
// constructor throws (InputError).
WholeMechanismSolve SolveSimultaneous(const Mechanism& mechanism, const WholeMechanismSpec& spec,
                                      const Solver& solver,
                                      const SimultaneousSolveOptions& options = {});

}  // namespace suspopt
