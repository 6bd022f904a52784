// Where an edge collapse puts its vertex, and what it costs: Lindstrom and Turk, "Fast and memory
// efficient polygonal simplification" (1998), memoryless. For the triangles t around the edge
// (the two it removes too), with area normals n_t, the vertex v sweeps the volume (n_t·v − n_t·t₀)/6 under
// each; v keeps the total volume (a hard constraint), then makes the sum of the squared volumes
// least, then the squared areas it sweeps over border lines, then the squared distances to the
// link's vertices (the shape term), each added only in directions the earlier ones leave free by
// more than one degree (their "alpha compatibility"). The cost is
// volume weight · Σ volume² + boundary weight · Σ area² · L², L the edge's length, the units of
// a volume squared. Hard planes (a vertex that must stay on a mirror plane) come before
// everything else.
#pragma once

#include "symremesh/core/plane.h"
#include "symremesh/core/types.h"

#include <array>
#include <vector>

namespace symremesh {

struct LindstromTurkWeights {
  double volume = 0.5;    // CGAL's defaults (LindstromTurk_params; its shape weight is 0 too)
  double boundary = 0.5;
};

// What the placement and the cost need of the faces around an edge, as sums about `origin` (the
// edge's midpoint keeps them well conditioned): a face of area normal n through the point t has
// offset n·(t − origin), and the vertex x sweeps (n·(x − origin) − offset)/6 under it. Faces
// that share a point can be added as one fan, and a face counted twice subtracted once.
struct EdgeStar {
  Vec3 origin = Vec3::Zero();
  Mat3 normalSquares = Mat3::Zero();   // Σ n nᵀ
  Vec3 normalOffsets = Vec3::Zero();   // Σ offset · n
  double offsetSquares = 0.0;          // Σ offset²
  Vec3 normalSum = Vec3::Zero();       // Σ n
  double offsetSum = 0.0;              // Σ offset
  std::vector<std::array<Vec3, 2>> lines;  // border (and kept) lines from an end of the edge: (end, other)
  Vec3 linkSum = Vec3::Zero();         // Σ (l − origin) over the vertices l around the edge
  int linkCount = 0;
  std::vector<Plane> planes;           // the vertex stays on these (pairwise perpendicular)
  double squaredLength = 0.0;          // of the edge

  void clear(const Vec3& newOrigin);
  // A face (sign 1) or the removal of one counted twice (sign −1).
  void addTriangle(const std::array<Vec3, 3>& t, double sign = 1.0);
  // Faces that all pass through `through`: their Σ n nᵀ and Σ n.
  void addFan(const Mat3& squares, const Vec3& sum, const Vec3& through);
  void addLinkVertex(const Vec3& l);
};

struct LindstromTurkPlacement {
  bool ok = false;  // false: the constraints left a direction free (a degenerate star)
  Vec3 position = Vec3::Zero();
};

LindstromTurkPlacement lindstromTurkPlacement(const EdgeStar& star);
double lindstromTurkCost(const EdgeStar& star, const Vec3& position, const LindstromTurkWeights& weights = {});

}  // namespace symremesh
