// A CGAL AABB tree over the triangles of an indexed mesh, for closest-point queries (distances,
// the face nearest to a point, where on it). Queries are const and may run in parallel. Include it
// only in translation units that already pay for CGAL headers.
//
// The query walks CGAL's tree in CGAL's order with its own traversal traits: boxes and triangles
// measured in plain double arithmetic (Ericson's closest point on a triangle), starting from a
// hint triangle when the caller has one (the answer to a nearby query) and from CGAL's k-d tree
// of reference points otherwise. CGAL's own projection traits construct kernel objects for every
// box and triangle; this walk takes about half their time.
#pragma once

#include "symremesh/core/closest_point.h"
#include "symremesh/core/surface_mesh.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>

#include <array>
#include <limits>
#include <vector>

namespace symremesh {

class TriangleTree {
 public:
  // The answer to a query: the nearest triangle (one of them on a tie), where on it, how far.
  struct Closest {
    int triangle = -1;
    Vec3 barycentric = Vec3::Zero();
    Vec3 point = Vec3::Zero();
    double squaredDistance = std::numeric_limits<double>::infinity();
  };

  TriangleTree(const std::vector<Vec3>& positions, const std::vector<std::array<int, 3>>& triangles) {
    triangles_.reserve(triangles.size());
    for (const auto& t : triangles) {
      triangles_.emplace_back(toPoint3(positions[t[0]]), toPoint3(positions[t[1]]), toPoint3(positions[t[2]]));
    }
    tree_.insert(triangles_.cbegin(), triangles_.cend());
    tree_.build();
    tree_.accelerate_distance_queries();
  }
  explicit TriangleTree(const IndexedMesh& mesh) : TriangleTree(mesh.positions, mesh.triangles) {}
  TriangleTree(const TriangleTree&) = delete;  // the tree points into triangles_
  TriangleTree& operator=(const TriangleTree&) = delete;

  std::size_t size() const { return triangles_.size(); }

  // The closest point of the mesh to p; `hint` is a triangle index near the answer, or -1. Of
  // triangles equally near (p nearest to an edge or a vertex they share): the hint if it is one
  // of them, else the first that CGAL's left-first walk meets. Without a hint the walk starts, as
  // CGAL's closest_point_and_primitive does, from the k-d tree's nearest first corner (CGAL's
  // rounding differs: on a tie its answer may be the other triangle). An empty tree answers
  // triangle -1 at infinite distance.
  Closest closest(const Vec3& p, int hint = -1) const {
    Walk walk(p, triangles_);
    if (triangles_.empty()) return walk.best;
    if (hint >= 0 && hint < static_cast<int>(triangles_.size())) {
      walk.visit(hint);
      walk.visited = hint;  // the walk need not measure it again
    } else {
      const auto start = tree_.best_hint(toPoint3(p));
      const Vec3 corner = toVec3(start.first);
      walk.best = {static_cast<int>(start.second - triangles_.cbegin()), Vec3(1.0, 0.0, 0.0), corner,
                   (corner - p).squaredNorm()};
    }
    tree_.traversal(toPoint3(p), walk);
    return walk.best;
  }
  double squaredDistance(const Vec3& p) const { return closest(p).squaredDistance; }
  // Index of a triangle nearest to p (one of them on a tie).
  int closestTriangle(const Vec3& p) const { return closest(p).triangle; }

 private:
  using Triangle = Kernel::Triangle_3;
  using Primitive = CGAL::AABB_triangle_primitive<Kernel, std::vector<Triangle>::const_iterator>;
  using Traits = CGAL::AABB_traits<Kernel, Primitive>;
  using Tree = CGAL::AABB_tree<Traits>;

  static Vec3 corner(const Triangle& t, int i) {
    const auto& q = t.vertex(i);
    return {q.x(), q.y(), q.z()};
  }

  // CGAL's traversal-traits concept: visit a node's children while their boxes are nearer than
  // the best triangle so far.
  struct Walk {
    Vec3 p;
    const std::vector<Triangle>& triangles;
    Closest best;
    int visited = -1;  // the hint, measured before the walk

    Walk(const Vec3& query, const std::vector<Triangle>& all) : p(query), triangles(all) {}
    void visit(int index) {
      const Triangle& t = triangles[index];
      const Vec3 a = corner(t, 0), b = corner(t, 1), c = corner(t, 2);
      const Vec3 w = closestBarycentric(p, a, b, c);
      const Vec3 q = w[0] * a + w[1] * b + w[2] * c;
      const double d = (q - p).squaredNorm();
      if (d < best.squaredDistance) best = {index, w, q, d};
    }
    double boxDistance(const CGAL::Bbox_3& box) const {
      double d = 0.0;
      for (int i = 0; i < 3; ++i) {
        const double below = box.min(i) - p[i], above = p[i] - box.max(i);
        if (below > 0.0) d += below * below;
        else if (above > 0.0) d += above * above;
      }
      return d;
    }
    bool go_further() const { return true; }
    void intersection(const Point3&, const Primitive& primitive) {
      const int index = static_cast<int>(primitive.id() - triangles.cbegin());
      if (index != visited) visit(index);
    }
    template <class Node>
    bool do_intersect(const Point3&, const Node& node) const {
      return boxDistance(node.bbox()) < best.squaredDistance;
    }
  };

  std::vector<Triangle> triangles_;
  Tree tree_;
};

}  // namespace symremesh
