// The imposed trajectory of the wheel carrier (paper, eq. 7; docs/synthesis.md, steps 3–4).
#pragma once

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/common/error.h"
#include "core/kinematics/carrier_pose.h"
#include "core/kinematics/kinematic_functions.h"
#include "core/kinematics/mechanism.h"
#include "core/kinematics/newton_sweep.h"

namespace suspopt {

// Sub-unitary scale coefficients of eq. 7: q_E (track), q_L (wheelbase), q_gamma (camber),
// q_delta (toe). 1 keeps the initial variation, 0 asks for none.
struct ScaleCoefficients {
  double track = 1.0;
  double wheelbase = 1.0;
  double camber = 1.0;
  double toe = 1.0;
  // A steering criterion (core/kinematics/criterion.h SteeringCriteria) and its q; empty: the
  // rotation about the spin axis follows the initial design. The per-joint synthesis imposes caster
  // only: that rotation turns the kingpin in side view, while kpi and the scrub radius follow the
  // camber.
  std::string steering;
  double q_steering = 1.0;

  // q of criterion `criterion` (core/kinematics/criterion.h); throws std::out_of_range otherwise.
  double Of(std::string_view criterion) const;
};

// What the per-joint synthesis imposes of a synthesis block: the paper's four coefficients and
// caster's where the block scales it. A criterion it cannot impose (kpi and scrub_radius follow
// the camber and the ball joints; any other) is an InputError keyed synthesis.scale.NAME naming
// `mechanism` when `refuse_others`, and left out otherwise.
ScaleCoefficients ScaleCoefficientsOf(const SynthesisDescription& synthesis,
                                      const std::string& mechanism, bool refuse_others);

// Targets and carrier poses at every travel position of the initial analysis.
struct ImposedTrajectory {
  std::vector<double> travel;
  std::vector<double> dE;       // dE^f = q_E · dE^i
  std::vector<double> dL;       // dL^f = q_L · dL^i
  std::vector<double> d_delta;  // dδ^f = q_δ · dδ^i, radians
  std::vector<double> d_gamma;  // dγ^f = q_γ · dγ^i, radians
  std::vector<CarrierPose> poses;
  // The steering criterion's target variation from design (its channel's unit), when one is given.
  std::vector<double> steering;
  std::string steering_criterion;  // its name, empty when none
  // The paper's four criteria's target curves as their channels read them
  // (core/kinematics/criterion.h: the conventional toe, camber, track and wheelbase), evaluated on
  // `poses`.
  std::vector<std::pair<std::string_view, std::vector<double>>> criterion_targets;

  std::size_t size() const { return travel.size(); }
  // The target curve of criterion `criterion` (a paper criterion, or the steering one) in its
  // channel's unit and sign (mm or degrees); throws std::out_of_range for any other name.
  std::vector<double> Target(std::string_view criterion) const;
};

// Builds the imposed poses in closed form, position by position: the spin axis direction from the
// imposed δ and γ (eq. 1) and the rigid distance |G_d G_s|; G_s from the imposed X_K, Y_K (eq. 3)
// and Z_Gs (the travel); the remaining rotation about the spin axis, which the four criteria leave
// free (the paper's "sixth motion"), from the initial mechanism at the same travel (the smallest
// rotation that turns the initial axis into the imposed one) — or, with a steering criterion in
// `q`, the rotation that gives its imposed value (Newton on the angle, exact derivative). `initial`
// must be a complete sweep and `curves` its kinematic functions. With all q = 1 the poses are the
// initial ones. Throws InputError when the steering criterion needs two outer ball joints that
// the mechanism lacks, or no rotation gives its target.
ImposedTrajectory ImposeTrajectory(const Mechanism& mechanism, const SweepData& initial,
                                   const KinematicCurves& curves, const ScaleCoefficients& q);

// Positions of carrier point `carrier_point` on each pose (eq. 5 with the frame of eq. 6),
// one column per pose.
Eigen::Matrix3Xd CarrierPointTrajectory(const Mechanism& mechanism,
                                        const std::vector<CarrierPose>& poses, int carrier_point);

}  // namespace suspopt
