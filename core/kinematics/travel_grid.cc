#include "core/kinematics/travel_grid.h"

#include <cmath>

#include "core/common/error.h"
#include "core/common/input_limits.h"

namespace suspopt {

TravelGrid TravelGrid::FromRange(const TravelRange& range) {
  if (!std::isfinite(range.from) || !std::isfinite(range.to) || !std::isfinite(range.step)) {
    throw InputError("travel from, to and step must be finite numbers", "travel");
  }
  if (!(range.step > 0.0)) throw InputError("travel step must be positive", "travel.step");
  if (std::abs(range.from) > limits::kMaxTravelMm || std::abs(range.to) > limits::kMaxTravelMm) {
    throw InputError("travel from and to must lie within ±10000 mm", "travel");
  }
  if (!(range.from <= 0.0 && range.to >= 0.0 && range.from < range.to)) {
    throw InputError(
        "travel must run from a value ≤ 0 to a value ≥ 0 with from < to: the sweep "
        "starts at the design position dz = 0",
        "travel");
  }
  if ((range.to - range.from) / range.step > static_cast<double>(limits::kMaxSweepPositions)) {
    throw InputError("travel would have more than a million positions; use a larger step",
                     "travel.step");
  }
  // Positions closer than this to a grid point are that grid point (guards 80.0000000001).
  const double snap = 1e-9 * range.step;
  TravelGrid grid;
  const auto below = static_cast<long>(std::floor(-range.from / range.step + 1e-9));
  const auto above = static_cast<long>(std::floor(range.to / range.step + 1e-9));
  if (-range.from - static_cast<double>(below) * range.step > snap)
    grid.travel.push_back(range.from);
  for (long k = -below; k <= above; ++k) grid.travel.push_back(static_cast<double>(k) * range.step);
  if (range.to - static_cast<double>(above) * range.step > snap) grid.travel.push_back(range.to);
  for (std::size_t i = 0; i < grid.travel.size(); ++i) {
    if (grid.travel[i] == 0.0) grid.design_index = i;
  }
  return grid;
}

}  // namespace suspopt
