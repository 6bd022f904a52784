// Splitting faces at symmetry planes (paper §3.5): "we preprocess the model by splitting each
// triangle that crosses a reflection plane, creating new vertices where the original triangle's
// edges intersect the reflection plane and replacing the original with three new triangles".
// Vertices within a tolerance of the plane count as on it, so a triangle touching the plane at a
// vertex is split into two, and a triangle only touching it is left alone.
#include "symremesh/remesh/split_faces.h"

#include "symremesh/core/errors.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>

namespace symremesh {

void SplitOptions::validate() const {
  if (!(planeTolerance >= 0.0 && planeTolerance < 0.1))
    throw UsageError("split plane tolerance must be in [0, 0.1) of the diagonal");
  if (!(snapFraction >= 0.0 && snapFraction < 0.5))
    throw UsageError("split snap fraction must be in [0, 0.5) of the shortest edge");
  if (!(partnerTolerance >= 0.0 && partnerTolerance < 0.1))
    throw UsageError("split partner tolerance must be in [0, 0.1) of the diagonal");
}

namespace {

// One plane's split of an indexed mesh, carrying the per-face and per-vertex maps along.
class PlaneSplitter {
 public:
  PlaneSplitter(IndexedMesh& mesh, std::vector<int>& originalFace, std::vector<int>& vertexOnPlane,
                const Plane& plane, int planeIndex, double tolerance)
      : mesh_(mesh), originalFace_(originalFace), vertexOnPlane_(vertexOnPlane), plane_(plane),
        planeIndex_(planeIndex) {
    side_.resize(mesh_.positions.size());
    distance_.resize(mesh_.positions.size());
    for (std::size_t v = 0; v < mesh_.positions.size(); ++v) {
      distance_[v] = plane_.signedDistance(mesh_.positions[v]);
      side_[v] = std::abs(distance_[v]) <= tolerance ? 0 : (distance_[v] > 0.0 ? 1 : -1);
    }
  }

  void run() {
    std::vector<std::array<int, 3>> triangles;
    std::vector<int> original;
    triangles.reserve(mesh_.triangles.size());
    original.reserve(mesh_.triangles.size());
    auto emit = [&](int a, int b, int c, int from) {
      triangles.push_back({a, b, c});
      original.push_back(from);
    };
    for (std::size_t f = 0; f < mesh_.triangles.size(); ++f) {
      const auto& t = mesh_.triangles[f];
      const int from = originalFace_[f];
      // Phase 1: classify; faces without vertices strictly on both sides stay as they are.
      bool positive = false, negative = false;
      for (int v : t) {
        positive |= side_[v] > 0;
        negative |= side_[v] < 0;
      }
      if (!(positive && negative)) {
        emit(t[0], t[1], t[2], from);
        continue;
      }
      // Phase 2: one vertex on the plane: rotate it to the front, split the opposite edge.
      int zero = -1;
      for (int k = 0; k < 3; ++k)
        if (side_[t[k]] == 0) zero = k;
      if (zero >= 0) {
        const int a = t[zero], b = t[(zero + 1) % 3], c = t[(zero + 2) % 3];
        const int w = cut(b, c);
        emit(a, b, w, from);
        emit(a, w, c, from);
        continue;
      }
      // Phase 3: one vertex alone on its side: a triangle at it and a quadrilateral split along
      // its shorter diagonal.
      int lone = 0;
      for (int k = 0; k < 3; ++k)
        if (side_[t[k]] != side_[t[(k + 1) % 3]] && side_[t[k]] != side_[t[(k + 2) % 3]]) lone = k;
      const int a = t[lone], b = t[(lone + 1) % 3], c = t[(lone + 2) % 3];
      const int u = cut(a, b), w = cut(c, a);
      emit(a, u, w, from);
      const auto& p = mesh_.positions;
      if ((p[u] - p[c]).squaredNorm() <= (p[b] - p[w]).squaredNorm()) {
        emit(u, b, c, from);
        emit(u, c, w, from);
      } else {
        emit(u, b, w, from);
        emit(b, c, w, from);
      }
    }
    mesh_.triangles = std::move(triangles);
    originalFace_ = std::move(original);
  }

