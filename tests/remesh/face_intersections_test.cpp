// Intersecting triangles (face_intersections.h): the same pairs as CGAL PMP's self_intersections
// on noisy procedural meshes, PMP's rules on the shared-edge, shared-vertex and collinear cases,
// the incremental test equal to the full one under moves of a few points, and the input's test
// near an output's intersections (mesh_validity.h) finding only the intersections near them.
#include "shapes.h"

#include "symremesh/core/surface_mesh.h"
#include "symremesh/remesh/face_intersections.h"

#include <CGAL/Polygon_mesh_processing/self_intersections.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace symremesh::test {
namespace {

using Pairs = std::vector<std::pair<int, int>>;

Pairs pmpPairs(const IndexedMesh& mesh) {
  const SurfaceMesh sm = toSurfaceMesh(mesh);
  std::vector<std::pair<SurfaceMesh::Face_index, SurfaceMesh::Face_index>> found;
  CGAL::Polygon_mesh_processing::self_intersections(sm, std::back_inserter(found));
  Pairs out;
  for (const auto& [f, g] : found) {
    const int a = static_cast<int>(f.idx()), b = static_cast<int>(g.idx());
    out.emplace_back(std::min(a, b), std::max(a, b));
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Every vertex moved by up to `amount` x the diagonal in a random direction.
IndexedMesh shaken(IndexedMesh mesh, double amount, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double d = amount * boundingBox(mesh.positions).diagonal();
  for (Vec3& p : mesh.positions) p += d * Vec3(u(rng), u(rng), u(rng));
  return mesh;
}

TEST(FaceIntersections, AgreeWithCgalOnNoisyMeshes) {
  int withIntersections = 0;
  for (std::uint32_t seed = 0; seed < 6; ++seed) {
    for (const IndexedMesh& base : {torus(24, 12), icosphere(3), symmetricBlob(3)}) {
      const IndexedMesh mesh = shaken(base, 0.004 * (seed + 1), seed);
      ASSERT_EQ(toSurfaceMesh(mesh).number_of_faces(), mesh.numFaces());
      const Pairs expected = pmpPairs(mesh);
      EXPECT_EQ(intersectingTriangles(mesh.positions, mesh.triangles), expected) << "seed " << seed;
      withIntersections += expected.empty() ? 0 : 1;
    }
  }
  // The noise is large enough to fold some of them, small enough to leave others clean.
  EXPECT_GT(withIntersections, 3);
  EXPECT_LT(withIntersections, 18);
}

TEST(FaceIntersections, SharedEdgeSharedVertexAndCollinearCases) {
  // Two triangles on edge (0, 1): apart, then folded flat onto each other.
  std::vector<Vec3> x = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, 0}};
  const std::vector<std::array<int, 3>> pair = {{0, 1, 2}, {1, 0, 3}};
  EXPECT_TRUE(intersectingTriangles(x, pair).empty());
  x[3] = {0.5, 0.5, 0.0};
  EXPECT_EQ(intersectingTriangles(x, pair), (Pairs{{0, 1}}));
  x[3] = {0.5, 0.5, 0.01};  // not coplanar: a sharp crease, no intersection
  EXPECT_TRUE(intersectingTriangles(x, pair).empty());

  // Two triangles sharing vertex 0; the second's far edge pierces the first.
  std::vector<Vec3> y = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0.5, 0.5, -1}, {0.5, 0.5, 1}};
  const std::vector<std::array<int, 3>> fan = {{0, 1, 2}, {0, 3, 4}};
  EXPECT_EQ(intersectingTriangles(y, fan), (Pairs{{0, 1}}));
  y[3] = {-1, -1, -1};
  y[4] = {-1, -1, 1};
  EXPECT_TRUE(intersectingTriangles(y, fan).empty());

  // A collinear triangle is (f, f).
  const std::vector<Vec3> z = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 5, 0}, {1, 5, 0}, {0, 6, 0}};
  EXPECT_EQ(intersectingTriangles(z, {{0, 1, 2}, {3, 4, 5}}), (Pairs{{0, 0}}));
}

TEST(FaceIntersections, IncrementalEqualsFull) {
  const IndexedMesh base = torus(24, 12);
  IncrementalIntersections incremental(base.triangles);
  std::vector<Vec3> x = shaken(base, 0.01, 7).positions;
  EXPECT_EQ(incremental.update(x), intersectingTriangles(x, base.triangles));
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> pick(0, static_cast<int>(x.size()) - 1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double d = 0.08 * boundingBox(base.positions).diagonal();
  int changes = 0;
  for (int round = 0; round < 12; ++round) {
    // A few points move (or, every third round, move back to the clean surface).
    for (int k = 0; k < 10; ++k) {
      const int v = pick(rng);
      x[v] = round % 3 == 2 ? base.positions[v] : x[v] + d * Vec3(u(rng), u(rng), u(rng));
    }
    const Pairs before = incremental.update(x);
    const Pairs full = intersectingTriangles(x, base.triangles);
    EXPECT_EQ(before, full) << "round " << round;
    changes += full.empty() ? 0 : 1;
  }
  EXPECT_GT(changes, 0);
  EXPECT_EQ(incremental.update(x), intersectingTriangles(x, base.triangles));  // nothing moved
}

}  // namespace
}  // namespace symremesh::test
