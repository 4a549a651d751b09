// The upper median of a sample: the value at index size/2 once sorted (the larger of the two middle
// values of an even count), so that it is one of the values; 1 for an empty sample, the neutral
// ratio where the callers summarise ratios.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace suspopt::bench {

inline double UpperMedian(std::vector<double> values) {
  if (values.empty()) return 1.0;
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

}  // namespace suspopt::bench