 private:
  // The vertex where edge (a, b) meets the plane, created once per edge.
  int cut(int a, int b) {
    const int lo = std::min(a, b), hi = std::max(a, b);
    const std::uint64_t key = (static_cast<std::uint64_t>(lo) << 32) | static_cast<std::uint32_t>(hi);
    const auto found = cuts_.find(key);
    if (found != cuts_.end()) return found->second;
    const double t = distance_[lo] / (distance_[lo] - distance_[hi]);
    const Vec3 p0 = mesh_.positions[lo], p1 = mesh_.positions[hi];
    Vec3 x = p0 + t * (p1 - p0);
    x -= plane_.signedDistance(x) * plane_.normal();
    const int index = static_cast<int>(mesh_.positions.size());
    mesh_.positions.push_back(x);
    vertexOnPlane_.push_back(planeIndex_);
    cuts_.emplace(key, index);
    return index;
  }

  IndexedMesh& mesh_;
  std::vector<int>& originalFace_;
  std::vector<int>& vertexOnPlane_;
  Plane plane_;
  int planeIndex_;
  std::vector<int> side_;
  std::vector<double> distance_;
  std::unordered_map<std::uint64_t, int> cuts_;
};

// The vertices of a point set bucketed in cubes at least `radius` wide, for "the nearest vertex
// within `radius` of this point" queries.
class VertexGrid {
 public:
  VertexGrid(const std::vector<Vec3>& points, double radius) : points_(points), radius_(radius) {
    const BoundingBox box = boundingBox(points);
    origin_ = box.min;
    cell_ = std::max(radius, box.extent().maxCoeff() / (kCells - 2));  // every point in a cell
    cells_.reserve(points.size());
    for (std::size_t v = 0; v < points.size(); ++v)
      cells_.push_back({key(cellOf(points[v])), static_cast<int>(v)});
    std::sort(cells_.begin(), cells_.end());
  }

  // The vertex nearest to x among those within the radius of it, or -1.
  int nearest(const Vec3& x) const {
    const Eigen::Array3i c = cellOf(x);
    int best = -1;
    double bestDistance = radius_ * radius_;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const Eigen::Array3i n = c + Eigen::Array3i(dx, dy, dz);
          if ((n < 0).any() || (n >= kCells).any()) continue;
          const std::uint64_t k = key(n);
          auto it = std::lower_bound(cells_.begin(), cells_.end(), std::make_pair(k, -1));
          for (; it != cells_.end() && it->first == k; ++it) {
            const double d = (points_[it->second] - x).squaredNorm();
            if (d <= bestDistance) bestDistance = d, best = it->second;
          }
        }
    return best;
  }

 private:
  static constexpr int kCells = 1 << 21;

  Eigen::Array3i cellOf(const Vec3& x) const {
    const Vec3 c = ((x - origin_) / cell_).array().floor().cwiseMax(-1.0).cwiseMin(kCells);
    return c.cast<int>().array();
  }
  static std::uint64_t key(const Eigen::Array3i& c) {
    return (static_cast<std::uint64_t>(c.x()) << 42) | (static_cast<std::uint64_t>(c.y()) << 21) |
           static_cast<std::uint64_t>(c.z());
  }

