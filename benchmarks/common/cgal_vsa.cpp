// The CGAL VSA baseline (see cgal_vsa.h): the only translation unit that includes its headers.
#include "symremesh/bench/cgal_vsa.h"

#include <CGAL/Variational_shape_approximation.h>
#include <boost/property_map/function_property_map.hpp>

#include <array>
#include <iterator>
#include <vector>

namespace symremesh::bench {

using VertexPointMap = boost::property_map<SurfaceMesh, boost::vertex_point_t>::type;
using Metric = CGAL::Surface_mesh_approximation::L21_metric_plane_proxy<SurfaceMesh>;
using Approximation = CGAL::Variational_shape_approximation<SurfaceMesh, VertexPointMap, Metric>;

struct CgalVsa::Impl {
  explicit Impl(const SurfaceMesh& mesh)
      : points(get(boost::vertex_point, const_cast<SurfaceMesh&>(mesh))),
        metric(mesh, points),
        approximation(mesh, points, metric),
        faces(mesh.number_of_faces()) {}
  VertexPointMap points;
  Metric metric;
  Approximation approximation;
  std::size_t faces;
};

CgalVsa::CgalVsa(const SurfaceMesh& mesh) : impl_(std::make_unique<Impl>(mesh)) {}
CgalVsa::~CgalVsa() = default;

void CgalVsa::seed(int maxProxies) {
  impl_->approximation.initialize_seeds(
      CGAL::parameters::seeding_method(CGAL::Surface_mesh_approximation::HIERARCHICAL)
          .max_number_of_proxies(static_cast<std::size_t>(maxProxies)));
}

void CgalVsa::run(int iterations) { impl_->approximation.run(static_cast<std::size_t>(iterations)); }

bool CgalVsa::extractMesh() { return impl_->approximation.extract_mesh(CGAL::parameters::all_default()); }

std::size_t CgalVsa::proxies() const { return impl_->approximation.number_of_proxies(); }

std::vector<int> CgalVsa::faceProxies() const {
  std::vector<int> out(impl_->faces, -1);
  auto sink = boost::make_function_property_map<SurfaceMesh::Face_index, int&>(
      [&out](SurfaceMesh::Face_index f) -> int& { return out[f.idx()]; });
  impl_->approximation.proxy_map(sink);
  return out;
}

IndexedMesh CgalVsa::output() const {
  std::vector<Point3> anchors;
  std::vector<std::array<std::size_t, 3>> triangles;
  impl_->approximation.output(CGAL::parameters::anchors(std::back_inserter(anchors))
                                  .triangles(std::back_inserter(triangles)));
  IndexedMesh out;
  for (const Point3& p : anchors) out.positions.push_back(toVec3(p));
  for (const auto& t : triangles)
    out.triangles.push_back({static_cast<int>(t[0]), static_cast<int>(t[1]), static_cast<int>(t[2])});
  return out;
}

}  // namespace symremesh::bench
