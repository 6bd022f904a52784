// Proxy fitting (paper §3.2, step 2; Cohen-Steiner et al. 2004): for L2,1 the optimal normal
// is the normalised area-weighted normal sum and the centre is bookkeeping (the area-weighted
// centroid); the combined metric's position term is minimised by that same centroid, so one closed
// form serves every α. Patches enter mapped into the proxy frame by their transforms.
#include "symremesh/remesh/proxy_fit.h"

#include "symremesh/core/parallel.h"

namespace symremesh {

FaceBuckets bucketFaces(const std::vector<int>& faceProxy, int numProxies) {
  FaceBuckets b;
  b.offsets.assign(static_cast<std::size_t>(numProxies) + 1, 0);
  for (int p : faceProxy)
    if (p >= 0) ++b.offsets[p + 1];
  for (int p = 0; p < numProxies; ++p) b.offsets[p + 1] += b.offsets[p];
  b.faces.resize(b.offsets.back());
  std::vector<int> cursor(b.offsets.begin(), b.offsets.end() - 1);
  for (std::size_t f = 0; f < faceProxy.size(); ++f)
    if (faceProxy[f] >= 0) b.faces[cursor[faceProxy[f]]++] = static_cast<int>(f);
  return b;
}

Proxy fitProxy(const ProxyMoments& m, const FaceGeometry& faces, const Proxy& previous) {
  Proxy p = previous;
  if (m.area > 0.0) p.center = faces.origin + m.areaCentroid / m.area;
  const double norm = m.areaNormal.norm();
  if (norm > 1e-300) p.normal = m.areaNormal / norm;
  return p;
}

ProxyMoments proxyMoments(const VsaMetric& metric, const FaceBuckets& buckets,
                          const std::vector<int>& faceTransform, int p) {
  ProxyMoments m;
  for (const int* f = buckets.begin(p); f != buckets.end(p); ++f)
    m += metric.moments(*f, faceTransform[*f]);
  return m;
}

void refitProxies(const VsaMetric& metric, const FaceBuckets& buckets,
                  const std::vector<int>& faceTransform, std::vector<Proxy>& proxies) {
  parallelFor(
      proxies.size(),
      [&](std::size_t i) {
        const int p = static_cast<int>(i);
        if (buckets.size(p) == 0) {
          proxies[p].error = 0.0;
          return;
        }
        // Phase 1: the optimum over all patches, each in the proxy frame.
        Proxy fitted = fitProxy(proxyMoments(metric, buckets, faceTransform, p), metric.faces(),
                                proxies[p]);
        // Phase 2: its error as the plain sum of face errors (no cancellation).
        double error = 0.0;
        for (const int* f = buckets.begin(p); f != buckets.end(p); ++f)
          error += metric.error(*f, faceTransform[*f], fitted);
        fitted.error = error;
        proxies[p] = fitted;
      },
      buckets.grain());
}

double totalError(const std::vector<Proxy>& proxies) {
  double sum = 0.0;
  for (const Proxy& p : proxies) sum += p.error;
  return sum;
}

}  // namespace symremesh
