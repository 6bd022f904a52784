#include "symremesh/detect/surface_sampling.h"

#include "shapes.h"

#include <gtest/gtest.h>

#include <cmath>

namespace symremesh {
namespace {

TEST(SurfaceSampling, CountCloseToRequestedAndPointsOnTheirFaces) {
  const IndexedMesh mesh = test::icosphere(3);
  const SurfaceSamples s = sampleSurface(mesh, 20000, 1);
  EXPECT_NEAR(static_cast<double>(s.points.size()), 20000.0, 600.0);
  ASSERT_EQ(s.points.size(), s.faces.size());
  ASSERT_EQ(s.points.size(), s.normals.size());
  for (std::size_t i = 0; i < s.points.size(); i += 97) {
    const auto& t = mesh.triangles[s.faces[i]];
    const Vec3 n = faceNormal(mesh, s.faces[i]);
    EXPECT_NEAR(n.dot(s.points[i] - mesh.positions[t[0]]), 0.0, 1e-12);
    EXPECT_NEAR(s.normals[i].norm(), 1.0, 1e-12);
  }
  EXPECT_NEAR(s.areaPerSample * s.points.size(), surfaceArea(mesh), 1e-9);
}

TEST(SurfaceSampling, AreaUniformNotVertexUniform) {
  // A patch whose left half is finely and right half coarsely tessellated: samples follow area.
  IndexedMesh mesh = test::gridPatch(40);
  for (Vec3& p : mesh.positions) p.x() = p.x() < 0.5 ? 0.5 * std::pow(2.0 * p.x(), 3.0) : p.x();
  const SurfaceSamples s = sampleSurface(mesh, 40000, 3);
  std::size_t left = 0;
  for (const Vec3& p : s.points) left += p.x() < 0.5 ? 1 : 0;
  EXPECT_NEAR(static_cast<double>(left) / s.points.size(), 0.5, 0.02);
}

TEST(SurfaceSampling, DeterministicForASeed) {
  const IndexedMesh mesh = test::torus(30, 12);
  const SurfaceSamples a = sampleSurface(mesh, 5000, 9), b = sampleSurface(mesh, 5000, 9);
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) EXPECT_EQ(a.points[i], b.points[i]);
  const SurfaceSamples c = sampleSurface(mesh, 5000, 10);
  EXPECT_NE(a.points.front(), c.points.front());
}

TEST(SurfaceSampling, SkipsDegenerateAndInvalidFaces) {
  IndexedMesh mesh = test::icosphere(1);
  mesh.triangles.push_back({0, 0, 1});
  mesh.triangles.push_back({0, 1, 100000});
  const SurfaceSamples s = sampleSurface(mesh, 2000, 1);
  for (int f : s.faces) EXPECT_LT(f, static_cast<int>(mesh.numFaces()) - 2);
}

}  // namespace
}  // namespace symremesh
