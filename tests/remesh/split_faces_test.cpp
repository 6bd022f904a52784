// Splitting faces at symmetry planes (paper §3.5): invariants of the split mesh.
#include "symremesh/remesh/split_faces.h"

#include "partition_checks.h"
#include "shapes.h"
#include "symremesh/core/errors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace symremesh {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The plane x = 0 turned about z by half a torus ring step: it runs between vertex rings and so
// crosses faces (the torus is still mirror-symmetric about it).
Plane halfStepPlane(int ring) {
  const double delta = kPi / ring;
  return Plane(Vec3(std::cos(delta), std::sin(delta), 0.0), 0.0);
}

std::vector<Vec3> corners(const SurfaceMesh& m, SurfaceMesh::Face_index f) {
  std::vector<Vec3> out;
  for (auto v : CGAL::vertices_around_face(m.halfedge(f), m)) out.push_back(toVec3(m.point(v)));
  return out;
}

double faceArea(const std::vector<Vec3>& c) { return 0.5 * (c[1] - c[0]).cross(c[2] - c[0]).norm(); }

// Checks that no face of `split` has vertices strictly on both sides of any plane.
void expectOneSided(const SplitMesh& split, const std::vector<Plane>& planes, double tolerance) {
  for (auto f : split.mesh.faces()) {
    for (const Plane& plane : planes) {
      bool positive = false, negative = false;
      for (const Vec3& p : corners(split.mesh, f)) {
        positive |= plane.signedDistance(p) > tolerance;
        negative |= plane.signedDistance(p) < -tolerance;
      }
      EXPECT_FALSE(positive && negative) << "face " << f.idx() << " still crosses a plane";
    }
  }
}

TEST(SplitFaces, TorusPlaneBetweenRingsSplitsCrossedFacesOnly) {
  const SurfaceMesh mesh = toSurfaceMesh(test::torus(48, 24));
  const Plane plane = halfStepPlane(48);
  const SplitMesh split = splitFacesAtPlanes(mesh, {plane});

  // The mesh stays a valid closed 2-manifold with more faces, and every face is one-sided.
  EXPECT_TRUE(split.mesh.is_valid(false));
  EXPECT_TRUE(CGAL::is_closed(split.mesh));
  EXPECT_GT(split.mesh.number_of_faces(), mesh.number_of_faces());
  expectOneSided(split, {plane}, 1e-12);

  // Two rings of quads cross the plane (at both sides of the torus): 2 · 2 · 24 triangles, each
  // split into three.
  EXPECT_EQ(split.mesh.number_of_faces(), mesh.number_of_faces() + 2 * 2 * 2 * 24);

  // New vertices lie on the plane; old ones are marked -1.
  ASSERT_EQ(split.vertexOnPlane.size(), split.mesh.number_of_vertices());
  int created = 0;
  for (auto v : split.mesh.vertices()) {
    if (split.vertexOnPlane[v.idx()] < 0) continue;
    ++created;
    EXPECT_EQ(split.vertexOnPlane[v.idx()], 0);
    EXPECT_LT(std::abs(plane.signedDistance(toVec3(split.mesh.point(v)))), 1e-14);
  }
  EXPECT_EQ(created, static_cast<int>(split.mesh.number_of_vertices() - mesh.number_of_vertices()));
  EXPECT_GT(created, 0);

  // The pieces of every input face add up to its area.
  std::vector<double> original, pieces(mesh.number_of_faces(), 0.0);
  for (auto f : mesh.faces()) original.push_back(faceArea(corners(mesh, f)));
  ASSERT_EQ(split.originalFace.size(), split.mesh.number_of_faces());
  for (auto f : split.mesh.faces()) {
    const int from = split.originalFace[f.idx()];
    ASSERT_GE(from, 0);
    ASSERT_LT(from, static_cast<int>(mesh.number_of_faces()));
    pieces[from] += faceArea(corners(split.mesh, f));
  }
  for (std::size_t f = 0; f < original.size(); ++f) EXPECT_NEAR(pieces[f], original[f], 1e-12);
}

TEST(SplitFaces, WithoutPlanesTheMeshIsUnchanged) {
  const SurfaceMesh mesh = toSurfaceMesh(test::symmetricBlob(2));
  const SplitMesh split = splitFacesAtPlanes(mesh, {});
  EXPECT_EQ(split.mesh.number_of_faces(), mesh.number_of_faces());
  EXPECT_EQ(split.mesh.number_of_vertices(), mesh.number_of_vertices());
  for (std::size_t f = 0; f < split.originalFace.size(); ++f)
    EXPECT_EQ(split.originalFace[f], static_cast<int>(f));
  for (int v : split.vertexOnPlane) EXPECT_EQ(v, -1);
}

TEST(SplitFaces, PlaneAlongEdgesSplitsNothing) {
  // x = 0.5 runs along grid lines of an 8 x 8 grid: no face crosses it.
  const SurfaceMesh mesh = toSurfaceMesh(test::gridPatch(8));
  const SplitMesh split = splitFacesAtPlanes(mesh, {Plane(Vec3::UnitX(), 0.5)});
  EXPECT_EQ(split.mesh.number_of_faces(), mesh.number_of_faces());
}

