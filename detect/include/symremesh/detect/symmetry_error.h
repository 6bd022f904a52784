// The symmetry error of a plane on the surface, and the exact-aware measure that ranks the
// planes. The query points are reflected and measured against the mesh itself
// (surface_projection.h), so an exact symmetry measures ~1e-12 of the diagonal where the nearest
// sample or its tangent plane would measure the sample spacing or the curvature between samples.
//
// `strength`, the ranking measure, is a support graded by exactness and weighted by how much
// each point tests the plane:
//   strength = sum_i s_i k(d_i) / sum_i s_i,   s_i = |N . n_i|,
//   k(d) = 1 for d <= exactBound, log(supportBound / d) / log(supportBound / exactBound) between,
//          0 for d >= supportBound or when the reflected normal disagrees with the surface's,
// with N the plane's normal, n_i the query's surface normal and d_i the distance of its
// reflection to the surface. The grading makes an exact symmetry outrank an approximate one of
// similar support: off by 1.4e-4 of the diagonal, k = 0.42. The weight s_i is the rate at which
// d_i changes when the plane moves along N: a point whose surface is perpendicular to the plane
// reflects onto its own tangent plane for every nearby plane and certifies none of them, and
// without the weight the interior of any flat face would count as an exact symmetry of every
// plane perpendicular to it.
#pragma once

#include "symremesh/core/plane.h"
#include "symremesh/detect/nearest_samples.h"
#include "symremesh/detect/surface_projection.h"
#include "symremesh/detect/surface_sampling.h"

#include <vector>

namespace symremesh {

struct SymmetryErrorOptions {
  double supportBound = 0.005;   // supported: reflection this near the surface, fraction of diagonal
  double exactBound = 1e-6;      // exact: this near (k = 1), fraction of the diagonal; a 6-digit
                                 // or float32 file of an exact symmetry is exact at this level
  double minNormalCosine = 0.5;  // |cos| between the reflected normal and the surface's

  // Throws UsageError naming the offending field.
  void validate() const;
};

struct SymmetryError {
  double error = 0.0;     // RMS distance of the supported reflections to the surface, absolute
  double support = 0.0;   // fraction of the queries supported, in [0, 1]
  double strength = 0.0;  // the ranking measure above, in [0, 1]
};

// Where the reflected queries land on the surface.
struct Landing {
  std::vector<int> face;         // closest face, -1 when no sample was within reach
  std::vector<Vec3> point;       // closest point of the surface
  std::vector<double> distance;  // to it
};

// The queries, the surface and the bounds, set up once per mesh; every call is const.
class SymmetryMeasure {
 public:
  // `queries` are reflected; the walk on `surface` starts at the face of the nearest sample of
  // `index` (whose faces are `targetFaces`, about `targetSpacing` apart). Throws UsageError for
  // invalid options.
  SymmetryMeasure(const SurfaceSamples& queries, const NearestSampleIndex& index,
                  const std::vector<int>& targetFaces, double targetSpacing,
                  const SurfaceProjection& surface, double diagonal, const SymmetryErrorOptions& options);

  SymmetryError measure(const Plane& plane) const;

  // The pieces, for the refinement on the surface: landings from the nearest samples within
  // `radius` (absolute), landings walked from the previous ones' faces (for a plane that moved a
  // little), and the measures of a plane from landings made with it within supportRadius().
  void land(const Plane& plane, double radius, Landing& out) const;
  void reland(const Plane& plane, Landing& landing) const;
  SymmetryError evaluate(const Plane& plane, const Landing& landing) const;
  // |cos| test of query i's reflected normal against the normal where it landed.
  bool normalsAgree(const Plane& plane, const Landing& landing, std::size_t i) const;

  double supportRadius() const { return supportBound_ + 2.5 * spacing_; }
  double diagonal() const { return diagonal_; }
  const SurfaceSamples& queries() const { return queries_; }
  const SurfaceProjection& surface() const { return surface_; }
  const SymmetryErrorOptions& options() const { return options_; }

 private:
  const SurfaceSamples& queries_;
  const NearestSampleIndex& index_;
  const std::vector<int>& targetFaces_;
  const SurfaceProjection& surface_;
  double spacing_, diagonal_, supportBound_, exactBound_;
  SymmetryErrorOptions options_;
};

}  // namespace symremesh
