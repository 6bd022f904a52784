// Invariant checks on partitions shared by the partition tests.
#pragma once

#include "symremesh/core/surface_mesh.h"
#include "symremesh/remesh/partition.h"

#include <Eigen/Geometry>

#include <map>
#include <utility>
#include <vector>

namespace symremesh::test {

// Neighbouring faces across each edge (-1 on a border).
inline std::vector<std::vector<int>> faceNeighbours(const SurfaceMesh& m) {
  std::vector<std::vector<int>> out(m.number_of_faces());
  for (auto f : m.faces())
    for (auto h : CGAL::halfedges_around_face(m.halfedge(f), m)) {
      const auto g = m.face(m.opposite(h));
      if (g != SurfaceMesh::null_face()) out[f.idx()].push_back(static_cast<int>(g.idx()));
    }
  return out;
}

// Number of connected components of every (proxy, transform) patch.
inline std::map<std::pair<int, int>, int> patchComponents(const Partition& p) {
  const auto nb = faceNeighbours(p.split.mesh);
  const std::size_t n = p.faceProxy.size();
  std::vector<char> seen(n, 0);
  std::map<std::pair<int, int>, int> count;
  for (std::size_t s = 0; s < n; ++s) {
    if (seen[s]) continue;
    const int proxy = p.faceProxy[s], t = p.faceTransform[s];
    ++count[{proxy, t}];
    std::vector<int> stack{static_cast<int>(s)};
    seen[s] = 1;
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      for (int g : nb[f])
        if (!seen[g] && p.faceProxy[g] == proxy && p.faceTransform[g] == t) {
          seen[g] = 1;
          stack.push_back(g);
        }
    }
  }
  return count;
}

// Mesh area.
inline double meshArea(const SurfaceMesh& m) {
  double a = 0.0;
  for (auto f : m.faces()) {
    Vec3 c[3];
    int k = 0;
    for (auto v : CGAL::vertices_around_face(m.halfedge(f), m)) c[k++] = toVec3(m.point(v));
    a += 0.5 * (c[1] - c[0]).cross(c[2] - c[0]).norm();
  }
  return a;
}

}  // namespace symremesh::test
