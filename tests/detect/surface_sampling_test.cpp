#include "symremesh/detect/surface_sampling.h"

#include "symremesh/detect/nearest_samples.h"
#include "shapes.h"
#include "symmetry_shapes.h"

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

// The samples depend on the surface alone: a rigid motion with scaling, another order of the
// faces and vertices, another starting corner of each face and reversed faces give the moved
// samples (so the refinement's objective is the same function in every pose).
TEST(SurfaceSampling, SamplesMoveWithTheSurfaceWhateverItsOrder) {
  const IndexedMesh mesh = test::mirrorTessellated(test::MirrorSymmetricShape(4), 4);
  const SurfaceSamples a = sampleSurface(mesh, 8000, 7);
  const test::RigidMotion motion = test::randomRigidMotion(5, 2.0, 1.5);
  IndexedMesh moved = test::reordered(test::transformed(mesh, motion), 9);
  for (std::size_t f = 0; f < moved.numFaces(); f += 2) std::swap(moved.triangles[f][1], moved.triangles[f][2]);
  const SurfaceSamples b = sampleSurface(moved, 8000, 7);
  ASSERT_EQ(a.points.size(), b.points.size());
  std::vector<Vec3> back;
  for (const Vec3& p : b.points) back.push_back(motion.rotation.transpose() * (p - motion.translation) / motion.scale);
  const NearestSampleIndex index(a.points);
  std::vector<int> match;
  std::vector<double> distance;
  const double diagonal = boundingBox(mesh.positions).diagonal();
  index.nearest(back, 1e-3 * diagonal, match, distance);
  std::size_t same = 0;
  for (std::size_t i = 0; i < back.size(); ++i) same += match[i] >= 0 && distance[i] < 1e-12 * diagonal;
  EXPECT_EQ(same, back.size());
  // Another seed gives other points.
  const SurfaceSamples c = sampleSurface(mesh, 8000, 8);
  index.nearest(c.points, 1e-3 * diagonal, match, distance);
  same = 0;
  for (std::size_t i = 0; i < c.points.size(); ++i) same += match[i] >= 0 && distance[i] < 1e-12 * diagonal;
  EXPECT_LT(same, c.points.size() / 100);
}

// Mirror-image faces about a symmetry plane through the centroid cannot be told apart by any
// rigid invariant: they get mirror-image samples, so an exactly symmetric mesh has an exactly
// symmetric sample set.
TEST(SurfaceSampling, MirrorSymmetricMeshHasMirrorSymmetricSamples) {
  const IndexedMesh mesh = test::mirrorTessellated(test::MirrorSymmetricShape(6), 4);
  const SurfaceSamples s = sampleSurface(mesh, 8000, 3);
  const Plane plane = test::MirrorSymmetricShape::symmetryPlane();
  std::vector<Vec3> mirrored;
  for (const Vec3& p : s.points) mirrored.push_back(plane.reflectPoint(p));
  const NearestSampleIndex index(s.points);
  std::vector<int> match;
  std::vector<double> distance;
  const double diagonal = boundingBox(mesh.positions).diagonal();
  index.nearest(mirrored, 1e-3 * diagonal, match, distance);
  std::size_t same = 0;
  for (std::size_t i = 0; i < mirrored.size(); ++i) same += match[i] >= 0 && distance[i] < 1e-12 * diagonal;
  EXPECT_GT(same, 0.99 * mirrored.size());
}

TEST(SurfaceSampling, SkipsDegenerateAndInvalidFaces) {
  IndexedMesh mesh = test::icosphere(1);
  mesh.triangles.push_back({0, 0, 1});
  mesh.triangles.push_back({0, 1, 100000});
  const SurfaceSamples s = sampleSurface(mesh, 2000, 1);
  for (int f : s.faces) EXPECT_LT(f, static_cast<int>(mesh.numFaces()) - 2);
}

// The tree holds floats: coordinates near 1e38 (and near 1e-38) are brought to a float's range
// first (unscaled, FLANN's build recurses on their infinities until the stack overflows).
TEST(NearestSampleIndex, ExactAtFarOffScales) {
  for (double scale : {1e38, 1e-40, 1.0}) {
    std::vector<Vec3> points;
    for (int i = 0; i < 200; ++i) points.push_back(scale * Vec3(std::cos(i), std::sin(1.3 * i), 0.01 * i - 1.0));
    const NearestSampleIndex index(points);
    std::vector<Vec3> queries;
    for (const Vec3& p : points) queries.push_back(p + Vec3::Constant(1e-4 * scale));
    std::vector<int> match;
    std::vector<double> distance;
    index.nearest(queries, 1e-2 * scale, match, distance);
    for (std::size_t i = 0; i < points.size(); ++i) {
      EXPECT_EQ(match[i], static_cast<int>(i)) << scale;
      EXPECT_NEAR(distance[i], std::sqrt(3.0) * 1e-4 * scale, 1e-9 * scale) << scale;
    }
  }
}

}  // namespace
}  // namespace symremesh
