// Surface distances by area-uniform sampling and CGAL AABB-tree closest-point queries (queries run
// in parallel on the const tree; the samples and their order are fixed by the seed). Mirror
// partners of the result's vertices through a grid of cells sorted by key (O(n log n)).
#include "symremesh/pipeline/evaluate.h"

#include "symremesh/core/errors.h"
#include "symremesh/core/morton.h"
#include "symremesh/core/parallel.h"
#include "symremesh/core/surface_mesh.h"
#include "symremesh/core/triangle_tree.h"

#include <CGAL/Polygon_mesh_processing/self_intersections.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numeric>
#include <random>
#include <unordered_map>

namespace symremesh {
namespace {

// Closest-point distances to a triangle mesh. The queries run along a Morton curve, each
// starting from the previous one's triangle (the distance does not depend on where a query
// starts; this takes about 0.6 of the time of queries without a start).
class DistanceField {
 public:
  explicit DistanceField(const IndexedMesh& mesh) : tree_(mesh) {}
  std::vector<double> distances(const std::vector<Vec3>& points) const {
    std::vector<double> d(points.size());
    alongMortonOrder(points, 1024, [&](std::size_t i, int hint) {
      const TriangleTree::Closest c = tree_.closest(points[i], hint);
      d[i] = std::sqrt(c.squaredDistance);
      return c.triangle;
    });
    return d;
  }

 private:
  TriangleTree tree_;
};

// Area-uniform samples; with `faces`, the face of each.
std::vector<Vec3> sampleSurface(const IndexedMesh& mesh, int count, std::uint64_t seed,
                                std::vector<int>* faces = nullptr) {
  std::vector<double> cumulative(mesh.numFaces());
  double total = 0.0;
  for (std::size_t f = 0; f < mesh.numFaces(); ++f) {
    total += triangleArea(mesh, f);
    cumulative[f] = total;
  }
  std::vector<Vec3> samples;
  if (total <= 0.0) return samples;
  samples.reserve(count);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  for (int i = 0; i < count; ++i) {
    const double u = uni(rng) * total;
    std::size_t f = std::lower_bound(cumulative.begin(), cumulative.end(), u) - cumulative.begin();
    f = std::min(f, mesh.numFaces() - 1);
    double r1 = uni(rng), r2 = uni(rng);
    if (r1 + r2 > 1.0) {
      r1 = 1.0 - r1;
      r2 = 1.0 - r2;
    }
    const auto& t = mesh.triangles[f];
    const Vec3& a = mesh.positions[t[0]];
    samples.push_back(a + r1 * (mesh.positions[t[1]] - a) + r2 * (mesh.positions[t[2]] - a));
    if (faces) faces->push_back(static_cast<int>(f));
  }
  return samples;
}

double rms(const std::vector<double>& d) {
  if (d.empty()) return 0.0;
  const double s = parallelSum<double>(d.size(), [&](std::size_t i) { return d[i] * d[i]; });
  return std::sqrt(s / static_cast<double>(d.size()));
}

double maxOf(const std::vector<double>& d) { return d.empty() ? 0.0 : *std::max_element(d.begin(), d.end()); }

// Points binned into cubic cells sorted by cell key: every point within `radius` of a query lies
// in one of the 27 cells around the query's cell, each found by binary search.
class PointGrid {
 public:
  PointGrid(const std::vector<Vec3>& points, double radius) : points_(points), radius_(radius) {
    box_ = boundingBox(points_);
    // Cells no smaller than the radius (so 27 of them cover its ball) and at most 2^40 per axis
    // (so cell coordinates stay exact in 64 bits whatever the radius).
    cell_ = std::max({radius, box_.diagonal() * 0x1p-40, std::numeric_limits<double>::min()});
    cells_.reserve(points_.size());
    for (std::size_t i = 0; i < points_.size(); ++i) cells_.push_back({key(points_[i]), static_cast<int>(i)});
    std::sort(cells_.begin(), cells_.end());
  }

  // Whether a point lies within the radius of q.
  bool anyWithin(const Vec3& q) const {
    for (int i = 0; i < 3; ++i)
      if (!(q[i] >= box_.min[i] - radius_ && q[i] <= box_.max[i] + radius_)) return false;
    const Key c = key(q);
    const double r2 = radius_ * radius_;
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const Key k{c[0] + dx, c[1] + dy, c[2] + dz};
          auto it = std::lower_bound(cells_.begin(), cells_.end(), std::make_pair(k, -1));
          for (; it != cells_.end() && it->first == k; ++it)
            if ((points_[it->second] - q).squaredNorm() <= r2) return true;
        }
    return false;
  }

