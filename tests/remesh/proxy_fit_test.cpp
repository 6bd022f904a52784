// Proxy fitting (paper §3.2 step 2): the closed form is the optimum, patches enter through their
// transforms, buckets are in face order.
#include "symremesh/remesh/proxy_fit.h"

#include "shapes.h"

#include <gtest/gtest.h>

#include <random>

namespace symremesh {
namespace {

TEST(ProxyFit, BucketsListEveryLabelledFaceInIncreasingOrder) {
  const std::vector<int> labels{2, 0, -1, 2, 1, 0, 2};
  const FaceBuckets b = bucketFaces(labels, 3);
  ASSERT_EQ(b.numProxies(), 3);
  EXPECT_EQ(b.size(0), 2);
  EXPECT_EQ(b.size(1), 1);
  EXPECT_EQ(b.size(2), 3);
  EXPECT_EQ(std::vector<int>(b.begin(2), b.end(2)), (std::vector<int>{0, 3, 6}));
  EXPECT_EQ(std::vector<int>(b.begin(0), b.end(0)), (std::vector<int>{1, 5}));
}

TEST(ProxyFit, TheFittedProxyIsOptimal) {
  const FaceGeometry g = computeFaceGeometry(toSurfaceMesh(test::symmetricBlob(2)));
  // A region: the faces in a cap around +z.
  std::vector<int> labels(g.size(), -1);
  for (std::size_t f = 0; f < g.size(); ++f)
    if (g.centroid[f].z() > 0.5 * g.diagonal / 3.0) labels[f] = 0;
  const FaceBuckets b = bucketFaces(labels, 1);
  ASSERT_GT(b.size(0), 10);
  const std::vector<int> transforms(g.size(), 0);
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.05);
  for (double alpha : {0.0, 0.002, 0.5}) {
    const VsaMetric metric(g, {}, alpha);
    std::vector<Proxy> proxies(1);
    refitProxies(metric, b, transforms, proxies);
    const double best = proxies[0].error;
    EXPECT_NEAR(proxies[0].normal.norm(), 1.0, 1e-12);
    for (int trial = 0; trial < 50; ++trial) {
      Proxy q = proxies[0];
      q.normal = (q.normal + Vec3(noise(rng), noise(rng), noise(rng))).normalized();
      if (alpha > 0.0) q.center += 0.1 * Vec3(noise(rng), noise(rng), noise(rng));
      double e = 0.0;
      for (const int* f = b.begin(0); f != b.end(0); ++f) e += metric.error(*f, 0, q);
      EXPECT_GE(e, best * (1.0 - 1e-12)) << "alpha " << alpha;
    }
  }
}

TEST(ProxyFit, AMirrorPatchFitsLikeItsOriginal) {
  // symmetricBlob is exactly symmetric about x = 0: a patch on x > 0 plus its mirror image on
  // x < 0 (transform 1) fits the same proxy as the patch alone, with twice the error.
  const FaceGeometry g = computeFaceGeometry(toSurfaceMesh(test::symmetricBlob(2)));
  const Plane plane(Vec3::UnitX(), 0.0);
  const VsaMetric metric(g, {plane}, 0.002);
  std::vector<int> alone(g.size(), -1), both(g.size(), -1), transforms(g.size(), 0);
  for (std::size_t f = 0; f < g.size(); ++f) {
    const Vec3& c = g.centroid[f];
    if (std::abs(c.x()) > 0.3 && c.y() > 0.2) {
      both[f] = 0;
      if (c.x() > 0.0) alone[f] = 0;
      else transforms[f] = 1;
    }
  }
  std::vector<Proxy> pa(1), pb(1);
  refitProxies(metric, bucketFaces(alone, 1), transforms, pa);
  refitProxies(metric, bucketFaces(both, 1), transforms, pb);
  EXPECT_LT((pa[0].normal - pb[0].normal).norm(), 1e-9);
  EXPECT_LT((pa[0].center - pb[0].center).norm(), 1e-9);
  EXPECT_NEAR(pb[0].error, 2.0 * pa[0].error, 1e-9 * pb[0].error);
  EXPECT_NEAR(totalError(pb), pb[0].error, 0.0);
}

}  // namespace
}  // namespace symremesh
