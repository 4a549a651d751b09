// The objectives of a multi-objective study of the whole mechanism: one number per target
// criterion saying how far a design's curve lies from its target, for a Pareto front
// (docs/optimisation.md "Pareto fronts": each criterion's RMS deviation is an objective).
#pragma once

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "core/kinematics/mechanism.h"
#include "problems/whole_mechanism_problem.h"

namespace suspopt {

enum class DeviationMeasure {
  kRms,  // RMS over the positions of (achieved − target)/tolerance (the weighted RMS deviation)
  kMax,  // the largest |achieved − target| over the positions, in the criterion's unit
};
std::string_view ToString(DeviationMeasure measure);  // "rms", "max"

// The objective value of a design that cannot assemble at some position (or is no valid
// mechanism): larger than any a design that assembles can take (those are capped just below it),
// so that every design that assembles dominates it, and finite, so that crowding distances and
// hypervolumes stay numbers.
inline constexpr double kUnassembledObjective = 1e12;

// The objectives of `spec`'s targets (one objective per target, in order; their weights are
// ignored) over the parameters of the WholeMechanismProblem of `spec` (without its constraints or
// loss). Evaluate is const and touches no shared state: it may run on several threads at once.
// `mechanism` must outlive the object.
class DesignObjectives {
 public:
  // Throws InputError where WholeMechanismProblem does, and when `spec` has no target.
  DesignObjectives(const Mechanism& mechanism, WholeMechanismSpec spec, DeviationMeasure measure);

  int parameter_count() const { return problem_.parameter_count(); }
  int objective_count() const { return static_cast<int>(problem_.targets().size()); }
  const std::vector<CriterionTarget>& targets() const { return problem_.targets(); }
  DeviationMeasure measure() const { return measure_; }
  // The column names of the objectives: MEASURE_CRITERION ("rms_track").
  std::vector<std::string> names() const;

  // Finite bounds of the search: each envelope, and ±50 mm around the design's joint along an axis
  // where the envelope is unbounded (as RandomStarts).
  const Eigen::VectorXd& lower_bounds() const { return lower_; }
  const Eigen::VectorXd& upper_bounds() const { return upper_; }
  // The parameters of the design's own joints (the problem's start).
  Eigen::VectorXd start() const { return problem_.start(); }

  // Writes objective_count() values to `objectives`; returns false, and writes
  // kUnassembledObjective everywhere, for a design that cannot assemble over the travel.
  bool Evaluate(const double* x, double* objectives) const;

  // The chassis joints at parameters x, and the parameters of given joints (the inverse on the
  // parameters' own coordinates).
  std::vector<Vec3> Joints(const double* x) const { return problem_.Joints(x); }
  Eigen::VectorXd Parameters(const std::vector<Vec3>& joints) const;
  const WholeMechanismProblem& problem() const { return problem_; }
  const WholeMechanismSpec& spec() const { return spec_; }
  const Mechanism& mechanism() const { return mechanism_; }

 private:
  static WholeMechanismSpec Unconstrained(WholeMechanismSpec spec);
  const Mechanism& mechanism_;
  WholeMechanismSpec spec_;
  WholeMechanismProblem problem_;
  DeviationMeasure measure_;
  Eigen::VectorXd lower_, upper_;
};

}  // namespace suspopt