  const std::vector<Vec3>& points_;
  double radius_;
  double cell_ = 0.0;
  Vec3 origin_;
  std::vector<std::pair<std::uint64_t, int>> cells_;
};

// Vertices within snapFraction x their shortest edge of exactly one plane move onto it, unless
// one of their faces would turn over, or a mirror partner in another plane would no longer be
// one, and are marked on it. A vertex moves less than its distance to any other plane, so it stays
// on its side of those.
void snapToPlanes(IndexedMesh& mesh, std::vector<int>& vertexOnPlane,
                  const std::vector<Plane>& planes, double snapFraction, double partnerDistance) {
  const std::size_t nv = mesh.positions.size();
  const auto& p = mesh.positions;
  std::vector<double> shortest(nv, std::numeric_limits<double>::infinity());
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const double length = (p[t[k]] - p[t[(k + 1) % 3]]).norm();
      shortest[t[k]] = std::min(shortest[t[k]], length);
      shortest[t[(k + 1) % 3]] = std::min(shortest[t[(k + 1) % 3]], length);
    }
  // Phase 1: the candidates, each with its one near plane, and where they would move.
  std::vector<int> nearPlane(nv, -1);
  std::vector<Vec3> moved(p);
  bool any = false;
  for (std::size_t v = 0; v < nv; ++v) {
    int count = 0;
    for (std::size_t k = 0; k < planes.size(); ++k)
      if (std::abs(planes[k].signedDistance(p[v])) <= snapFraction * shortest[v]) nearPlane[v] = static_cast<int>(k), ++count;
    if (count != 1) nearPlane[v] = -1;
    if (nearPlane[v] < 0) continue;
    any = true;
    const Plane& near = planes[nearPlane[v]];
    moved[v] = p[v] - near.signedDistance(p[v]) * near.normal();
  }
  if (!any) return;
  // Phase 2: candidates whose mirror partner in another plane would stop being one stay where
  // they are; that may break a partner's pair in turn, so until nothing changes.
  if (planes.size() > 1 && partnerDistance > 0.0) {
    const VertexGrid grid(p, partnerDistance);
    std::vector<std::vector<std::pair<int, int>>> partners(nv);  // (plane, partner)
    for (std::size_t v = 0; v < nv; ++v) {
      if (nearPlane[v] < 0) continue;
      for (std::size_t k = 0; k < planes.size(); ++k) {
        if (static_cast<int>(k) == nearPlane[v]) continue;
        const int partner = grid.nearest(planes[k].reflectPoint(p[v]));
        if (partner >= 0) partners[v].push_back({static_cast<int>(k), partner});
      }
    }
    for (bool changed = true; changed;) {
      changed = false;
      for (std::size_t v = 0; v < nv; ++v) {
        if (nearPlane[v] < 0) continue;
        for (const auto& [k, partner] : partners[v])
          if ((moved[partner] - planes[k].reflectPoint(moved[v])).norm() > partnerDistance) {
            nearPlane[v] = -1;
            moved[v] = p[v];
            changed = true;
            break;
          }
      }
    }
  }
  std::vector<std::vector<int>> faces(nv);
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
    for (int v : mesh.triangles[f])
      if (nearPlane[v] >= 0) faces[v].push_back(static_cast<int>(f));
  // Phase 3: move, unless a face would turn over (checked against the positions moved so far).
  for (std::size_t v = 0; v < nv; ++v) {
    if (nearPlane[v] < 0) continue;
    bool keepsOrientation = true;
    for (int f : faces[v]) {
      const auto& t = mesh.triangles[f];
      auto at = [&](int k) { return t[k] == static_cast<int>(v) ? moved[v] : p[t[k]]; };
      const Vec3 before = (p[t[1]] - p[t[0]]).cross(p[t[2]] - p[t[0]]);
      const Vec3 after = (at(1) - at(0)).cross(at(2) - at(0));
      if (!(before.dot(after) > 0.0)) keepsOrientation = false;
    }
    if (!keepsOrientation) continue;
    mesh.positions[v] = moved[v];
    vertexOnPlane[v] = nearPlane[v];
  }
}

}  // namespace

SplitMesh splitFacesAtPlanes(const SurfaceMesh& mesh, const std::vector<Plane>& planes,
                             const SplitOptions& options) {
  options.validate();
  // Phase 1: the input as an indexed mesh, faces in iterator order.
  IndexedMesh indexed = toIndexedMesh(mesh);
  std::vector<int> originalFace(indexed.triangles.size());
  for (std::size_t f = 0; f < originalFace.size(); ++f) originalFace[f] = static_cast<int>(f);
  std::vector<int> vertexOnPlane(indexed.positions.size(), -1);
  const double diagonal = boundingBox(indexed.positions).diagonal();
  const double tolerance = options.planeTolerance * diagonal;
  if (options.snapFraction > 0.0)
    snapToPlanes(indexed, vertexOnPlane, planes, options.snapFraction,
                 options.partnerTolerance * diagonal);

  // Phase 2: one plane after the other (a later plane may split faces an earlier one created).
  for (std::size_t k = 0; k < planes.size(); ++k) {
    PlaneSplitter(indexed, originalFace, vertexOnPlane, planes[k], static_cast<int>(k), tolerance)
        .run();
  }

  // Phase 3: back to a half-edge mesh whose indices are those of the indexed mesh (rebuilt even
  // without planes, so that face f of the result is always the f-th face, without garbage).
  SplitMesh out;
  out.mesh = toSurfaceMesh(indexed);
  out.originalFace = std::move(originalFace);
  out.vertexOnPlane = std::move(vertexOnPlane);
  return out;
}

}  // namespace symremesh
