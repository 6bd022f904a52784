// Per-face and total support of a plane (see plane_support.h). Phases: (1) test points: every
// sample plus every face centroid (so faces too small to hold a sample still get a value),
// reflected; (2) their nearest samples (the tree, or walks from the seeds' answers), acceptance by
// distance and normal agreement; (3) per-face fraction, area-weighted total.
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

namespace {

// The test points of a mesh: every sample, then every face centroid (so faces too small to hold a
// sample still get a value), with their normals; centroids of degenerate faces unusable.
struct TestPoints {
  std::vector<Vec3> points, normals;
  std::vector<unsigned char> usable;
};

TestPoints testPoints(const IndexedMesh& mesh, const SurfaceSamples& samples) {
  const std::size_t numSamples = samples.points.size(), numFaces = mesh.numFaces();
  TestPoints t;
  t.points = samples.points;
  t.normals = samples.normals;
  t.points.resize(numSamples + numFaces, Vec3::Zero());
  t.normals.resize(numSamples + numFaces, Vec3::Zero());
  t.usable.assign(numSamples + numFaces, 1);
  parallelFor(numFaces, [&](std::size_t f) {
    const Vec3 normal = faceNormal(mesh, f);
    if (normal.isZero()) {
      t.usable[numSamples + f] = 0;
      return;
    }
    const auto& tri = mesh.triangles[f];
    t.points[numSamples + f] =
        (mesh.positions[tri[0]] + mesh.positions[tri[1]] + mesh.positions[tri[2]]) / 3.0;
    t.normals[numSamples + f] = normal;
  });
  return t;
}

// Phases 2 and 3 of either search: acceptance of each reflected test point given its nearest
// sample (match, within `reach`), then per-face fractions and the area-weighted total.
PlaneSupport supportFrom(const IndexedMesh& mesh, const Plane& plane, const SurfaceSamples& samples,
                         const std::vector<Vec3>& normals, const std::vector<unsigned char>& usable,
                         const std::vector<Vec3>& reflected,
                         const std::vector<int>& match, const std::vector<double>& distance,
                         double bound, double reach, const SupportOptions& options) {
  const std::size_t numFaces = mesh.numFaces(), numSamples = samples.points.size();
  PlaneSupport out;
  out.faceSupport.assign(numFaces, 0.0f);
  std::vector<unsigned char> accepted(reflected.size(), 0);
  parallelFor(reflected.size(), [&](std::size_t i) {
    if (!usable[i] || match[i] < 0 || distance[i] > reach) return;
    const Vec3& nq = samples.normals[match[i]];
    if (std::abs(nq.dot(reflected[i] - samples.points[match[i]])) >= bound) return;
    accepted[i] = std::abs(plane.reflectVector(normals[i]).dot(nq)) >= options.minNormalCosine;
  });
  // Per-face fractions (samples are grouped by face in sampleSurface's order, but do not rely on
  // it: count per face), then the area-weighted total.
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

// Two bounds: the reflected point must lie within `bound` of the surface along the matched
// sample's normal (point-to-plane: not limited by the sample spacing) and within a few sample
// spacings of that sample (so that the match is a neighbour, not a far tangent plane).
double reachOf(const SurfaceSamples& samples, double bound) {
  return std::max(bound, 2.5 * std::sqrt(samples.areaPerSample));
}

}  // namespace

PlaneSupport measureSupport(const IndexedMesh& mesh, const Plane& plane,
                            const SurfaceSamples& samples, const NearestSampleIndex& index,
                            double diagonal, const SupportOptions& options) {
  options.validate();
  if (mesh.numFaces() == 0 || index.size() == 0) return {0.0, std::vector<float>(mesh.numFaces(), 0.0f)};
  const double bound = options.distanceBound * diagonal;
  const double reach = reachOf(samples, bound);
  // Phase 1: the test points, reflected; phase 2: their nearest samples in the tree.
  const TestPoints t = testPoints(mesh, samples);
  std::vector<Vec3> reflected(t.points.size());
  parallelFor(t.points.size(), [&](std::size_t i) { reflected[i] = plane.reflectPoint(t.points[i]); });
  std::vector<int> match;
  std::vector<double> distance;
  index.nearest(reflected, reach, match, distance);
  return supportFrom(mesh, plane, samples, t.normals, t.usable, reflected, match, distance, bound, reach,
                     options);
}

SupportMeasure::SupportMeasure(const IndexedMesh& mesh, const SurfaceSamples& samples,
                               const NearestSampleIndex& index, const SurfaceSamples& seeds,
                               double diagonal, const SupportOptions& options)
    : mesh_(mesh), samples_(samples), index_(index), seeds_(seeds), diagonal_(diagonal), options_(options) {
  options.validate();
  // The test points and, for each, the nearest seed (plane-independent: found once).
  TestPoints t = testPoints(mesh, samples);
  points_ = std::move(t.points);
  normals_ = std::move(t.normals);
  usable_ = std::move(t.usable);
  if (seeds.points.empty()) return;
  const NearestSampleIndex seedIndex(seeds.points);
  std::vector<double> unused;
  seedIndex.nearest(points_, diagonal, seedOf_, unused);
}

PlaneSupport SupportMeasure::measure(const Plane& plane) const {
  const std::size_t numFaces = mesh_.numFaces();
  if (numFaces == 0 || index_.size() == 0) return {0.0, std::vector<float>(numFaces, 0.0f)};
  const double bound = options_.distanceBound * diagonal_;
  const double reach = reachOf(samples_, bound);
  // Phase 1: the seeds' reflections in the tree (as far as four reaches: a reflection that far
  // from the surface starts walks that end beyond reach anyway), then every test point's
  // reflection walked from the answer for its seed (the tree within reach, which rejects far
  // points quickly, for those whose seed found nothing).
  std::vector<Vec3> seedReflected(seeds_.points.size());
  for (std::size_t q = 0; q < seeds_.points.size(); ++q) seedReflected[q] = plane.reflectPoint(seeds_.points[q]);
  std::vector<int> seedMatch;
  std::vector<double> seedDistance;
  index_.nearest(seedReflected, 4.0 * reach, seedMatch, seedDistance);
  std::vector<Vec3> reflected(points_.size());
  std::vector<int> match(points_.size(), -1);
  parallelFor(points_.size(), [&](std::size_t i) {
    reflected[i] = plane.reflectPoint(points_[i]);
    if (!seedOf_.empty() && seedOf_[i] >= 0) match[i] = seedMatch[seedOf_[i]];
  });
  std::vector<double> distance;
  index_.nearestFrom(reflected, reach, match, distance);
  return supportFrom(mesh_, plane, samples_, normals_, usable_, reflected, match, distance, bound, reach,
                     options_);
}

}  // namespace symremesh
