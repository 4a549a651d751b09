// The paper's multi-criteria synthesis of a whole mechanism (docs/synthesis.md, steps 1–6).
#pragma once

#include <array>
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/common/error.h"
#include "core/kinematics/imposed_trajectory.h"
#include "core/kinematics/kinematic_functions.h"
#include "core/kinematics/mechanism.h"
#include "core/kinematics/newton_sweep.h"
#include "core/opt/solver.h"

namespace suspopt {

struct SynthesisOptions {
  // Freeze the revolute axis of RS/RR joints and numerically undetermined directions at the initial
  // joint (the minimum-norm correction). false: the unguarded solve.
  bool guarded = true;
  double rcond = 1e-9;
  // Guarded: the largest correction of a joint along any free direction, mm.
  double max_move_mm = 200.0;
  // Scale coefficients replacing the file's synthesis.scale.
  std::optional<ScaleCoefficients> scale;
  // Start every fit this far from the initial joint, along (1, −1, 1)/√3 (recovery studies).
  double start_offset_mm = 0.0;
  NewtonOptions newton;
  // Each fit's solve limits (an evaluation budget per fit).
  SolveLimits limits;
};

// The scale coefficients of `mechanism`'s synthesis block with the paper's four replaced by
// `paper` = (track, wheelbase, camber, toe), as `synthesize --scale` gives them: the block's caster
// criterion, if any, stays.
ScaleCoefficients WithPaperScales(const Mechanism& mechanism, const std::array<double, 4>& paper);

// Per criterion, over the travel: max |·| of the initial, imposed and achieved variation and the
// RMS and max |achieved − imposed|.
struct CriterionOutcome {
  std::string name;  // track, wheelbase, toe, camber
  std::string unit;  // mm or deg
  double initial_max = 0.0;
  double imposed_max = 0.0;
  double achieved_max = 0.0;
  double rms_deviation = 0.0;
  double max_deviation = 0.0;
};

struct JointOutcome {
  std::string id;
  Vec3 initial = Vec3::Zero();
  Vec3 result = Vec3::Zero();
  double moved_mm = 0.0;
  bool inside_envelope = true;
  double envelope_violation_mm = 0.0;
  bool envelope_enforced = false;  // the solver kept the joint inside as a constraint
};

struct FitOutcome {
  std::string joint;
  Vec3 singular_values = Vec3::Zero();  // of the linearised system of eq. 11
  int frozen_directions = 0;
  std::vector<Vec3> frozen;  // the frozen directions (unit): the joint is not determined along them
  std::optional<Vec3> revolute_axis;
  bool at_move_limit = false;    // the guard's bound on the correction is active
  double rms_residual_mm = 0.0;  // RMS of |M − c| − l at the solution
  SolverSummary summary;
};

struct SynthesisResult {
  std::string mechanism;
  std::string mechanism_file;  // the mechanism synthesized from, as a file (MechanismFileText)
  std::string solver;
  nlohmann::json solver_options;
  ScaleCoefficients scale;
  bool guarded = true;
  // "converged"; "fit_failed" (a solver did not converge); "achieved_incomplete" (the synthesized
  // mechanism cannot assemble over the whole travel); "invalid_result" (it is not a valid
  // mechanism).
  std::string status = "converged";
  std::string message;
  MechanismDescription synthesized;
  std::vector<CriterionOutcome> criteria;  // one per criterion of PaperCriteria(), in its order
  std::vector<JointOutcome> joints;
  std::vector<FitOutcome> fits;
  KinematicCurves initial;
  ImposedTrajectory imposed;
  KinematicCurves achieved;
  double wall_time_s = 0.0;

  bool ok() const { return status == "converged"; }
};

// Analyses `mechanism`, imposes its scaled variations, fits every chassis joint with `solver`
// (envelopes as constraints when the solver handles them) and analyses the result. Throws
// InputError when there are no scale coefficients (no synthesis block and no options.scale) or the
// initial mechanism cannot assemble over its travel. Failures of the fits or of the result are
// recorded in `status`, not thrown.
SynthesisResult Synthesize(const Mechanism& mechanism, const Solver& solver,
                           const SynthesisOptions& options);

// The report of `synthesize --report` (docs/cli.md "synthesize").
nlohmann::json ToJson(const SynthesisResult& result);

// A readable summary: criteria table, joints table, fit conditioning.
void WriteSynthesisTable(const SynthesisResult& result, std::ostream& out);

}  // namespace suspopt
