// Per-face and total support of a plane (see plane_support.h). Phases: (1) test points: every
// sample plus every face centroid (so faces too small to hold a sample still get a value);
// (2) reflect, nearest sample, accept by distance and normal agreement; (3) per-face fraction,
// area-weighted total.
#include "symremesh/detect/plane_support.h"

#include "symremesh/core/errors.h"
#include "symremesh/core/parallel.h"

#include <algorithm>
#include <cmath>

namespace symremesh {

void SupportOptions::validate() const {
  if (!(distanceBound > 0.0)) throw UsageError("support distanceBound must be > 0");
  if (!(minNormalCosine >= 0.0 && minNormalCosine <= 1.0)) {
    throw UsageError("support minNormalCosine must be in [0, 1]");
  }
}

PlaneSupport measureSupport(const IndexedMesh& mesh, const Plane& plane,
                            const SurfaceSamples& samples, const NearestSampleIndex& index,
                            double diagonal, const SupportOptions& options) {
  options.validate();
  const std::size_t numFaces = mesh.numFaces();
  const std::size_t numSamples = samples.points.size();
  PlaneSupport out;
  out.faceSupport.assign(numFaces, 0.0f);
  if (numFaces == 0 || index.size() == 0) return out;
  // Two bounds: the reflected point must lie within `bound` of the surface along the matched
  // sample's normal (point-to-plane: not limited by the sample spacing) and within a few sample
  // spacings of that sample (so that the match is a neighbour, not a far tangent plane).
  const double bound = options.distanceBound * diagonal;
  const double reach = std::max(bound, 2.5 * std::sqrt(samples.areaPerSample));

  // Phase 1: test points (reflected) and their normals: samples first, then face centroids.
  std::vector<Vec3> reflected(numSamples + numFaces);
  std::vector<Vec3> normals(numSamples + numFaces);
  std::vector<unsigned char> usable(numSamples + numFaces, 1);
  parallelFor(numSamples, [&](std::size_t s) {
    reflected[s] = plane.reflectPoint(samples.points[s]);
    normals[s] = plane.reflectVector(samples.normals[s]);
  });
  parallelFor(numFaces, [&](std::size_t f) {
    const Vec3 normal = faceNormal(mesh, f);
    if (normal.isZero()) {
      usable[numSamples + f] = 0;
      reflected[numSamples + f] = Vec3::Zero();
      return;
    }
    const auto& t = mesh.triangles[f];
    const Vec3 centroid = (mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]) / 3.0;
    reflected[numSamples + f] = plane.reflectPoint(centroid);
    normals[numSamples + f] = plane.reflectVector(normal);
  });

  // Phase 2: nearest samples and acceptance.
  std::vector<int> match;
  std::vector<double> distance;
  index.nearest(reflected, reach, match, distance);
  std::vector<unsigned char> accepted(reflected.size(), 0);
  parallelFor(reflected.size(), [&](std::size_t i) {
    if (!usable[i] || match[i] < 0) return;
    const Vec3& nq = samples.normals[match[i]];
    if (std::abs(nq.dot(reflected[i] - samples.points[match[i]])) >= bound) return;
    accepted[i] = std::abs(normals[i].dot(nq)) >= options.minNormalCosine;
  });

  // Phase 3: per-face fractions (samples are grouped by face in sampleSurface's order, but do not
  // rely on it: count per face), then the area-weighted total.
  std::vector<std::uint32_t> hits(numFaces, 0), tests(numFaces, 0);
  for (std::size_t s = 0; s < numSamples; ++s) {
    const int f = samples.faces[s];
    ++tests[f];
    hits[f] += accepted[s];
  }
  for (std::size_t f = 0; f < numFaces; ++f) {
    if (!usable[numSamples + f]) continue;
    ++tests[f];
    hits[f] += accepted[numSamples + f];
    out.faceSupport[f] = static_cast<float>(hits[f]) / static_cast<float>(tests[f]);
  }
  double weighted = 0.0, total = 0.0;
  for (std::size_t f = 0; f < numFaces; ++f) {
    if (!usable[numSamples + f]) continue;
    const double a = triangleArea(mesh, f);
    weighted += a * out.faceSupport[f];
    total += a;
  }
  out.support = total > 0.0 ? weighted / total : 0.0;
  return out;
}

}  // namespace symremesh
