// A criterion's target curve over a mechanism's travel grid, and how far a mechanism's curves
// are from their targets: what the whole-mechanism problem, the Pareto objectives and the reports
// compare.
#pragma once

#include <vector>

#include "core/common/error.h"
#include "core/kinematics/criterion.h"
#include "core/kinematics/mechanism.h"
#include "core/kinematics/newton_sweep.h"

namespace suspopt {

// One criterion's target: its curve over the mechanism's travel grid (the criterion's channel,
// as a variation from design for a from_design criterion) and its weight.
struct CriterionTarget {
  Criterion criterion;
  std::vector<double> target;
  double weight = 1.0;
  // The target is the channel's value itself rather than its variation from design (for a
  // from_design criterion; curves from a file, where the value at design is as uncertain as any).
  bool absolute = false;
};

// The curves the targets compare over the solved part of `sweep`, a sweep of `mechanism` (one per
// target, in order: the criterion's variation from the sweep's design position, or its value for
// an absolute target). Value channels need only the poses; rate and first-order channels need a
// sweep with velocities (else std::logic_error, as ComputeChannelTable).
std::vector<std::vector<double>> CriterionCurvesOf(const Mechanism& mechanism,
                                                   const SweepData& sweep,
                                                   const std::vector<CriterionTarget>& targets);

// The curves the targets compare, of `mechanism` over its travel grid (one per target, in order:
// the criterion's variation from design, or its value for an absolute target). Throws InputError
// when the mechanism cannot assemble over its travel.
std::vector<std::vector<double>> CriterionCurves(const Mechanism& mechanism,
                                                 const std::vector<CriterionTarget>& targets,
                                                 const NewtonOptions& newton = {});

// Per target: the RMS over the positions of (achieved − target)/tolerance, and the largest
// |achieved − target| in the criterion's unit; the RMS over all targets.
struct WeightedDeviation {
  std::vector<double> per_criterion;
  std::vector<double> max_abs;  // mm or deg
  double total = 0.0;
};
// Of `mechanism` against `targets` (the travel grids must match); throws InputError when the
// mechanism cannot assemble over its travel.
WeightedDeviation WeightedRmsDeviation(const Mechanism& mechanism,
                                       const std::vector<CriterionTarget>& targets,
                                       const NewtonOptions& newton = {});

}  // namespace suspopt
