// Fitting proxies to their regions (VSA's "proxy fitting" step, paper §3.2 step 2): every patch
// of a proxy is mapped into the proxy's frame by its transform, then the closed-form optimum of
// the metric (vsa_metric.h) is taken over all patches together.
#pragma once

#include "symremesh/remesh/vsa_metric.h"

#include <vector>

namespace symremesh {

// The faces of every proxy, in increasing face index (a counting sort of the labels): the order
// in which sums over a proxy are taken, so they do not depend on the thread count.
struct FaceBuckets {
  std::vector<int> offsets;  // numProxies + 1 entries; proxy p owns faces[offsets[p], offsets[p+1])
  std::vector<int> faces;

  int numProxies() const { return static_cast<int>(offsets.size()) - 1; }
  int size(int p) const { return offsets[p + 1] - offsets[p]; }
  const int* begin(int p) const { return faces.data() + offsets[p]; }
  const int* end(int p) const { return faces.data() + offsets[p + 1]; }
  // Proxies per parallel chunk, so a chunk holds about `facesPerChunk` faces (4 at least): on a
  // small mesh with many proxies, finer chunks cost more in waking threads than they save.
  std::size_t grain(std::size_t facesPerChunk = 4096) const {
    const std::size_t perChunk = faces.empty() ? 4 : facesPerChunk * offsets.size() / faces.size();
    return perChunk > 4 ? perChunk : 4;
  }
};

// faceProxy[f] in [0, numProxies) or -1 (unlabelled faces are left out).
FaceBuckets bucketFaces(const std::vector<int>& faceProxy, int numProxies);

// The optimal proxy for the moments; `previous` supplies the normal when the area-weighted
// normal sum vanishes (and the centre when the area does).
Proxy fitProxy(const ProxyMoments& moments, const FaceGeometry& faces, const Proxy& previous);

// Moments of proxy p's faces, each mapped by its own transform.
ProxyMoments proxyMoments(const VsaMetric& metric, const FaceBuckets& buckets,
                          const std::vector<int>& faceTransform, int p);

// Refits every proxy with at least one face (in parallel over proxies) and sets each proxy's
// error to the sum of its face errors. Proxies without faces keep their plane, error 0.
void refitProxies(const VsaMetric& metric, const FaceBuckets& buckets,
                  const std::vector<int>& faceTransform, std::vector<Proxy>& proxies);

// Sum of the proxies' errors, in proxy order.
double totalError(const std::vector<Proxy>& proxies);

}  // namespace symremesh
