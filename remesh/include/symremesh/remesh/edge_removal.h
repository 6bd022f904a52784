// Edge removal of the dual triangulation (paper §3.4: "as a final pass, edge flipping and edge
// removal are run to obtain a better tessellation"). Flips mend caps inside a patch; what they
// cannot mend are needles: a triangle whose shortest edge is much shorter than its other two,
// made where two points of the dual lie close together (an anchor and a chord point of the next
// chord, two anchors a few mesh edges apart, a repair point beside a chord). Such an edge is
// removed by collapsing it: the less important end point (a repair point before a secondary point
// before an anchor; a point on a plane stays) merges into the other, which keeps its position.
// A collapse is made only when
// - the link condition holds (the mesh stays a 2-manifold of the same topology) and a border
//   point stays on the border;
// - no changed face degenerates or turns by more than 45 degrees, and the smallest angle of the
//   faces around the two points grows;
// - the edge is at most `maxLength` long (the chord tolerance: the surface moves at most that);
// - the mirror image of the edge collapses with it, where the end point has a partner: the two
//   collapses are made together or not at all, so one proxy cannot break its mirror's topology.
// Edges are visited in the order of their end points' shared ranks, so mirrored patches collapse
// alike.
#pragma once

#include "symremesh/remesh/triangulate.h"

#include <vector>

namespace symremesh {

struct EdgeRemovalReport {
  int removed = 0;        // points merged away (edges collapsed)
  int mirroredPairs = 0;  // of them, collapses made together with their mirror image
  int left = 0;           // needle edges left (a condition above failed), counted per face
};

// Collapses in place the edges shorter than sin(needleAngle) x the shorter of the other two edges
// of one of their faces (needleAngle in degrees), records merged points in dual.mergedInto. Edges
// at a `frozen` point (per point; empty = none) or at its mirror partner stay.
EdgeRemovalReport removeNeedleEdges(const PatchMesh& mesh, const MeshPoints& points,
                                    double needleAngle, double maxLength,
                                    const std::vector<char>& frozen, DualMesh& dual);

}  // namespace symremesh
