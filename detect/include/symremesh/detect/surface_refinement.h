// The last refinement of a plane: ISP against the mesh itself with a trimming bound that shrinks
// towards exactness, keeping the plane of the highest strength (symmetry_error.h). The ISP of
// plane_refinement.h matches reflections to sample tangent planes with a bound of 1 % of the
// diagonal, so where only part of the surface maps exactly (mirrored components of a soup beside
// approximate ones) its plane is a compromise of both, off the exact plane by ~1e-5 of the
// diagonal, which the exactness grade sees. Here the bound starts at the support bound and is
// divided by 4 per level while at least half of the first level's inliers stay within it: an
// exact (partial) symmetry keeps its inliers down to the exact bound and its plane converges on
// them (Gauss-Newton converges quadratically at zero residual); an approximate one loses them
// within a level or two and keeps its plane unless a tighter fit measured stronger.
#pragma once

#include "symremesh/core/plane.h"
#include "symremesh/detect/symmetry_error.h"

namespace symremesh {

struct SurfaceRefinementOptions {
  int maxLevels = 8;          // levels of the bound at most (>= 1)
  double shrink = 0.25;       // bound ratio from one level to the next, in (0, 1)
  int roundsPerLevel = 4;     // Gauss-Newton rounds per level at most (>= 1); a level ends early
                              // when no reflection moves by 1e-3 of its bound
  double minInliers = 0.5;    // stop after a level that keeps fewer than this fraction of the
                              // first level's inliers within its bound, in (0, 1]

  // Throws UsageError naming the offending field.
  void validate() const;
};

struct SurfaceRefinedPlane {
  Plane plane;
  SymmetryError error;  // of `plane`
  int rounds = 0;       // Gauss-Newton rounds made
};

// Refines `start` against the surface of `measure`; the first level's bound is the measure's
// support bound, no level goes below its exact bound.
SurfaceRefinedPlane refineOnSurface(const Plane& start, const SymmetryMeasure& measure,
                                    const SurfaceRefinementOptions& options);

}  // namespace symremesh
