// Closest points on the mesh by a descending walk over faces (surface_projection.h). Setup:
// (1) vertices grouped by exact position, so that faces of a soup sharing a corner position are
// neighbours; (2) per position class the usable faces around it (CSR). Query: Ericson's closest
// point on the current face; if it lies on an edge or a corner, the faces around that feature's
// vertices are measured and the walk moves to the nearest if it is strictly nearer.
#include "symremesh/detect/surface_projection.h"

#include "symremesh/core/closest_point.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace symremesh {
namespace {

constexpr int kMaxSteps = 64;

}  // namespace

SurfaceProjection::SurfaceProjection(const IndexedMesh& mesh) {
  const std::size_t numFaces = mesh.numFaces();
  const std::size_t numVertices = mesh.numVertices();
  corners_.resize(numFaces);
  normals_.assign(numFaces, Vec3::Zero());
  vertexIds_.assign(numFaces, {-1, -1, -1});

  // Phase 1: position classes (lexicographic order of the positions, ties share a class).
  std::vector<int> order(numVertices);
  std::iota(order.begin(), order.end(), 0);
  const auto& pos = mesh.positions;
  std::sort(order.begin(), order.end(), [&pos](int a, int b) {
    for (int k = 0; k < 3; ++k) {
      if (pos[a][k] != pos[b][k]) return pos[a][k] < pos[b][k];
    }
    return a < b;
  });
  std::vector<int> positionClass(numVertices, -1);
  int classes = 0;
  for (std::size_t i = 0; i < order.size(); ++i) {
    if (i == 0 || pos[order[i]] != pos[order[i - 1]]) ++classes;
    positionClass[order[i]] = classes - 1;
  }

  // Phase 2: usable faces and the faces around each class.
  std::vector<int> valence(classes + 1, 0);
  for (std::size_t f = 0; f < numFaces; ++f) {
    const auto& t = mesh.triangles[f];
    bool valid = true;
    for (int v : t) valid = valid && v >= 0 && static_cast<std::size_t>(v) < numVertices;
    if (!valid) continue;
    const Vec3 &a = pos[t[0]], &b = pos[t[1]], &c = pos[t[2]];
    const Vec3 n = (b - a).cross(c - a);
    const double length = n.norm();
    if (!(length > 0.0) || !std::isfinite(length)) continue;
    corners_[f] = {a, b, c};
    normals_[f] = n / length;
    for (int k = 0; k < 3; ++k) {
      vertexIds_[f][k] = positionClass[t[k]];
      ++valence[vertexIds_[f][k] + 1];
    }
  }
  std::partial_sum(valence.begin(), valence.end(), valence.begin());
  ringStart_ = valence;
  ringFaces_.assign(ringStart_.back(), -1);
  std::vector<int> fill(ringStart_.begin(), ringStart_.end() - 1);
  for (std::size_t f = 0; f < numFaces; ++f) {
    if (vertexIds_[f][0] < 0) continue;
    for (int id : vertexIds_[f]) ringFaces_[fill[id]++] = static_cast<int>(f);
  }
}

SurfaceProjection::Closest SurfaceProjection::measure(const Vec3& p, int f, Vec3& barycentric) const {
  const auto& c = corners_[f];
  barycentric = closestBarycentric(p, c[0], c[1], c[2]);
  Closest out;
  out.face = f;
  out.point = barycentric[0] * c[0] + barycentric[1] * c[1] + barycentric[2] * c[2];
  out.squaredDistance = (out.point - p).squaredNorm();
  return out;
}

SurfaceProjection::Closest SurfaceProjection::closest(const Vec3& p, int start) const {
  if (start < 0 || static_cast<std::size_t>(start) >= normals_.size() || vertexIds_[start][0] < 0) {
    return {};
  }
  Vec3 w;
  Closest best = measure(p, start, w);
  for (int step = 0; step < kMaxSteps; ++step) {
    // Interior closest point: no neighbour is nearer on a locally convex or flat surface.
    if (w[0] > 0.0 && w[1] > 0.0 && w[2] > 0.0) break;
    Closest next = best;
    Vec3 nextW = w;
    for (int k = 0; k < 3; ++k) {
      if (!(w[k] > 0.0)) continue;  // the feature's vertices are those with positive weight
      const int id = vertexIds_[best.face][k];
      for (int r = ringStart_[id]; r < ringStart_[id + 1]; ++r) {
        const int g = ringFaces_[r];
        if (g == best.face) continue;
        Vec3 gw;
        const Closest candidate = measure(p, g, gw);
        if (candidate.squaredDistance < next.squaredDistance) {
          next = candidate;
          nextW = gw;
        }
      }
    }
    if (next.face == best.face) break;
    best = next;
    w = nextW;
  }
  // On an edge or a corner the faces around it are equally near; which one the walk reached
  // depends on the order of the faces, so the one facing p best (largest |n . (p - c)|) is
  // returned: its normal does not depend on how the mesh is listed.
  if (!(w[0] > 0.0 && w[1] > 0.0 && w[2] > 0.0)) {
    const Vec3 away = p - best.point;
    const double tolerance = best.squaredDistance * 1e-12 + 1e-300;
    double facing = std::abs(normals_[best.face].dot(away));
    int chosen = best.face;
    for (int k = 0; k < 3; ++k) {
      if (!(w[k] > 0.0)) continue;
      const int id = vertexIds_[best.face][k];
      for (int r = ringStart_[id]; r < ringStart_[id + 1]; ++r) {
        const int g = ringFaces_[r];
        if (g == chosen) continue;
        Vec3 gw;
        const Closest candidate = measure(p, g, gw);
        if (candidate.squaredDistance > best.squaredDistance + tolerance) continue;
        const double f = std::abs(normals_[g].dot(away));
        if (f > facing) {
          facing = f;
          chosen = g;
        }
      }
    }
    best.face = chosen;
  }
  return best;
}

}  // namespace symremesh
