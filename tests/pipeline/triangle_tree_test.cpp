// The core's triangle tree (closest point, triangle and barycentric weights) against a brute-force
// scan and CGAL's own query, with and without hints, on procedural meshes; and Ericson's closest
// point on a triangle.
#include "symremesh/core/closest_point.h"
#include "symremesh/core/triangle_tree.h"

#include "shapes.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

namespace symremesh {
namespace {

using test::gridPatch;
using test::icosphere;
using test::torus;

// Uniform in [-r, r]^3 from a fixed splitmix64 stream.
struct Points {
  std::uint64_t state;
  double next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  }
  Vec3 point(double r) { return {r * (2 * next() - 1), r * (2 * next() - 1), r * (2 * next() - 1)}; }
};

double bruteForce(const IndexedMesh& mesh, const Vec3& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : mesh.triangles) {
    const Vec3 &a = mesh.positions[t[0]], &b = mesh.positions[t[1]], &c = mesh.positions[t[2]];
    const Vec3 w = closestBarycentric(p, a, b, c);
    best = std::min(best, (w[0] * a + w[1] * b + w[2] * c - p).squaredNorm());
  }
  return best;
}

TEST(ClosestBarycentric, VerticesEdgesAndInterior) {
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_TRUE(closestBarycentric({-1, -1, 0}, a, b, c).isApprox(Vec3(1, 0, 0)));
  EXPECT_TRUE(closestBarycentric({2, -0.5, 3}, a, b, c).isApprox(Vec3(0, 1, 0)));
  EXPECT_TRUE(closestBarycentric({-0.1, 3, -2}, a, b, c).isApprox(Vec3(0, 0, 1)));
  EXPECT_TRUE(closestBarycentric({0.5, -2, 1}, a, b, c).isApprox(Vec3(0.5, 0.5, 0)));  // edge ab
  EXPECT_TRUE(closestBarycentric({1, 1, 5}, a, b, c).isApprox(Vec3(0, 0.5, 0.5)));     // edge bc
  const Vec3 w = closestBarycentric({0.2, 0.3, -4}, a, b, c);                          // inside
  EXPECT_TRUE(w.isApprox(Vec3(0.5, 0.2, 0.3)));
}

TEST(TriangleTree, MatchesABruteForceScanWithAndWithoutHints) {
  using Triangle = Kernel::Triangle_3;
  using Primitive = CGAL::AABB_triangle_primitive<Kernel, std::vector<Triangle>::const_iterator>;
  for (const IndexedMesh& mesh : std::vector<IndexedMesh>{icosphere(3), torus(24, 12), gridPatch(12)}) {
    const TriangleTree tree(mesh);
    ASSERT_EQ(tree.size(), mesh.numFaces());
    std::vector<Triangle> cgalTriangles;
    for (const auto& t : mesh.triangles)
      cgalTriangles.emplace_back(toPoint3(mesh.positions[t[0]]), toPoint3(mesh.positions[t[1]]), toPoint3(mesh.positions[t[2]]));
    CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>> cgal(cgalTriangles.cbegin(), cgalTriangles.cend());
    cgal.accelerate_distance_queries();
    Points random{7};
    for (int i = 0; i < 300; ++i) {
      const Vec3 p = random.point(1.5);
      const double expected = bruteForce(mesh, p);
      EXPECT_NEAR(tree.squaredDistance(p), cgal.squared_distance(toPoint3(p)), 1e-12 * (1.0 + expected));
      const int hints[] = {-1, 0, static_cast<int>(mesh.numFaces()) - 1, i % static_cast<int>(mesh.numFaces())};
      for (int hint : hints) {
        const TriangleTree::Closest c = tree.closest(p, hint);
        ASSERT_GE(c.triangle, 0);
        EXPECT_NEAR(c.squaredDistance, expected, 1e-12 * (1.0 + expected)) << "hint " << hint;
        // The answer is consistent: its point lies on its triangle at its weights.
        const auto& t = mesh.triangles[c.triangle];
        const Vec3 q = c.barycentric[0] * mesh.positions[t[0]] + c.barycentric[1] * mesh.positions[t[1]] +
                       c.barycentric[2] * mesh.positions[t[2]];
        EXPECT_LT((q - c.point).norm(), 1e-12);
        EXPECT_NEAR((c.point - p).squaredNorm(), c.squaredDistance, 1e-12);
        EXPECT_NEAR(c.barycentric.sum(), 1.0, 1e-12);
        EXPECT_GE(c.barycentric.minCoeff(), -1e-12);
      }
      EXPECT_DOUBLE_EQ(tree.squaredDistance(p), tree.closest(p).squaredDistance);
      EXPECT_EQ(tree.closestTriangle(p), tree.closest(p).triangle);
    }
  }
}

TEST(TriangleTree, PointsOnTheSurfaceAreAtDistanceZero) {
  const IndexedMesh mesh = icosphere(2);
  const TriangleTree tree(mesh);
  for (std::size_t f = 0; f < mesh.numFaces(); ++f) {
    const auto& t = mesh.triangles[f];
    const Vec3 centroid = (mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]) / 3.0;
    const TriangleTree::Closest c = tree.closest(centroid, static_cast<int>((f * 37) % mesh.numFaces()));
    EXPECT_EQ(c.triangle, static_cast<int>(f));
    EXPECT_LT(c.squaredDistance, 1e-24);
  }
}

TEST(TriangleTree, ATieGoesToTheHint) {
  // A ridge along the x axis: two triangles sloping down on either side; a point right above the
  // ridge is equally near to both (its closest point lies on the shared edge).
  const std::vector<Vec3> positions{{-1, 0, 0}, {1, 0, 0}, {0, 1, -1}, {0, -1, -1}};
  const std::vector<std::array<int, 3>> triangles{{0, 1, 2}, {1, 0, 3}};
  const TriangleTree tree(positions, triangles);
  for (const Vec3& above : {Vec3(0.25, 0.0, 2.0), Vec3(-0.7, 0.0, 0.5), Vec3(0.0, 0.0, 10.0)}) {
    EXPECT_EQ(tree.closest(above, 0).triangle, 0);
    EXPECT_EQ(tree.closest(above, 1).triangle, 1);
    EXPECT_NEAR(tree.closest(above, 1).squaredDistance, above.z() * above.z(), 1e-12);
  }
  // Off the ridge, the nearer triangle wins whatever the hint.
  EXPECT_EQ(tree.closest(Vec3(0.25, -0.5, -0.4), 0).triangle, 1);
  EXPECT_EQ(tree.closest(Vec3(0.25, 0.5, -0.4), 1).triangle, 0);
}

TEST(TriangleTree, AnEmptyTreeAnswersNoTriangle) {
  const TriangleTree tree(std::vector<Vec3>{}, std::vector<std::array<int, 3>>{});
  const TriangleTree::Closest c = tree.closest(Vec3(1, 2, 3), 5);
  EXPECT_EQ(c.triangle, -1);
  EXPECT_EQ(c.squaredDistance, std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace symremesh
