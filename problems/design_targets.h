// What a whole-mechanism run aims at (docs/optimisation.md "Targets"): curves from a file, else
// the synthesis block's scaled curves, with gradient targets replacing their criteria's; and the
// criteria nobody targeted held at their initial curves, so that a request about one criterion
// does not buy itself with the others.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/common/error.h"
#include "core/io/csv_table.h"
#include "core/kinematics/criterion.h"
#include "core/kinematics/imposed_trajectory.h"
#include "core/kinematics/mechanism.h"
#include "problems/criterion_target.h"

namespace suspopt {

// Targets from the scale coefficients, as in the paper: q × the initial variation.
std::vector<CriterionTarget> TargetsFromScale(const Mechanism& mechanism,
                                              const ScaleCoefficients& q,
                                              const NewtonOptions& newton = {});

// Targets that hold each of `criteria` at its initial curve (q = 1).
std::vector<CriterionTarget> HeldTargets(const Mechanism& mechanism,
                                         const std::vector<Criterion>& criteria,
                                         const NewtonOptions& newton = {});

// Targets from a synthesis block: the paper's four and every steering criterion it scales
// (caster, kpi, scrub_radius; they need a steering axis, else InputError).
std::vector<CriterionTarget> TargetsFromSynthesis(const Mechanism& mechanism,
                                                  const SynthesisDescription& synthesis,
                                                  const NewtonOptions& newton = {});

// Targets from curves with `analyze --out` columns (measured, or another mechanism's): a
// travel_mm column equal to the mechanism's travel grid (to 1e-6 mm) and the channel column of
// every criterion to fit (the paper's four, caster_deg, kpi_deg, scrub_radius_mm: every one
// present is a target; the steering ones as absolute values). Throws InputError (`FILE:LINE:
// COLUMN: what` where a row is at fault) for a missing travel_mm, no criterion column, a row count
// or travel that does not match the grid, a non-finite value in a column used, or a criterion the
// mechanism has no channel for.
std::vector<CriterionTarget> TargetsFromCurves(const Mechanism& mechanism, const CsvTable& curves);

// Targets from gradients: for each (criterion, rate), the variation rate × s at every travel s of
// the grid (s = 0 at design), i.e. a constant rate of change over the travel: camber gain
// {camber, −0.02} in deg per mm, bump steer {toe, 0}. Throws InputError when the mechanism has no
// channel for a criterion.
std::vector<CriterionTarget> TargetsFromGradients(
    const Mechanism& mechanism, const std::vector<std::pair<Criterion, double>>& rates);

// `targets` with each criterion of `replacements` replaced by its target there (or added when
// `targets` has none).
std::vector<CriterionTarget> ReplaceTargets(std::vector<CriterionTarget> targets,
                                            const std::vector<CriterionTarget>& replacements);

struct TargetRequest {
  std::string curves_csv;  // a CSV of curves with `analyze --out` columns; empty: none
  std::vector<std::pair<Criterion, double>> gradients = {};  // (criterion, rate per mm of travel)
  std::vector<std::string> free = {};  // criteria not to hold at their initial curves
  // Hold the judged criteria nobody targets at their initial curves; an identification, whose
  // curves are all it knows, holds none.
  bool hold_untargeted = true;
};

struct DesignTargets {
  std::vector<CriterionTarget> targets;  // in the criteria's order (core/kinematics/criterion.h)
  std::vector<std::string> held;         // the criteria among them held at their initial curves
  std::string source;                    // for people: the file, the synthesis block, gradients
  bool IsHeld(std::string_view criterion) const;
};

// The targets of a run on `mechanism` (read from `mechanism_path`, for messages): the curves of
// request.curves_csv, or else the synthesis block's scaled curves, each gradient replacing its
// criterion's target; then every criterion of the paper's four and of the synthesis block that
// none of these targets, and that request.free does not release, held at its initial curve
// (unless request.hold_untargeted is false).
// Throws InputError when there is nothing to target (no file, no synthesis block, no gradient)
// and where TargetsFromCurves, TargetsFromSynthesis and TargetsFromGradients do; SpecError
// "TargetRequest::free: ..." for a name in request.free that is not a criterion, or not one that
// would be held.
DesignTargets MakeDesignTargets(const Mechanism& mechanism, const TargetRequest& request,
                                const std::string& mechanism_path);

}  // namespace suspopt
