// Morton order (core/morton.h): a permutation whose neighbours are near each other, whatever
// order the points come in, that survives degenerate boxes and non-finite coordinates.
#include "symremesh/core/morton.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

namespace symremesh {
namespace {

std::vector<Vec3> shuffledGrid(int n, std::uint32_t seed) {
  std::vector<Vec3> points;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) points.emplace_back(i, j, 2.0 * k);
  std::mt19937 rng(seed);
  std::shuffle(points.begin(), points.end(), rng);
  return points;
}

double meanStep(const std::vector<Vec3>& points, const std::vector<int>& order) {
  double total = 0.0;
  for (std::size_t k = 1; k < order.size(); ++k) total += (points[order[k]] - points[order[k - 1]]).norm();
  return total / static_cast<double>(order.size() - 1);
}

TEST(MortonOrder, IsAPermutationWhoseNeighboursAreNear) {
  const std::vector<Vec3> points = shuffledGrid(16, 3);
  const std::vector<int> order = mortonOrder(points);
  std::vector<int> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  std::vector<int> identity(points.size());
  std::iota(identity.begin(), identity.end(), 0);
  EXPECT_EQ(sorted, identity);
  std::vector<int> given(points.size());
  std::iota(given.begin(), given.end(), 0);
  // The grid's spacing is 1 and 2; in the given (shuffled) order a step is about 12 long.
  EXPECT_LT(meanStep(points, order), 2.0);
  EXPECT_GT(meanStep(points, given), 8.0);
  // The order depends on where the points are, not on the order they come in.
  const std::vector<Vec3> again = shuffledGrid(16, 4);
  const std::vector<int> order2 = mortonOrder(again);
  for (std::size_t k = 0; k < order.size(); ++k) EXPECT_EQ(points[order[k]], again[order2[k]]);
}

TEST(MortonOrder, FlatBoxesAndNonFinitePoints) {
  EXPECT_TRUE(mortonOrder({}).empty());
  // All on one plane (zero extent in z), a duplicate, a NaN and an infinity.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Vec3> points = {{0, 0, 1}, {1, 1, 1}, {0, 0, 1}, {nan, 0, 1}, {0.5, 0.5, 1},
                                    {std::numeric_limits<double>::infinity(), 0, 1}};
  std::vector<int> order = mortonOrder(points);
  ASSERT_EQ(order.size(), points.size());
  EXPECT_EQ(order.front(), 0);  // ties keep the given order: 0 before its duplicate 2
  std::sort(order.begin(), order.end());
  for (int i = 0; i < static_cast<int>(points.size()); ++i) EXPECT_EQ(order[i], i);
}

TEST(AlongMortonOrder, VisitsEveryPointOnceWithItsPredecessorsAnswer) {
  const std::vector<Vec3> points = shuffledGrid(12, 5);
  const std::vector<int> order = mortonOrder(points);
  std::vector<int> place(points.size());
  for (std::size_t k = 0; k < order.size(); ++k) place[order[k]] = static_cast<int>(k);
  auto run = [&] {
    std::vector<int> calls(points.size(), 0), previousSeen(points.size(), -2);
    alongMortonOrder(points, 100, [&](std::size_t i, int previous) {
      ++calls[i];
      previousSeen[i] = previous;
      return static_cast<int>(i);  // the next point in the chunk sees this one
    });
    for (int c : calls) EXPECT_EQ(c, 1);
    return previousSeen;
  };
  const std::vector<int> seen = run();
  int starts = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const int k = place[i];
    if (seen[i] == -1) ++starts;
    else EXPECT_EQ(seen[i], order[k - 1]) << "place " << k;
  }
  EXPECT_EQ(seen[order[0]], -1);
  // Chunks of at most 100 points, at least 50 (TBB halves the range down to the grain).
  EXPECT_GE(starts, static_cast<int>(points.size()) / 100);
  EXPECT_LE(starts, 2 * static_cast<int>(points.size()) / 100 + 1);
  EXPECT_EQ(run(), seen);  // the chunks depend on the size and the grain only
}

}  // namespace
}  // namespace symremesh
