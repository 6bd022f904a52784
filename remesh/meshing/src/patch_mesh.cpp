// Flattening of a partition for the meshing stages (see patch_mesh.h). Phases: arrays and patches,
// corner adjacency, vertex neighbourhoods, mirror maps (patch and vertex), component topology.
#include "symremesh/remesh/patch_mesh.h"

#include "symremesh/core/errors.h"
#include "symremesh/remesh/mirror_halves.h"
#include "symremesh/remesh/mirror_map.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <string>
#include <tuple>
#include <unordered_map>

namespace symremesh {
namespace {

// Area and area-weighted sum of face centroids of a face set, for its area centroid.
struct AreaMoment {
  double area = 0.0;
  Vec3 moment = Vec3::Zero();

  void add(const PatchMesh& pm, int face) {
    const auto& t = pm.triangles[face];
    const Vec3 &a = pm.positions[t[0]], &b = pm.positions[t[1]], &c = pm.positions[t[2]];
    const double w = 0.5 * (b - a).cross(c - a).norm();
    moment += w * (a + b + c) / 3.0;
    area += w;
  }
};

Vec3 faceCentroid(const PatchMesh& pm, int f) {
  const auto& t = pm.triangles[f];
  return (pm.positions[t[0]] + pm.positions[t[1]] + pm.positions[t[2]]) / 3.0;
}

// Along the face normal, twice the face's area long.
Vec3 faceAreaNormal(const PatchMesh& pm, int f) {
  const auto& t = pm.triangles[f];
  return (pm.positions[t[1]] - pm.positions[t[0]]).cross(pm.positions[t[2]] - pm.positions[t[0]]);
}

Vec3 faceNormal(const PatchMesh& pm, int f) {
  return faceAreaNormal(pm, f).normalized();
}

int findRoot(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

// The neighbouring patch sharing most edges (the lowest index among equals); `shared` is not empty.
int mostShared(const std::map<int, int>& shared) {
  auto best = shared.begin();
  for (auto it = shared.begin(); it != shared.end(); ++it)
    if (it->second > best->second) best = it;
  return best->first;
}

// A small patch's mirror patch merges with it below this x the minimum size ...
constexpr int kTwinAbsorbFactor = 2;
// ... where the two are mirror images to within this x kMirroredPatchOffset: the centroids of
// small patches differ more than those of large ones for the same shape.
constexpr double kTwinOffsetFactor = 2.0;

// Merges every patch with fewer than `fraction` x the mean faces per patch (at least 4) into the
// neighbouring patch it shares most edges with (among equals the one whose plane its faces fit
// best, then the lowest index), smallest first, until none is left. Such specks (a mirror patch of
// one face, an island of a dozen) cannot be triangulated as a disk of their own, and add nothing
// to the approximation. A small patch merges together with its mirror patch (`mirrorOf`, in plane
// `mirrorPlane`) when that one is small too, or below kTwinAbsorbFactor x the minimum and a mirror
// image (kTwinOffsetFactor); such pairs go first, each into its best neighbour, ties broken
// towards a neighbour whose mirror is the twin's best, and the twin into that mirror where it is
// among its best. A patch without neighbours of its own (a whole component) stays. Pairs go first
// because, merged one at a time, a mirrorless speck can grow one side of a pair past the minimum
// and leave the other side to merge alone. Needs facePatch and oppositeFace.
void absorbSmallPatches(PatchMesh& pm, double fraction, const std::vector<int>& mirrorOf,
                        const std::vector<int>& mirrorPlane) {
  const int nf = pm.numFaces();
  const int np = static_cast<int>(pm.patches.size());
  if (np < 2 || fraction <= 0.0) return;
  const int minimum = std::max(4, static_cast<int>(std::ceil(fraction * nf / np)));
  std::vector<std::vector<int>> facesOf(np);
  for (int f = 0; f < nf; ++f) facesOf[pm.facePatch[f]].push_back(f);
  auto small = [&](int p) {
    const int size = static_cast<int>(facesOf[p].size());
    return size > 0 && size < minimum;
  };
  auto neighbours = [&](int p, int a, int b) {  // patch -> shared edges, without a and b
    std::map<int, int> shared;
    for (int f : facesOf[p])
      for (int g : pm.oppositeFace[f])
        if (g >= 0 && pm.facePatch[g] != a && pm.facePatch[g] != b) shared[pm.facePatch[g]] += 1;
    return shared;
  };
  // How far the twin is from being the patch's mirror image (mirrorOffset, area centroids).
  auto offsetFromTwin = [&](int patch, int twin) {
    auto centroid = [&](int p) {
      AreaMoment sum;
      for (int f : facesOf[p]) sum.add(pm, f);
      return sum.area > 0.0
                 ? Vec3(sum.moment / sum.area)
                 : Vec3(pm.positions[pm.triangles[facesOf[p].front()][0]]);  // p has faces
    };
    return mirrorOffset(pm.planes[mirrorPlane[patch]], centroid(patch), centroid(twin),
                        pm.patches[twin].normal);
  };
  // How well patch p's faces fit neighbour x's plane: their area normal against x's normal.
  // (the unit area normal of p's faces, zero when they have no area, once per patch).
  auto areaNormal = [&](int p) {
    Vec3 normal = Vec3::Zero();
    for (int f : facesOf[p]) normal += faceAreaNormal(pm, f);
    return normal.norm() > 0.0 ? Vec3(normal.normalized()) : Vec3(Vec3::Zero());
  };
  auto fit = [&](const Vec3& normal, int x) { return normal.dot(pm.patches[x].normal); };
  // The neighbour sharing most edges, ties broken by the fit, then by index.
  auto bestNeighbour = [&](int p, const std::map<int, int>& shared) {
    int best = -1, count = 0;
    double bestFit = 0.0;
    const Vec3 normal = areaNormal(p);
    for (const auto& [x, n] : shared) {
      if (best >= 0 && n < count) continue;
      const double f = fit(normal, x);
      if (best < 0 || n > count || f > bestFit) best = x, count = n, bestFit = f;
    }
    return best;
  };
  auto merge = [&](int from, int into) {
    for (int f : facesOf[from]) pm.facePatch[f] = into;
    facesOf[into].insert(facesOf[into].end(), facesOf[from].begin(), facesOf[from].end());
    facesOf[from].clear();
  };
  // A mirror pair of small patches goes before the others, as one: merged first, a mirrorless
  // speck could grow one of the pair past the minimum and leave the other to merge alone.
  auto pairedSmall = [&](int p) {
    const int twin = mirrorOf[p];
    if (twin < 0 || twin == p || facesOf[twin].empty()) return false;
    return small(twin) ||
           (static_cast<int>(facesOf[twin].size()) < kTwinAbsorbFactor * minimum &&
            offsetFromTwin(p, twin) <= kTwinOffsetFactor * kMirroredPatchOffset * pm.diagonal);
  };
  while (true) {
    int smallest = -1;
    bool twinToo = false;
    for (int p = 0; p < np; ++p) {
      if (!small(p)) continue;
      const bool paired = pairedSmall(p);
      if (smallest < 0 || paired > twinToo ||
          (paired == twinToo && facesOf[p].size() < facesOf[smallest].size()))
        smallest = p, twinToo = paired;
    }
    if (smallest < 0) return;
    const int twin = mirrorOf[smallest];
    if (twinToo) {
      const std::map<int, int> shared = neighbours(smallest, smallest, twin);
      const std::map<int, int> sharedTwin = neighbours(twin, smallest, twin);
      // Both need neighbours of their own; else each is merged (or kept) as a single patch.
      if (!shared.empty() && !sharedTwin.empty()) {
        // Each side's own best neighbour (most shared edges), ties broken towards a neighbour
        // whose mirror is among the twin's best too, then by the fit, then by the pair's lower
        // index; the twin goes into that mirror where it is among its best.
        auto maxShared = [](const std::map<int, int>& m) {
          int best = 0;
          for (const auto& [x, count] : m) best = std::max(best, count);
          return best;
        };
        const int bestHere = maxShared(shared), bestThere = maxShared(sharedTwin);
        auto mirrorIsBest = [&](int x) {
          auto it = mirrorOf[x] >= 0 ? sharedTwin.find(mirrorOf[x]) : sharedTwin.end();
          return it != sharedTwin.end() && it->second == bestThere;
        };
        auto rank = [&](int x) { return mirrorOf[x] >= 0 ? std::min(x, mirrorOf[x]) : x; };
        int into = -1;
        double intoFit = 0.0;
        const Vec3 normal = areaNormal(smallest);
        for (const auto& [x, count] : shared) {
          if (count != bestHere) continue;
          const double f = fit(normal, x);
          if (into < 0 || mirrorIsBest(x) > mirrorIsBest(into) ||
              (mirrorIsBest(x) == mirrorIsBest(into) &&
               (f > intoFit || (f == intoFit && rank(x) < rank(into)))))
            into = x, intoFit = f;
        }
        const int twinInto = mirrorIsBest(into) ? mirrorOf[into] : bestNeighbour(twin, sharedTwin);
        merge(smallest, into);
        merge(twin, twinInto);
        continue;
      }
    }
    std::map<int, int> shared = neighbours(smallest, smallest, smallest);
    if (shared.empty()) {  // a whole component: it keeps its patch (and is never picked again)
      facesOf[smallest].clear();
      continue;
    }
    merge(smallest, bestNeighbour(smallest, shared));
  }
}

// Each patch keeps its largest edge-connected piece; the other pieces go to the neighbour they
// share most edges with (a few rounds, as a handed-over piece can join another stray piece).
void keepLargestPieces(PatchMesh& pm) {
  const int nf = pm.numFaces();
  for (int round = 0; round < 8; ++round) {
    std::vector<int> piece(nf, -1), pieceSize, piecePatch;
    for (int f = 0; f < nf; ++f) {
      if (piece[f] >= 0) continue;
      const int id = static_cast<int>(pieceSize.size());
      pieceSize.push_back(0);
      piecePatch.push_back(pm.facePatch[f]);
      std::vector<int> stack{f};
      piece[f] = id;
      while (!stack.empty()) {
        const int x = stack.back();
        stack.pop_back();
        ++pieceSize[id];
        for (int y : pm.oppositeFace[x])
          if (y >= 0 && piece[y] < 0 && pm.facePatch[y] == pm.facePatch[x]) piece[y] = id, stack.push_back(y);
      }
    }
    std::map<int, int> largest;  // patch -> its largest piece
    for (int id = 0; id < static_cast<int>(pieceSize.size()); ++id) {
      auto it = largest.find(piecePatch[id]);
      if (it == largest.end() || pieceSize[id] > pieceSize[it->second]) largest[piecePatch[id]] = id;
    }
    std::vector<std::map<int, int>> shared(pieceSize.size());
    for (int f = 0; f < nf; ++f)
      for (int g : pm.oppositeFace[f])
        if (g >= 0 && pm.facePatch[g] != pm.facePatch[f]) shared[piece[f]][pm.facePatch[g]] += 1;
    bool changed = false;
    std::vector<int> target(pieceSize.size(), -1);
    for (int id = 0; id < static_cast<int>(pieceSize.size()); ++id) {
      if (largest[piecePatch[id]] == id || shared[id].empty()) continue;
      target[id] = mostShared(shared[id]);
    }
    for (int f = 0; f < nf; ++f)
      if (target[piece[f]] >= 0) pm.facePatch[f] = target[piece[f]], changed = true;
    if (!changed) break;
  }
}

constexpr double kMirrorLabelFit = 2.0;            // new squared normal deviation <= 2 x the current
constexpr double kMirrorLabelMinDeviation = 0.01;  // ... or <= 0.01 (about 6 degrees)
// ... or, where the input is symmetric at the face (isMirrorImage), <= 0.5 (41 degrees). Two
// floods over the halves of an exactly mirrored mesh still part ways where two proxies fit about
// equally, and the fit guard alone would keep the follower side's own labels there; the 0.5
// bound keeps faces whose mirror face fits its own proxy badly from moving.
constexpr double kMirrorLabelMaxDeviation = 0.5;

// Relabels the supported faces on the negative side of each plane as the mirror image of the
// positive side: a face takes the mirror patch of the patch its mirror face is in, where both that
// patch's proxy and the face's current proxy hold a patch on each side and the face fits the new
// plane about as well (the fit guard: on a scan whose halves differ, copied labels that fit badly
// cost RMSD). Two floods over halves
// tessellated differently leave boundaries that mirror only approximately, so junctions of three
// patches (anchors) on one side need not have a counterpart on the other; copied labels make the
// follower side's patch layout the lead side's. Then every patch keeps only its largest piece
// (keepLargestPieces).
void mirrorFollowerLabels(PatchMesh& pm, const Partition& partition, const std::map<long, int>& patchOfKey) {
  const int nf = pm.numFaces();
  const int nt = partition.numTransforms();
  if (partition.planes.empty() || partition.mirrorFace.size() != partition.planes.size()) return;
  auto patchOf = [&](int proxy, int t) {
    auto it = patchOfKey.find(static_cast<long>(proxy) * nt + t);
    return it == patchOfKey.end() ? -1 : it->second;
  };
  auto paired = [&](int proxy, int k) { return patchOf(proxy, 0) >= 0 && patchOf(proxy, k + 1) >= 0; };
  std::vector<int> relabelled = pm.facePatch;
  for (int f = 0; f < nf; ++f) {
    const int k = partition.faceSymmetry[f];
    if (k < 0) continue;
    const Vec3 c = faceCentroid(pm, f);
    if (partition.planes[k].signedDistance(c) >= 0.0) continue;
    const int g = partition.mirrorFace[k][f];
    if (g < 0 || partition.faceSymmetry[g] != k) continue;
    const int across = partition.faceTransform[g];
    if (across != 0 && across != k + 1) continue;
    const int mirrored = across == 0 ? k + 1 : 0;  // the patch of the same proxy across the plane
    const int lead = partition.faceProxy[g];
    if (!paired(lead, k) || !paired(partition.faceProxy[f], k)) continue;
    const int into = patchOf(lead, mirrored);
    // Not where the halves differ: the face must fit the new patch's plane about as well, unless
    // its mirror face is its mirror image there (the input symmetric at the face).
    const Vec3 n = faceNormal(pm, f);
    const bool symmetricHere = isMirrorImage(partition.planes[k], c, n, faceCentroid(pm, g),
                                             faceNormal(pm, g), pm.diagonal);
    const Proxy& now = partition.proxies[partition.faceProxy[f]];
    const Proxy& then = partition.proxies[lead];
    const double fitNow = (n - partition.transformVector(partition.faceTransform[f], now.normal)).squaredNorm();
    const double fitThen = (n - partition.transformVector(mirrored, then.normal)).squaredNorm();
    const bool fits = fitThen <= std::max(kMirrorLabelFit * fitNow, kMirrorLabelMinDeviation) ||
                      (symmetricHere && fitThen <= kMirrorLabelMaxDeviation);
    if (!fits) continue;
    relabelled[f] = into;
  }
  pm.facePatch = std::move(relabelled);
  keepLargestPieces(pm);
}

// The vertex mirror maps: per plane, the partner within kMirrorVertexTolerance of each vertex's
// reflection. In the planes perpendicular to every earlier one (the first always), the
// partners are then moved onto exact mirror images (each pair to the mean of one and the other's
// reflection, a vertex that is its own partner onto the plane), so the collapses can keep them
// exact; a pair whose move turns a face over stays where it was, unpaired.
void snapMirrorPairs(PatchMesh& pm) {
  const int nv = pm.numVertices();
  const double tolerance = kMirrorVertexTolerance * pm.diagonal;
  std::vector<Plane> snapped;
  for (const Plane& plane : pm.planes) {
    std::vector<int> map = mirrorVertices(pm.positions, plane, tolerance);
    bool perpendicular = true;
    for (const Plane& p : snapped) perpendicular &= perpendicularPlanes(p, plane);
    if (perpendicular) {
      snapped.push_back(plane);
      const std::vector<Vec3> before = pm.positions;
      std::vector<char> moved(nv, 0);
      for (int v = 0; v < nv; ++v) {
        const int w = map[v];
        if (w < 0 || w < v) continue;
        const Vec3 p = w == v ? Vec3(before[v] - plane.signedDistance(before[v]) * plane.normal())
                              : Vec3(0.5 * (before[v] + plane.reflectPoint(before[w])));
        pm.positions[v] = p;
        if (w != v) pm.positions[w] = plane.reflectPoint(p);
        moved[v] = moved[w] = 1;
      }
      // A face turned over (or flattened) by the moves: its pairs go back and unpair.
      for (int round = 0; round < 2; ++round) {
        bool reverted = false;
        for (const auto& t : pm.triangles) {
          if (!moved[t[0]] && !moved[t[1]] && !moved[t[2]]) continue;
          const Vec3 was = (before[t[1]] - before[t[0]]).cross(before[t[2]] - before[t[0]]);
          const Vec3 now = (pm.positions[t[1]] - pm.positions[t[0]]).cross(pm.positions[t[2]] - pm.positions[t[0]]);
          if (now.dot(was) > 0.5 * was.squaredNorm()) continue;
          for (int v : t) {
            if (!moved[v]) continue;
            const int w = map[v];
            pm.positions[v] = before[v];
            moved[v] = 0;
            map[v] = -1;
            if (w >= 0) pm.positions[w] = before[w], moved[w] = 0, map[w] = -1;
            reverted = true;
          }
        }
        if (!reverted) break;
      }
    }
    pm.vertexMirror.push_back(std::move(map));
  }
}

}  // namespace

std::vector<int> mirrorVertices(const std::vector<Vec3>& positions, const Plane& plane,
                                double tolerance) {
  const int n = static_cast<int>(positions.size());
  std::vector<int> mirror(n, -1);
  if (!(tolerance > 0.0)) return mirror;
  const double cell = 4.0 * tolerance;
  using Cell = std::array<std::int64_t, 3>;
  auto cellOf = [cell](const Vec3& p) {
    return Cell{static_cast<std::int64_t>(std::floor(p.x() / cell)),
                static_cast<std::int64_t>(std::floor(p.y() / cell)),
                static_cast<std::int64_t>(std::floor(p.z() / cell))};
  };
  auto hash = [](const Cell& c) {
    return static_cast<std::uint64_t>(c[0]) * 73856093ULL ^ static_cast<std::uint64_t>(c[1]) * 19349663ULL ^
           static_cast<std::uint64_t>(c[2]) * 83492791ULL;
  };
  std::unordered_multimap<std::uint64_t, int> grid;
  grid.reserve(positions.size() * 2);
  for (int v = 0; v < n; ++v) grid.emplace(hash(cellOf(positions[v])), v);
  // Every pair (v <= w) within the tolerance: with cells four tolerances wide, a match lies in
  // the image's cell or its neighbour towards the nearer side along each axis (eight cells).
  struct Candidate {
    double distance;
    int v, w;
    bool operator<(const Candidate& o) const {
      return std::tie(distance, v, w) < std::tie(o.distance, o.v, o.w);
    }
  };
  std::vector<Candidate> candidates;
  for (int v = 0; v < n; ++v) {
    const Vec3 r = plane.reflectPoint(positions[v]);
    const Cell base = cellOf(r);
    Cell step{};
    for (int i = 0; i < 3; ++i) step[i] = r[i] / cell - std::floor(r[i] / cell) < 0.5 ? -1 : 1;
    for (int corner = 0; corner < 8; ++corner) {
      Cell c = base;
      for (int i = 0; i < 3; ++i)
        if (corner & (1 << i)) c[i] += step[i];
      auto range = grid.equal_range(hash(c));
      for (auto it = range.first; it != range.second; ++it) {
        const int w = it->second;
        if (w < v) continue;
        const double d = (positions[w] - r).norm();
        if (d <= tolerance) candidates.push_back({d, v, w});
      }
    }
  }
  // One partner each, the closest pairs first (duplicate vertices would leave a nearest-only map
  // one-sided).
  std::sort(candidates.begin(), candidates.end());
  for (const Candidate& c : candidates)
    if (mirror[c.v] < 0 && mirror[c.w] < 0) mirror[c.v] = c.w, mirror[c.w] = c.v;
  return mirror;
}

PatchMesh buildPatchMesh(const Partition& partition, double minPatchFraction, bool mirrorLabels) {
  PatchMesh pm;
  const SurfaceMesh& mesh = partition.split.mesh;

  // Phase 1: arrays (vertex and face order of the mesh's iterators) and, from the half-edges,
  // the face across every corner's edge.
  std::vector<int> vertexIndex(mesh.num_vertices(), -1), faceIndex(mesh.num_faces(), -1);
  for (auto v : mesh.vertices()) {
    vertexIndex[v.idx()] = pm.numVertices();
    pm.positions.push_back(toVec3(mesh.point(v)));
  }
  for (auto f : mesh.faces()) faceIndex[f.idx()] = static_cast<int>(pm.triangles.size()), pm.triangles.push_back({});
  for (auto f : mesh.faces()) {
    std::array<int, 3> t{}, across{-1, -1, -1};
    int k = 0;
    for (auto h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
      if (k < 3) {
        t[k] = vertexIndex[mesh.source(h).idx()];
        const auto g = mesh.face(mesh.opposite(h));
        across[k] = g == SurfaceMesh::null_face() ? -1 : faceIndex[g.idx()];
      }
      ++k;
    }
    if (k != 3) throw ProcessingError("meshing needs a triangle mesh");
    pm.triangles[faceIndex[f.idx()]] = t;
    pm.oppositeFace.push_back(across);
  }
  const int nv = pm.numVertices();
  const int nf = pm.numFaces();
  if (static_cast<int>(partition.faceProxy.size()) != nf ||
      static_cast<int>(partition.faceTransform.size()) != nf) {
    throw ProcessingError("partition labels (" + std::to_string(partition.faceProxy.size()) +
                          ") do not match the split mesh (" + std::to_string(nf) + " faces)");
  }
  pm.planes = partition.planes;
  pm.vertexOnPlane.assign(nv, -1);
  if (partition.split.vertexOnPlane.size() == mesh.num_vertices()) {
    for (auto v : mesh.vertices()) pm.vertexOnPlane[vertexIndex[v.idx()]] = partition.split.vertexOnPlane[v.idx()];
  }
  const BoundingBox box = boundingBox(pm.positions);
  pm.diagonal = box.diagonal() > 0.0 ? box.diagonal() : 1.0;

  // Phase 2: patches, one per (proxy, transform) pair present, in key order.
  const int nt = partition.numTransforms();
  std::map<long, int> patchOfKey;
  for (int f = 0; f < nf; ++f) {
    const int p = partition.faceProxy[f], t = partition.faceTransform[f];
    if (p < 0 || p >= static_cast<int>(partition.proxies.size()) || t < 0 || t >= nt) {
      throw ProcessingError("face " + std::to_string(f) + " has an invalid proxy or transform");
    }
    patchOfKey.emplace(static_cast<long>(p) * nt + t, 0);
  }
  for (auto& [key, index] : patchOfKey) {
    index = static_cast<int>(pm.patches.size());
    Patch patch;
    patch.proxy = static_cast<int>(key / nt);
    patch.transform = static_cast<int>(key % nt);
    const Proxy& proxy = partition.proxies[patch.proxy];
    patch.center = partition.transformPoint(patch.transform, proxy.center);
    patch.normal = partition.transformVector(patch.transform, proxy.normal);
    if (patch.normal.norm() > 0.0) patch.normal.normalize();
    pm.patches.push_back(patch);
  }
  pm.facePatch.resize(nf);
  for (int f = 0; f < nf; ++f) {
    pm.facePatch[f] = patchOfKey.at(static_cast<long>(partition.faceProxy[f]) * nt + partition.faceTransform[f]);
  }
  if (mirrorLabels) mirrorFollowerLabels(pm, partition, patchOfKey);
  {
    // The mirror of (P, 0) in plane k is (P, k + 1) and back (the first plane where both exist).
    std::vector<int> mirrorOf(pm.patches.size(), -1), mirrorPlane(pm.patches.size(), -1);
    for (int i = 0; i < static_cast<int>(pm.patches.size()); ++i) {
      const Patch& patch = pm.patches[i];
      for (int t = 0; t < nt && mirrorOf[i] < 0; ++t) {
        if ((patch.transform == 0) == (t == 0)) continue;
        auto it = patchOfKey.find(static_cast<long>(patch.proxy) * nt + t);
        if (it == patchOfKey.end()) continue;
        mirrorOf[i] = it->second;
        mirrorPlane[i] = std::max(patch.transform, t) - 1;
      }
    }
    absorbSmallPatches(pm, minPatchFraction, mirrorOf, mirrorPlane);
  }
  {  // drop the absorbed patches and renumber, keeping key order
    std::vector<int> faces(pm.patches.size(), 0), index(pm.patches.size(), -1);
    for (int patch : pm.facePatch) faces[patch] += 1;
    std::vector<Patch> kept;
    for (std::size_t i = 0; i < pm.patches.size(); ++i) {
      if (faces[i] == 0) continue;
      index[i] = static_cast<int>(kept.size());
      kept.push_back(pm.patches[i]);
    }
    pm.patches = std::move(kept);
    for (int& patch : pm.facePatch) patch = index[patch];
    patchOfKey.clear();
    for (int i = 0; i < static_cast<int>(pm.patches.size()); ++i)
      patchOfKey[static_cast<long>(pm.patches[i].proxy) * nt + pm.patches[i].transform] = i;
  }
  // Each patch plane passes through its own area centroid: the proxy fixes the normal, but the
  // patches of a symmetric proxy on a mesh that is symmetric only approximately lie at slightly
  // different offsets, and a shared offset would pull every anchor of both off the surface by half
  // the difference. (A one-patch proxy's fitted center is already its centroid.)
  {
    std::vector<AreaMoment> sum(pm.patches.size());
    for (int f = 0; f < nf; ++f) sum[pm.facePatch[f]].add(pm, f);
    for (std::size_t i = 0; i < pm.patches.size(); ++i) {
      if (sum[i].area > 0.0) pm.patches[i].center = sum[i].moment / sum[i].area;
    }
  }
  // The mirror of (P, 0) in plane k is (P, k + 1) and back; other transforms have none.
  for (Patch& patch : pm.patches) {
    patch.mirror.assign(pm.planes.size(), -1);
    for (int k = 0; k < static_cast<int>(pm.planes.size()); ++k) {
      const int t = patch.transform == 0 ? k + 1 : (patch.transform == k + 1 ? 0 : -1);
      if (t < 0) continue;
      auto it = patchOfKey.find(static_cast<long>(patch.proxy) * nt + t);
      if (it != patchOfKey.end()) patch.mirror[k] = it->second;
    }
  }

  // Phase 4: vertex neighbourhoods (each undirected edge once per endpoint), sorted for determinism.
  std::vector<std::vector<int>> adjacency(nv);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = pm.triangles[f][k], b = pm.triangles[f][(k + 1) % 3];
      const int g = pm.oppositeFace[f][k];
      if (g < 0 || f < g) {
        adjacency[a].push_back(b);
        adjacency[b].push_back(a);
      }
    }
  pm.neighborStart.assign(nv + 1, 0);
  for (int v = 0; v < nv; ++v) {
    std::sort(adjacency[v].begin(), adjacency[v].end());
    adjacency[v].erase(std::unique(adjacency[v].begin(), adjacency[v].end()), adjacency[v].end());
    pm.neighborStart[v + 1] = pm.neighborStart[v] + static_cast<int>(adjacency[v].size());
  }
  pm.neighbors.reserve(pm.neighborStart[nv]);
  for (int v = 0; v < nv; ++v)
    for (int w : adjacency[v]) {
      pm.neighbors.push_back(w);
      pm.neighborLength.push_back((pm.positions[v] - pm.positions[w]).norm());
    }

