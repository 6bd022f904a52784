// Small helpers every benchmark uses: medians, maxima and printf-style cells.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace symremesh::bench {

// The median (mean of the two middle values for an even count); 0 for none.
inline double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// The geometric mean of positive values (those <= 0 count as 1e-300); 0 for none.
inline double geometricMean(const std::vector<double>& values) {
  if (values.empty()) return 0.0;
  double log = 0.0;
  for (double x : values) log += std::log(std::max(x, 1e-300));
  return std::exp(log / static_cast<double>(values.size()));
}

inline double maxOf(const std::vector<double>& values) {
  return values.empty() ? 0.0 : *std::max_element(values.begin(), values.end());
}

// One value through a printf format, e.g. format("%.2f", 1.234) == "1.23".
inline std::string format(const char* fmt, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, fmt, value);
  return buffer;
}

}  // namespace symremesh::bench
