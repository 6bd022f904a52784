// The grid function of the symmetry transform: a smooth non-negative function concentrated on the
// surface, sampled on an N^3 grid that no rotation about its centre can clip.
// Paper: Podolak et al. 2006 §4 (via Golovinskiy et al. 2007 §3.1); REFERENCE.md §1.
// f = G_sigma * (area density of the surface): area-uniform samples are splatted trilinearly and
// blurred with a separable Gaussian, so that near a locally flat surface f is a Gaussian of the
// distance to it, and f does not depend on the tessellation.
#pragma once

#include "symremesh/core/types.h"
#include "symremesh/detect/surface_sampling.h"

#include <cstdint>
#include <vector>

namespace symremesh {

struct GridFunctionOptions {
  int gridSize = 128;          // N of the N^3 grid (8 ... 1024)
  double sigmaVoxels = 2.0;    // Gaussian standard deviation, voxels (0.5 ... 8)
  double fillFraction = 0.4;   // bounding-sphere radius / N: 0.4 leaves room for the blur (0.1 ... 0.45)

  // Throws UsageError naming the offending field.
  void validate() const;
};

// A scalar function on an N^3 grid; voxel (i, j, k) has value values[(k * N + j) * N + i] and sits at
// input position center + (ijk - (N - 1) / 2) / scale.
struct GridFunction {
  int size = 0;
  Vec3 center = Vec3::Zero();   // input coordinates of the grid centre
  double scale = 1.0;           // voxels per input unit
  double radiusVoxels = 0.0;    // radius of the support of f about the centre, voxels (sphere + blur)
  double sigmaVoxels = 0.0;
  std::vector<float> values;

  double gridCentre() const { return 0.5 * (size - 1); }
  Vec3 toGrid(const Vec3& p) const { return (p - center) * scale + Vec3::Constant(gridCentre()); }
};

// Builds f from area-uniform `samples` of a surface whose bounding sphere is (center, radius).
GridFunction computeGridFunction(const SurfaceSamples& samples, const Vec3& center, double radius,
                                 const GridFunctionOptions& options);

}  // namespace symremesh
