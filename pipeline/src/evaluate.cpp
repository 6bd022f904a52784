// Surface distances by area-uniform sampling and CGAL AABB-tree closest-point queries (queries run
// in parallel on the const tree; the samples and their order are fixed by the seed).
#include "symremesh/pipeline/evaluate.h"

#include "symremesh/core/errors.h"
#include "symremesh/core/morton.h"
#include "symremesh/core/parallel.h"
#include "symremesh/core/surface_mesh.h"
#include "symremesh/core/triangle_tree.h"

#include <CGAL/Polygon_mesh_processing/self_intersections.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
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

struct EdgeKeyHash {
  std::size_t operator()(const std::pair<int, int>& e) const {
    return std::hash<long long>()((static_cast<long long>(e.first) << 32) ^ e.second);
  }
};

}  // namespace

void EvaluateOptions::validate() const {
  if (samples < 100 || samples > 100000000) throw UsageError("samples must be in [100, 1e8]");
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
