// Repair: soups weld, non-manifold configurations split, holes and components are kept, closed
// components face outward, and tolerances scale with the mesh.
#include "shapes.h"
#include "test_paths.h"

#include "symremesh/core/errors.h"
#include "symremesh/pipeline/evaluate.h"
#include "symremesh/pipeline/mesh_io.h"
#include "symremesh/pipeline/repair.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>

using namespace symremesh;

namespace {

IndexedMesh toSoup(const IndexedMesh& m) {
  IndexedMesh soup;
  for (const auto& t : m.triangles) {
    const int b = static_cast<int>(soup.positions.size());
    for (int v : t) soup.positions.push_back(m.positions[v]);
    soup.triangles.push_back({b, b + 1, b + 2});
  }
  return soup;
}

void expectValid(const SurfaceMesh& mesh, bool closed) {
  const MeshStats s = meshStats(toIndexedMesh(mesh), false);
  EXPECT_TRUE(s.manifold);
  EXPECT_TRUE(s.oriented);
  EXPECT_EQ(s.closed, closed);
  EXPECT_EQ(s.degenerateFaces, 0);
  EXPECT_TRUE(mesh.is_valid());
}

}  // namespace

TEST(Repair, WeldsAPolygonSoup) {
  const IndexedMesh sphere = test::icosphere(3);
  const RepairResult r = repairMesh(toSoup(sphere));
  EXPECT_EQ(r.report.outputVertices, static_cast<long>(sphere.numVertices()));
  EXPECT_EQ(r.report.outputFaces, static_cast<long>(sphere.numFaces()));
  EXPECT_EQ(r.report.weldedVertices, static_cast<long>(3 * sphere.numFaces() - sphere.numVertices()));
  EXPECT_EQ(r.report.components, 1);
  expectValid(r.mesh, true);
}

TEST(Repair, WorksAtHugeAndTinyScales) {
  for (double scale : {1e12, 1e-9}) {
    IndexedMesh soup = toSoup(test::icosphere(2));
    for (Vec3& p : soup.positions) p = p * scale + Vec3::Constant(3.0 * scale);
    const RepairResult r = repairMesh(soup);
    EXPECT_EQ(r.report.outputFaces, 320) << scale;
    EXPECT_EQ(r.report.degenerateFaces, 0) << scale;
    expectValid(r.mesh, true);
  }
}

TEST(Repair, DropsDegenerateAndDuplicateFaces) {
  IndexedMesh m = test::gridPatch(4);
  m.triangles.push_back(m.triangles[3]);                       // duplicate
  m.triangles.push_back({m.triangles[5][2], m.triangles[5][1], m.triangles[5][0]});  // reversed duplicate
  m.triangles.push_back({0, 0, 1});                            // repeated vertex
  m.triangles.push_back({0, 1, 2});                            // collinear (grid row)
  const RepairResult r = repairMesh(m);
  EXPECT_EQ(r.report.duplicateFaces, 2);
  EXPECT_EQ(r.report.degenerateFaces, 2);
  EXPECT_EQ(r.report.outputFaces, 32);
  expectValid(r.mesh, false);
}

// A triangle and its reversed copy hanging off an edge of a closed mesh (what fanning a quad
// pinched onto a symmetry plane makes: suzanne.obj has one) are both dropped, so the sphere stays
// closed and one piece. Keeping one copy made the edge non-manifold, split the copy off as its
// own component and left it facing one side of the plane only.
TEST(Repair, DropsAZeroThicknessFlapWithBothCopies) {
  IndexedMesh m = test::icosphere(2);
  const auto t = m.triangles[7];
  const int tip = static_cast<int>(m.positions.size());
  m.positions.push_back(0.5 * (m.positions[t[0]] + m.positions[t[1]]) + 0.3 * Vec3::UnitZ());
  m.triangles.push_back({t[0], t[1], tip});
  m.triangles.push_back({t[1], t[0], tip});
  const RepairResult r = repairMesh(m);
  EXPECT_EQ(r.report.flapFaces, 2);
  EXPECT_EQ(r.report.duplicateFaces, 0);
  EXPECT_EQ(r.report.unreferencedVertices, 1);
  EXPECT_EQ(r.report.splitVertices, 0);
  EXPECT_EQ(r.report.components, 1);
  EXPECT_EQ(r.report.outputFaces, 320);
  expectValid(r.mesh, true);
}

// A two-sided sheet (every face with its reversed copy) is no flap: one copy of each face stays.
TEST(Repair, KeepsOneSideOfATwoSidedSheet) {
  IndexedMesh m = test::gridPatch(4);
  const std::size_t faces = m.triangles.size();
  for (std::size_t f = 0; f < faces; ++f) {
    const auto t = m.triangles[f];
    m.triangles.push_back({t[2], t[1], t[0]});
  }
  const RepairResult r = repairMesh(m);
  EXPECT_EQ(r.report.flapFaces, 0);
  EXPECT_EQ(r.report.duplicateFaces, static_cast<long>(faces));
  EXPECT_EQ(r.report.outputFaces, static_cast<long>(faces));
  expectValid(r.mesh, false);
}