 private:
  using Key = std::array<std::int64_t, 3>;
  Key key(const Vec3& p) const {
    Key k;
    for (int i = 0; i < 3; ++i) k[i] = static_cast<std::int64_t>(std::floor((p[i] - box_.min[i]) / cell_));
    return k;
  }

  const std::vector<Vec3>& points_;
  double radius_;
  BoundingBox box_;
  double cell_ = 1.0;
  std::vector<std::pair<Key, int>> cells_;
};

struct EdgeKeyHash {
  std::size_t operator()(const std::pair<int, int>& e) const {
    return std::hash<long long>()((static_cast<long long>(e.first) << 32) ^ e.second);
  }
};

}  // namespace

void EvaluateOptions::validate() const {
  if (samples < 100 || samples > 100000000) throw UsageError("samples must be in [100, 1e8]");
  if (!(pairTolerance >= 0.0 && pairTolerance <= 0.1)) throw UsageError("pair tolerance must be in [0, 0.1]");
  if (!(supportDistance > 0.0 && supportDistance <= 1.0)) throw UsageError("support distance must be in (0, 1]");
}

MeshStats meshStats(const IndexedMesh& mesh, bool testSelfIntersections) {
  MeshStats s;
  s.vertices = static_cast<long>(mesh.numVertices());
  s.faces = static_cast<long>(mesh.numFaces());
  // Directed and undirected edge use.
  std::unordered_map<std::pair<int, int>, int, EdgeKeyHash> directed, undirected;
  directed.reserve(3 * mesh.numFaces());
  undirected.reserve(3 * mesh.numFaces());
  for (std::size_t f = 0; f < mesh.numFaces(); ++f) {
    const auto& t = mesh.triangles[f];
    const Vec3& a = mesh.positions[t[0]];
    const Vec3& b = mesh.positions[t[1]];
    const Vec3& c = mesh.positions[t[2]];
    const double longest2 = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || !((b - a).cross(c - a).norm() > 1e-12 * longest2))
      ++s.degenerateFaces;
    for (int k = 0; k < 3; ++k) {
      const int u = t[k], v = t[(k + 1) % 3];
      ++directed[{u, v}];
      ++undirected[{std::min(u, v), std::max(u, v)}];
    }
  }
  for (const auto& [e, n] : undirected) {
    if (n == 1) ++s.borderEdges;
    if (n > 2) ++s.nonManifoldEdges;
    if (n == 2) {
      const auto it = directed.find(e);
      if (it != directed.end() && it->second != 1) ++s.misorientedEdges;
    }
  }
  // Vertex fans: faces around a vertex connected through shared edges at that vertex.
  std::vector<std::vector<int>> vertexFaces(mesh.numVertices());
  for (std::size_t f = 0; f < mesh.numFaces(); ++f)
    for (int v : mesh.triangles[f]) vertexFaces[v].push_back(static_cast<int>(f));
  for (std::size_t v = 0; v < mesh.numVertices(); ++v) {
    const auto& fs = vertexFaces[v];
    if (fs.size() <= 1) continue;
    // Union-find over the faces of the fan, joined when they share an edge through v.
    std::vector<int> parent(fs.size());
    std::iota(parent.begin(), parent.end(), 0);
    std::function<int(int)> find = [&](int x) { return parent[x] == x ? x : parent[x] = find(parent[x]); };
    std::map<int, int> firstByOther;
    for (std::size_t i = 0; i < fs.size(); ++i) {
      for (int w : mesh.triangles[fs[i]]) {
        if (w == static_cast<int>(v)) continue;
        auto [it, inserted] = firstByOther.emplace(w, static_cast<int>(i));
        if (!inserted) parent[find(static_cast<int>(i))] = find(it->second);
      }
    }
    int roots = 0;
    for (std::size_t i = 0; i < fs.size(); ++i) roots += find(static_cast<int>(i)) == static_cast<int>(i);
    if (roots > 1) ++s.nonManifoldVertices;
  }
  // Components over shared edges.
  {
    std::vector<int> parent(mesh.numFaces());
    std::iota(parent.begin(), parent.end(), 0);
    std::function<int(int)> find = [&](int x) { return parent[x] == x ? x : parent[x] = find(parent[x]); };
    std::unordered_map<std::pair<int, int>, int, EdgeKeyHash> edgeFace;
    edgeFace.reserve(3 * mesh.numFaces());
    for (std::size_t f = 0; f < mesh.numFaces(); ++f) {
      const auto& t = mesh.triangles[f];
      for (int k = 0; k < 3; ++k) {
        const std::pair<int, int> e{std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])};
        auto [it, inserted] = edgeFace.emplace(e, static_cast<int>(f));
        if (!inserted) parent[find(static_cast<int>(f))] = find(it->second);
      }
    }
    for (std::size_t f = 0; f < mesh.numFaces(); ++f) s.components += find(static_cast<int>(f)) == static_cast<int>(f);
  }
  s.manifold = s.nonManifoldEdges == 0 && s.nonManifoldVertices == 0;
  s.oriented = s.manifold && s.misorientedEdges == 0;
  s.closed = s.manifold && s.borderEdges == 0;
  if (testSelfIntersections && s.oriented && s.degenerateFaces == 0) {
    try {
      const SurfaceMesh sm = toSurfaceMesh(mesh);
      s.selfIntersecting = CGAL::Polygon_mesh_processing::does_self_intersect<CGAL::Parallel_if_available_tag>(sm);
    } catch (const ProcessingError&) {
      // Not representable as a Surface_mesh: leave unknown.
    }
  }
  return s;
}

