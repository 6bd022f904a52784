// The frame detection works in: origin at the surface's area centroid, axes along the principal
// axes of its area-weighted second moments (largest first), signed by the third moment along
// them. It depends on the surface alone, so a rigidly moved (or uniformly scaled) copy of a mesh
// looks the same in its own frame, up to rounding, and the grid, the transform, the candidates and
// every length measured on the bounding box are then the same in every pose (grids built in the
// input's own axes would put the refinement's starts, and with them the end points on flat
// basins, in different places for different poses).
//
// Two cases are left open by the surface itself: equal principal moments (a surface of
// revolution, a cube: any axes in that eigenspace are principal) and a third moment of zero (an
// axis that is the normal of an exact mirror symmetry, or lies in its plane with the shape
// balanced along it). There the axes are whatever the eigensolver returns for the rounding at
// hand, and the frames of two poses may differ by a rotation; the refinement then has to bring
// the different starts to one plane (it does for exact symmetries, the common case of a zero
// third moment).
#pragma once

#include "symremesh/core/plane.h"
#include "symremesh/core/types.h"

namespace symremesh {

struct PrincipalFrame {
  Vec3 origin = Vec3::Zero();      // area centroid, input coordinates
  Mat3 rotation = Mat3::Identity();  // rows: the axes; frame point = rotation * (p - origin)

  Vec3 toFrame(const Vec3& p) const { return rotation * (p - origin); }
  // A plane given in frame coordinates, in input coordinates.
  Plane planeToInput(const Plane& framePlane) const;
};

// The principal frame of the triangles' area (exact moments of each triangle; faces with invalid
// indices or zero area ignored). A mesh without area gets the identity frame at its first vertex.
PrincipalFrame principalFrame(const IndexedMesh& mesh);

// `mesh` with its vertices in `frame` coordinates (same faces, same order).
IndexedMesh inFrame(const IndexedMesh& mesh, const PrincipalFrame& frame);

}  // namespace symremesh
