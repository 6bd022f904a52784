// Symmetry error and strength of a plane (symmetry_error.h). Landing: reflect the queries, find
// the nearest target sample within the radius, walk from that sample's face to the closest point
// of the surface. Measures: support, RMS error and the graded, weighted strength, summed serially
// in query order (identical for any thread count).
#include "symremesh/detect/symmetry_error.h"

#include "symremesh/core/errors.h"
#include "symremesh/core/parallel.h"

#include <cmath>

namespace symremesh {

void SymmetryErrorOptions::validate() const {
  if (!(exactBound > 0.0 && supportBound > exactBound)) {
    throw UsageError("symmetry error bounds must satisfy 0 < exactBound < supportBound");
  }
  if (!(minNormalCosine >= 0.0 && minNormalCosine <= 1.0)) {
    throw UsageError("symmetry error minNormalCosine must be in [0, 1]");
  }
}

SymmetryMeasure::SymmetryMeasure(const SurfaceSamples& queries, const NearestSampleIndex& index,
                                 const std::vector<int>& targetFaces, double targetSpacing,
                                 const SurfaceProjection& surface, double diagonal,
                                 const SymmetryErrorOptions& options)
    : queries_(queries), index_(index), targetFaces_(targetFaces), surface_(surface),
      spacing_(targetSpacing), diagonal_(diagonal), supportBound_(options.supportBound * diagonal),
      exactBound_(options.exactBound * diagonal), options_(options) {
  options.validate();
}

void SymmetryMeasure::land(const Plane& plane, double radius, Landing& out) const {
  const std::size_t n = queries_.points.size();
  out.face.assign(n, -1);
  out.point.assign(n, Vec3::Zero());
  out.distance.assign(n, 0.0);
  if (n == 0 || index_.size() == 0) return;
  std::vector<Vec3> reflected(n);
  for (std::size_t i = 0; i < n; ++i) reflected[i] = plane.reflectPoint(queries_.points[i]);
  std::vector<int> match;
  std::vector<double> sampleDistance;
  index_.nearest(reflected, radius, match, sampleDistance);
  parallelFor(n, [&](std::size_t i) {
    if (match[i] < 0) return;
    const SurfaceProjection::Closest c = surface_.closest(reflected[i], targetFaces_[match[i]]);
    out.face[i] = c.face;
    out.point[i] = c.point;
    out.distance[i] = std::sqrt(c.squaredDistance);
  }, 256);
}

void SymmetryMeasure::reland(const Plane& plane, Landing& landing) const {
  parallelFor(landing.face.size(), [&](std::size_t i) {
    if (landing.face[i] < 0) return;
    const SurfaceProjection::Closest c = surface_.closest(plane.reflectPoint(queries_.points[i]), landing.face[i]);
    landing.face[i] = c.face;
    landing.point[i] = c.point;
    landing.distance[i] = std::sqrt(c.squaredDistance);
  }, 256);
}

bool SymmetryMeasure::normalsAgree(const Plane& plane, const Landing& landing, std::size_t i) const {
  return std::abs(plane.reflectVector(queries_.normals[i]).dot(surface_.normal(landing.face[i]))) >=
         options_.minNormalCosine;
}

SymmetryError SymmetryMeasure::evaluate(const Plane& plane, const Landing& landing) const {
  SymmetryError out;
  const std::size_t n = queries_.points.size();
  if (n == 0) return out;
  const double logRange = std::log(supportBound_ / exactBound_);
  double sum2 = 0.0, graded = 0.0, sensitivity = 0.0;
  std::size_t supported = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double s = std::abs(plane.normal().dot(queries_.normals[i]));
    sensitivity += s;
    if (landing.face[i] < 0) continue;
    const double d = landing.distance[i];
    if (d >= supportBound_ || !normalsAgree(plane, landing, i)) continue;
    ++supported;
    sum2 += d * d;
    graded += s * (d <= exactBound_ ? 1.0 : std::log(supportBound_ / d) / logRange);
  }
  out.support = static_cast<double>(supported) / static_cast<double>(n);
  out.error = supported > 0 ? std::sqrt(sum2 / static_cast<double>(supported)) : 0.0;
  out.strength = sensitivity > 0.0 ? graded / sensitivity : 0.0;
  return out;
}

SymmetryError SymmetryMeasure::measure(const Plane& plane) const {
  Landing landing;
  land(plane, supportRadius(), landing);
  return evaluate(plane, landing);
}

}  // namespace symremesh
