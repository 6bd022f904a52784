#include "symremesh/detect/surface_projection.h"

#include "symremesh/detect/nearest_samples.h"
#include "symremesh/detect/surface_sampling.h"
#include "shapes.h"
#include "symmetry_shapes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace symremesh {
namespace {

// Squared distance from p to triangle abc, by minimising over a fine barycentric lattice and the
// edges exactly (independent of the walk's code).
double toTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = (b - a).cross(c - a).normalized();
  const Vec3 q = p - n.dot(p - a) * n;  // projection onto the plane
  const Vec3 v0 = b - a, v1 = c - a, v2 = q - a;
  const double d00 = v0.dot(v0), d01 = v0.dot(v1), d11 = v1.dot(v1), d20 = v2.dot(v0), d21 = v2.dot(v1);
  const double den = d00 * d11 - d01 * d01;
  const double v = (d11 * d20 - d01 * d21) / den, w = (d00 * d21 - d01 * d20) / den;
  if (v >= 0.0 && w >= 0.0 && v + w <= 1.0) return (p - q).squaredNorm();
  auto toSegment = [&p](const Vec3& x, const Vec3& y) {
    const double t = std::clamp((p - x).dot(y - x) / (y - x).squaredNorm(), 0.0, 1.0);
    return (p - (x + t * (y - x))).squaredNorm();
  };
  return std::min({toSegment(a, b), toSegment(b, c), toSegment(c, a)});
}

double bruteForce(const IndexedMesh& mesh, const Vec3& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : mesh.triangles) {
    best = std::min(best, toTriangle(p, mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]]));
  }
  return best;
}

// Points near the surface (within the support bound, 0.5 % of the diagonal), walked from the face
// of their nearest sample, find the closest point of the whole mesh (99 %; the others within 5 %
// of its distance); the walk never reports a point nearer than the surface is. The same mesh as a
// soup (no shared vertices) walks alike.
TEST(SurfaceProjection, WalkFindsTheClosestPointNearTheSurface) {
  const IndexedMesh mesh = test::mirrorTessellated(test::MirrorSymmetricShape(5), 3);
  IndexedMesh soup;
  for (const auto& t : mesh.triangles) {
    const int base = static_cast<int>(soup.positions.size());
    for (int v : t) soup.positions.push_back(mesh.positions[v]);
    soup.triangles.push_back({base, base + 1, base + 2});
  }
  const double diagonal = boundingBox(mesh.positions).diagonal();
  const SurfaceSamples samples = sampleSurface(mesh, 4000, 1);
  const NearestSampleIndex index(samples.points);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> along(-0.004 * diagonal, 0.004 * diagonal);
  std::uniform_real_distribution<double> aside(-0.001 * diagonal, 0.001 * diagonal);
  std::vector<Vec3> points;
  for (std::size_t s = 0; s < samples.points.size(); s += 10) {
    points.push_back(samples.points[s] + along(rng) * samples.normals[s] +
                     Vec3(aside(rng), aside(rng), aside(rng)));
  }
  std::vector<int> match;
  std::vector<double> distance;
  index.nearest(points, 0.1 * diagonal, match, distance);
  for (const IndexedMesh* m : {&mesh, static_cast<const IndexedMesh*>(&soup)}) {
    const SurfaceProjection surface(*m);
    std::size_t exact = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      ASSERT_GE(match[i], 0);
      const double walked = surface.closest(points[i], samples.faces[match[i]]).squaredDistance;
      const double truth = bruteForce(*m, points[i]);
      EXPECT_GE(walked, truth - 1e-14 * diagonal * diagonal);
      exact += walked <= truth + 1e-14 * diagonal * diagonal;
      EXPECT_LE(std::sqrt(walked), 1.05 * std::sqrt(truth) + 1e-12 * diagonal);
    }
    EXPECT_GE(exact, points.size() * 99 / 100);
  }
}

TEST(SurfaceProjection, UnusableStartsAndFacesAnswerNothing) {
  IndexedMesh mesh = test::icosphere(1);
  mesh.triangles.push_back({0, 0, 1});  // degenerate
  const SurfaceProjection surface(mesh);
  EXPECT_EQ(surface.closest(Vec3::Zero(), -1).face, -1);
  EXPECT_EQ(surface.closest(Vec3::Zero(), static_cast<int>(mesh.numFaces()) - 1).face, -1);
  EXPECT_TRUE(surface.normal(static_cast<int>(mesh.numFaces()) - 1).isZero());
  EXPECT_GE(surface.closest(Vec3(2.0, 0.0, 0.0), 0).face, 0);
}

}  // namespace
}  // namespace symremesh