TEST(SplitFaces, PlaneThroughVerticesSplitsTouchingFacesInTwo) {
  // A plane through two opposite icosahedron vertices (0, ±1, ±φ), not along any edge: the faces
  // around those vertices that it crosses have a vertex on it and split into two.
  const SurfaceMesh mesh = toSurfaceMesh(test::icosphere(0));
  const Vec3 axis = Vec3(0.0, 1.0, 1.618033988749895).normalized();
  const Plane plane(axis.cross(Vec3(1.0, 0.3, 0.0)), 0.0);
  const SplitMesh split = splitFacesAtPlanes(mesh, {plane});
  EXPECT_TRUE(split.mesh.is_valid(false));
  EXPECT_TRUE(CGAL::is_closed(split.mesh));
  expectOneSided(split, {plane}, 1e-12);
  std::vector<int> pieces(mesh.number_of_faces(), 0);
  for (int from : split.originalFace) ++pieces[from];
  int halves = 0, thirds = 0;
  for (int k : pieces) {
    EXPECT_TRUE(k == 1 || k == 2 || k == 3);
    halves += k == 2;
    thirds += k == 3;
  }
  EXPECT_EQ(halves, 4);  // the line through a vertex crosses two faces of its fan
  EXPECT_GT(thirds, 0);
}

TEST(SplitFaces, TwoPlanesUnderARigidMotion) {
  const test::RigidMotion motion = test::randomRigidMotion(7, 1.0, 2.5);
  const SurfaceMesh mesh = toSurfaceMesh(test::transformed(test::torus(24, 12), motion));
  const std::vector<Plane> planes{motion.apply(halfStepPlane(24)),
                                  motion.apply(Plane(Vec3(0.2, 0.1, 1.0), 0.05))};
  SplitOptions exact;
  exact.snapFraction = 0.0;  // no vertex moves: the area is kept exactly
  const SplitMesh split = splitFacesAtPlanes(mesh, planes, exact);
  EXPECT_TRUE(split.mesh.is_valid(false));
  EXPECT_TRUE(CGAL::is_closed(split.mesh));
  expectOneSided(split, planes, 1e-9 * 2.6 * 5);
  EXPECT_NEAR(test::meshArea(split.mesh), test::meshArea(mesh), 1e-9 * test::meshArea(mesh));
  // With the snap, vertices near one plane move onto it; each face is still one-sided.
  const SplitMesh snapped = splitFacesAtPlanes(mesh, planes);
  EXPECT_TRUE(snapped.mesh.is_valid(false));
  expectOneSided(snapped, planes, 1e-9 * 2.6 * 5);
  for (auto v : snapped.mesh.vertices()) {
    const int k = snapped.vertexOnPlane[v.idx()];
    if (k >= 0) {
      EXPECT_LT(std::abs(planes[k].signedDistance(toVec3(snapped.mesh.point(v)))), 1e-12);
    }
  }
  for (auto v : split.mesh.vertices()) {
    const int k = split.vertexOnPlane[v.idx()];
    if (k >= 0) {
      EXPECT_LT(std::abs(planes[k].signedDistance(toVec3(split.mesh.point(v)))), 1e-12);
    }
  }
}

// A torus whose vertex ring next to the plane sits a hair (1e-3 of an edge) off it: the snap
// moves those vertices onto the plane and marks them, so no sliver strip is left on one side; the
// vertices farther off stay where they were.
TEST(SplitFaces, SnapsVerticesAHairOffThePlaneOntoIt) {
  const IndexedMesh torus = test::torus(48, 24);
  const double step = 2.0 * kPi / 48;
  const Plane plane(Vec3(std::cos(1e-3 * step), std::sin(1e-3 * step), 0.0), 0.0);  // x = 0, turned
  const SurfaceMesh mesh = toSurfaceMesh(torus);
  const SplitMesh split = splitFacesAtPlanes(mesh, {plane});
  EXPECT_TRUE(split.mesh.is_valid(false));
  EXPECT_TRUE(CGAL::is_closed(split.mesh));
  expectOneSided(split, {plane}, 1e-12);
  // The two vertex rings in the plane x = 0 (one per side of the torus), 24 vertices each.
  int snapped = 0, moved = 0;
  for (auto v : split.mesh.vertices()) {
    if (v.idx() >= torus.positions.size()) continue;  // created by the split
    const Vec3 before = torus.positions[v.idx()];
    const Vec3 after = toVec3(split.mesh.point(v));
    if (split.vertexOnPlane[v.idx()] == 0) {
      ++snapped;
      EXPECT_LT(std::abs(plane.signedDistance(after)), 1e-12);
    }
    if ((after - before).norm() > 0.0) ++moved;
  }
  EXPECT_EQ(snapped, 2 * 24);
  EXPECT_EQ(moved, 2 * 24);
  // No face was cut: every crossing face had its off-plane corners on one side once snapped.
  EXPECT_EQ(split.mesh.number_of_faces(), mesh.number_of_faces());

  SplitOptions exact;
  exact.snapFraction = 0.0;
  EXPECT_GT(splitFacesAtPlanes(mesh, {plane}, exact).mesh.number_of_faces(), mesh.number_of_faces());
}

