// Moves a surface part of the way towards its own mirror image before it is remeshed.
// Not in the paper. A scan whose halves differ by more than the approximation error at the asked
// proxy count gets a remesh whose mirrored proxies cannot make it symmetric: each side follows its
// own half. The blend moves every vertex x by amount / 2 of the way to the reflection of the
// surface point y nearest to x's reflection, (R(y) − x) · amount / 2: amount = 1 puts each vertex
// midway between its side and the other's image, the least squares symmetric surface near the
// input; a smaller amount trades part of the asymmetry for distance to the input. Only the first
// plane counts. A vertex whose reflection lies farther than `cutoff` from the surface has no
// partner (a partial symmetry, or no symmetry there) and stays; between half the cutoff and the
// cutoff its move fades out linearly. Where a move degenerates a face, turns it by more than 60
// degrees, flattens it to a tenth of its height over its longest edge or makes it intersect a face
// it did not before, the moves around that face are smoothed, and if that does not mend it, halved
// (up to 6 times), then withheld.
#pragma once

#include "symremesh/core/plane.h"
#include "symremesh/core/types.h"

#include <vector>

namespace symremesh {

struct MirrorBlendOptions {
  double amount = 0.0;    // in [0, 1]: the fraction of the way to the midway symmetric surface;
                          // 0 = off; more lowers the symmetry error and raises the RMSD
  double cutoff = 0.1;    // x the bounding-box diagonal: a vertex whose reflection lies farther
                          // from the surface stays (moves fade out from half of it)
  double exact = 0.0;     // x the diagonal: a vertex whose reflection lies within this of the
                          // surface is a mirror image already and stays (moves fade in up to
                          // twice it)
  void validate() const;  // throws UsageError
};

struct MirrorBlendReport {
  double amount = 0.0;      // the options' amount (0: the blend did not run)
  int movedVertices = 0;    // vertices that moved
  int limitedVertices = 0;  // vertices whose move was halved or withheld (folds, intersections)
  double rmsMove = 0.0;     // RMS of the moves over all vertices, x the bounding-box diagonal
  double maxMove = 0.0;     // the largest move, x the diagonal
};

// The blended positions of `mesh`'s vertices (same order); `report` (optional) says what moved.
std::vector<Vec3> blendTowardsMirror(const IndexedMesh& mesh, const Plane& plane,
                                     const MirrorBlendOptions& options,
                                     MirrorBlendReport* report = nullptr);

}  // namespace symremesh
