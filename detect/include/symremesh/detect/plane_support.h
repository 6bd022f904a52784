// Support of a symmetry plane: which part of the surface its reflection maps onto the surface.
// Paper: Golovinskiy et al. 2007 §3.1 ("each face considers only its strongest symmetry": remesh
// segments the mesh by these per-face values). A surface point is supported when its reflection
// lies within a few sample spacings of a surface sample, within `distanceBound` of that sample's
// tangent plane, and the sample's normal agrees with the reflected normal.
#pragma once

#include "symremesh/core/plane.h"
#include "symremesh/core/types.h"
#include "symremesh/detect/nearest_samples.h"
#include "symremesh/detect/surface_sampling.h"

#include <vector>

namespace symremesh {

struct SupportOptions {
  double distanceBound = 0.005;  // point-to-tangent-plane bound, fraction of the bbox diagonal
  double minNormalCosine = 0.5;  // |cos| between reflected and matched normals

  // Throws UsageError naming the offending field.
  void validate() const;
};

struct PlaneSupport {
  double support = 0.0;            // area-weighted mean of faceSupport, in [0, 1]
  std::vector<float> faceSupport;  // per input face: fraction of its test points supported
};

// Test points of face f are its centroid and the samples lying on it; `samples` are indexed by
// `index` (the same set, area-uniform on `mesh`).
PlaneSupport measureSupport(const IndexedMesh& mesh, const Plane& plane,
                            const SurfaceSamples& samples, const NearestSampleIndex& index,
                            double diagonal, const SupportOptions& options);

// The same measure for many planes of one mesh, cheaper per plane: only the
// reflections of `seeds` (a few thousand points on the surface) are searched in the tree; every
// test point walks (NearestSampleIndex::nearestFrom) from the answer for its nearest seed, which
// is plane-independent and found once. A walk can end at a sample nearest only among its
// neighbours, so a few faces differ from measureSupport (tested: 99 % of the faces equal).
class SupportMeasure {
 public:
  // Keeps references to all four; throws UsageError for invalid options.
  SupportMeasure(const IndexedMesh& mesh, const SurfaceSamples& samples, const NearestSampleIndex& index,
                 const SurfaceSamples& seeds, double diagonal, const SupportOptions& options);
  PlaneSupport measure(const Plane& plane) const;

 private:
  const IndexedMesh& mesh_;
  const SurfaceSamples& samples_;
  const NearestSampleIndex& index_;
  const SurfaceSamples& seeds_;
  double diagonal_;
  SupportOptions options_;
  std::vector<Vec3> points_, normals_;  // test points: the samples, then the face centroids
  std::vector<unsigned char> usable_;
  std::vector<int> seedOf_;             // per test point: its nearest seed
};

}  // namespace symremesh