  pm.vertexFaceStart.assign(nv + 1, 0);
  for (const auto& t : pm.triangles)
    for (int v : t) pm.vertexFaceStart[v + 1] += 1;
  for (int v = 0; v < nv; ++v) pm.vertexFaceStart[v + 1] += pm.vertexFaceStart[v];
  pm.vertexFaces.resize(pm.vertexFaceStart[nv]);
  {
    std::vector<int> fill(pm.vertexFaceStart.begin(), pm.vertexFaceStart.end() - 1);
    for (int f = 0; f < nf; ++f)
      for (int v : pm.triangles[f]) pm.vertexFaces[fill[v]++] = f;
  }

  // Phase 5: vertex mirror maps, and mutual partners made exact mirror images.
  snapMirrorPairs(pm);

  // Phase 6: components and their Euler characteristic and border edges.
  std::vector<int> parent(nv);
  std::iota(parent.begin(), parent.end(), 0);
  for (const auto& t : pm.triangles) {
    parent[findRoot(parent, t[1])] = findRoot(parent, t[0]);
    parent[findRoot(parent, t[2])] = findRoot(parent, t[0]);
  }
  std::vector<int> componentOfRoot(nv, -1);
  pm.vertexComponent.assign(nv, -1);
  int components = 0;
  for (int v = 0; v < nv; ++v) {
    const int r = findRoot(parent, v);
    if (componentOfRoot[r] < 0) componentOfRoot[r] = components++;
    pm.vertexComponent[v] = componentOfRoot[r];
  }
  pm.componentEuler.assign(components, 0);
  pm.componentBorderEdges.assign(components, 0);
  for (int v = 0; v < nv; ++v) pm.componentEuler[pm.vertexComponent[v]] += 1;
  for (int f = 0; f < nf; ++f) {
    const int c = pm.vertexComponent[pm.triangles[f][0]];
    pm.componentEuler[c] += 1;
    for (int k = 0; k < 3; ++k) {
      const int g = pm.oppositeFace[f][k];
      if (g < 0) {
        pm.componentEuler[c] -= 1;
        pm.componentBorderEdges[c] += 1;
      } else if (f < g) {
        pm.componentEuler[c] -= 1;
      }
    }
  }
  return pm;
}

}  // namespace symremesh
