// Where an edge collapse puts its vertex, and what it costs: Lindstrom and Turk, "Fast and memory
// efficient polygonal simplification" (1998), memoryless. For the triangles t around the edge
// that survive it, with area normals n_t, the vertex v sweeps the volume (n_t·v − n_t·t₀)/6 under
// each; v keeps the total volume (a hard constraint), then makes the sum of the squared volumes
// least, then the squared areas it sweeps over border lines, then the squared distances to the
// link's vertices (the shape term), each added only in directions the earlier ones leave free by
// more than one degree (their "alpha compatibility"). The cost is
// volume weight · Σ volume² + boundary weight · Σ area² · L² (+ shape weight · Σ |v − l|² · L⁴),
// L the edge's length, the units of a volume squared. Hard planes (a vertex that must stay on a
// mirror plane) come before everything else.
#pragma once

#include "symremesh/core/plane.h"
#include "symremesh/core/types.h"

#include <array>
#include <vector>

namespace symremesh {

struct LindstromTurkWeights {
  double volume = 0.5;    // CGAL's defaults (LindstromTurk_params)
  double boundary = 0.5;
  double shape = 0.0;
};

struct EdgeStar {
  std::vector<std::array<Vec3, 3>> triangles;  // the faces around the edge that survive it, oriented
  std::vector<std::array<Vec3, 2>> lines;      // border (and kept) lines from an end of the edge: (end, other)
  std::vector<Vec3> link;                      // the vertices around the edge
  std::vector<Plane> planes;                   // the vertex stays on these (pairwise perpendicular)
  double squaredLength = 0.0;                  // of the edge

  void clear() {
    triangles.clear();
    lines.clear();
    link.clear();
    planes.clear();
  }
};

struct LindstromTurkPlacement {
  bool ok = false;  // false: the constraints left a direction free (a degenerate star)
  Vec3 position = Vec3::Zero();
};

LindstromTurkPlacement lindstromTurkPlacement(const EdgeStar& star);
double lindstromTurkCost(const EdgeStar& star, const Vec3& position, const LindstromTurkWeights& weights = {});

}  // namespace symremesh
