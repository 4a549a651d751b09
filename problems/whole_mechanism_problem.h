// The whole mechanism as one least-squares problem (docs/optimisation.md):
// every chassis joint at once, residuals the weighted deviations of the criteria from their
// targets at every position, exact derivatives through the pose sensitivities.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/common/error.h"
#include "core/kinematics/criterion.h"
#include "core/kinematics/imposed_trajectory.h"
#include "core/kinematics/mechanism.h"
#include "core/kinematics/newton_sweep.h"
#include "core/opt/problem.h"
#include "core/opt/solver.h"
#include "problems/criterion_target.h"
#include "problems/robust_loss.h"

namespace suspopt {

struct WholeMechanismSpec {
  std::vector<CriterionTarget> targets;
  // Where every chassis joint starts (one per Mechanism::chassis_joints()); empty: the design's.
  std::vector<Vec3> start;
  bool bounded = true;  // the envelopes as parameter bounds
  // Applied to every weighted residual (in units of the criterion's tolerance); none by default.
  RobustLoss loss;
  // Constraints, for the solvers that take them (with_constraints; Ipopt and SLSQP): the two
  // chassis joints of an R pair (RS, RR) at least min_joint_distance_mm apart (0: none), and
  // every link length — the design distance from a carrier point to its chassis joint — within
  // [min_link_length_mm, max_link_length_mm].
  bool with_constraints = false;
  double min_joint_distance_mm = 50.0;
  double min_link_length_mm = 0.0;
  double max_link_length_mm = std::numeric_limits<double>::infinity();
  // ε-constraints: |variation from design| ≤ ε at every position, for each criterion listed.
  std::vector<std::pair<Criterion, double>> max_variation = {};
  NewtonOptions newton = {};
};

// Parameters: the chassis joints' coordinates, without the one a joint of an R pair (RS, RR) can
// slide along its revolute axis without changing anything: for those the coordinate most aligned
// with the initial axis stays at its initial value. (A strut's top mount keeps all three: the
// strut axis is fixed in the carrier, so the mount's place along it changes the motion.) Residuals,
// for each target c and position i:
//   w_c (achieved_ci − target_ci) / tolerance_c.
// A design that is not a valid mechanism or cannot assemble at some position is outside the
// domain: Residuals returns false (nothing throws, nothing turns NaN). The Jacobian is exact: the
// criteria's gradients with respect to the pose (forward mode) times the pose sensitivities
// (PoseSensitivities, the implicit function theorem with lengths defined at design).
class WholeMechanismProblem final : public Problem {
 public:
  // Throws InputError when a target's curve does not match the travel grid, or a start lies
  // outside its envelope with bounds on. Keeps its own copy of the mechanism.
  WholeMechanismProblem(const Mechanism& mechanism, WholeMechanismSpec spec);

  std::string name() const override { return "whole:" + mechanism_.name(); }
  int parameter_count() const override { return static_cast<int>(layout_.size()); }
  Eigen::VectorXd start() const override;
  int residual_count() const override { return residual_count_; }
  bool Residuals(const double* x, double* residuals, double* jacobian) const override;
  bool has_derivatives() const override { return true; }
  Eigen::VectorXd lower_bounds() const override;
  Eigen::VectorXd upper_bounds() const override;
  // With spec.with_constraints: one row per R pair (the joints' distance, ≥ the minimum), one per
  // distance row of the mechanism (its link length, within the limits), then one per position
  // for each bounded criterion (its variation, within ±ε); exact gradients. Constraints returns
  // false where Residuals does.
  int constraint_count() const override;
  Eigen::VectorXd constraint_lower() const override { return ConstraintBounds(false); }
  Eigen::VectorXd constraint_upper() const override { return ConstraintBounds(true); }
  bool Constraints(const double* x, double* values, double* jacobian) const override;

  // The chassis joints at parameters x, and the description of the mechanism they make (the
  // envelopes as explicit boxes, WithChassisJoints).
  std::vector<Vec3> Joints(const double* x) const;
  MechanismDescription DescriptionAt(const double* x) const;
  std::size_t positions() const { return grid_size_; }
  const std::vector<CriterionTarget>& targets() const { return spec_.targets; }
  const Mechanism& mechanism() const { return mechanism_; }
  const WholeMechanismSpec& spec() const { return spec_; }
  // What parameter k is: coordinate `axis` (0, 1, 2: x, y, z) of chassis joint `joint`.
  struct Coordinate {
    int joint;
    int axis;
  };
  const std::vector<Coordinate>& coordinates() const { return layout_; }

 private:
  Eigen::VectorXd ConstraintBounds(bool upper) const;
  using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  // This thread's evaluation at x (the design moved there, swept, its curves): held from the last
  // call at the same x, else computed; nullptr outside the domain.
  struct Evaluation;
  const Evaluation* Evaluate(const double* x) const;
  // ∂curve/∂x of `targets`' curves (unscaled), rows c · positions + i.
  void CurveJacobian(const Mechanism& m, const SweepData& sweep,
                     const std::vector<CriterionTarget>& targets,
                     Eigen::Ref<RowMajorMatrix> jacobian) const;
  Mechanism mechanism_;
  WholeMechanismSpec spec_;
  std::vector<Coordinate> layout_;
  // A constraint row: the distance between two chassis joints, or between a chassis joint and a
  // carrier point at design (second = -1, `point` the carrier point).
  struct DistanceRow {
    int first = 0;
    int second = -1;
    Vec3 point = Vec3::Zero();
    double lower = 0.0;
    double upper = 0.0;
  };
  std::vector<DistanceRow> rows_;
  std::vector<CriterionTarget> variation_targets_;  // the ε-constrained criteria
  std::size_t grid_size_ = 0;
  int residual_count_ = 0;
  // Tells this problem's evaluations apart in the per-thread cache of the last solved design
  // (Residuals); a copy, being the same problem, shares it.
  std::uint64_t id_ = 0;
};

// The chassis joint of a strut's top mount (an index into Mechanism::chassis_joints()), or -1: a
// point of the steering axis, on which the steering criteria depend directly.
int TopMountJoint(const Mechanism& mechanism);

// The channel each target reads, in order.
std::vector<const Channel*> TargetChannels(const std::vector<CriterionTarget>& targets);

// ∂(design value)/∂(top mount) of each target's channel (targets × 3: X Y Z of the mount), which a
// from-design criterion subtracts from its value at every position; zero rows for the other
// targets. Requires a strut (TopMountJoint ≥ 0).
Eigen::Matrix<double, Eigen::Dynamic, 3> TopMountAtDesign(
    const Mechanism& mechanism, const std::vector<CriterionTarget>& targets);

// A number no other problem of this process has: what a problem's per-thread evaluation cache
// is keyed by (a copy, being the same problem, shares it).
std::uint64_t NewProblemId();

}  // namespace suspopt
