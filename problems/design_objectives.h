// The objectives of a multi-objective study of the whole mechanism: one number per target
// criterion saying how far a design's curve lies from its target, for a Pareto front
// (docs/optimisation.md "Pareto fronts": each criterion's RMS deviation is an objective).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/error.h"
#include "core/kinematics/mechanism.h"
#include "core/opt/problem.h"
#include "core/opt/scalarised_solves.h"
#include "problems/whole_mechanism_problem.h"
#include "problems/whole_mechanism_solve.h"

namespace suspopt {

enum class DeviationMeasure {
  kRms,  // RMS over the positions of (achieved − target)/tolerance (the weighted RMS deviation)
  kMax,  // the largest |achieved − target| over the positions, in the criterion's unit
};
std::string_view ToString(DeviationMeasure measure);  // "rms", "max"

// The objective value of a design that cannot assemble at some position (or is no valid
// mechanism): larger than any a design that assembles can take (those are capped just below it),
// so that every design that assembles dominates it.
inline constexpr double kUnassembledObjective = kInfeasibleObjective;

// The multi-objective problem of the whole mechanism: one objective per target of `spec` (in
// order; their weights are ignored) over the parameters of the WholeMechanismProblem of `spec`
// (without its constraints or loss). Its scalarised solves are whole-mechanism solves
// (SolveWholeMechanism) towards weighted targets, and ε-constraint solves (RmsBoundedProblem) for
// the anchors. Const and sharing nothing mutable: ThreadSafety::kConstant.
class DesignObjectives final : public Problem, public ScalarisedSolves {
 public:
  // Throws InputError where WholeMechanismProblem does, and when `spec` has no target. Keeps its
  // own copy of the mechanism.
  DesignObjectives(const Mechanism& mechanism, WholeMechanismSpec spec, DeviationMeasure measure);

  std::string name() const override { return "objectives:" + mechanism().name(); }
  int parameter_count() const override { return problem_.parameter_count(); }
  int objective_count() const override { return static_cast<int>(problem_.targets().size()); }
  // Writes objective_count() values to `objectives`; returns false, and writes
  // kUnassembledObjective everywhere, for a design that cannot assemble over the travel.
  bool Objectives(const double* x, double* objectives) const override;
  // With one target, its objective is a scalar one (without derivatives).
  bool Objective(const double* x, double* value, double* gradient) const override;
  const ScalarisedSolves* scalarised_solves() const override { return this; }
  std::optional<Eigen::VectorXd> SolveScalarised(const Scalarisation& scalarisation,
                                                 const Eigen::VectorXd& start, const Solver& solver,
                                                 ScalarisedTally* tally) const override;
  // kMax objectives are in the criterion's unit, kRms ones in its tolerances.
  double objective_scale(int c) const override;

  const std::vector<CriterionTarget>& targets() const { return problem_.targets(); }
  DeviationMeasure measure() const { return measure_; }
  // The column names of the objectives: MEASURE_CRITERION ("rms_track").
  std::vector<std::string> names() const;

  // Finite bounds of the search: each envelope, and ±50 mm around the design's joint along an axis
  // where the envelope is unbounded (as RandomStarts).
  Eigen::VectorXd lower_bounds() const override { return lower_; }
  Eigen::VectorXd upper_bounds() const override { return upper_; }
  // The parameters of the design's own joints (the problem's start).
  Eigen::VectorXd start() const override { return problem_.start(); }

  // The chassis joints at parameters x, and the parameters of given joints (the inverse on the
  // parameters' own coordinates).
  std::vector<Vec3> Joints(const double* x) const { return problem_.Joints(x); }
  Eigen::VectorXd Parameters(const std::vector<Vec3>& joints) const;
  const WholeMechanismProblem& problem() const { return problem_; }
  const WholeMechanismSpec& spec() const { return problem_.spec(); }
  const Mechanism& mechanism() const { return problem_.mechanism(); }

 private:
  static WholeMechanismSpec Unconstrained(WholeMechanismSpec spec);
  // The design a solve towards `goal` from x0 reaches, when it returns one.
  std::optional<Eigen::VectorXd> SolveTowards(const Eigen::VectorXd& x0,
                                              std::vector<CriterionTarget> goal,
                                              const Solver& solver, ScalarisedTally* tally) const;
  std::optional<Eigen::VectorXd> EpsilonConstraint(const Scalarisation& scalarisation,
                                                   const Eigen::VectorXd& start,
                                                   const Solver& solver,
                                                   ScalarisedTally* tally) const;
  WholeMechanismProblem problem_;
  DeviationMeasure measure_;
  Eigen::VectorXd lower_, upper_;
};

}  // namespace suspopt
