// Body roll as an axle's input: the two wheel travels that roll the body by given angles at the
// design heave, both wheels on a flat road (docs/axles.md "Sweeps").
#pragma once

#include "core/common/error.h"
#include "core/kinematics/axle_mechanism.h"
#include "core/kinematics/axle_sweep.h"
#include "core/kinematics/mechanism_description.h"
#include "core/kinematics/newton_sweep.h"

namespace suspopt {

// The path of kind "roll_deg" whose position k rolls the body by degrees.travel[k] (roll_deg,
// + = the body's left side rises) with the road's height at the centre plane at design (heave_mm
// 0), the rack at 0. Each position's travels solve those two equations by Newton on the travels
// from the previous position's (each step solves both corners, SolvePosition, and reads the exact
// derivatives of the contact points), to 1e-12 deg and 1e-9 mm. Throws InputError (key "sweep")
// for an angle range beyond ±45° or TravelGrid's errors, and when a corner cannot assemble at a
// position or Newton on the travels does not converge: the message gives the angle.
AxlePath RollPath(const AxleMechanism& axle, const TravelRange& degrees,
                  const NewtonOptions& options = {});

}  // namespace suspopt
