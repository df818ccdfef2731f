#pragma once
// Small statistics shared by core's summaries of several trials.

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

namespace puttkin {

/// The median of `values`: the middle one, or the mean of the middle two for an even count;
/// NaN when empty.
inline double median(std::vector<double> values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const std::size_t middle = values.size() / 2;
  return values.size() % 2 == 1 ? values[middle] : 0.5 * (values[middle - 1] + values[middle]);
}

}  // namespace puttkin