double symmetryError(const IndexedMesh& mesh, const Plane& plane, int samples, std::uint64_t seed,
                     double diagonal) {
  if (diagonal <= 0.0) diagonal = boundingBox(mesh.positions).diagonal();
  if (diagonal <= 0.0 || mesh.triangles.empty()) return 0.0;
  std::vector<Vec3> pts = sampleSurface(mesh, samples, seed);
  for (Vec3& p : pts) p = plane.reflectPoint(p);
  const DistanceField field(mesh);
  return rms(field.distances(pts)) / diagonal;
}

std::vector<float> symmetryDeviation(const IndexedMesh& mesh, const Plane& plane, double diagonal) {
  if (diagonal <= 0.0) diagonal = boundingBox(mesh.positions).diagonal();
  std::vector<float> out(mesh.numVertices(), 0.0f);
  if (diagonal <= 0.0 || mesh.triangles.empty()) return out;
  std::vector<Vec3> reflected(mesh.numVertices());
  for (std::size_t v = 0; v < mesh.numVertices(); ++v) reflected[v] = plane.reflectPoint(mesh.positions[v]);
  const std::vector<double> d = DistanceField(mesh).distances(reflected);
  for (std::size_t v = 0; v < d.size(); ++v) out[v] = static_cast<float>(d[v] / diagonal);
  return out;
}

std::vector<int> unpairedVertices(const IndexedMesh& mesh, const Plane& plane, double tolerance, double diagonal) {
  if (diagonal <= 0.0) diagonal = boundingBox(mesh.positions).diagonal();
  std::vector<char> used(mesh.numVertices(), 0);
  for (const auto& t : mesh.triangles)
    for (int v : t) used[v] = 1;
  std::vector<Vec3> corners;
  for (std::size_t v = 0; v < mesh.numVertices(); ++v)
    if (used[v]) corners.push_back(mesh.positions[v]);
  const double radius = tolerance * diagonal;
  const PointGrid grid(corners, radius);
  std::vector<int> out;
  for (std::size_t v = 0; v < mesh.numVertices(); ++v) {
    if (!used[v]) continue;
    const Vec3& p = mesh.positions[v];
    if (std::abs(plane.signedDistance(p)) > radius && !grid.anyWithin(plane.reflectPoint(p))) out.push_back(static_cast<int>(v));
  }
  return out;
}

