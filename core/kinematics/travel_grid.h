// The wheel-travel positions of a sweep.
#pragma once

#include <cstddef>
#include <vector>

#include "core/common/error.h"
#include "core/kinematics/mechanism_description.h"

namespace suspopt {

// Travel values dz in ascending order, mm; they always include the design position dz = 0, from
// which the sweep starts. Positions lie on multiples of `step` from 0; `from` and `to` are added
// when they are not multiples.
struct TravelGrid {
  std::vector<double> travel;
  std::size_t design_index = 0;

  std::size_t size() const { return travel.size(); }

  // Throws InputError (key "travel") when the range is not finite, the step is not positive, the
  // range does not contain 0 or it would hold more than a million positions.
  static TravelGrid FromRange(const TravelRange& range);
};

}  // namespace suspopt
