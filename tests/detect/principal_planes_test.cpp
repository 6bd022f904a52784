#include "symremesh/detect/principal_planes.h"

#include "symremesh/core/errors.h"
#include "symremesh/detect/symmetry_transform.h"

#include <gtest/gtest.h>

#include <cmath>

namespace symremesh {
namespace {

// A synthetic transform: Gaussian bumps in (direction, offset) around given planes.
std::vector<float> synthetic(const std::vector<Vec3>& dirs, int offsets,
                             const std::vector<std::pair<Vec3, int>>& peaks,
                             const std::vector<double>& heights) {
  std::vector<float> v(dirs.size() * offsets, 0.0f);
  for (std::size_t d = 0; d < dirs.size(); ++d) {
    for (int m = 0; m < offsets; ++m) {
      double value = 0.05;
      for (std::size_t p = 0; p < peaks.size(); ++p) {
        const double c = dirs[d].dot(peaks[p].first);
        const int mm = c >= 0 ? m : offsets - 1 - m;  // the same plane seen from -n
        const double angle = std::acos(std::min(1.0, std::abs(c)));
        const double off = mm - peaks[p].second;
        value = std::max(value, heights[p] * std::exp(-angle * angle / 0.02 - off * off / 8.0));
      }
      v[d * offsets + m] = static_cast<float>(value);
    }
  }
  return v;
}

TEST(PrincipalPlanes, FindsSeparatedPeaksBestFirst) {
  const std::vector<Vec3> dirs = hemisphereDirections(800);
  const int offsets = 63;
  const Vec3 a = Vec3(0.2, 0.1, 1.0).normalized(), b = Vec3(1.0, 0.3, 0.4).normalized();
  const auto v = synthetic(dirs, offsets, {{a, 31}, {b, 20}}, {0.9, 0.6});
  const auto maxima = findPrincipalPlanes(dirs, v, offsets, hemisphereSpacing(800), {});
  ASSERT_GE(maxima.size(), 2u);
  EXPECT_GT(std::abs(dirs[maxima[0].direction].dot(a)), std::cos(0.1));
  EXPECT_NEAR(maxima[0].offset, 31, 1);
  EXPECT_GT(std::abs(dirs[maxima[1].direction].dot(b)), std::cos(0.1));
  EXPECT_NEAR(maxima[1].offset, 20, 1);
  EXPECT_GE(maxima[0].value, maxima[1].value);
}

TEST(PrincipalPlanes, PeakOnTheEquatorIsFoundOnce) {
  // A peak at a horizontal normal appears near both ends of the hemisphere's equator (n and -n):
  // the wrap makes it one maximum.
  const std::vector<Vec3> dirs = hemisphereDirections(800);
  const int offsets = 63;
  const Vec3 a = Vec3(1.0, 0.2, 0.0).normalized();
  const auto v = synthetic(dirs, offsets, {{a, 40}}, {0.9});
  const auto maxima = findPrincipalPlanes(dirs, v, offsets, hemisphereSpacing(800), {});
  ASSERT_EQ(maxima.size(), 1u);
  const Vec3& n = dirs[maxima[0].direction];
  EXPECT_GT(std::abs(n.dot(a)), std::cos(0.1));
  EXPECT_NEAR(n.dot(a) > 0 ? maxima[0].offset : offsets - 1 - maxima[0].offset, 40, 1);
}

TEST(PrincipalPlanes, SamePlaneAtDifferentOffsetsSurvives) {
  // Partial symmetries: two parallel planes far apart are two maxima.
  const std::vector<Vec3> dirs = hemisphereDirections(800);
  const int offsets = 63;
  const Vec3 a = Vec3(0.0, 0.0, 1.0);
  const auto v = synthetic(dirs, offsets, {{a, 15}, {a, 45}}, {0.9, 0.8});
  const auto maxima = findPrincipalPlanes(dirs, v, offsets, hemisphereSpacing(800), {});
  ASSERT_EQ(maxima.size(), 2u);
  EXPECT_NE(maxima[0].offset, maxima[1].offset);
}

TEST(PrincipalPlanes, RespectsMaxCandidatesAndValidates) {
  const std::vector<Vec3> dirs = hemisphereDirections(200);
  PrincipalPlanesOptions o;
  o.maxCandidates = 1;
  const auto v = synthetic(dirs, 31, {{Vec3::UnitZ(), 10}, {Vec3::UnitX(), 20}}, {0.9, 0.8});
  EXPECT_EQ(findPrincipalPlanes(dirs, v, 31, hemisphereSpacing(200), o).size(), 1u);
  o.maxCandidates = 0;
  EXPECT_THROW(o.validate(), UsageError);
}

}  // namespace
}  // namespace symremesh
