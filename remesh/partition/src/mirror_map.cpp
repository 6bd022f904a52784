// Nearest-mirror-face maps (paper §3.2): when face Δ joins patch (P, T), the faces nearest to its
// mirror images are pushed for P's other transforms. The map is precomputed once: reflect every
// face centroid, find the closest point of the surface with the core's triangle tree (a CGAL AABB
// tree; its queries are const and thread-safe), keep that triangle. The same query yields the
// per-face support of user-typed planes, which come without one (§4.2 segments the mesh by the
// planes' support).
#include "symremesh/remesh/mirror_map.h"

#include "symremesh/core/errors.h"
#include "symremesh/core/parallel.h"

#include "symremesh/core/triangle_tree.h"

#include <algorithm>
#include <cmath>

namespace symremesh {

void MirrorMapOptions::validate() const {
  if (!(supportDistance > 0.0 && supportDistance <= 1.0))
    throw UsageError("mirror support distance must be in (0, 1] of the diagonal");
  if (!(supportAngle > 0.0 && supportAngle <= 180.0))
    throw UsageError("mirror support angle must be in (0, 180] degrees");
}

MirrorMaps computeMirrorMaps(const SurfaceMesh& mesh, const FaceGeometry& faces,
                             const std::vector<Plane>& planes, const MirrorMapOptions& options) {
  options.validate();
  MirrorMaps maps;
  const std::size_t n = faces.size();
  maps.face.assign(planes.size(), std::vector<int>(n, -1));
  maps.distance.assign(planes.size(), std::vector<double>(n, 0.0));
  maps.support.assign(planes.size(), std::vector<float>(n, 0.0f));
  if (planes.empty() || n == 0) return maps;

  // Phase 1: the tree over all faces (toIndexedMesh keeps the faces' order: triangle i is the
  // i-th face, faceIndex[i] its index).
  std::vector<int> faceIndex;
  faceIndex.reserve(mesh.number_of_faces());
  for (auto f : mesh.faces()) faceIndex.push_back(static_cast<int>(f.idx()));
  const TriangleTree tree(toIndexedMesh(mesh));

  // Phase 2: per plane and face, the closest surface point to the reflected centroid.
  const double scale = faces.diagonal > 0.0 ? faces.diagonal : 1.0;
  const double cosAngle = std::cos(options.supportAngle * 3.14159265358979323846 / 180.0);
  for (std::size_t k = 0; k < planes.size(); ++k) {
    const Plane& plane = planes[k];
    parallelFor(n, [&](std::size_t f) {
        const Vec3 mirrored = plane.reflectPoint(faces.centroid[f]);
        const Vec3 normal = plane.reflectVector(faces.normal[f]);
        // No hint: of faces equally near (an image nearest to a vertex or an edge they share),
        // the k-d tree's start and CGAL's walk pick CGAL's face, whatever the chunks.
        const TriangleTree::Closest hit = tree.closest(mirrored);
        const int g = faceIndex[hit.triangle];
        const double distance = std::sqrt(hit.squaredDistance) / scale;
        maps.face[k][f] = g;
        maps.distance[k][f] = distance;
        // Phase 3: support: close to the surface with an agreeing normal.
        const bool agrees = normal.dot(faces.normal[g]) >= cosAngle;
        const double s = agrees ? 1.0 - distance / options.supportDistance : 0.0;
        maps.support[k][f] = static_cast<float>(std::clamp(s, 0.0, 1.0));
    }, /*grain=*/256);
  }
  return maps;
}

MirrorConsistency mirrorConsistency(const Partition& partition, double proxyTolerance) {
  MirrorConsistency out;
  const std::size_t n = partition.faceProxy.size();
  const int numProxies = static_cast<int>(partition.proxies.size());
  if (n == 0 || partition.planes.empty()) return out;
  std::vector<double> area(n);
  for (auto f : partition.split.mesh.faces()) {
    Vec3 c[3];
    int k = 0;
    for (auto v : CGAL::vertices_around_face(partition.split.mesh.halfedge(f), partition.split.mesh))
      if (k < 3) c[k++] = toVec3(partition.split.mesh.point(v));
    area[f.idx()] = 0.5 * (c[1] - c[0]).cross(c[2] - c[0]).norm();
  }

  // Phase 1: per face, whether its mirror face is in the same proxy with the paired transform.
  std::vector<char> mirrored(n, 0);
  for (std::size_t f = 0; f < n; ++f) {
    const int t = partition.faceTransform[f];
    const int k = t > 0 ? t - 1 : partition.faceSymmetry[f];
    if (k < 0) continue;
    const int g = partition.mirrorFace[k][f];
    const int paired = t == 0 ? k + 1 : 0;
    mirrored[f] = g >= 0 && partition.faceProxy[g] == partition.faceProxy[f] &&
                  partition.faceTransform[g] == paired;
  }

  // Phase 2: per proxy, the area not mirrored and the transforms in use.
  std::vector<double> notMirrored(numProxies, 0.0);
  std::vector<int> transforms(numProxies, 0);  // bit mask of the transforms in use
  std::vector<double> proxyArea(numProxies, 0.0);
  double total = 0.0, mirroredArea = 0.0;
  for (std::size_t f = 0; f < n; ++f) {
    const int p = partition.faceProxy[f];
    total += area[f];
    proxyArea[p] += area[f];
    if (mirrored[f]) mirroredArea += area[f];
    else notMirrored[p] += area[f];
    transforms[p] |= 1 << std::min(partition.faceTransform[f], 30);
  }
  double proxyMirroredArea = 0.0;
  for (int p = 0; p < numProxies; ++p) {
    const bool several = (transforms[p] & (transforms[p] - 1)) != 0;
    out.proxiesWithSeveralPatches += several;
    if (several && proxyArea[p] > 0.0 && notMirrored[p] <= proxyTolerance * proxyArea[p]) {
      ++out.mirroredProxies;
      proxyMirroredArea += proxyArea[p];
    }
  }
  out.mirroredFaceArea = total > 0.0 ? mirroredArea / total : 0.0;
  out.mirroredProxyArea = total > 0.0 ? proxyMirroredArea / total : 0.0;
  return out;
}

bool isMirrorImage(const Plane& plane, const Vec3& centroidF, const Vec3& normalF,
                   const Vec3& centroidG, const Vec3& normalG, double diagonal) {
  const Vec3 image = plane.reflectVector(normalG);
  return std::abs(image.dot(centroidF - plane.reflectPoint(centroidG))) <=
             kMirrorImageOffset * diagonal &&
         (image - normalF).squaredNorm() <= kMirrorImageNormalDeviation;
}

}  // namespace symremesh