// The input vertices whose reflection in `plane` was an input vertex but, after the split, is no
// longer among the split's vertices (to within 1e-12).
int brokenMirrorPairs(const IndexedMesh& input, const SplitMesh& split, const Plane& plane) {
  std::vector<Vec3> out;
  for (auto v : split.mesh.vertices()) out.push_back(toVec3(split.mesh.point(v)));
  auto nearest = [](const std::vector<Vec3>& points, const Vec3& x, std::size_t count) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < count; ++i) best = std::min(best, (points[i] - x).norm());
    return best;
  };
  int broken = 0;
  const std::size_t n = input.positions.size();
  for (std::size_t v = 0; v < n; ++v) {
    if (nearest(input.positions, plane.reflectPoint(input.positions[v]), n) > 1e-12) continue;
    if (nearest(out, plane.reflectPoint(out[v]), n) > 1e-12) ++broken;
  }
  return broken;
}

// The torus is a mirror image of itself in x = 0. A second plane through the z axis, a hundredth
// of a ring step past vertex ring 3, is not perpendicular to it: snapping rings 3 and 27 onto it
// (2.5e-4 … 4.6e-4 of the diagonal, within the snap's 5 % of an edge) would move them but not their
// mirror images, rings 21 and 45, so the snap leaves them. The plane z = 1e-3 is perpendicular to
// x = 0: the vertices on the torus' equator and their mirror images move alike, so they snap.
TEST(SplitFaces, TheSnapKeepsMirrorPartnersInOtherPlanes) {
  const IndexedMesh torus = test::torus(48, 24);
  const SurfaceMesh mesh = toSurfaceMesh(torus);
  const Plane mirror(Vec3::UnitX(), 0.0);
  const double step = 2.0 * kPi / 48, phi = 3.01 * step;
  const Plane weak(Vec3(-std::sin(phi), std::cos(phi), 0.0), 0.0);
  const Plane level(Vec3::UnitZ(), 1e-3);
  auto snappedOnto = [&](const SplitMesh& split, int plane) {  // input vertices marked on it
    int count = 0;
    for (std::size_t v = 0; v < torus.positions.size(); ++v)
      count += split.vertexOnPlane[v] == plane;
    return count;
  };

  const SplitMesh kept = splitFacesAtPlanes(mesh, {mirror, weak});
  EXPECT_TRUE(kept.mesh.is_valid(false));
  expectOneSided(kept, {mirror, weak}, 1e-9 * 3.8);
  EXPECT_EQ(brokenMirrorPairs(torus, kept, mirror), 0);
  EXPECT_EQ(snappedOnto(kept, 1), 0);
  for (int ring : {3, 27})
    for (int j = 0; j < 24; ++j) {
      const std::size_t v = ring * 24 + j;
      EXPECT_EQ(toVec3(kept.mesh.point(SurfaceMesh::Vertex_index(v))), torus.positions[v]);
    }

  // Partners are found at any tolerance, however fine against the mesh's extent.
  SplitOptions fine;
  fine.partnerTolerance = 1e-12;
  EXPECT_EQ(brokenMirrorPairs(torus, splitFacesAtPlanes(mesh, {mirror, weak}, fine), mirror), 0);

  SplitOptions unchecked;
  unchecked.partnerTolerance = 0.0;
  const SplitMesh broken = splitFacesAtPlanes(mesh, {mirror, weak}, unchecked);
  EXPECT_EQ(brokenMirrorPairs(torus, broken, mirror), 2 * 2 * 24);  // rings 3, 27 and partners
  EXPECT_EQ(snappedOnto(broken, 1), 2 * 24);

  const SplitMesh levelSplit = splitFacesAtPlanes(mesh, {mirror, level});
  EXPECT_TRUE(levelSplit.mesh.is_valid(false));
  EXPECT_EQ(brokenMirrorPairs(torus, levelSplit, mirror), 0);
  EXPECT_EQ(snappedOnto(levelSplit, 1),
            2 * (48 - 2));  // the equator's two rings but where they meet x = 0
}

TEST(SplitFaces, RejectsBadTolerance) {
  SplitOptions options;
  options.planeTolerance = -1.0;
  EXPECT_THROW(options.validate(), UsageError);
  options.planeTolerance = 1e-9;
  options.snapFraction = 0.5;
  EXPECT_THROW(options.validate(), UsageError);
  options.snapFraction = 0.05;
  options.partnerTolerance = -1e-4;
  EXPECT_THROW(options.validate(), UsageError);
}

}  // namespace
}  // namespace symremesh