EvaluateResult evaluate(const IndexedMesh& original, const IndexedMesh& result,
                        const std::vector<Plane>& planes, const EvaluateOptions& options,
                        const std::vector<std::vector<char>>& selectedFaces) {
  options.validate();
  if (!selectedFaces.empty()) {
    if (selectedFaces.size() != planes.size())
      throw UsageError("evaluate: one face selection per plane is needed");
    for (const std::vector<char>& s : selectedFaces)
      if (s.size() != result.numFaces()) throw UsageError("evaluate: one flag per face is needed");
  }
  EvaluateResult r;
  r.diagonal = boundingBox(original.positions).diagonal();
  if (!(r.diagonal > 0.0)) throw InputError("original mesh has zero extent");
  r.original = meshStats(original, options.selfIntersections);
  r.result = meshStats(result, options.selfIntersections);

  const std::vector<Vec3> sa = sampleSurface(original, options.samples, options.seed);
  std::vector<int> sampleFace;
  const std::vector<Vec3> sb = sampleSurface(result, options.samples, options.seed + 1,
                                             selectedFaces.empty() ? nullptr : &sampleFace);
  const DistanceField fa(original), fb(result);
  // The result's vertices that a face uses (a partner must be one of them too).
  std::vector<Vec3> corners;
  {
    std::vector<char> used(result.numVertices(), 0);
    for (const auto& t : result.triangles)
      for (int v : t) used[v] = 1;
    for (std::size_t v = 0; v < result.numVertices(); ++v)
      if (used[v]) corners.push_back(result.positions[v]);
  }
  const double pairRadius = options.pairTolerance * r.diagonal;
  const PointGrid cornerGrid(corners, pairRadius);
  const std::vector<double> dab = fb.distances(sa);
  const std::vector<double> dba = fa.distances(sb);
  r.rmsForward = rms(dab) / r.diagonal;
  r.rmsBackward = rms(dba) / r.diagonal;
  r.rmsd = std::sqrt(0.5 * (r.rmsForward * r.rmsForward + r.rmsBackward * r.rmsBackward));
  r.hausdorff = std::max(maxOf(dab), maxOf(dba)) / r.diagonal;
  for (const Plane& plane : planes) {
    std::vector<Vec3> ra = sa, rb = sb;
    for (Vec3& p : ra) p = plane.reflectPoint(p);
    for (Vec3& p : rb) p = plane.reflectPoint(p);
    r.symmetryErrorOriginal.push_back(rms(fa.distances(ra)) / r.diagonal);
    const std::vector<double> db = fb.distances(rb);
    r.symmetryErrorResult.push_back(rms(db) / r.diagonal);
    // Exact partners, and the supported region: reflections near the original's surface.
    {
      std::vector<Vec3> reflected(corners.size());
      for (std::size_t i = 0; i < corners.size(); ++i) reflected[i] = plane.reflectPoint(corners[i]);
      const std::vector<double> toOriginal = fa.distances(reflected);
      std::vector<char> paired(corners.size(), 0);
      parallelFor(corners.size(), [&](std::size_t i) {
        paired[i] = std::abs(plane.signedDistance(corners[i])) <= pairRadius || cornerGrid.anyWithin(reflected[i]);
      });
      std::size_t pairedCount = 0, supported = 0, supportedPaired = 0;
      for (std::size_t i = 0; i < corners.size(); ++i) {
        const bool inRegion = toOriginal[i] <= options.supportDistance * r.diagonal;
        pairedCount += paired[i];
        supported += inRegion;
        supportedPaired += inRegion && paired[i];
      }
      PairedVertices pv;
      const double n = static_cast<double>(corners.size());
      if (!corners.empty()) {
        pv.pairedFraction = static_cast<double>(pairedCount) / n;
        pv.supportedVertexFraction = static_cast<double>(supported) / n;
      }
      if (supported > 0) pv.supportedPairedFraction = static_cast<double>(supportedPaired) / static_cast<double>(supported);
      r.pairedVertices.push_back(pv);
    }
    if (selectedFaces.empty()) continue;
    const std::vector<char>& selected = selectedFaces[r.symmetryErrorSelected.size()];
    std::vector<double> onSelected;
    for (std::size_t i = 0; i < db.size(); ++i)
      if (selected[sampleFace[i]]) onSelected.push_back(db[i]);
    std::vector<char> used(result.numVertices(), 0);
    std::size_t count = 0;
    for (std::size_t f = 0; f < result.numFaces(); ++f) {
      if (!selected[f]) continue;
      ++count;
      for (int v : result.triangles[f]) used[v] = 1;
    }
    if (onSelected.empty()) {
      r.symmetryErrorSelected.push_back(std::nullopt);
      continue;
    }
    std::vector<Vec3> vertices;
    for (std::size_t v = 0; v < result.numVertices(); ++v)
      if (used[v]) vertices.push_back(plane.reflectPoint(result.positions[v]));
    SelectedSymmetryError e;
    e.rms = rms(onSelected) / r.diagonal;
    e.max = maxOf(fb.distances(vertices)) / r.diagonal;
    e.faceFraction = static_cast<double>(count) / static_cast<double>(result.numFaces());
    r.symmetryErrorSelected.push_back(e);
  }
  return r;
}

}  // namespace symremesh