TEST(Repair, SplitsANonManifoldFanAndBowtie) {
  // Three triangles on one edge, plus two triangles meeting at a single vertex.
  IndexedMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, 0}, {0.5, 0, 1},
                 {2, 0, 0}, {3, 1, 0}, {3, -1, 0}};
  m.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}, {1, 5, 6}, {1, 7, 5}};
  const RepairResult r = repairMesh(m);
  EXPECT_GT(r.report.splitVertices, 0);
  EXPECT_EQ(r.report.outputFaces, 5);
  expectValid(r.mesh, false);
}

TEST(Repair, OrientsInconsistentAndInwardFaces) {
  IndexedMesh m = test::icosphere(2);
  for (std::size_t f = 0; f < m.numFaces(); f += 3) std::swap(m.triangles[f][0], m.triangles[f][1]);
  RepairResult r = repairMesh(m);
  EXPECT_GT(r.report.reorientedFaces, 0);
  expectValid(r.mesh, true);
  // Outward: positive signed volume.
  const IndexedMesh out = toIndexedMesh(r.mesh);
  double vol = 0;
  for (const auto& t : out.triangles)
    vol += out.positions[t[0]].dot(out.positions[t[1]].cross(out.positions[t[2]]));
  EXPECT_GT(vol, 0.0);
}

TEST(Repair, KeepsHolesAndThousandsOfComponents) {
  IndexedMesh m = test::gridPatch(10);
  m.triangles.erase(m.triangles.begin() + 90, m.triangles.begin() + 96);  // a hole
  IndexedMesh all;
  for (int i = 0; i < 2000; ++i) {
    IndexedMesh piece = test::icosphere(0);
    for (Vec3& p : piece.positions) p += Vec3(3.0 * (i % 50), 3.0 * (i / 50), 0.0);
    all = test::combined(all, piece);
  }
  all = test::combined(all, m);
  const RepairResult r = repairMesh(toSoup(all));
  EXPECT_EQ(r.report.components, 2001);
  EXPECT_EQ(r.report.outputFaces, static_cast<long>(all.numFaces()));
  expectValid(r.mesh, false);
}

TEST(Repair, AllDegenerateIsAnInputError) {
  IndexedMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  m.triangles = {{0, 1, 2}, {0, 0, 1}};
  EXPECT_THROW(repairMesh(m), InputError);
  m.positions = {{1, 1, 1}, {1, 1, 1}, {1, 1, 1}};
  EXPECT_THROW(repairMesh(m), InputError);
}

TEST(Repair, ShapeNetSoupsBecomeManifold) {
  const std::string dir = test::sharedMeshesDir();
  if (dir.empty()) GTEST_SKIP() << "shared meshes not available";
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir + "/shapenet")) {
    if (files >= (std::getenv("SYMREMESH_SANITIZE") ? 3 : 12)) break;
    const RepairResult r = repairMesh(readMeshFile(entry.path().string()));
    expectValid(r.mesh, r.report.borderEdges == 0);
    EXPECT_GE(r.report.components, 1) << entry.path();
    EXPECT_GT(r.report.outputFaces, 0) << entry.path();
    ++files;
  }
  EXPECT_GT(files, 0);
}

namespace {

double meanCentroidStep(const IndexedMesh& mesh) {
  auto centroid = [&](std::size_t f) {
    const auto& t = mesh.triangles[f];
    return (mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]) / 3.0;
  };
  double total = 0.0;
  for (std::size_t f = 1; f < mesh.numFaces(); ++f) total += (centroid(f) - centroid(f - 1)).norm();
  return total / static_cast<double>(mesh.numFaces() - 1);
}

}  // namespace

