// Repair of a triangle soup into what VSA needs: a 2-manifold, consistently oriented
// Surface_mesh. Welds duplicated vertices, drops degenerate and duplicate faces, orients every
// component consistently (closed components outward), splits non-manifold edges and vertices, and
// keeps every component. Tolerances are relative to the bounding-box diagonal, so 1e12 and 1e-9
// scales behave alike. The result depends on the geometry alone: the faces come out along a
// Morton curve of their centroids and the vertices in the order the faces use them, whatever order
// the soup lists them in.
#pragma once

#include "symremesh/core/surface_mesh.h"
#include "symremesh/core/types.h"

#include <string>
#include <vector>

namespace symremesh {

struct RepairOptions {
  double weldTolerance = 1e-7;  // vertices closer than this fraction of the bbox diagonal merge (0 = exact)
  void validate() const;        // throws UsageError
};

// What the repair changed, as counts.
struct RepairReport {
  long inputVertices = 0;
  long inputFaces = 0;
  long weldedVertices = 0;        // vertices merged into another one
  long unreferencedVertices = 0;  // vertices no face used, dropped
  long degenerateFaces = 0;       // faces with repeated vertices or zero area, dropped
  long duplicateFaces = 0;        // faces on the same vertices as an earlier one, dropped
  long flapFaces = 0;             // a face and its reversed copy hanging off one edge, both dropped
  long reorientedFaces = 0;       // faces whose orientation was flipped
  long splitVertices = 0;         // copies made to split non-manifold edges and vertices
  long components = 0;
  long borderEdges = 0;
  long outputVertices = 0;
  long outputFaces = 0;

  bool changedAnything() const;
  std::string summary() const;    // one line, e.g. "repair: welded 1200 vertices, dropped 3 ..."
};

struct RepairResult {
  SurfaceMesh mesh;
  RepairReport report;
  // Where the vertices came from, for carrying per-vertex attributes through the repair:
  std::vector<int> weldedInto;    // per soup vertex, the soup vertex it was welded into (itself if kept)
  std::vector<int> vertexSource;  // per mesh vertex (in toIndexedMesh's order), the soup vertex it is
};

// Throws InputError when nothing usable remains (e.g. all faces degenerate).
RepairResult repairMesh(const IndexedMesh& soup, const RepairOptions& options = {});

}  // namespace symremesh
