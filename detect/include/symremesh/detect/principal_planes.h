// Principal planes: the local maxima of the symmetry transform over (direction, offset), with
// non-maximum suppression. Paper: Podolak et al. 2006 §5 (via Golovinskiy et al. 2007 §3.1);
// REFERENCE.md §1 "Principal planes". Neighbourhoods wrap across the hemisphere's equator: (n, rho)
// and (-n, -rho) are one plane, so a neighbour direction on the other side of the equator is
// compared at the mirrored offset index.
#pragma once

#include "symremesh/core/types.h"

#include <vector>

namespace symremesh {

struct PrincipalPlanesOptions {
  double minFraction = 0.25;       // keep maxima >= minFraction * global maximum (0 ... 1)
  int maxCandidates = 12;          // at most this many, best first (>= 1)
  double neighbourSpacings = 1.6;  // direction neighbours within this many lattice spacings (>= 1)
  int offsetWindow = 1;            // offset neighbours within this many samples (>= 1)
  double suppressSpacings = 2.5;   // NMS: a maximum is a duplicate of a better one when within
  double suppressOffsetSamples = 6;  // this many direction spacings AND this many offset samples

  // Throws UsageError naming the offending field.
  void validate() const;
};

struct TransformMaximum {
  int direction = 0;  // index into the direction set
  int offset = 0;     // offset sample m
  double value = 0.0;
};

// values: directions.size() * numOffsets, row-major (SymmetryTransform::evaluate). `spacing` is the
// angular spacing of the direction set (radians). Result sorted by value, best first; ties broken by
// (direction, offset) so the order is deterministic.
std::vector<TransformMaximum> findPrincipalPlanes(const std::vector<Vec3>& directions,
                                                  const std::vector<float>& values, int numOffsets,
                                                  double spacing,
                                                  const PrincipalPlanesOptions& options);

}  // namespace symremesh
