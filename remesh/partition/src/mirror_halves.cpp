// Mirroring one side of a near-exact mirror image onto the other, component by component.
// Phases: components and their images from the mirror maps; the vertices of the candidates
// measured; the plane chosen; the mesh rebuilt; its topology checked.
#include "symremesh/remesh/mirror_halves.h"

#include "symremesh/core/errors.h"
#include "symremesh/core/parallel.h"
#include "symremesh/core/triangle_tree.h"
#include "symremesh/remesh/face_intersections.h"
#include "symremesh/remesh/split_faces.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <unordered_map>
#include <utility>

namespace symremesh {

void MirrorHalvesOptions::validate() const {
  if (!(tolerance >= 0.0 && tolerance < 0.1))
    throw UsageError("mirror tolerance must be in [0, 0.1) of the diagonal");
  if (!(coverage > 0.0 && coverage <= 1.0))
    throw UsageError("mirror coverage must be in (0, 1]");
  if (!(minArea >= 0.0 && minArea <= 1.0))
    throw UsageError("mirror minimum area must be in [0, 1]");
}

namespace {

// A face's twin: the face whose centroid is its reflected centroid within this x the diagonal,
// an exact mirror image to rounding. Twins a little apart (suzanne's eyes, 1e-7 apart, whose
// partitions then came out apart) are mirrored like the rest, which makes them exact.
constexpr double kTwinDistance = 1e-9;
// A component whose faces all have twins is left as it is (to rounding of the area sums).
constexpr double kTwinnedFraction = 1.0 - 1e-9;

std::string rejectedForArea(double fraction) {
  return "the components that are mirror images cover " +
         std::to_string(static_cast<int>(std::lround(100.0 * fraction))) +
         " % of the area, less than the minimum";
}

// Components (faces joined through shared vertices), Euler characteristic V - E + F and border
// cycles: what mirroring must not change.
struct Topology {
  int components = 0;
  long euler = 0;
  int borderCycles = 0;
  bool operator==(const Topology& o) const {
    return components == o.components && euler == o.euler && borderCycles == o.borderCycles;
  }
};

Topology topologyOf(const SurfaceMesh& mesh) {
  Topology t;
  const std::size_t nv = mesh.num_vertices();
  std::vector<int> parent(nv);
  for (std::size_t v = 0; v < nv; ++v) parent[v] = static_cast<int>(v);
  auto find = [&](int v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  std::vector<char> used(nv, 0);
  for (auto f : mesh.faces()) {
    int first = -1;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      used[v.idx()] = 1;
      if (first < 0)
        first = static_cast<int>(v.idx());
      else
        parent[find(static_cast<int>(v.idx()))] = find(first);
    }
  }
  long vertices = 0;
  for (std::size_t v = 0; v < nv; ++v)
    if (used[v]) {
      ++vertices;
      t.components += find(static_cast<int>(v)) == static_cast<int>(v);
    }
  t.euler = vertices - static_cast<long>(mesh.number_of_edges()) +
            static_cast<long>(mesh.number_of_faces());
  std::vector<char> seen(mesh.num_halfedges(), 0);
  for (auto h : mesh.halfedges()) {
    if (!mesh.is_border(h) || seen[h.idx()]) continue;
    ++t.borderCycles;
    for (auto g : CGAL::halfedges_around_face(h, mesh)) seen[g.idx()] = 1;
  }
  return t;
}

// The faces `which` of `mesh` as a mesh of their own.
IndexedMesh subMesh(const IndexedMesh& mesh, const std::vector<int>& which) {
  IndexedMesh out;
  std::unordered_map<int, int> local;
  for (int f : which) {
    std::array<int, 3> t;
    for (int k = 0; k < 3; ++k) {
      const auto [it, added] =
          local.emplace(mesh.triangles[f][k], static_cast<int>(out.positions.size()));
      if (added) out.positions.push_back(mesh.positions[mesh.triangles[f][k]]);
      t[k] = it->second;
    }
    out.triangles.push_back(t);
  }
  return out;
}

// The topology of a mesh, or false when it is not a 2-manifold.
bool topologyOf(const IndexedMesh& mesh, Topology& t) {
  try {
    t = topologyOf(toSurfaceMesh(mesh));
    return true;
  } catch (const ProcessingError&) {
    return false;
  }
}

// Per vertex: 0 on plane k (marked so by the split, or within its tolerance), else the sign of its
// distance.
std::vector<int> sidesOf(const IndexedMesh& in, const SplitMesh& split,
                         const std::vector<Plane>& planes, int k, double diagonal) {
  const double onTolerance = SplitOptions{}.planeTolerance * diagonal;
  std::vector<int> side(in.positions.size(), 0);
  for (std::size_t v = 0; v < side.size(); ++v) {
    const double d = planes[k].signedDistance(in.positions[v]);
    side[v] = split.vertexOnPlane[v] == k || std::abs(d) <= onTolerance ? 0 : (d > 0.0 ? 1 : -1);
  }
  return side;
}

// What of a self-image component its kept side cannot stand for, and how the rest is stitched to
// it. Where the two sides are not each other's image (a gash or a hole on one side, a part that
// reaches farther than the tolerance), a blob of the kept side is kept as it is (not mirrored) and
// the replaced side keeps its own faces under the blob's image; between the reflected part's hole
// and the replaced side's kept faces (two rings apart by construction) a strip of triangles zips
// the two loops. Blobs that reach the plane, or whose loops are not single, make the plan fail.
// A chain of vertices along a boundary: a closed loop, or an open path between mesh borders.
struct Chain {
  std::vector<int> vertices;
  bool closed = true;
};

enum FaceRole : char {
  kDefault = 0,       // as the component's keep says
  kKeptAlone = 1,     // kept side, kept but not mirrored
  kReplacedKept = 2,  // replaced side, kept as it is
};
struct PartialPlan {
  bool ok = true;
  std::vector<char> role;  // per face of the mesh (kDefault outside the component; empty: none)
  // Per blob: the loop of kept-side vertices around it (to be reflected), in the direction of the
  // reflected part's border, and the loop of replaced-side vertices around the kept faces, in
  // the direction of their border.
  std::vector<Chain> outer, inner;
  std::vector<int> strip;  // per blob: a face of the input the strip stands for
  int blobs = 0;
};

constexpr int kInnerRings = 1;  // rings around the faces without an image taken along
constexpr int kGapRings = 2;    // rings between the replaced side's kept faces and the reflection
// A reflected centroid beyond the other side's border by more than this x the tolerance has no
// image there (it lies over a hole).
constexpr double kBeyondBorder = 0.2;
// Rounds of taking the faces where a mirrored mesh intersects itself out of the mirroring.
constexpr int kIntersectionRounds = 3;

// Chains directed half-edges (u -> v, at most one out of and one into each vertex) into closed
// loops and open paths (from a vertex nothing enters to one nothing leaves, as where a blob meets
// a mesh border); false when they branch.
bool chainHalfedges(const std::vector<std::pair<int, int>>& halfedges, std::vector<Chain>& chains) {
  std::unordered_map<int, int> next, previous;
  for (const auto& [u, v] : halfedges)
    if (!next.emplace(u, v).second || !previous.emplace(v, u).second) return false;
  std::unordered_map<int, char> used;
  auto walk = [&](int start, bool closed) {
    Chain chain;
    chain.closed = closed;
    for (int v = start;;) {
      used[v] = 1;
      chain.vertices.push_back(v);
      const auto it = next.find(v);
      if (it == next.end() || it->second == start) break;
      v = it->second;
    }
    chains.push_back(std::move(chain));
  };
  for (const auto& [u, v] : halfedges)
    if (!previous.count(u) && !used.count(u)) walk(u, false);
  for (const auto& [u, v] : halfedges)
    if (!used.count(u)) walk(u, true);
  return true;
}

// `extra`: faces of the input (either side) that must have no image either (where a mirrored
// mesh intersected itself), or null.
PartialPlan planUnpaired(const IndexedMesh& in, const std::vector<int>& faces, const std::vector<int>& side,
                         int keptSide, const Plane& plane, double tolerance,
                         const std::vector<char>* extra = nullptr) {
  PartialPlan plan;
  plan.role.assign(in.triangles.size(), kDefault);
  auto faceSide = [&](int f) {
    int s = 0;
    for (int v : in.triangles[f]) s = side[v] != 0 ? side[v] : s;
    return s;
  };
  std::vector<int> kept, replaced;
  for (int f : faces) {
    const int s = faceSide(f);
    if (s == keptSide) kept.push_back(f);
    else if (s == -keptSide) replaced.push_back(f);
  }
  if (kept.empty() || replaced.empty()) return plan;
  const IndexedMesh keptMesh = subMesh(in, kept), replacedMesh = subMesh(in, replaced);
  const TriangleTree keptTree(keptMesh), replacedTree(replacedMesh);
  auto centroid = [&](int f) {
    const auto& t = in.triangles[f];
    return Vec3((in.positions[t[0]] + in.positions[t[1]] + in.positions[t[2]]) / 3.0);
  };
  const double limit2 = tolerance * tolerance;
  // Phase 1: the component's edges.
  std::unordered_map<std::uint64_t, std::vector<int>> edgeFaces;
  auto key = [](int a, int b) {
    return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | static_cast<std::uint32_t>(std::max(a, b));
  };
  for (int f : faces) {
    const auto& t = in.triangles[f];
    for (int k = 0; k < 3; ++k) edgeFaces[key(t[k], t[(k + 1) % 3])].push_back(f);
  }
  auto across = [&](int f, int a, int b) {
    for (int g : edgeFaces[key(a, b)])
      if (g != f) return g;
    return -1;
  };
  // Phase 2: seeds: kept faces without an image (the reflected centroid farther than the
  // tolerance from the other side, or beyond its border: in a hole of it), and the kept faces
  // nearest to the image of a replaced face without one.
  auto imageless = [&](const TriangleTree::Closest& c, const std::vector<int>& sideFaces) {
    if (c.triangle < 0) return true;
    if (c.squaredDistance > limit2) return true;
    if (c.squaredDistance <= kBeyondBorder * kBeyondBorder * limit2) return false;
    const int f = sideFaces[c.triangle];
    const auto& t = in.triangles[f];
    for (int k = 0; k < 3; ++k)
      if (c.barycentric[k] <= 0.0 && across(f, t[(k + 1) % 3], t[(k + 2) % 3]) < 0) return true;
    return false;
  };
  std::vector<char> seed(in.triangles.size(), 0);
  std::vector<int> nearestKept(in.triangles.size(), -1);
  for (int f : kept)
    if (imageless(replacedTree.closest(plane.reflectPoint(centroid(f))), replaced)) seed[f] = 1;
  for (int g : replaced) {
    const TriangleTree::Closest c = keptTree.closest(plane.reflectPoint(centroid(g)));
    nearestKept[g] = c.triangle >= 0 ? kept[c.triangle] : -1;
    if (nearestKept[g] >= 0 && (imageless(c, kept) || (extra && (*extra)[g]))) seed[nearestKept[g]] = 1;
  }
  if (extra)
    for (int f : kept)
      if ((*extra)[f]) seed[f] = 1;
  if (std::find(seed.begin(), seed.end(), 1) == seed.end()) return plan;

  // Phase 3: the blobs: the seeds grown by kInnerRings, then by kGapRings (rings of faces sharing
  // a vertex); the replaced faces under the inner part stay too.
  std::unordered_map<int, std::vector<int>> keptAround;
  for (int f : kept)
    for (int v : in.triangles[f]) keptAround[v].push_back(f);
  auto dilate = [&](std::vector<char> mark, int rings) {
    for (int r = 0; r < rings; ++r) {
      std::vector<char> grown = mark;
      for (int f : kept)
        if (mark[f])
          for (int v : in.triangles[f])
            for (int g : keptAround[v]) grown[g] = 1;
      mark.swap(grown);
    }
    return mark;
  };
  const std::vector<char> inner = dilate(seed, kInnerRings);
  const std::vector<char> alone = dilate(inner, kGapRings);
  std::vector<int> blobOf(in.triangles.size(), -1);
  int blobs = 0;
  for (int f : kept) {
    if (!alone[f] || blobOf[f] >= 0) continue;
    std::vector<int> stack{f};
    blobOf[f] = blobs;
    while (!stack.empty()) {
      const int g = stack.back();
      stack.pop_back();
      const auto& t = in.triangles[g];
      for (int k = 0; k < 3; ++k) {
        const int h = across(g, t[k], t[(k + 1) % 3]);
        if (h >= 0 && alone[h] && faceSide(h) == keptSide && blobOf[h] < 0) blobOf[h] = blobs, stack.push_back(h);
      }
    }
    ++blobs;
  }

  // Phase 4: per blob, its faces, the replaced faces it keeps, and its two loops (a mesh border
  // inside them, a hole, is no part of them); a blob that reaches the plane, or whose loops are not
  // single closed ones (it reaches the mesh's outer border), is mirrored after all.
  std::vector<std::vector<int>> keptOf(blobs), replacedOf(blobs);
  for (int f : kept)
    if (blobOf[f] >= 0) keptOf[blobOf[f]].push_back(f);
  for (int g : replaced)
    if (nearestKept[g] >= 0 && inner[nearestKept[g]] && blobOf[nearestKept[g]] >= 0)
      replacedOf[blobOf[nearestKept[g]]].push_back(g);
  std::vector<char> mark(in.triangles.size(), 0);
  for (int b = 0; b < blobs; ++b) {
    auto touches = [&](const std::vector<int>& fs) {
      for (int f : fs)
        for (int v : in.triangles[f])
          if (side[v] == 0) return true;
      return false;
    };
    if (replacedOf[b].empty() || touches(keptOf[b]) || touches(replacedOf[b])) continue;
    for (int f : keptOf[b]) mark[f] = 1;
    for (int g : replacedOf[b]) mark[g] = 2;
    // Outer: the paired kept faces' half-edges facing the blob (reflected, a border of the
    // reflection running the same way); inner: the kept replaced faces' half-edges facing a
    // dropped one, reversed (their border).
    std::vector<std::pair<int, int>> outerEdges, innerEdges;
    for (int f : keptOf[b]) {
      const auto& t = in.triangles[f];
      for (int k = 0; k < 3; ++k) {
        const int g = across(f, t[k], t[(k + 1) % 3]);
        if (g >= 0 && mark[g] != 1) outerEdges.emplace_back(t[(k + 1) % 3], t[k]);
      }
    }
    for (int g : replacedOf[b]) {
      const auto& t = in.triangles[g];
      for (int k = 0; k < 3; ++k) {
        const int h = across(g, t[k], t[(k + 1) % 3]);
        if (h >= 0 && mark[h] != 2) innerEdges.emplace_back(t[(k + 1) % 3], t[k]);
      }
    }
    for (int f : keptOf[b]) mark[f] = 0;
    for (int g : replacedOf[b]) mark[g] = 0;
    std::vector<Chain> outer, innerChain;
    if (!chainHalfedges(outerEdges, outer) || !chainHalfedges(innerEdges, innerChain) || outer.size() != 1 ||
        innerChain.size() != 1 || !outer[0].closed || !innerChain[0].closed)
      continue;
    for (int f : keptOf[b]) plan.role[f] = kKeptAlone;
    for (int g : replacedOf[b]) plan.role[g] = kReplacedKept;
    plan.outer.push_back(std::move(outer[0]));
    plan.inner.push_back(std::move(innerChain[0]));
    plan.strip.push_back(keptOf[b].front());
  }
  plan.blobs = static_cast<int>(plan.outer.size());
  return plan;
}

// Triangles zipping chain `outer` (vertex ids of the result, running the way its border runs) to
// chain `inner` beside it (running the way its own border runs, so the other way round): each
// step advances the chain whose next vertex makes the shorter new edge. Closed chains start at
// the closest pair; an open one runs from its first vertex, matched with the inner one's last.
void zipChains(const std::vector<Vec3>& x, const Chain& outerChain, const Chain& innerChain,
               std::vector<std::array<int, 3>>& out) {
  const std::vector<int>& outer = outerChain.vertices;
  const std::vector<int>& inner = innerChain.vertices;
  const int n = static_cast<int>(outer.size()), m = static_cast<int>(inner.size());
  const bool closed = outerChain.closed;
  int start = m - 1;
  if (closed) {
    double best = std::numeric_limits<double>::infinity();
    for (int j = 0; j < m; ++j) {
      const double d = (x[outer[0]] - x[inner[j]]).squaredNorm();
      if (d < best) best = d, start = j;
    }
  }
  auto a = [&](int i) { return outer[i % n]; };
  auto b = [&](int j) { return inner[((start - j) % m + m) % m]; };  // inner walked backwards
  const int steps = closed ? n : n - 1, backSteps = closed ? m : m - 1;
  int i = 0, j = 0;
  while (i < steps || j < backSteps) {
    const bool stepOuter =
        j >= backSteps ||
        (i < steps && (x[a(i + 1)] - x[b(j)]).squaredNorm() <= (x[a(i)] - x[b(j + 1)]).squaredNorm());
    if (stepOuter) {
      out.push_back({a(i), a(i + 1), b(j)});
      ++i;
    } else {
      out.push_back({b(j + 1), b(j), a(i)});
      ++j;
    }
  }
}

// The mesh with the components marked in `keep` mirrored: keep[c] = +1 / -1 for a component that
// is its own image (the side kept), 2 for the kept one of a pair, -2 for the one it replaces, 0
// for a component left alone. `stands` gets, per face of the result, the component of the input it
// stands for (a pair's reflected faces stand for the one replaced).
struct Rebuilt {
  IndexedMesh mesh;
  std::vector<int> vertexOnPlane, originalFace, stands;
  std::vector<int> sourceFace;  // per face: the input face it is, reflects or stands for (a strip)
  std::vector<char> mirroredFace;
};

Rebuilt rebuild(const IndexedMesh& in, const SplitMesh& split, const std::vector<int>& component,
                const std::vector<int>& keep, const std::vector<int>& image,
                const std::vector<int>& side, const std::vector<Plane>& planes, int planeIndex,
                const std::vector<PartialPlan>& partial) {
  const Plane& plane = planes[planeIndex];
  const std::size_t nv = in.positions.size(), nf = in.triangles.size();
  auto faceSide = [&](std::size_t f) {
    int s = 0;
    for (int v : in.triangles[f]) s = side[v] != 0 ? side[v] : s;
    return s;
  };
  auto selfImage = [&](int c) { return keep[c] == 1 || keep[c] == -1; };
  Rebuilt out;
  std::vector<int> kept(nv, -1), reflected(nv, -1);
  // What is kept keeps its vertices (those on the plane of a mirrored component moved exactly
  // onto it) ...
  auto keepVertex = [&](int v, bool onPlaneMoved) {
    if (kept[v] < 0) {
      kept[v] = static_cast<int>(out.mesh.positions.size());
      const Vec3& p = in.positions[v];
      const bool on = onPlaneMoved && side[v] == 0;
      out.mesh.positions.push_back(on ? Vec3(p - plane.signedDistance(p) * plane.normal()) : p);
      out.vertexOnPlane.push_back(on ? planeIndex : split.vertexOnPlane[v]);
    }
    return kept[v];
  };
  std::vector<std::size_t> source;  // the kept faces of mirrored components, to reflect
  for (std::size_t f = 0; f < nf; ++f) {
    const int c = component[f];
    const auto& t = in.triangles[f];
    // A face in the plane (a fold touching it) is dropped with the replaced side: the kept
    // side's faces along it meet their reflections there.
    const char role = selfImage(c) && partial[c].ok ? partial[c].role[f] : static_cast<char>(kDefault);
    if (role != kReplacedKept &&
        (keep[c] == -2 || (selfImage(c) && (faceSide(f) == -keep[c] || faceSide(f) == 0))))
      continue;
    const bool moved = keep[c] != 0;
    const bool mirrored = moved && role == kDefault;
    out.mesh.triangles.push_back(
        {keepVertex(t[0], moved), keepVertex(t[1], moved), keepVertex(t[2], moved)});
    out.originalFace.push_back(split.originalFace[f]);
    out.sourceFace.push_back(static_cast<int>(f));
    out.stands.push_back(c);
    out.mirroredFace.push_back(mirrored);
    if (mirrored) source.push_back(f);
  }
  // ... then every kept face of a mirrored component is added reflected and reversed.
  auto reflectVertex = [&](int v, bool self) {
    if (self && side[v] == 0) return kept[v];
    if (reflected[v] < 0) {
      reflected[v] = static_cast<int>(out.mesh.positions.size());
      out.mesh.positions.push_back(plane.reflectPoint(out.mesh.positions[kept[v]]));
      // A mark on a plane perpendicular to this one holds for the image too.
      const int j = out.vertexOnPlane[kept[v]];
      const bool perpendicular = j >= 0 && perpendicularPlanes(plane, planes[j]);
      out.vertexOnPlane.push_back(perpendicular ? j : -1);
    }
    return reflected[v];
  };
  for (std::size_t f : source) {
    const int c = component[f];
    const bool self = selfImage(c);
    const auto& t = in.triangles[f];
    out.mesh.triangles.push_back(
        {reflectVertex(t[0], self), reflectVertex(t[2], self), reflectVertex(t[1], self)});
    out.originalFace.push_back(split.originalFace[f]);
    out.sourceFace.push_back(static_cast<int>(f));
    out.stands.push_back(self ? c : image[c]);
    out.mirroredFace.push_back(1);
  }
  // ... and the strips between the reflected parts and the replaced side's kept faces.
  for (std::size_t c = 0; c < partial.size(); ++c) {
    if (!selfImage(static_cast<int>(c)) || !partial[c].ok) continue;
    const PartialPlan& plan = partial[c];
    for (int b = 0; b < plan.blobs; ++b) {
      Chain outer = plan.outer[b], inner = plan.inner[b];
      for (int& v : outer.vertices) v = reflectVertex(v, true);
      for (int& v : inner.vertices) v = kept[v];
      std::vector<std::array<int, 3>> strip;
      zipChains(out.mesh.positions, outer, inner, strip);
      for (const auto& t : strip) {
        out.mesh.triangles.push_back(t);
        out.originalFace.push_back(split.originalFace[plan.strip[b]]);
        out.sourceFace.push_back(plan.strip[b]);
        out.stands.push_back(static_cast<int>(c));
        out.mirroredFace.push_back(0);
      }
    }
  }
  return out;
}

}  // namespace

bool perpendicularPlanes(const Plane& a, const Plane& b) {
  return std::abs(a.normal().dot(b.normal())) <= 1e-12;
}

MirroredHalves mirrorHalves(const SplitMesh& split, const std::vector<Plane>& planes,
                            const MirrorMaps& maps, const std::vector<int>& component, int count,
                            const MirrorHalvesOptions& options) {
  options.validate();
  MirroredHalves result;
  result.components.assign(planes.size(), 0);
  result.area.assign(planes.size(), 0.0);
  result.twinned.assign(planes.size(), 0.0);
  result.totalComponents = count;
  const std::size_t nf = split.mesh.number_of_faces();
  if (options.tolerance <= 0.0 || planes.empty() || nf == 0 || component.size() != nf)
    return result;

  // Phase 1: the free test: every face's reflected centroid lies within the tolerance of the
  // surface (the maps' distances are fractions of the diagonal). A scan stops here.
  std::vector<std::vector<char>> nearby(planes.size(), std::vector<char>(count, 1));
  bool any = false;
  std::vector<int> facesIn(count, 0);
  for (std::size_t f = 0; f < nf; ++f) facesIn[component[f]] += 1;
  for (std::size_t k = 0; k < planes.size(); ++k) {
    std::vector<int> far(count, 0);
    for (std::size_t f = 0; f < nf; ++f)
      if (maps.face[k][f] < 0 || maps.distance[k][f] > options.tolerance) far[component[f]] += 1;
    for (int c = 0; c < count; ++c) {
      nearby[k][c] = far[c] <= (1.0 - options.coverage) * facesIn[c];
      any |= nearby[k][c] != 0;
    }
  }
  if (!any) return result;
  const IndexedMesh in = toIndexedMesh(split.mesh);
  const std::size_t nv = in.positions.size();
  const double diagonal = boundingBox(in.positions).diagonal();
  if (!(diagonal > 0.0)) return result;
  const double limit = options.tolerance * diagonal;

  // Phase 2: components: faces, vertices, area.
  std::vector<std::vector<int>> facesOf(count), verticesOf(count);
  std::vector<double> area(count, 0.0), faceArea(nf);
  std::vector<Vec3> centroid(nf);
  double totalArea = 0.0;
  for (std::size_t f = 0; f < nf; ++f) {
    facesOf[component[f]].push_back(static_cast<int>(f));
    faceArea[f] = triangleArea(in, f);
    area[component[f]] += faceArea[f];
    totalArea += faceArea[f];
    const auto& t = in.triangles[f];
    centroid[f] = (in.positions[t[0]] + in.positions[t[1]] + in.positions[t[2]]) / 3.0;
  }
  const double twinDistance = kTwinDistance * diagonal;
  // Components already triangulated alike (nearly every face has its exact mirror image, which
  // the partition and the meshing pair already) are left as they are. At most the components
  // left can qualify: stop here when they cover too little.
  double bound = 0.0;
  for (std::size_t k = 0; k < planes.size(); ++k) {
    std::vector<double> twinArea(count, 0.0);
    for (std::size_t f = 0; f < nf; ++f) {
      const int g = maps.face[k][f];
      if (g >= 0 && (planes[k].reflectPoint(centroid[f]) - centroid[g]).squaredNorm() <=
                        twinDistance * twinDistance)
        twinArea[component[f]] += faceArea[f];
    }
    for (int c = 0; c < count; ++c) {
      result.twinned[k] += twinArea[c] / totalArea;
      if (twinArea[c] >= kTwinnedFraction * area[c]) nearby[k][c] = 0;
    }
    double near = 0.0;
    for (int c = 0; c < count; ++c) near += nearby[k][c] ? area[c] : 0.0;
    bound = std::max(bound, near / totalArea);
  }
  if (bound < options.minArea) {
    result.rejected = rejectedForArea(bound);
    return result;
  }
  {
    std::vector<char> seen(nv, 0);
    for (std::size_t f = 0; f < nf; ++f)
      for (int v : in.triangles[f])
        if (!seen[v]) {
          seen[v] = 1;
          verticesOf[component[f]].push_back(v);
        }
  }
  std::vector<std::unique_ptr<TriangleTree>> trees(count);  // per component, built when needed
  auto treeOf = [&](int c) -> const TriangleTree& {
    if (!trees[c]) trees[c] = std::make_unique<TriangleTree>(subMesh(in, facesOf[c]));
    return *trees[c];
  };
  std::vector<Topology> before(count);
  std::vector<char> known(count, 0), manifold(count, 0);
  auto topologyBefore = [&](int c) -> const Topology& {
    if (!known[c]) {
      known[c] = 1;
      manifold[c] = topologyOf(subMesh(in, facesOf[c]), before[c]);
    }
    return before[c];
  };

  bool topologyChanged = false;  // a plane's qualifying components all failed phase 6
  std::vector<std::vector<int>> image(planes.size(), std::vector<int>(count, -1));
  std::vector<std::vector<int>> keepOf(planes.size());
  std::vector<std::vector<PartialPlan>> partialOf(planes.size());
  for (std::size_t k = 0; k < planes.size(); ++k) {
    const Plane& plane = planes[k];
    std::vector<int>& im = image[k];
    // Phase 3: the image of a component that passed is the component most of its faces' images
    // land on.
    std::vector<std::pair<int, int>> hits;  // (component, component hit)
    for (std::size_t f = 0; f < nf; ++f)
      if (nearby[k][component[f]]) hits.emplace_back(component[f], component[maps.face[k][f]]);
    std::sort(hits.begin(), hits.end());
    std::vector<int> votes(count, 0);
    for (std::size_t i = 0; i < hits.size();) {
      std::size_t j = i;
      while (j < hits.size() && hits[j] == hits[i]) ++j;
      const int c = hits[i].first;
      if (static_cast<int>(j - i) > votes[c]) {
        votes[c] = static_cast<int>(j - i);
        im[c] = hits[i].second;
      }
      i = j;
    }
    // Phase 4: the candidates' vertices and centroids, reflected, lie within the tolerance of
    // their image's own surface, both ways for a pair.
    std::vector<char> verified(count, 0);
    for (int c = 0; c < count; ++c) {
      if (im[c] < 0) continue;
      const TriangleTree& tree = treeOf(im[c]);
      std::vector<Vec3> points;
      for (int v : verticesOf[c]) points.push_back(in.positions[v]);
      for (int f : facesOf[c]) points.push_back(centroid[f]);
      std::vector<char> far(points.size(), 0);
      parallelFor(
          points.size(),
          [&](std::size_t i) {
            far[i] = tree.squaredDistance(plane.reflectPoint(points[i])) > limit * limit;
          },
          256);
      verified[c] = std::count(far.begin(), far.end(), 1) <= (1.0 - options.coverage) * far.size();
    }
    for (int c = 0; c < count; ++c)
      if (im[c] >= 0 && !(verified[c] && verified[im[c]] && im[im[c]] == c)) im[c] = -1;
    // Too little left to reach minArea: the rest is not needed.
    double verifiedArea = 0.0;
    for (int c = 0; c < count; ++c)
      if (im[c] >= 0) {
        result.components[k] += 1;
        verifiedArea += area[c] / totalArea;
      }
    result.area[k] = verifiedArea;
    if (verifiedArea < options.minArea) continue;
    result.components[k] = 0;
    result.area[k] = 0.0;

    // Phase 5: the kept side of each qualifying component.
    const std::vector<int> side = sidesOf(in, split, planes, static_cast<int>(k), diagonal);
    std::vector<long> positive(count, 0), negative(count, 0);
    for (std::size_t f = 0; f < nf; ++f) {
      int s = 0;
      for (int v : in.triangles[f]) s = side[v] != 0 ? side[v] : s;
      positive[component[f]] += s > 0;
      negative[component[f]] += s < 0;
    }
    std::vector<int> keep(count, 0);
    std::vector<PartialPlan> partial(count);
    for (int c = 0; c < count; ++c) {
      if (im[c] < 0 || keep[c] != 0) continue;
      const int o = im[c];
      if (o == c) {
        if (positive[c] + negative[c] > 0) keep[c] = positive[c] >= negative[c] ? 1 : -1;
      } else if (topologyBefore(c) == topologyBefore(o) && manifold[c] && manifold[o]) {
        const long fc = static_cast<long>(facesOf[c].size()),
                   fo = static_cast<long>(facesOf[o].size());
        const bool first = fc > fo || (fc == fo && positive[c] >= positive[o]);
        keep[c] = first ? 2 : -2;
        keep[o] = first ? -2 : 2;
      }
    }
    // Phase 6: a component whose mirrored faces do not have the topology it had (touching the
    // plane at a vertex, say, or a handle on one side only) keeps its other side instead, and if
    // that fails too, is left alone; until every mirrored one has its topology.
    // The parts of a self-image component without an image stay as they are, zipped in.
    auto planPartial = [&](int c) {
      partial[c] = keep[c] == 1 || keep[c] == -1
                       ? planUnpaired(in, facesOf[c], side, keep[c], plane, limit)
                       : PartialPlan{};
    };
    for (int c = 0; c < count; ++c) planPartial(c);
    std::vector<char> flipped(count, 0);
    for (int round = 0; round < 6; ++round) {
      const Rebuilt r = rebuild(in, split, component, keep, im, side, planes, static_cast<int>(k), partial);
      std::vector<std::vector<int>> standing(count);
      for (std::size_t f = 0; f < r.stands.size(); ++f)
        standing[r.stands[f]].push_back(static_cast<int>(f));
      bool changed = false;
      for (int c = 0; c < count; ++c) {
        if (keep[c] == 0) continue;
        const Topology& was = topologyBefore(c);
        Topology after;
        if (manifold[c] && topologyOf(subMesh(r.mesh, standing[c]), after) && after == was)
          continue;
        changed = true;
        if ((keep[c] == 1 || keep[c] == -1) && !flipped[c]) {
          flipped[c] = 1;
          keep[c] = -keep[c];
          planPartial(c);
          continue;
        }
        if (keep[c] == 2 || keep[c] == -2) keep[im[c]] = 0;
        keep[c] = 0;
      }
      if (!changed) break;
    }
    for (int c = 0; c < count; ++c)
      if (keep[c] != 0) {
        result.components[k] += 1;
        result.area[k] += area[c] / totalArea;
      }
    if (result.components[k] == 0) topologyChanged = true;
    keepOf[k] = std::move(keep);
    partialOf[k] = std::move(partial);
  }

  // Phase 7: the plane with the most area that qualifies; its mesh, checked as a whole.
  int best = -1;
  for (std::size_t k = 0; k < planes.size(); ++k)
    if (result.components[k] > 0 && (best < 0 || result.area[k] > result.area[best]))
      best = static_cast<int>(k);
  if (best < 0) {
    if (topologyChanged) result.rejected = "mirrored, the components that are mirror images change their topology";
    return result;
  }
  if (result.area[best] < options.minArea) {
    result.rejected = rejectedForArea(result.area[best]);
    return result;
  }
  // Where the mirrored mesh intersects itself (the reflection of one side crossing what stays of
  // the other), the faces involved have no usable image: they join the unpaired parts of their
  // self-image component (a pair of components is left alone), a few rounds at most.
  const std::vector<int> bestSide = sidesOf(in, split, planes, best, diagonal);
  std::vector<int>& keep = keepOf[best];
  std::vector<PartialPlan>& partial = partialOf[best];
  const bool inputIntersects = !intersectingTriangles(in.positions, in.triangles).empty();
  std::vector<std::vector<char>> unpairable(count);
  Rebuilt r;
  for (int round = 0;; ++round) {
    r = rebuild(in, split, component, keep, image[best], bestSide, planes, best, partial);
    if (inputIntersects) break;
    const auto crossing = intersectingTriangles(r.mesh.positions, r.mesh.triangles);
    if (crossing.empty()) break;
    if (round == kIntersectionRounds) {
      result.rejected = "the mirrored mesh intersects itself";
      return result;
    }
    std::vector<char> touched(count, 0);
    for (const auto& [a, b] : crossing)
      for (int f : {a, b}) {
        const int source = r.sourceFace[f], c = component[source];
        if (keep[c] == 2 || keep[c] == -2) {
          keep[image[best][c]] = 0;
          keep[c] = 0;
        } else if (keep[c] != 0) {
          if (unpairable[c].empty()) unpairable[c].assign(nf, 0);
          unpairable[c][source] = 1;
          touched[c] = 1;
        }
      }
    for (int c = 0; c < count; ++c)
      if (touched[c]) partial[c] = planUnpaired(in, facesOf[c], bestSide, keep[c], planes[best], limit, &unpairable[c]);
  }
  result.area[best] = 0.0;
  for (int c = 0; c < count; ++c)
    if (keep[c] != 0) result.area[best] += area[c] / totalArea;
  if (result.area[best] < options.minArea) {
    result.rejected = rejectedForArea(result.area[best]);
    return result;
  }
  SurfaceMesh mesh;
  try {
    mesh = toSurfaceMesh(r.mesh);
  } catch (const ProcessingError&) {
    result.rejected = "the mirrored mesh is not a 2-manifold";
    return result;
  }
  if (!(topologyOf(mesh) == topologyOf(split.mesh))) {
    result.rejected = "the mirrored mesh changes the topology";
    return result;
  }
  result.plane = best;
  result.split.mesh = std::move(mesh);
  result.split.originalFace = std::move(r.originalFace);
  result.split.vertexOnPlane = std::move(r.vertexOnPlane);
  result.mirroredFace = std::move(r.mirroredFace);
  return result;
}

}  // namespace symremesh
