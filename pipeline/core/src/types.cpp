#include "symremesh/core/types.h"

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

}  // namespace symremesh
