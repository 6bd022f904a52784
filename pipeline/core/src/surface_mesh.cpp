#include "symremesh/core/surface_mesh.h"

#include "symremesh/core/errors.h"

#include <string>

namespace symremesh {

IndexedMesh toIndexedMesh(const SurfaceMesh& mesh) {
  IndexedMesh out;
  out.positions.reserve(mesh.number_of_vertices());
  std::vector<int> index(mesh.num_vertices(), -1);
  for (auto v : mesh.vertices()) {
    index[v.idx()] = static_cast<int>(out.positions.size());
    out.positions.push_back(toVec3(mesh.point(v)));
  }
  out.triangles.reserve(mesh.number_of_faces());
  for (auto f : mesh.faces()) {
    std::array<int, 3> t{};
    int k = 0;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      if (k < 3) t[k] = index[v.idx()];
      ++k;
    }
    if (k != 3) throw ProcessingError("mesh has a face with " + std::to_string(k) + " vertices");
    out.triangles.push_back(t);
  }
  return out;
}

SurfaceMesh toSurfaceMesh(const IndexedMesh& in) {
  SurfaceMesh mesh;
  mesh.reserve(in.positions.size(), 3 * in.triangles.size() / 2 + 3, in.triangles.size());
  std::vector<SurfaceMesh::Vertex_index> vs;
  vs.reserve(in.positions.size());
  for (const Vec3& p : in.positions) vs.push_back(mesh.add_vertex(toPoint3(p)));
  for (std::size_t f = 0; f < in.triangles.size(); ++f) {
    const auto& t = in.triangles[f];
    if (mesh.add_face(vs[t[0]], vs[t[1]], vs[t[2]]) == SurfaceMesh::null_face()) {
      throw ProcessingError("face " + std::to_string(f) +
                            " breaks the 2-manifold structure (repair the mesh first)");
    }
  }
  return mesh;
}

}  // namespace symremesh
