// Parsing of the --travel FROM:TO:STEP option.
#pragma once

#include <string>

#include "core/mechanism_description.h"

namespace suspopt::cli {

// Parses "FROM:TO:STEP" (mm). Throws InputError with the expected form when it does not parse.
TravelRange ParseTravelOption(const std::string& text);

}  // namespace suspopt::cli
