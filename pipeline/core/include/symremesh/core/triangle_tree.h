// A CGAL AABB tree over the triangles of an indexed mesh, for closest-point queries (distances,
// the face nearest to a point). Queries are const and may run in parallel. Include it only in
// translation units that already pay for CGAL headers.
#pragma once

#include "symremesh/core/surface_mesh.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>

#include <array>
#include <vector>

namespace symremesh {

class TriangleTree {
 public:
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

  double squaredDistance(const Vec3& p) const { return tree_.squared_distance(toPoint3(p)); }
  // Index of a triangle nearest to p (one of them on a tie).
  int closestTriangle(const Vec3& p) const {
    return static_cast<int>(tree_.closest_point_and_primitive(toPoint3(p)).second - triangles_.cbegin());
  }

 private:
  using Triangle = Kernel::Triangle_3;
  using Primitive = CGAL::AABB_triangle_primitive<Kernel, std::vector<Triangle>::const_iterator>;
  std::vector<Triangle> triangles_;
  CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>> tree_;
};

}  // namespace symremesh
