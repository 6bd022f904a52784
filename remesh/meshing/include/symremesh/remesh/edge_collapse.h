// The step from partition to mesh: mirror-paired edge collapses of the split input mesh,
// constrained to the patch structure, that stop at a face budget or at the structure itself.
// Not in the paper (which triangulates a Dijkstra dual, §3.4); REFERENCE.md §7 states the facts
// used: the link condition (Dey et al. 1999), memoryless placement (Lindstrom & Turk 1998).
//
// Every collapse merges the two ends of an edge into one vertex placed and ordered by Lindstrom and
// Turk's memoryless volume-preserving placement and cost (lindstrom_turk.h; border and patch-border
// lines keep their place). It is done only when the mesh stays a 2-manifold with the input's
// topology (link condition; no component shrinks below a tetrahedron or a triangle; no border
// loop closes), no face degenerates or turns over, and no face comes to intersect a face it did
// not intersect before (a dynamic box tree of the faces); with a budget, unless that face met
// the collapse's region before: an intersection the input has may move along the faces around it
// (held in place, it keeps the faces there from collapsing at all). With mirror maps, a collapse is done
// together with all its mirror images, their vertices placed as the exact reflections of the one
// computed (on the plane where an image is the edge itself), so exact mirror images stay exact.
//
// While the structure is kept, a vertex inside a patch may merge with anything, a vertex on a
// patch border (a line between two patches, or a mesh border) only with its neighbours along the
// line or into a corner, and a corner (three or more lines meet, or fixed by the caller: the
// partition's anchors and secondary points) never moves: with no budget the collapses stop at one
// vertex per corner where nothing blocks them, the paper's triangulation of anchors and secondary
// points. A budget below that goes on without the patch borders (mesh borders stay); one still
// not met goes on with looser checks (turns up to 90, then 120 degrees, a fifth, then a 25th of
// the quality) before the result says the budget is below what the input allows.
#pragma once

#include "symremesh/core/plane.h"
#include "symremesh/core/types.h"

#include <string>
#include <vector>

namespace symremesh {

struct CollapseOptions {
  int targetFaces = 0;           // stop at this many faces or fewer; 0 = at the patch structure
  bool keepStructure = true;     // respect the patch borders (then, for a budget below the
                                 // structure, go on without them); false: mesh borders only
  double maxNormalTurn = 60.0;   // degrees: no collapse turns a face's normal further
  double minQuality = 0.05;      // no collapse leaves a face of quality 4√3·area / Σ edge² below
                                 // this (1 = equilateral) unless it was below it already
  bool checkSelfIntersections = true;

  void validate() const;  // throws UsageError
};

// What constrains the collapses; every vector may be empty.
struct CollapseConstraints {
  std::vector<int> faceLabel;     // per face: its patch; edges between labels are patch borders
  std::vector<char> fixedVertex;  // per vertex: a corner of the structure (never moves while kept)
  // Mirror planes, pairwise perpendicular, and per plane the vertex at each vertex's exact mirror
  // image (itself on the plane, -1 where there is none): an involution per plane.
  std::vector<Plane> planes;
  std::vector<std::vector<int>> mirror;
};

struct CollapseReport {
  int inputFaces = 0;
  int outputFaces = 0;
  int collapses = 0;            // edge collapses done (each mirror image counts)
  int mirroredOperations = 0;   // operations done with at least one mirror image
  int structureFaces = -1;      // faces when the constrained collapses ran out (-1: budget first)
  bool reachedTarget = false;   // targetFaces > 0 and met
  int refusedTopology = 0;      // candidate operations refused by the link condition and its kin
  int refusedGeometry = 0;      // ... by a degenerate or turned face
  int refusedIntersection = 0;  // ... by a new self-intersection
  std::string note;             // why the budget was not met, when it was not
};

struct CollapseResult {
  IndexedMesh mesh;               // compacted; faces keep their input orientation
  std::vector<int> faceOrigin;    // per output face: the input face it continues
  std::vector<int> vertexOrigin;  // per output vertex: one input vertex merged into it
  CollapseReport report;
};

// Simplifies `mesh` (a 2-manifold, oriented) by constrained, mirror-paired edge collapses.
// Throws UsageError on constraints that do not match the mesh.
CollapseResult collapseEdges(const IndexedMesh& mesh, const CollapseConstraints& constraints,
                             const CollapseOptions& options);

}  // namespace symremesh
