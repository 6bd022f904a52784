// Per-proxy edge flips of the dual triangulation (paper §3.4): an edge whose two triangles lie in
// one patch is flipped when the angles opposite it sum to more than pi (the Delaunay criterion)
// and the flip neither folds nor degenerates the pair. Edges between patches never flip, so one
// proxy cannot change its mirror's topology; edges are visited in the order of their end points'
// shared ranks, so mirrored patches flip alike.
#pragma once

#include "symremesh/remesh/triangulate.h"

namespace symremesh {

// Flips in place; returns the number of flips.
int flipEdgesPerPatch(const PatchMesh& mesh, const MeshPoints& points, DualMesh& dual);

}  // namespace symremesh
