// Face geometry and the VSA error metrics (paper §3.6; Cohen-Steiner et al. 2004 for L2,1).
// The moment form of the error expands the squares around the origin of the moments:
//   Σ A ‖c − c_P‖² = Σ A‖c‖² − 2 c_P·Σ A c + ‖c_P‖² Σ A,   Σ A ‖n − n_P‖² = 2 Σ A − 2 n_P·Σ A n
// (unit n and n_P; degenerate faces have zero area and do not count).
#include "symremesh/remesh/vsa_metric.h"

#include "symremesh/core/parallel.h"

#include <algorithm>

namespace symremesh {

FaceGeometry computeFaceGeometry(const SurfaceMesh& mesh) {
  FaceGeometry g;
  const std::size_t n = mesh.number_of_faces();
  g.area.assign(n, 0.0);
  g.centroid.assign(n, Vec3::Zero());
  g.normal.assign(n, Vec3::Zero());

  // Phase 1: per face, in parallel (every face writes its own slot).
  std::vector<std::array<Vec3, 3>> corners(n);
  for (auto f : mesh.faces()) {
    int k = 0;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      if (k < 3) corners[f.idx()][k++] = toVec3(mesh.point(v));
  }
  parallelFor(n, [&](std::size_t f) {
    const auto& c = corners[f];
    const Vec3 cross = (c[1] - c[0]).cross(c[2] - c[0]);
    const double norm = cross.norm();
    g.area[f] = 0.5 * norm;
    g.centroid[f] = (c[0] + c[1] + c[2]) / 3.0;
    g.normal[f] = norm > 0.0 ? Vec3(cross / norm) : Vec3(Vec3::Zero());
  });

  // Phase 2: totals (chunked, thread-count independent) and the bounding box.
  g.totalArea = parallelSum<double>(n, [&](std::size_t f) { return g.area[f]; });
  g.averageArea = n > 0 ? g.totalArea / static_cast<double>(n) : 0.0;
  std::vector<Vec3> points;
  points.reserve(mesh.number_of_vertices());
  for (auto v : mesh.vertices()) points.push_back(toVec3(mesh.point(v)));
  const BoundingBox box = boundingBox(points);
  g.diagonal = box.diagonal();
  g.origin = box.center();
  return g;
}

ProxyMoments& ProxyMoments::operator+=(const ProxyMoments& o) {
  area += o.area;
  areaCentroid += o.areaCentroid;
  areaCentroidSq += o.areaCentroidSq;
  areaNormal += o.areaNormal;
  return *this;
}

ProxyMoments& ProxyMoments::operator-=(const ProxyMoments& o) {
  area -= o.area;
  areaCentroid -= o.areaCentroid;
  areaCentroidSq -= o.areaCentroidSq;
  areaNormal -= o.areaNormal;
  return *this;
}

VsaMetric::VsaMetric(const FaceGeometry& faces, const std::vector<Plane>& planes, double alpha)
    : faces_(faces), planes_(planes), alpha_(alpha),
      normalWeight_((1.0 - alpha) * faces.averageArea) {
  terms_.resize(faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f) terms_[f] = {faces.normal[f], faces.area[f], faces.centroid[f]};
}

ProxyMoments VsaMetric::moments(int f, int t) const {
  const double a = faces_.area[f];
  const Vec3 c = centroid(f, t) - faces_.origin;
  ProxyMoments m;
  m.area = a;
  m.areaCentroid = a * c;
  m.areaCentroidSq = a * c.squaredNorm();
  m.areaNormal = a * normal(f, t);
  return m;
}

double VsaMetric::error(const ProxyMoments& m, const Proxy& proxy) const {
  const Vec3 c = proxy.center - faces_.origin;
  const double position = m.areaCentroidSq - 2.0 * c.dot(m.areaCentroid) + c.squaredNorm() * m.area;
  const double orientation = 2.0 * m.area - 2.0 * proxy.normal.dot(m.areaNormal);
  return std::max(0.0, alpha_ * position + normalWeight_ * orientation);
}

}  // namespace symremesh
