// Parsing of the --travel FROM:TO:STEP option.
#pragma once

#include <string>

#include "core/kinematics/mechanism_description.h"

namespace suspopt::cli {

// Parses "FROM:TO:STEP" (mm) into a range that TravelGrid accepts: finite numbers, from ≤ 0 ≤ to,
// from < to, step > 0, within ±10000 mm and at most a million positions. Throws UsageError
// ("'TEXT': expected FROM:TO:STEP in mm ...", or what is wrong with it).
TravelRange ParseTravelOption(const std::string& text);

}  // namespace suspopt::cli
