#include "symremesh/detect/symmetry_transform.h"

#include "symremesh/core/parallel.h"
#include "shapes.h"
#include "symmetry_shapes.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace symremesh {
namespace {

struct Fixture {
  GridFunction f;
  explicit Fixture(const IndexedMesh& mesh, int n = 32) {
    GridFunctionOptions o;
    o.gridSize = n;
    const BoundingBox box = boundingBox(mesh.positions);
    double r = 0.0;
    for (const Vec3& p : mesh.positions) r = std::max(r, (p - box.center()).norm());
    f = computeGridFunction(sampleSurface(mesh, 80000, 2), box.center(), r, o);
  }
};

TEST(HemisphereDirections, UnitUpperAndSpread) {
  const std::vector<Vec3> d = hemisphereDirections(500);
  ASSERT_EQ(d.size(), 500u);
  double worst = 1.0;
  for (const Vec3& v : d) {
    EXPECT_NEAR(v.norm(), 1.0, 1e-12);
    EXPECT_GE(v.z(), 0.0);
  }
  // Every direction of a finer set has a neighbour within ~1.5 spacings.
  for (const Vec3& probe : hemisphereDirections(3000)) {
    double best = -1.0;
    for (const Vec3& v : d) best = std::max(best, std::abs(v.dot(probe)));
    worst = std::min(worst, best);
  }
  EXPECT_GT(worst, std::cos(1.5 * hemisphereSpacing(500)));
}

TEST(SymmetryTransform, ValuesInUnitIntervalAndMaximalAtTheMirrorPlane) {
  const Fixture fx(test::mirrorTessellated(test::MirrorSymmetricShape(4), 4));
  const SymmetryTransform t(fx.f);
  const std::vector<Vec3> dirs = hemisphereDirections(300);
  const std::vector<float> v = t.evaluate(dirs);
  float best = 0.0f;
  for (float x : v) {
    ASSERT_GE(x, 0.0f);
    ASSERT_LE(x, 1.0f + 1e-4f);
    best = std::max(best, x);
  }
  const Plane truth = test::MirrorSymmetricShape::symmetryPlane();
  const std::vector<float> row = t.evaluate({truth.normal()});
  const double atTruth = t.interpolate(row.data(), truth);
  EXPECT_GT(atTruth, 0.97);
  EXPECT_GE(atTruth, best - 1e-3);
}

TEST(SymmetryTransform, SymmetricInDirectionSignAndOffset) {
  // (n, rho) and (-n, -rho) are one plane: the rows are reverses of each other.
  const Fixture fx(test::symmetricBlob(3));
  const SymmetryTransform t(fx.f);
  const Vec3 n = Vec3(0.3, -0.5, 0.8).normalized();
  const std::vector<float> v = t.evaluate({n, -n});
  const int m = t.numOffsets();
  for (int i = 0; i < m; ++i) EXPECT_NEAR(v[i], v[m + (m - 1 - i)], 2e-3);
}

TEST(SymmetryTransform, SameBitsForAnyThreadCount) {
  const Fixture fx(test::symmetricBlob(3));
  const SymmetryTransform t(fx.f);
  const std::vector<Vec3> dirs = hemisphereDirections(64);
  std::vector<float> serial, parallel;
  {
    const ThreadLimit one(1);
    serial = t.evaluate(dirs);
  }
  parallel = t.evaluate(dirs);
  EXPECT_EQ(serial, parallel);
}

}  // namespace
}  // namespace symremesh
