// Edge removal of needles (edge_removal.h) on hand-made duals: an icosahedron whose edges are
// split next to an end point, once or in mirrored pairs.
#include "symremesh/remesh/edge_removal.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace symremesh::test {
namespace {

// A regular icosahedron as a dual: every vertex an anchor, every face of patch 0. Symmetric about
// the plane x = 0 (partners set when `paired`).
struct Dual {
  PatchMesh mesh;
  MeshPoints points;
  DualMesh dual;
};

Dual icosahedron(bool paired) {
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  const std::vector<Vec3> v = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0},
                               {0, -1, g}, {0, 1, g}, {0, -1, -g}, {0, 1, -g},
                               {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
  Dual d;
  d.mesh.diagonal = 2.0 * std::sqrt(1.0 + g * g);
  d.mesh.planes = {Plane(Vec3::UnitX(), 0.0)};
  d.points.pointOfVertex.assign(32, -1);  // a vertex id per point, room for added ones
  for (int i = 0; i < 12; ++i) d.points.add(i, v[i], PointKind::kAnchor);
  d.dual.faces = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                  {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                  {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                  {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  d.dual.facePatch.assign(d.dual.faces.size(), 0);
  d.dual.faceSource.assign(d.dual.faces.size(), 0);
  if (paired) {
    for (int i = 0; i < 12; ++i)
      for (int j = 0; j < 12; ++j)
        if ((v[j] - Vec3(-v[i].x(), v[i].y(), v[i].z())).norm() < 1e-12 && i <= j)
          d.points.pair(i, j, 0);
  }
  return d;
}

// Splits edge (a, b) at `t` of its length from a with a new secondary point; returns it.
int splitEdge(Dual& d, int a, int b, double t) {
  const Vec3 position = (1.0 - t) * d.points.points[a].position + t * d.points.points[b].position;
  const int p = d.points.add(d.points.size(), position, PointKind::kSecondary);
  const std::size_t n = d.dual.faces.size();
  for (std::size_t f = 0; f < n; ++f) {
    auto& t3 = d.dual.faces[f];
    for (int k = 0; k < 3; ++k) {
      const int u = t3[k], w = t3[(k + 1) % 3], x = t3[(k + 2) % 3];
      if (!((u == a && w == b) || (u == b && w == a))) continue;
      t3 = {u, p, x};
      d.dual.faces.push_back({p, w, x});
      d.dual.facePatch.push_back(0);
      d.dual.faceSource.push_back(0);
      break;
    }
  }
  return p;
}

double smallestAngle(const Dual& d) {
  double smallest = 180.0;
  for (const auto& t : d.dual.faces)
    for (int k = 0; k < 3; ++k) {
      const Vec3 u = d.points.points[t[(k + 1) % 3]].position - d.points.points[t[k]].position;
      const Vec3 w = d.points.points[t[(k + 2) % 3]].position - d.points.points[t[k]].position;
      smallest = std::min(smallest,
                          std::atan2(u.cross(w).norm(), u.dot(w)) * 180.0 / 3.14159265358979323846);
    }
  return smallest;
}

std::set<std::array<int, 3>> sortedFaces(const DualMesh& dual) {
  std::set<std::array<int, 3>> out;
  for (auto t : dual.faces) {
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    out.insert(t);
  }
  return out;
}

TEST(EdgeRemoval, ANeedleCollapsesIntoItsAnchor) {
  Dual d = icosahedron(false);
  const auto original = sortedFaces(d.dual);
  const int p = splitEdge(d, 1, 9, 0.02);
  ASSERT_EQ(d.dual.faces.size(), 22u);
  ASSERT_LT(smallestAngle(d), 2.0);
  const EdgeRemovalReport report = removeNeedleEdges(d.mesh, d.points, 10.0, 1.0, {}, d.dual);
  EXPECT_EQ(report.removed, 1);
  EXPECT_EQ(report.mirroredPairs, 0);
  EXPECT_EQ(report.left, 0);
  EXPECT_EQ(d.dual.resolve(p), 1);  // the secondary point goes, the anchor stays
  EXPECT_EQ(sortedFaces(d.dual), original);
  EXPECT_NEAR(smallestAngle(d), 60.0, 1e-9);
}

TEST(EdgeRemoval, NothingMovesWhenOffFrozenOrTooLong) {
  for (int variant = 0; variant < 3; ++variant) {
    SCOPED_TRACE(variant);
    Dual d = icosahedron(false);
    const int p = splitEdge(d, 1, 9, 0.02);
    std::vector<char> frozen;
    double angle = 10.0, maxLength = 1.0;
    if (variant == 0) angle = 0.0;
    if (variant == 1) frozen.assign(d.points.size(), 0), frozen[1] = 1;
    if (variant == 2) maxLength = 0.01;  // the needle's edge is 0.04 long
    const EdgeRemovalReport report =
        removeNeedleEdges(d.mesh, d.points, angle, maxLength, frozen, d.dual);
    EXPECT_EQ(report.removed, 0);
    EXPECT_EQ(d.dual.faces.size(), 22u);
    EXPECT_EQ(d.dual.resolve(p), p);
  }
}

// Mirrored needles collapse together, and the result is the mirror image of itself.
TEST(EdgeRemoval, MirroredNeedlesCollapseTogether) {
  Dual d = icosahedron(true);
  const int p = splitEdge(d, 1, 9, 0.02), q = splitEdge(d, 0, 11, 0.02);  // 1 <-> 0, 9 <-> 11
  d.points.pair(p, q, 0);
  const EdgeRemovalReport report = removeNeedleEdges(d.mesh, d.points, 10.0, 1.0, {}, d.dual);
  EXPECT_EQ(report.removed, 2);
  EXPECT_EQ(report.mirroredPairs, 1);
  EXPECT_EQ(d.dual.resolve(p), 1);
  EXPECT_EQ(d.dual.resolve(q), 0);
  EXPECT_EQ(sortedFaces(d.dual), sortedFaces(icosahedron(true).dual));
}

// Ends paired by different planes: the image of the collapse under the removed point's plane is
// not the partners' collapse, so the needle stays.
TEST(EdgeRemoval, EndsPairedByDifferentPlanesStay) {
  Dual d = icosahedron(true);
  const int p = splitEdge(d, 1, 9, 0.02), q = splitEdge(d, 0, 11, 0.02);
  d.points.pair(p, q, 0);
  d.mesh.planes.push_back(Plane(Vec3::UnitY(), 0.0));
  d.points.pair(0, 1, 1);  // as if 0 and 1 corresponded by another plane
  const EdgeRemovalReport report = removeNeedleEdges(d.mesh, d.points, 10.0, 1.0, {}, d.dual);
  EXPECT_EQ(d.dual.resolve(p), p);
  EXPECT_EQ(d.dual.resolve(q), q);
  EXPECT_EQ(report.removed, 0);
}

// A needle whose point has a partner without the mirror edge stays: one side alone would break
// the other's topology.
TEST(EdgeRemoval, ANeedleWithoutItsMirrorImageStays) {
  Dual d = icosahedron(true);
  const int p = splitEdge(d, 1, 9, 0.02);
  const int q = d.points.add(d.points.size(),
                             Vec3(-d.points.points[p].position.x(), d.points.points[p].position.y(),
                                  d.points.points[p].position.z()),
                             PointKind::kSecondary);  // an image that is in no face
  d.points.pair(p, q, 0);
  const EdgeRemovalReport report = removeNeedleEdges(d.mesh, d.points, 10.0, 1.0, {}, d.dual);
  EXPECT_EQ(report.removed, 0);
  EXPECT_EQ(report.left, 2);  // the needle edge, once per face that has it
  EXPECT_EQ(d.dual.resolve(p), p);
}

// A point on the plane stays before a more important one off it: the image of the collapse the
// other way round would have to merge the plane point a second time.
TEST(EdgeRemoval, APointOnThePlaneStays) {
  Dual d = icosahedron(true);
  ASSERT_EQ(d.points.points[5].partner, 5);
  d.points.points[5].kind = PointKind::kSecondary;
  const int p = splitEdge(d, 5, 1, 0.02);  // next to 5, off the plane, unpaired
  d.points.points[p].kind = PointKind::kAnchor;
  const EdgeRemovalReport report = removeNeedleEdges(d.mesh, d.points, 10.0, 1.0, {}, d.dual);
  EXPECT_EQ(report.removed, 1);
  EXPECT_EQ(d.dual.resolve(p), 5);
  EXPECT_EQ(d.dual.resolve(5), 5);
}

}  // namespace
}  // namespace symremesh::test
