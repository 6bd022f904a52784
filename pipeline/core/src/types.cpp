#include "symremesh/core/types.h"

#include <algorithm>
#include <cstdint>
#include <unordered_map>

namespace symremesh {

BoundingBox boundingBox(const std::vector<Vec3>& points) {
  BoundingBox box;
  if (points.empty()) return box;
  box.min = box.max = points.front();
  for (const Vec3& p : points) {
    box.min = box.min.cwiseMin(p);
    box.max = box.max.cwiseMax(p);
  }
  return box;
}

double triangleArea(const IndexedMesh& mesh, std::size_t f) {
  const auto& t = mesh.triangles[f];
  const Vec3& a = mesh.positions[t[0]];
  return 0.5 * (mesh.positions[t[1]] - a).cross(mesh.positions[t[2]] - a).norm();
}

double surfaceArea(const IndexedMesh& mesh) {
  double area = 0.0;
  for (std::size_t f = 0; f < mesh.numFaces(); ++f) area += triangleArea(mesh, f);
  return area;
}

IndexedMesh subdivideMidpoint(const IndexedMesh& in) {
  IndexedMesh out;
  out.positions = in.positions;
  out.triangles.reserve(4 * in.numFaces());
  std::unordered_map<std::uint64_t, int> midpoints;
  midpoints.reserve(2 * in.numFaces());
  auto midpoint = [&](int a, int b) {
    const std::uint64_t key = (static_cast<std::uint64_t>(std::min(a, b)) << 32) |
                              static_cast<std::uint32_t>(std::max(a, b));
    const auto [it, inserted] = midpoints.try_emplace(key, static_cast<int>(out.positions.size()));
    if (inserted) out.positions.push_back(0.5 * (in.positions[a] + in.positions[b]));
    return it->second;
  };
  for (const auto& t : in.triangles) {
    const int ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
    out.triangles.push_back({t[0], ab, ca});
    out.triangles.push_back({ab, t[1], bc});
    out.triangles.push_back({ca, bc, t[2]});
    out.triangles.push_back({ab, bc, ca});
  }
  return out;
}

}  // namespace symremesh
