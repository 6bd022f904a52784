// Morton order (morton.h): quantise each coordinate to 21 bits of the bounding box, interleave.
#include "symremesh/core/morton.h"

#include <algorithm>
#include <cstdint>
#include <utility>

namespace symremesh {
namespace {

// The 21 low bits of x spread to every third bit.
std::uint64_t spreadBits(std::uint64_t x) {
  x &= 0x1fffff;
  x = (x | x << 32) & 0x1f00000000ffffULL;
  x = (x | x << 16) & 0x1f0000ff0000ffULL;
  x = (x | x << 8) & 0x100f00f00f00f00fULL;
  x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
  x = (x | x << 2) & 0x1249249249249249ULL;
  return x;
}

}  // namespace

std::vector<std::uint64_t> mortonCodes(const std::vector<Vec3>& points) {
  BoundingBox box;
  bool first = true;
  for (const Vec3& p : points) {
    if (!p.allFinite()) continue;
    if (first) box.min = box.max = p, first = false;
    box.min = box.min.cwiseMin(p);
    box.max = box.max.cwiseMax(p);
  }
  const Vec3 extent = box.extent();
  std::vector<std::uint64_t> codes(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::uint64_t code = 0;
    for (int a = 0; a < 3; ++a) {
      const double u = extent[a] > 0.0 ? (points[i][a] - box.min[a]) / extent[a] : 0.0;
      const double scaled = u >= 0.0 ? std::min(u, 1.0) * 2097151.0 : 0.0;  // NaN -> 0
      code |= spreadBits(static_cast<std::uint64_t>(scaled)) << a;
    }
    codes[i] = code;
  }
  return codes;
}

std::vector<int> mortonOrder(const std::vector<Vec3>& points) {
  const std::vector<std::uint64_t> codes = mortonCodes(points);
  std::vector<std::pair<std::uint64_t, int>> keyed(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) keyed[i] = {codes[i], static_cast<int>(i)};
  std::sort(keyed.begin(), keyed.end());
  std::vector<int> order(points.size());
  for (std::size_t i = 0; i < keyed.size(); ++i) order[i] = keyed[i].second;
  return order;
}

}  // namespace symremesh
