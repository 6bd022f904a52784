// The VSA metrics (paper §3.6): zero at the face's own plane, L2,1 at α = 0, scale invariance,
// the moment form equal to the sum of face errors, transforms acting as reflections of the proxy.
#include "symremesh/remesh/vsa_metric.h"

#include "shapes.h"

#include <gtest/gtest.h>

namespace symremesh {
namespace {

Proxy someProxy() {
  Proxy p;
  p.center = Vec3(0.1, -0.2, 0.3);
  p.normal = Vec3(0.3, 0.5, -0.8).normalized();
  return p;
}

TEST(VsaMetric, FaceGeometryMatchesTheMesh) {
  const IndexedMesh indexed = test::symmetricBlob(2);
  const FaceGeometry g = computeFaceGeometry(toSurfaceMesh(indexed));
  ASSERT_EQ(g.size(), indexed.numFaces());
  EXPECT_NEAR(g.totalArea, surfaceArea(indexed), 1e-12 * g.totalArea);
  EXPECT_NEAR(g.averageArea * g.size(), g.totalArea, 1e-12 * g.totalArea);
  for (std::size_t f = 0; f < g.size(); ++f) {
    EXPECT_NEAR(g.area[f], triangleArea(indexed, f), 1e-14);
    EXPECT_NEAR(g.normal[f].norm(), 1.0, 1e-12);
    EXPECT_GT(g.normal[f].dot(g.centroid[f]), 0.0);  // outward on a star-shaped blob
  }
}

TEST(VsaMetric, ZeroAtTheFacesOwnPlaneAndL21AtAlphaZero) {
  const FaceGeometry g = computeFaceGeometry(toSurfaceMesh(test::symmetricBlob(1)));
  const VsaMetric combined(g, {}, 0.002), l21(g, {}, 0.0);
  const Proxy other = someProxy();
  for (int f = 0; f < static_cast<int>(g.size()); ++f) {
    Proxy own;
    own.center = g.centroid[f];
    own.normal = g.normal[f];
    EXPECT_NEAR(combined.error(f, 0, own), 0.0, 1e-18);
    const double expected = g.area[f] * g.averageArea * (g.normal[f] - other.normal).squaredNorm();
    EXPECT_NEAR(l21.error(f, 0, other), expected, 1e-12 * expected);
    EXPECT_GT(combined.error(f, 0, other), 0.0);
  }
}

TEST(VsaMetric, ScaleInvariantUpToTheFourthPower) {
  const double s = 3.0;
  test::RigidMotion scaling;
  scaling.scale = s;
  const IndexedMesh mesh = test::symmetricBlob(1);
  const FaceGeometry g = computeFaceGeometry(toSurfaceMesh(mesh));
  const FaceGeometry gs = computeFaceGeometry(toSurfaceMesh(test::transformed(mesh, scaling)));
  const VsaMetric m(g, {}, 0.3), ms(gs, {}, 0.3);
  Proxy p = someProxy(), ps = p;
  ps.center *= s;
  for (int f = 0; f < static_cast<int>(g.size()); ++f) {
    const double e = m.error(f, 0, p);
    EXPECT_NEAR(ms.error(f, 0, ps), s * s * s * s * e, 1e-9 * s * s * s * s * e);
  }
}

TEST(VsaMetric, MomentsGiveTheSumOfFaceErrors) {
  const FaceGeometry g = computeFaceGeometry(toSurfaceMesh(test::symmetricBlob(2)));
  const std::vector<Plane> planes{Plane(Vec3::UnitX(), 0.0)};
  for (double alpha : {0.0, 0.002, 0.4, 1.0}) {
    const VsaMetric metric(g, planes, alpha);
    const Proxy p = someProxy();
    ProxyMoments m;
    double sum = 0.0;
    for (int f = 0; f < static_cast<int>(g.size()); f += 3) {
      const int t = f % 2;
      m += metric.moments(f, t);
      sum += metric.error(f, t, p);
    }
    EXPECT_NEAR(metric.error(m, p), sum, 1e-9 * sum) << "alpha " << alpha;
  }
}

TEST(VsaMetric, ATransformActsAsTheReflectedProxy) {
  const FaceGeometry g = computeFaceGeometry(toSurfaceMesh(test::symmetricBlob(1)));
  const Plane plane(Vec3(1.0, 0.2, -0.1), 0.05);
  const VsaMetric metric(g, {plane}, 0.01);
  const Proxy p = someProxy();
  Proxy reflected = p;
  reflected.center = plane.reflectPoint(p.center);
  reflected.normal = plane.reflectVector(p.normal);
  for (int f = 0; f < static_cast<int>(g.size()); ++f) {
    const double e = metric.error(f, 1, p);
    EXPECT_NEAR(metric.error(f, 0, reflected), e, 1e-12 * (1.0 + e));
  }
}

}  // namespace
}  // namespace symremesh