// The repaired mesh depends on the geometry alone: the same vertices and faces in the same order
// whatever order the file lists them in (so every later stage gives the same output), with the
// faces along a Morton curve, near each other in the order where they are near on the surface.
TEST(Repair, TheOrderOfTheFileDoesNotChangeTheRepairedMesh) {
  // A soup with welds (the copies of a vertex up to 1e-9 apart), a duplicate face, a reversed copy
  // and two components.
  test::RigidMotion aside;
  aside.translation = Vec3(3.0, 0.0, 0.0);
  IndexedMesh soup =
      toSoup(test::combined(test::icosphere(3), test::transformed(test::torus(24, 8), aside)));
  for (std::size_t v = 1; v < soup.numVertices(); v += 2)
    soup.positions[v] += Vec3(1e-9, -1e-9, 0.0);
  soup.triangles.push_back(soup.triangles[5]);
  const auto t = soup.triangles[40];
  soup.triangles.push_back({t[0], t[2], t[1]});
  const IndexedMesh a = toIndexedMesh(repairMesh(soup).mesh);
  for (std::uint32_t seed : {1u, 2u, 3u}) {
    SCOPED_TRACE(seed);
    const IndexedMesh shuffled = test::reordered(soup, seed);
    const RepairResult r = repairMesh(shuffled);
    const IndexedMesh b = toIndexedMesh(r.mesh);
    ASSERT_EQ(a.numVertices(), b.numVertices());
    ASSERT_EQ(a.numFaces(), b.numFaces());
    EXPECT_TRUE(a.positions == b.positions);
    EXPECT_TRUE(a.triangles == b.triangles);
    EXPECT_EQ(r.report.duplicateFaces, 2);
    EXPECT_LT(meanCentroidStep(b), 0.2 * meanCentroidStep(shuffled));
  }
}

// A vertex shared by a million faces. CGAL's build walks around the vertex for every
// face added (100 s for 100,000 faces); above a valence of 1024 the repair builds the mesh in
// linear time, into the same mesh.
namespace {

// A closed cone of n faces around its apex and n around its base's centre; with `fans`, also two
// open fans of 2000 faces meeting at one vertex.
IndexedMesh coneAndFans(int n, bool fans) {
  const double pi = std::acos(-1.0);
  IndexedMesh m;
  m.positions = {Vec3(0, 0, 1), Vec3(0, 0, 0)};
  for (int i = 0; i < n; ++i)
    m.positions.emplace_back(std::cos(2 * pi * i / n), std::sin(2 * pi * i / n), 0);
  for (int i = 0; i < n; ++i) {
    const int a = 2 + i, b = 2 + (i + 1) % n;
    m.triangles.push_back({0, a, b});
    m.triangles.push_back({1, b, a});
  }
  if (!fans) return m;
  const int base = static_cast<int>(m.positions.size());
  m.positions.emplace_back(5, 0, 0);
  for (int i = 0; i <= 2000; ++i)
    m.positions.emplace_back(5 + std::cos(pi * i / 2000), std::sin(pi * i / 2000), 0);
  for (int i = 0; i <= 2000; ++i)
    m.positions.emplace_back(5 + std::cos(pi * i / 2000), -std::sin(pi * i / 2000), 1);
  for (int i = 0; i < 2000; ++i) {
    m.triangles.push_back({base, base + 1 + i, base + 2 + i});
    m.triangles.push_back({base, base + 2002 + i + 1, base + 2002 + i});
  }
  return m;
}

}  // namespace

TEST(Repair, AVertexOfHugeValenceIsBuiltInLinearTime) {
  // The same faces, corners and order as CGAL's build of the same triangles (small enough for
  // CGAL's build to be quick, large enough for the linear one).
  for (bool fans : {false, true}) {
    const RepairResult r = repairMesh(coneAndFans(3000, fans));
    EXPECT_TRUE(r.mesh.is_valid(false));
    const IndexedMesh built = toIndexedMesh(r.mesh);
    const IndexedMesh rebuilt = toIndexedMesh(toSurfaceMesh(built));
    EXPECT_EQ(built.triangles, rebuilt.triangles);
    EXPECT_EQ(built.positions, rebuilt.positions);
    if (!fans) {
      expectValid(r.mesh, true);
      EXPECT_EQ(r.report.borderEdges, 0);
    } else {
      EXPECT_EQ(r.report.splitVertices, 1);  // the fans' common vertex
      EXPECT_EQ(r.report.borderEdges, 2 * 2002);
      EXPECT_EQ(r.report.components, 3);
    }
  }
  // Two vertices of valence 200,000.
  const int n = std::getenv("SYMREMESH_SANITIZE") ? 20000 : 200000;
  const auto start = std::chrono::steady_clock::now();
  const RepairResult r = repairMesh(coneAndFans(n, false));
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 20.0);
  EXPECT_EQ(r.report.outputFaces, 2 * n);
  expectValid(r.mesh, true);
}

// Coordinates beyond what areas squared can hold, or a mesh too small for them: a message.
TEST(Repair, CoordinatesBeyondWhatTheMeshCanBeComputedWithAreInputErrors) {
  for (double scale : {1e61, 1e-62}) {
    IndexedMesh soup = test::icosphere(1);
    for (Vec3& p : soup.positions) p *= scale;
    try {
      repairMesh(soup);
      ADD_FAILURE() << scale;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(scale > 1 ? "scale the mesh down" : "scale the mesh up"),
                std::string::npos)
          << e.what();
    }
    for (Vec3& p : soup.positions) p *= (scale > 1 ? 0.98e60 : 1.02e-60) / scale;
    EXPECT_EQ(repairMesh(soup).report.outputFaces, 80) << scale;  // within the limits
  }
}
