// Independent checks of a meshing output for the meshing tests: validity through the pipeline's
// evaluate (MeshStats), topology per the input, exact mirror symmetry of vertices and faces.
#pragma once

#include "symremesh/core/plane.h"
#include "symremesh/core/surface_mesh.h"
#include "symremesh/pipeline/evaluate.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <set>
#include <vector>

namespace symremesh::test {

inline long eulerCharacteristic(const IndexedMesh& mesh) {
  std::set<std::pair<int, int>> edges;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) edges.insert(std::minmax(t[k], t[(k + 1) % 3]));
  std::set<int> used;
  for (const auto& t : mesh.triangles) used.insert(t.begin(), t.end());
  return static_cast<long>(used.size()) - static_cast<long>(edges.size()) +
         static_cast<long>(mesh.triangles.size());
}

// Valid output: manifold, oriented, no degenerate faces, not self-intersecting (when the input is
// not), closed iff the input is, same components and Euler characteristic.
inline void expectValidOutput(const IndexedMesh& input, const SurfaceMesh& output,
                              bool inputSelfIntersects = false) {
  const IndexedMesh out = toIndexedMesh(output);
  const MeshStats in = meshStats(input, false);
  const MeshStats s = meshStats(out, !inputSelfIntersects);
  EXPECT_GT(s.faces, 0);
  EXPECT_TRUE(s.manifold);
  EXPECT_TRUE(s.oriented);
  EXPECT_EQ(s.degenerateFaces, 0);
  EXPECT_EQ(s.closed, in.closed);
  EXPECT_EQ(s.components, in.components);
  EXPECT_EQ(eulerCharacteristic(out), eulerCharacteristic(input));
  if (!inputSelfIntersects) {
    ASSERT_TRUE(s.selfIntersecting.has_value());
    EXPECT_FALSE(*s.selfIntersecting);
  }
}

// Every vertex has a vertex at its mirror image and every face a mirrored face (reversed);
// returns the fraction of faces with a mirror.
inline double mirroredFaceFraction(const SurfaceMesh& output, const Plane& plane, double tolerance) {
  const IndexedMesh out = toIndexedMesh(output);
  std::vector<int> order(out.positions.size());
  std::iota(order.begin(), order.end(), 0);
  auto less = [&](int a, int b) {
    const Vec3& p = out.positions[a];
    const Vec3& q = out.positions[b];
    return std::tie(p.x(), p.y(), p.z()) < std::tie(q.x(), q.y(), q.z());
  };
  std::sort(order.begin(), order.end(), less);
  auto mirrorOf = [&](int v) {
    const Vec3 r = plane.reflectPoint(out.positions[v]);
    int best = -1;
    double bestDistance = tolerance;
    for (int w = 0; w < static_cast<int>(out.positions.size()); ++w) {
      const double d = (out.positions[w] - r).norm();
      if (d <= bestDistance) {
        bestDistance = d;
        best = w;
      }
    }
    return best;
  };
  std::vector<int> mirror(out.positions.size());
  for (int v = 0; v < static_cast<int>(out.positions.size()); ++v) mirror[v] = mirrorOf(v);
  std::set<std::array<int, 3>> faces;
  auto canonical = [](std::array<int, 3> t) {
    while (t[0] != std::min({t[0], t[1], t[2]})) std::rotate(t.begin(), t.begin() + 1, t.end());
    return t;
  };
  for (const auto& t : out.triangles) faces.insert(canonical(t));
  int mirrored = 0;
  for (const auto& t : out.triangles) {
    if (mirror[t[0]] < 0 || mirror[t[1]] < 0 || mirror[t[2]] < 0) continue;
    if (faces.count(canonical({mirror[t[0]], mirror[t[2]], mirror[t[1]]}))) mirrored += 1;
  }
  return out.triangles.empty() ? 0.0 : static_cast<double>(mirrored) / out.triangles.size();
}

}  // namespace symremesh::test
