// Intersecting triangles of an indexed triangle mesh, with the meaning CGAL PMP's
// self_intersections gives them: two triangles that share an edge intersect when they fold onto
// each other (coplanar, on the same side of the edge); two that share a vertex, when the edge
// opposite it in one meets the other triangle; two that share nothing, when they meet at all. A
// triangle with collinear corners is reported as the pair (f, f). Exact predicates (CGAL Epick).
//
// The broad phase is CGAL's box intersection on the triangles' boxes, without PMP's half-edge mesh
// (connectivity comes from the shared vertex indices, so the mesh must be a 2-manifold where two
// triangles share two vertices). IncrementalIntersections re-tests only what moved: it vets the
// vertex fit's steps, whose retries move a few groups of points.
#pragma once

#include "symremesh/core/types.h"

#include <array>
#include <utility>
#include <vector>

namespace symremesh {

// Whether triangles f and g (vertex indices, corners at pf and pg) intersect by the rules above;
// shared corners are told by their indices.
bool trianglesIntersect(const std::array<Vec3, 3>& pf, const std::array<int, 3>& f,
                        const std::array<Vec3, 3>& pg, const std::array<int, 3>& g);

// The intersecting pairs (f, g), f <= g, sorted.
std::vector<std::pair<int, int>> intersectingTriangles(const std::vector<Vec3>& positions,
                                                       const std::vector<std::array<int, 3>>& triangles);

// The intersecting pairs of a fixed set of triangles as their corners move: each call after the
// first tests only the pairs with a triangle whose corners moved since the previous call, and keeps
// the previous pairs among the others. Results equal intersectingTriangles's.
class IncrementalIntersections {
 public:
  explicit IncrementalIntersections(std::vector<std::array<int, 3>> triangles);

  const std::vector<std::pair<int, int>>& update(const std::vector<Vec3>& positions);

 private:
  std::vector<std::array<int, 3>> triangles_;
  std::vector<Vec3> positions_;  // at the previous call
  std::vector<std::pair<int, int>> pairs_;
};

}  // namespace symremesh
