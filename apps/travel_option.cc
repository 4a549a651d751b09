#include "apps/travel_option.h"

#include <charconv>
#include <cmath>

#include "core/common/error.h"
#include "core/common/names.h"
#include "core/kinematics/travel_grid.h"

namespace suspopt::cli {

TravelRange ParseTravelOption(const std::string& text) {
  double values[3];
  const char* p = text.data();
  const char* end = text.data() + text.size();
  for (int k = 0; k < 3; ++k) {
    const auto [next, error] = std::from_chars(p, end, values[k]);
    const bool separator_ok = k < 2 ? (next != end && *next == ':') : next == end;
    if (error != std::errc() || !separator_ok || !std::isfinite(values[k])) {
      throw UsageError(Quoted(text) +
                       ": expected FROM:TO:STEP in mm with finite numbers, e.g. -80:80:1");
    }
    p = next + 1;
  }
  const TravelRange range{values[0], values[1], values[2]};
  try {
    TravelGrid::FromRange(range);
  } catch (const InputError& e) {
    throw UsageError(Quoted(text) + ": " + e.what());
  }
  return range;
}

}  // namespace suspopt::cli
