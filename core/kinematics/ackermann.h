// The Ackermann percentage of a symmetric steered axle, from one wheel's steer angles.
#pragma once

#include "core/kinematics/channel.h"
#include "core/kinematics/mechanism.h"

namespace suspopt {

// 100 (δ_i − δ_o)/(δ_i − δ_o,ideal) with δ_i ≥ δ_o the inner and outer road-wheel angles
// (magnitudes, deg) of one turn and cot δ_o,ideal = cot δ_i + track/wheelbase: 100 is Ackermann
// (all wheels about one centre on the rear axle line), 0 parallel steer, < 0 anti-Ackermann.
// NaN when the two angles turn opposite ways or the inner is within 0.01° of straight ahead.
double AckermannPercent(double steer_a_deg, double steer_b_deg, double track_mm,
                        double wheelbase_mm);

// Appends the column ackermann_pct to `rows` (a table with rack and steer_deg, from a rack sweep
// or a grid). At rack s the other wheel of the symmetric axle is this one's mirror image at rack
// −s, so it steers by −steer(−s); both angles are taken from straight ahead at the row's travel
// (rack 0), which removes the bump steer. `all` holds the rows at −s and 0 (a sweep of the range
// mirrored about 0); a row without them gets NaN. Requires vehicle.track.
void AddAckermannColumn(const Mechanism& mechanism, const ChannelTable& all, ChannelTable& rows);

}  // namespace suspopt
