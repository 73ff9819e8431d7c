// The q-quantile (0..1, nearest rank below) of a benchmark's timings; 0 for none.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace ballcloth::bench {

inline double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

}  // namespace ballcloth::bench
