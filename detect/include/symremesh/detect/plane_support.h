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

}  // namespace symremesh
