// What a whole-mechanism run aims at (docs/optimisation.md "Targets"): curves from a file, else
// the synthesis block's scaled curves, with gradient targets replacing their criteria's; and the
// criteria nobody targeted held at their initial curves, so that a request about one criterion
// does not buy itself with the others.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/kinematics/criterion.h"
#include "core/kinematics/mechanism.h"
#include "problems/whole_mechanism_problem.h"

namespace suspopt {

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
// and where TargetsFromCurves, TargetsFromSynthesis and TargetsFromGradients do; UsageError for a
// name in request.free that is not a criterion, or not one that would be held.
DesignTargets MakeDesignTargets(const Mechanism& mechanism, const TargetRequest& request,
                                const std::string& mechanism_path);

}  // namespace suspopt
