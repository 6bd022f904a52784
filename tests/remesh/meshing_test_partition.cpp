#include "meshing_test_partition.h"

#include "symremesh/core/surface_mesh.h"

#include <cmath>
#include <map>

namespace symremesh::test {
namespace {

// Splits every face the plane crosses (new vertices exactly on the plane), as the split mesh of a
// partition does; the shorter diagonal of a cut quad keeps mirrored faces mirrored.
IndexedMesh splitAtPlane(const IndexedMesh& mesh, const Plane& plane) {
  IndexedMesh out = mesh;
  out.triangles.clear();
  const double tolerance = 1e-9 * boundingBox(mesh.positions).diagonal();  // on the plane
  std::vector<char> cutVertex;
  auto side = [&](int v) {
    if (v < static_cast<int>(cutVertex.size()) && cutVertex[v]) return 0;
    const double d = plane.signedDistance(out.positions[v]);
    return d > tolerance ? 1 : (d < -tolerance ? -1 : 0);
  };
  std::map<std::pair<int, int>, int> cut;
  auto cutPoint = [&](int a, int b) {
    const auto key = std::minmax(a, b);
    auto it = cut.find(key);
    if (it != cut.end()) return it->second;
    const Vec3 pa = out.positions[key.first], pb = out.positions[key.second];
    const double da = plane.signedDistance(pa), db = plane.signedDistance(pb);
    Vec3 p = pa + (da / (da - db)) * (pb - pa);
    p -= plane.signedDistance(p) * plane.normal();
    out.positions.push_back(p);
    cutVertex.resize(out.positions.size(), 0);
    cutVertex.back() = 1;
    cut.emplace(key, static_cast<int>(out.positions.size()) - 1);
    return static_cast<int>(out.positions.size()) - 1;
  };
  auto addPolygon = [&](const std::vector<int>& poly) {
    if (poly.size() == 3) {
      out.triangles.push_back({poly[0], poly[1], poly[2]});
    } else if (poly.size() == 4) {
      const double d02 = (out.positions[poly[0]] - out.positions[poly[2]]).norm();
      const double d13 = (out.positions[poly[1]] - out.positions[poly[3]]).norm();
      const int s = d02 <= d13 ? 0 : 1;
      out.triangles.push_back({poly[s], poly[s + 1], poly[(s + 2) % 4]});
      out.triangles.push_back({poly[s], poly[(s + 2) % 4], poly[(s + 3) % 4]});
    }
  };
  for (const auto& t : mesh.triangles) {
    std::vector<int> poly;
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      poly.push_back(a);
      if (side(a) * side(b) < 0) poly.push_back(cutPoint(a, b));
    }
    std::vector<int> onPlane;
    for (int i = 0; i < static_cast<int>(poly.size()); ++i)
      if (side(poly[i]) == 0) onPlane.push_back(i);
    bool crosses = false;
    for (int v : poly) crosses |= side(v) > 0;
    bool negative = false;
    for (int v : poly) negative |= side(v) < 0;
    if (!(crosses && negative) || onPlane.size() != 2) {
      out.triangles.push_back(t);
      continue;
    }
    const int n = static_cast<int>(poly.size());
    std::vector<int> first, second;
    for (int i = onPlane[0]; i != onPlane[1]; i = (i + 1) % n) first.push_back(poly[i]);
    first.push_back(poly[onPlane[1]]);
    for (int i = onPlane[1]; i != onPlane[0]; i = (i + 1) % n) second.push_back(poly[i]);
    second.push_back(poly[onPlane[0]]);
    addPolygon(first);
    addPolygon(second);
  }
  return out;
}

}  // namespace

Partition clusteredPartition(const IndexedMesh& input, int proxies, const std::optional<Plane>& plane) {
  const IndexedMesh mesh = plane ? splitAtPlane(input, *plane) : input;
  Partition partition;
  partition.split.mesh = toSurfaceMesh(mesh);
  const int nf = static_cast<int>(mesh.numFaces());
  partition.split.originalFace.resize(nf);
  for (int f = 0; f < nf; ++f) partition.split.originalFace[f] = f;
  partition.split.vertexOnPlane.assign(mesh.numVertices(), -1);
  if (plane) {
    partition.planes.push_back(*plane);
    for (std::size_t v = 0; v < mesh.numVertices(); ++v) {
      if (v >= input.numVertices() ||
          std::abs(plane->signedDistance(mesh.positions[v])) <= 1e-9 * boundingBox(mesh.positions).diagonal()) {
        partition.split.vertexOnPlane[v] = 0;
      }
    }
  }

  // Seeds: a Fibonacci sphere, folded onto the positive side of the plane.
  std::vector<Vec3> seeds;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < proxies; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / proxies;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    Vec3 u(r * std::cos(golden * i), r * std::sin(golden * i), z);
    if (plane && plane->normal().dot(u) < 0.0) u = plane->reflectVector(u);
    seeds.push_back(u);
  }
  Vec3 center = boundingBox(mesh.positions).center();
  if (plane) center -= plane->signedDistance(center) * plane->normal();

  // Labels: nearest seed direction of the (mirrored, for the negative side) face centroid.
  partition.faceProxy.resize(nf);
  partition.faceTransform.resize(nf);
  std::vector<Vec3> normalSum(proxies, Vec3::Zero()), centroidSum(proxies, Vec3::Zero());
  std::vector<double> areaSum(proxies, 0.0);
  for (int f = 0; f < nf; ++f) {
    const auto& t = mesh.triangles[f];
    const Vec3& a = mesh.positions[t[0]];
    const Vec3& b = mesh.positions[t[1]];
    const Vec3& c = mesh.positions[t[2]];
    Vec3 centroid = (a + b + c) / 3.0;
    Vec3 areaNormal = 0.5 * (b - a).cross(c - a);
    int transform = 0;
    if (plane && plane->signedDistance(centroid) < 0.0) {  // faces no longer cross the plane
      transform = 1;
      centroid = plane->reflectPoint(centroid);
      areaNormal = plane->reflectVector(areaNormal);
    }
    const Vec3 direction = (centroid - center).normalized();
    int best = 0;
    for (int i = 1; i < proxies; ++i)
      if (seeds[i].dot(direction) > seeds[best].dot(direction)) best = i;
    partition.faceProxy[f] = best;
    partition.faceTransform[f] = transform;
    normalSum[best] += areaNormal;
    centroidSum[best] += areaNormal.norm() * centroid;
    areaSum[best] += areaNormal.norm();
  }
  for (int i = 0; i < proxies; ++i) {
    Proxy proxy;
    if (areaSum[i] > 0.0) {
      proxy.center = centroidSum[i] / areaSum[i];
      if (normalSum[i].norm() > 0.0) proxy.normal = normalSum[i].normalized();
    }
    partition.proxies.push_back(proxy);
  }
  partition.faceSymmetry.assign(nf, plane ? 0 : -1);
  return partition;
}

Partition clusteredPartition(const SurfaceMesh& mesh, int proxies, const std::optional<Plane>& plane) {
  return clusteredPartition(toIndexedMesh(mesh), proxies, plane);
}

}  // namespace symremesh::test
