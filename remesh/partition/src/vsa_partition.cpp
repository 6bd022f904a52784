// Symmetric Variational Shape Approximation (paper §3.2; Cohen-Steiner, Alliez, Desbrun 2004).
//
// A proxy is a plane (centre, normal) in its own frame and holds at most one connected patch per
// transform T_t (t = 0 identity, t = k+1 reflection in plane k). Facts the code relies on:
// - Faces are split at the planes first (split_faces.h), so every face lies on one side of each.
// - Each face considers only its strongest supported plane k_f (§4.2) and prefers one transform:
//   the identity on the plane's positive side, the reflection T_{k_f+1} on its negative side. So a
//   symmetric proxy keeps its identity patch on the positive side and its mirror patch on the
//   negative side, and a proxy straddling the plane splits exactly at it. Faces without support
//   always use the identity (plain VSA there).
// - The flood (one global priority queue of (error, face, proxy, transform)): when a face joins
//   patch (P, t) it pushes its free neighbours for P with their preferred transform, and the face
//   nearest to its mirror image for P's paired transform (Fig. 4b). A face may join (P, t) only
//   if that patch is still empty or the face touches it, so patches stay connected. A neighbour
//   whose preferred patch is refused falls back to its pusher's transform in a second queue that
//   is drained only when the first is empty (a third one, drained last, when that transform is
//   not one the face may use): every face of every seeded component is labelled.
// - The metric's optimal proxy is closed form (proxy_fit.h), so a refit never raises the energy;
//   the flood may, so an iteration that raises it is undone (the "error stops dropping" stop).
// - Teleportation (VSA's, plus §3.2: "individual patches ... to be deleted") works on proxy moments:
//   merge costs and patch-deletion costs are O(1) per candidate, evaluated in parallel.
// Everything runs serially or with the core parallel helper over fixed chunks: identical results
// for any thread count.
#include "symremesh/remesh/vsa_partition.h"

#include "symremesh/core/errors.h"
#include "symremesh/core/parallel.h"
#include "symremesh/remesh/mirror_map.h"
#include "symremesh/remesh/proxy_fit.h"
#include "symremesh/remesh/split_faces.h"
#include "symremesh/remesh/vsa_metric.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>

namespace symremesh {

void PartitionOptions::validate() const {
  if (proxies < 1) throw UsageError("the proxy count must be at least 1");
  if (iterations < 0) throw UsageError("the iteration count must not be negative");
  if (!(alpha >= 0.0 && alpha <= 1.0)) throw UsageError("alpha must be in [0, 1]");
  if (!(convergence >= 0.0)) throw UsageError("the convergence threshold must not be negative");
  if (!(minSupport >= 0.0 && minSupport <= 1.0))
    throw UsageError("the minimum plane support must be in [0, 1]");
  MirrorMapOptions{supportDistance, supportAngle}.validate();
  mirror.validate();
}

namespace {

constexpr int kSeedingIterations = 2;  // Lloyd iterations per level of the hierarchical seeding

struct Seed {
  int face = -1;
  int proxy = -1;
  int transform = 0;
};

// A queue entry: the error, then (face, proxy, transform) packed into one key whose integer order
// is their lexicographic order: a total tie break, so the flood is reproducible.
constexpr int kMaxQueueProxies = 1 << 24;
constexpr int kMaxQueueTransforms = 1 << 8;
struct QueueEntry {
  double error;
  std::uint64_t key;
  QueueEntry(double e, int face, int proxy, int transform)
      : error(e),
        key(static_cast<std::uint64_t>(face) << 32 | static_cast<std::uint64_t>(proxy) << 8 |
            static_cast<std::uint64_t>(transform)) {}
  int face() const { return static_cast<int>(key >> 32); }
  int proxy() const { return static_cast<int>((key >> 8) & 0xffffff); }
  int transform() const { return static_cast<int>(key & 0xff); }
  bool operator<(const QueueEntry& o) const { return error < o.error || (error == o.error && key < o.key); }
};
// A 4-ary min-heap on a vector that keeps its capacity from one flood to the next (the flood's
// time is mostly its pops: 4 children per node halve the levels a pop walks down).
class Queue {
 public:
  bool empty() const { return heap_.empty(); }
  const QueueEntry& top() const { return heap_.front(); }
  void push(const QueueEntry& e) {
    std::size_t i = heap_.size();
    heap_.push_back(e);
    while (i > 0) {
      const std::size_t parent = (i - 1) / 4;
      if (!(e < heap_[parent])) break;
      heap_[i] = heap_[parent];
      i = parent;
    }
    heap_[i] = e;
  }
  void pop() {
    const QueueEntry last = heap_.back();
    heap_.pop_back();
    const std::size_t n = heap_.size();
    if (n == 0) return;
    std::size_t i = 0;
    for (;;) {
      const std::size_t first = 4 * i + 1;
      if (first >= n) break;
      std::size_t best = first;
      const std::size_t end = std::min(first + 4, n);
      for (std::size_t c = first + 1; c < end; ++c)
        if (heap_[c] < heap_[best]) best = c;
      if (!(heap_[best] < last)) break;
      heap_[i] = heap_[best];
      i = best;
    }
    heap_[i] = last;
  }
  void clear() { heap_.clear(); }

 private:
  std::vector<QueueEntry> heap_;
};

// splitmix64: a portable deterministic generator for the seeding.
std::uint64_t splitmix(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace

struct VsaPartitioner::Impl {
  // The state a Lloyd iteration may have to undo.
  struct State {
    std::vector<Proxy> proxies;
    std::vector<int> faceProxy, faceTransform;
    std::vector<Seed> seeds;
    double energy = std::numeric_limits<double>::infinity();
  };

  PartitionOptions options;
  Partition part;  // split mesh, planes, maps and the live labels and proxies
  FaceGeometry faces;
  std::unique_ptr<VsaMetric> metric;
  std::vector<std::array<int, 3>> neighbours;  // across each edge, -1 on a border
  std::vector<int> component;
  int numComponents = 0;
  std::vector<int> preferred;  // per face: its preferred transform
  int targetProxies = 0;
  std::vector<Seed> seeds;
  bool hasEnergy = false;
  bool converged = false;
  State best;
  std::vector<std::string> warnings;
  std::vector<StageTiming> timings;
  MirrorSummary mirror;               // what mirrorHalves did
  std::vector<char> mirroredFace;     // per face: of a mirrored component (empty if none)
  Queue queue, fallback, lastResort;  // the flood's queues (members only to keep their memory)
  // What the flood reads of a face, packed so one visit touches one or two cache lines (the
  // flood is bound by memory on large meshes): fixed after construction ...
  struct FloodFace {
    std::array<int, 3> neighbours;
    int mirror;              // mirrorFace[symmetry][f], -1 without a plane
    int twin;                // the mirror face where it is f's mirror image (isMirrorImage), else -1
    std::int16_t symmetry;   // faceSymmetry[f] (fewer than kMaxQueueTransforms planes)
    std::int16_t preferred;  // preferred[f]; so the record stays 24 bytes
  };
  static_assert(sizeof(FloodFace) == 24);
  std::vector<FloodFace> floodFaces;
  // ... and changed by it: the patch slot p * numTransforms + t (-1 while free) and the slot of
  // the last entry pushed for the face.
  struct FloodState {
    int slot;
    int lastPush;
  };
  std::vector<FloodState> floodState;

  int numTransforms() const { return part.numTransforms(); }
  int numProxies() const { return static_cast<int>(part.proxies.size()); }
  std::size_t numFaces() const { return faces.size(); }

  State snapshot() const {
    return State{part.proxies, part.faceProxy, part.faceTransform, seeds, part.energy};
  }
  void restore(const State& s) {
    part.proxies = s.proxies;
    part.faceProxy = s.faceProxy;
    part.faceTransform = s.faceTransform;
    seeds = s.seeds;
    part.energy = s.energy;
  }

  // Face adjacency and connected components of part.split.mesh.
  void buildAdjacency() {
    const SurfaceMesh& m = part.split.mesh;
    const std::size_t n = m.number_of_faces();
    neighbours.assign(n, {-1, -1, -1});
    for (auto f : m.faces()) {
      int k = 0;
      for (auto h : CGAL::halfedges_around_face(m.halfedge(f), m)) {
        const auto g = m.face(m.opposite(h));
        if (k < 3) neighbours[f.idx()][k++] = g == SurfaceMesh::null_face() ? -1 : int(g.idx());
      }
    }
    component.assign(n, -1);
    numComponents = 0;
    for (std::size_t s = 0; s < n; ++s) {
      if (component[s] >= 0) continue;
      std::vector<int> stack{static_cast<int>(s)};
      component[s] = numComponents;
      while (!stack.empty()) {
        const int f = stack.back();
        stack.pop_back();
        for (int g : neighbours[f])
          if (g >= 0 && component[g] < 0) {
            component[g] = numComponents;
            stack.push_back(g);
          }
      }
      ++numComponents;
    }
  }

  // ---- construction: split, geometry, adjacency, components, mirror maps, supports ----
  Impl(const SurfaceMesh& mesh, const std::vector<SymmetryPlane>& symmetryPlanes,
       const PartitionOptions& opts)
      : options(opts) {
    options.validate();
    for (const SymmetryPlane& s : symmetryPlanes) part.planes.push_back(s.plane);

    // Phase 1: split the faces the planes cross; adjacency, components and mirror maps.
    auto start = std::chrono::steady_clock::now();
    part.split = splitFacesAtPlanes(mesh, part.planes);
    faces = computeFaceGeometry(part.split.mesh);
    buildAdjacency();
    timings.push_back({"split faces", secondsSince(start)});
    start = std::chrono::steady_clock::now();
    const MirrorMapOptions mapOptions{options.supportDistance, options.supportAngle};
    MirrorMaps maps = computeMirrorMaps(part.split.mesh, faces, part.planes, mapOptions);
    timings.push_back({"mirror maps", secondsSince(start)});

    // Phase 2: where components are their own (or each other's) mirror images within the
    // tolerance, one side replaces the other (its faces keep their input faces, its vertices
    // their plane marks; a second split cuts the reflected faces at the planes perpendicular to
    // the mirror plane), and all of the above is the mirrored mesh's.
    if (options.mirror.tolerance > 0.0 && !part.planes.empty()) {
      start = std::chrono::steady_clock::now();
      MirroredHalves mirrored =
          mirrorHalves(part.split, part.planes, maps, component, numComponents, options.mirror);
      mirror = {mirrored.plane,           mirrored.components,      mirrored.area,
                mirrored.twinned,         mirrored.totalComponents, mirrored.rejected,
                options.mirror.tolerance, options.mirror.coverage};
      if (mirrored.plane >= 0) {
        // Only at the planes the mirror plane maps onto themselves (itself, planes perpendicular
        // to it): the kept side was cut at any other plane q and the reflected side along q's
        // image, so cutting that side at q too would leave the mesh no mirror image of itself.
        std::vector<Plane> invariant;
        std::vector<int> planeOf;
        for (std::size_t k = 0; k < part.planes.size(); ++k)
          if (static_cast<int>(k) == mirrored.plane ||
              perpendicularPlanes(part.planes[mirrored.plane], part.planes[k])) {
            invariant.push_back(part.planes[k]);
            planeOf.push_back(static_cast<int>(k));
          }
        SplitMesh again = splitFacesAtPlanes(mirrored.split.mesh, invariant);
        for (int& k : again.vertexOnPlane)
          if (k >= 0) k = planeOf[k];
        for (int& f : again.originalFace) {
          mirroredFace.push_back(mirrored.mirroredFace[f]);
          f = mirrored.split.originalFace[f];
        }
        for (std::size_t v = 0; v < mirrored.split.vertexOnPlane.size(); ++v)
          if (again.vertexOnPlane[v] < 0) again.vertexOnPlane[v] = mirrored.split.vertexOnPlane[v];
        part.split = std::move(again);
        faces = computeFaceGeometry(part.split.mesh);
        buildAdjacency();
        maps = computeMirrorMaps(part.split.mesh, faces, part.planes, mapOptions);
      }
      timings.push_back({"mirror halves", secondsSince(start)});
    }
    metric = std::make_unique<VsaMetric>(faces, part.planes, options.alpha);
    const std::size_t n = numFaces();

    // Phase 3: per-face supports (given per input face, or computed).
    part.mirrorFace = maps.face;
    const std::size_t inputFaces = mesh.number_of_faces();
    std::vector<std::vector<float>> support = maps.support;
    const std::size_t planesWithOwnSupport = options.supportFromPlanes ? symmetryPlanes.size() : 0;
    for (std::size_t k = 0; k < planesWithOwnSupport; ++k) {
      const std::vector<float>& given = symmetryPlanes[k].faceSupport;
      if (given.empty()) continue;
      if (given.size() != inputFaces) {
        warnings.push_back("plane " + std::to_string(k) + ": per-face support has " +
                           std::to_string(given.size()) + " entries for " +
                           std::to_string(inputFaces) + " faces; computed from the mesh instead");
        continue;
      }
      // The faces of mirrored components keep the mesh's own support: each has its exact mirror
      // image (a sampled support would leave some of them unsupported).
      const bool mirroredPlane = static_cast<int>(k) == mirror.plane;
      for (std::size_t f = 0; f < n; ++f)
        if (!(mirroredPlane && mirroredFace[f])) support[k][f] = given[part.split.originalFace[f]];
      // The given support is sampled, so a face and its mirror image can land on either side of
      // minSupport; a pair of faces that are each other's mirror face shares the mean.
      for (std::size_t f = 0; f < n; ++f) {
        const int g = part.mirrorFace[k][f];
        if (g > static_cast<int>(f) && part.mirrorFace[k][g] == static_cast<int>(f)) {
          const float mean = 0.5f * (support[k][f] + support[k][g]);
          support[k][f] = support[k][g] = mean;
        }
      }
    }

    // Phase 4: each face's strongest plane and preferred transform.
    part.faceSymmetry.assign(n, -1);
    preferred.assign(n, 0);
    for (std::size_t f = 0; f < n; ++f) {
      float strongest = -1.0f;
      for (std::size_t k = 0; k < support.size(); ++k) {
        if (support[k][f] >= options.minSupport && support[k][f] > strongest) {
          strongest = support[k][f];
          part.faceSymmetry[f] = static_cast<int>(k);
        }
      }
      const int k = part.faceSymmetry[f];
      if (k >= 0 && part.planes[k].signedDistance(faces.centroid[f]) < 0.0) preferred[f] = k + 1;
    }

    // Phase 5: the proxy count: at most one per face, at least one per component.
    targetProxies = options.proxies;
    if (targetProxies > static_cast<int>(n)) {
      warnings.push_back("requested " + std::to_string(targetProxies) + " proxies for " +
                         std::to_string(n) + " faces; using " + std::to_string(n));
      targetProxies = static_cast<int>(n);
    }
    if (targetProxies < numComponents) {
      warnings.push_back("the mesh has " + std::to_string(numComponents) +
                         " connected components but " + std::to_string(targetProxies) +
                         " proxies were requested; using one proxy per component");
      targetProxies = numComponents;
    }
    floodFaces.resize(n);
    for (std::size_t f = 0; f < n; ++f) {
      const int k = part.faceSymmetry[f];
      floodFaces[f] = {neighbours[f], k >= 0 ? part.mirrorFace[k][f] : -1, -1, static_cast<std::int16_t>(k),
                       static_cast<std::int16_t>(preferred[f])};
    }
    // Twins, once per pair (the test is symmetric).
    for (std::size_t f = 0; f < n; ++f) {
      const int k = part.faceSymmetry[f];
      const int g = floodFaces[f].mirror;
      if (k < 0 || g <= static_cast<int>(f) || part.faceSymmetry[g] != k ||
          part.mirrorFace[k][g] != static_cast<int>(f)) {
        continue;
      }
      if (isMirrorImage(part.planes[k], faces.centroid[f], faces.normal[f], faces.centroid[g],
                        faces.normal[g], faces.diagonal) &&
          isMirrorImage(part.planes[k], faces.centroid[g], faces.normal[g], faces.centroid[f],
                        faces.normal[f], faces.diagonal)) {
        floodFaces[f].twin = g;
        floodFaces[g].twin = static_cast<int>(f);
      }
    }
    if (targetProxies >= kMaxQueueProxies)
      throw UsageError("at most " + std::to_string(kMaxQueueProxies - 1) + " proxies are supported");
    if (numTransforms() >= kMaxQueueTransforms)
      throw UsageError("at most " + std::to_string(kMaxQueueTransforms - 2) + " symmetry planes are supported");
    part.faceProxy.assign(n, -1);
    part.faceTransform.assign(n, 0);
  }

  // ---- the flood: one global priority queue (paper §3.2 step 1) ----
  void flood() {
    const std::size_t n = numFaces();
    const int numT = numTransforms();
    floodState.assign(n, {-1, -1});
    std::vector<int> patchSize(static_cast<std::size_t>(numProxies()) * numT, 0);
    queue.clear();
    fallback.clear();
    lastResort.clear();

    auto touchesPatch = [&](int f, int slot) {
      for (int g : floodFaces[f].neighbours)
        if (g >= 0 && floodState[g].slot == slot) return true;
      return false;
    };
    // The error of (face, proxy, transform) does not change during a flood, so an entry equal to
    // the last one pushed for a face is already queued: skip it (most duplicate pushes are of a
    // face touching several faces of one patch). A refused entry clears the record.
    auto pushOnce = [&](int g, int p, int t) {
      const int slot = p * numT + t;
      if (floodState[g].lastPush == slot) return;
      floodState[g].lastPush = slot;
      queue.push(QueueEntry(metric->error(g, t, part.proxies[p]), g, p, t));
    };
    auto assign = [&](int f, int p, int t) {
      const int slot = p * numT + t;
      floodState[f].slot = slot;
      ++patchSize[slot];
      const FloodFace& face = floodFaces[f];
      // Neighbours for P, each with its preferred transform (or, failing that, ours).
      for (int g : face.neighbours) {
        if (g < 0 || floodState[g].slot >= 0) continue;
        const FloodFace& other = floodFaces[g];
        const int tg = other.preferred;
        pushOnce(g, p, tg);
        if (tg == t) continue;
        const bool allowed = t == 0 || t == other.symmetry + 1;
        (allowed ? fallback : lastResort).push(QueueEntry(metric->error(g, t, part.proxies[p]), g, p, t));
      }
      // The face nearest to our mirror image, for P's paired transform (a patch with a
      // reflection lies where the face's own plane is its strongest).
      const int k = face.symmetry;
      if (k < 0 || (t > 0 && t != k + 1)) return;
      const int g = face.mirror;
      const int paired = t == 0 ? k + 1 : 0;
      if (g >= 0 && floodState[g].slot < 0 && floodFaces[g].symmetry == k && floodFaces[g].preferred == paired)
        pushOnce(g, p, paired);
    };

    // A face whose twin is free takes it along into the paired patch (when that patch is empty
    // or the twin touches it), so that over a symmetric input the two floods cannot part ways
    // where two proxies fit about equally (the queue would break the equal errors of coplanar
    // faces by index and rounding, one way on each side).
    auto pairedSlotOfTwin = [&](int f, int p, int t) {
      const FloodFace& face = floodFaces[f];
      if (face.twin < 0 || floodState[face.twin].slot >= 0 || (t > 0 && t != face.symmetry + 1))
        return -1;
      return p * numT + (t == 0 ? face.symmetry + 1 : 0);
    };
    auto assignWithTwin = [&](int f, int p, int t) {
      assign(f, p, t);
      const int slot = pairedSlotOfTwin(f, p, t);
      if (slot >= 0 && (patchSize[slot] == 0 || touchesPatch(floodFaces[f].twin, slot))) {
        assign(floodFaces[f].twin, p, slot % numT);
      }
    };

    // Phase 1: the seeds. A seed's twin seeds the paired patch in place of that patch's own seed
    // when both lie in one component (a patch is one piece, in one component).
    std::vector<int> seedOf(patchSize.size(), -1);
    for (const Seed& s : seeds) seedOf[s.proxy * numT + s.transform] = s.face;
    std::vector<char> seeded(patchSize.size(), 0);
    for (const Seed& s : seeds) {
      const int slot = s.proxy * numT + s.transform;
      if (seeded[slot] || floodState[s.face].slot >= 0) continue;
      assign(s.face, s.proxy, s.transform);
      seeded[slot] = 1;
      const int paired = pairedSlotOfTwin(s.face, s.proxy, s.transform);
      if (paired < 0 || seeded[paired]) continue;
      const int twin = floodFaces[s.face].twin;
      if (seedOf[paired] >= 0 && component[seedOf[paired]] != component[twin]) continue;
      assign(twin, s.proxy, paired % numT);
      seeded[paired] = 1;
    }
    // Phase 2: grow by increasing error; the fallback queue only when the main one is empty, the
    // last resort (a transform the face may not use) only when both are.
    while (!queue.empty() || !fallback.empty() || !lastResort.empty()) {
      const bool main = !queue.empty();
      Queue& from = main ? queue : (!fallback.empty() ? fallback : lastResort);
      const QueueEntry e = from.top();
      from.pop();
      const int face = e.face(), proxy = e.proxy(), t = e.transform();
      if (floodState[face].slot >= 0) continue;
      const int slot = proxy * numT + t;
      if (main && patchSize[slot] > 0 && !touchesPatch(face, slot)) {
        floodState[face].lastPush = -1;
        continue;
      }
      assignWithTwin(face, proxy, t);
    }
    // Phase 3: the labels.
    part.faceProxy.resize(n);
    part.faceTransform.resize(n);
    for (std::size_t f = 0; f < n; ++f) {
      const int slot = floodState[f].slot;
      part.faceProxy[f] = slot >= 0 ? slot / numT : -1;
      part.faceTransform[f] = slot >= 0 ? slot % numT : 0;
    }
  }

  // ---- seeds for the next flood: the lowest-error face of every patch ----
  // A mirror patch whose proxy's identity seed has its mirror face inside it is seeded there, so
  // patches that are mirror images stay so. Two patches of a proxy that are not mirror images at
  // all (fewer than half the faces of each have their mirror face in the other) are one proxy
  // fitting two unrelated regions: where the surface is symmetric at the larger patch's seed (its
  // mirror face is its mirror image, in the component of the smaller patch), the smaller patch
  // restarts there. The mirror-image condition keeps the rule off scans whose halves differ, where
  // such proxies fit better.
  void computeSeeds(const FaceBuckets& buckets) {
    const int numT = numTransforms();
    std::vector<std::vector<Seed>> perProxy(numProxies());
    // Whether the seed of a patch that is not its larger sibling's mirror image (`replaced`) moves
    // to face `to`, the mirror face in plane k of the sibling's seed.
    auto restartsAt = [&](int seed, int replaced, int to, int k) {
      return part.faceSymmetry[to] == k && component[to] == component[replaced] &&
             isMirrorImage(part.planes[k], faces.centroid[to], faces.normal[to],
                           faces.centroid[seed], faces.normal[seed], faces.diagonal);
    };
    parallelFor(
        perProxy.size(),
        [&](std::size_t i) {
          const int p = static_cast<int>(i);
          std::vector<int> bestFace(numT, -1);
          std::vector<double> bestError(numT, std::numeric_limits<double>::infinity());
          for (const int* f = buckets.begin(p); f != buckets.end(p); ++f) {
            const int t = part.faceTransform[*f];
            const double e = metric->error(*f, t, part.proxies[p]);
            if (e < bestError[t]) {
              bestError[t] = e;
              bestFace[t] = *f;
            }
          }
          for (int t = 1; t < numT && bestFace[0] >= 0; ++t) {
            if (bestFace[t] < 0) continue;
            const int g = part.mirrorFace[t - 1][bestFace[0]];
            if (part.faceProxy[g] == p && part.faceTransform[g] == t) {
              bestFace[t] = g;
              continue;
            }
            std::array<int, 2> size{0, 0}, mirrored{0, 0};  // of patches (p, 0) and (p, t)
            for (const int* f = buckets.begin(p); f != buckets.end(p); ++f) {
              const int tf = part.faceTransform[*f];
              if (tf != 0 && tf != t) continue;
              const int side = tf == 0 ? 0 : 1;
              const int m = part.mirrorFace[t - 1][*f];
              ++size[side];
              mirrored[side] +=
                  part.faceProxy[m] == p && part.faceTransform[m] == (side == 0 ? t : 0);
            }
            if (2 * mirrored[0] >= size[0] || 2 * mirrored[1] >= size[1]) continue;
            if (size[1] <= size[0]) {
              if (restartsAt(bestFace[0], bestFace[t], g, t - 1)) bestFace[t] = g;
            } else if (numT == 2) {
              const int h = part.mirrorFace[0][bestFace[1]];
              if (restartsAt(bestFace[1], bestFace[0], h, 0)) bestFace[0] = h;
            }
          }
          for (int t = 0; t < numT; ++t)
            if (bestFace[t] >= 0) perProxy[p].push_back({bestFace[t], p, t});
        },
        buckets.grain());
    seeds.clear();
    for (const auto& s : perProxy) seeds.insert(seeds.end(), s.begin(), s.end());
  }

  // One flood, refit, new seeds; returns the energy.
  double floodAndRefit() {
    flood();
    const FaceBuckets buckets = bucketFaces(part.faceProxy, numProxies());
    refitProxies(*metric, buckets, part.faceTransform, part.proxies);
    computeSeeds(buckets);
    reseedAnEmptyProxy(buckets);
    part.energy = totalError(part.proxies);
    return part.energy;
  }

  // A proxy the flood left without a face has no seed for the next one: one such proxy per flood
  // restarts at the worst face of the worst region, as teleportation places a proxy (a mirror
  // patch's twin seed can take an empty proxy's only seed face, which leaves it empty for good).
  void reseedAnEmptyProxy(const FaceBuckets& buckets) {
    int empty = -1;
    for (int p = 0; p < numProxies() && empty < 0; ++p)
      if (buckets.begin(p) == buckets.end(p)) empty = p;
    if (empty < 0) return;
    const std::vector<int> worst = worstFaces(buckets);
    const int worstProxy = worstRegion(worst);
    if (worstProxy < 0) return;
    const int f = worst[worstProxy];
    part.proxies[empty] = proxyAtFace(f, preferred[f]);
    seeds.push_back({f, empty, preferred[f]});
  }

  // The proxy of largest error among those with a face to spare (worst[p] >= 0), or -1.
  int worstRegion(const std::vector<int>& worst) const {
    int worstProxy = -1;
    for (int p = 0; p < numProxies(); ++p)
      if (worst[p] >= 0 &&
          (worstProxy < 0 || part.proxies[p].error > part.proxies[worstProxy].error))
        worstProxy = p;
    return worstProxy;
  }

  Proxy proxyAtFace(int f, int t) const {
    Proxy p;
    p.center = metric->centroid(f, t);
    const Vec3 normal = metric->normal(f, t);
    if (normal.squaredNorm() > 0.0) p.normal = normal;
    return p;
  }

  // Per proxy: a face that is not one of its seeds (-1 if none): the one with the largest error,
  // or, when `draws` (one uniform number in [0, 1) per proxy) is given, one drawn with
  // probability proportional to its error (uniformly if all errors vanish).
  std::vector<int> worstFaces(const FaceBuckets& buckets, const std::vector<double>* draws = nullptr) const {
    std::vector<char> isSeed(numFaces(), 0);
    for (const Seed& s : seeds) isSeed[s.face] = 1;
    std::vector<int> worst(numProxies(), -1);
    parallelFor(
        worst.size(),
        [&](std::size_t i) {
          const int p = static_cast<int>(i);
          double largest = -1.0, sum = 0.0;
          int candidates = 0;
          for (const int* f = buckets.begin(p); f != buckets.end(p); ++f) {
            if (isSeed[*f]) continue;
            const double e = metric->error(*f, part.faceTransform[*f], part.proxies[p]);
            sum += e;
            ++candidates;
            if (e > largest) {
              largest = e;
              worst[p] = *f;
            }
          }
          if (!draws || candidates == 0) return;
          // Draw by the cumulative error (or by count when every error is zero).
          const double target = (*draws)[p] * (sum > 0.0 ? sum : double(candidates));
          double cumulative = 0.0;
          for (const int* f = buckets.begin(p); f != buckets.end(p); ++f) {
            if (isSeed[*f]) continue;
            cumulative += sum > 0.0 ? metric->error(*f, part.faceTransform[*f], part.proxies[p]) : 1.0;
            worst[p] = *f;
            if (cumulative > target) break;
          }
        },
        buckets.grain());
    return worst;
  }

  // ---- hierarchical seeding ----
  void initialize() {
    const auto start = std::chrono::steady_clock::now();
    std::uint64_t state = options.seed;
    // Phase 1: one seed per connected component, at a random face of it.
    std::vector<std::vector<int>> members(numComponents);
    for (std::size_t f = 0; f < numFaces(); ++f) members[component[f]].push_back(static_cast<int>(f));
    part.proxies.clear();
    seeds.clear();
    for (int c = 0; c < numComponents; ++c) {
      const int f = members[c][splitmix(state) % members[c].size()];
      seeds.push_back({f, c, preferred[f]});
      part.proxies.push_back(proxyAtFace(f, preferred[f]));
    }
    for (int i = 0; i < kSeedingIterations; ++i) floodAndRefit();
    // Phase 2: double the proxies into the worst regions until the target count, each new seed
    // drawn in its region with probability proportional to the face error.
    while (numProxies() < targetProxies) {
      const int add = std::min(numProxies(), targetProxies - numProxies());
      const FaceBuckets buckets = bucketFaces(part.faceProxy, numProxies());
      std::vector<double> draws(numProxies());
      for (double& d : draws) d = static_cast<double>(splitmix(state) >> 11) * 0x1.0p-53;
      const std::vector<int> worst = worstFaces(buckets, &draws);
      std::vector<int> order(numProxies());
      for (int p = 0; p < numProxies(); ++p) order[p] = p;
      std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        return part.proxies[a].error > part.proxies[b].error;
      });
      int added = 0;
      for (int p : order) {
        if (added == add) break;
        const int f = worst[p];
        if (f < 0) continue;
        seeds.push_back({f, numProxies(), preferred[f]});
        part.proxies.push_back(proxyAtFace(f, preferred[f]));
        ++added;
      }
      // Every region is down to its seeds (a symmetric proxy holds a face on each side of its
      // plane, so a mirror-symmetric mesh supports about half its faces as proxies).
      if (added == 0) {
        warnings.push_back(std::to_string(targetProxies) + " proxies were requested but only " +
                           std::to_string(numProxies()) +
                           " could be seeded: every region is down to its seed faces");
        break;
      }
      for (int i = 0; i < kSeedingIterations; ++i) floodAndRefit();
    }
    hasEnergy = true;
    converged = false;
    best = snapshot();
    timings.push_back({"seeding", secondsSince(start)});
  }

  // ---- one Lloyd iteration ----
  double iterate() {
    if (part.proxies.empty()) throw UsageError("VsaPartitioner::iterate() before initialize()");
    State before = snapshot();
    const double energy = floodAndRefit();
    if (hasEnergy && energy > before.energy) {
      restore(before);
      converged = true;
      return part.energy;
    }
    const double drop = hasEnergy && before.energy > 0.0 ? (before.energy - energy) / before.energy
                                                         : std::numeric_limits<double>::infinity();
    converged = !(drop >= options.convergence) || energy == 0.0;
    hasEnergy = true;
    if (energy < best.energy) best = snapshot();
    return energy;
  }

  // ---- teleportation ----
  bool teleport() {
    const int numP = numProxies();
    const int numT = numTransforms();
    if (numP < 2) return false;
    const FaceBuckets buckets = bucketFaces(part.faceProxy, numP);
    auto slot = [numT](int p, int t) { return static_cast<std::size_t>(p) * numT + t; };

    // Phase 1: moments of every patch (in parallel over proxies).
    std::vector<ProxyMoments> patch(static_cast<std::size_t>(numP) * numT);
    std::vector<int> patchFaces(patch.size(), 0);
    parallelFor(
        static_cast<std::size_t>(numP),
        [&](std::size_t i) {
          const int p = static_cast<int>(i);
          for (const int* f = buckets.begin(p); f != buckets.end(p); ++f) {
            const int t = part.faceTransform[*f];
            patch[slot(p, t)] += metric->moments(*f, t);
            ++patchFaces[slot(p, t)];
          }
        },
        buckets.grain());
    std::vector<ProxyMoments> whole(numP);
    std::vector<int> numPatches(numP, 0);
    for (int p = 0; p < numP; ++p)
      for (int t = 0; t < numT; ++t) {
        whole[p] += patch[slot(p, t)];
        numPatches[p] += patchFaces[slot(p, t)] > 0;
      }
    auto fittedError = [&](const ProxyMoments& m, const Proxy& previous) {
      return m.area > 0.0 ? metric->error(m, fitProxy(m, faces, previous)) : 0.0;
    };

    // Phase 2: adjacency of patches with the same transform, as sorted unique (p, q, t), p < q.
    std::vector<std::array<int, 3>> adjacent;
    for (std::size_t f = 0; f < numFaces(); ++f)
      for (int g : neighbours[f]) {
        if (g < static_cast<int>(f)) continue;
        const int p = part.faceProxy[f], q = part.faceProxy[g];
        if (p == q || part.faceTransform[f] != part.faceTransform[g]) continue;
        adjacent.push_back({std::min(p, q), std::max(p, q), part.faceTransform[f]});
      }
    std::sort(adjacent.begin(), adjacent.end());
    adjacent.erase(std::unique(adjacent.begin(), adjacent.end()), adjacent.end());

    // Phase 3: patch deletion: patch (p, t) of a proxy with several patches, absorbed by the
    // adjacent (q, t); cost = the change of both proxies' fitted errors.
    struct Move {
      int from, to, t;
    };
    std::vector<Move> deletions;
    for (const auto& a : adjacent) {
      if (numPatches[a[0]] > 1) deletions.push_back({a[0], a[1], a[2]});
      if (numPatches[a[1]] > 1) deletions.push_back({a[1], a[0], a[2]});
    }
    std::vector<double> deletionCost(deletions.size());
    parallelFor(deletions.size(), [&](std::size_t i) {
      const Move& d = deletions[i];
      ProxyMoments to = whole[d.to], from = whole[d.from];
      to += patch[slot(d.from, d.t)];
      from -= patch[slot(d.from, d.t)];
      deletionCost[i] = fittedError(to, part.proxies[d.to]) - part.proxies[d.to].error +
                        fittedError(from, part.proxies[d.from]) - part.proxies[d.from].error;
    }, 64);
    const double tiny = 1e-9 * std::max(part.energy, 1e-300);
    int bestDeletion = -1;
    for (std::size_t i = 0; i < deletions.size(); ++i)
      if (deletionCost[i] < -tiny && (bestDeletion < 0 || deletionCost[i] < deletionCost[bestDeletion]))
        bestDeletion = static_cast<int>(i);
    if (bestDeletion >= 0) {
      const Move& d = deletions[bestDeletion];
      for (const int* f = buckets.begin(d.from); f != buckets.end(d.from); ++f)
        if (part.faceTransform[*f] == d.t) part.faceProxy[*f] = d.to;
      afterRelabel();
      return true;
    }

    // Phase 4: the worst region (the largest error with a face to spare).
    const std::vector<int> worst = worstFaces(buckets);
    const int worstProxy = worstRegion(worst);
    if (worstProxy < 0) return false;

    // Phase 5: the cheapest merge of two adjacent proxies (neither the worst): every transform
    // both use must be adjacent, so the merged patches stay connected.
    std::vector<std::array<int, 2>> pairs;
    for (std::size_t i = 0; i < adjacent.size();) {
      std::size_t j = i;
      int adjacentTransforms = 0;
      while (j < adjacent.size() && adjacent[j][0] == adjacent[i][0] && adjacent[j][1] == adjacent[i][1]) {
        adjacentTransforms |= 1 << adjacent[j][2];
        ++j;
      }
      const int p = adjacent[i][0], q = adjacent[i][1];
      bool mergeable = p != worstProxy && q != worstProxy;
      for (int t = 0; t < numT && mergeable; ++t)
        if (patchFaces[slot(p, t)] > 0 && patchFaces[slot(q, t)] > 0 && !(adjacentTransforms >> t & 1))
          mergeable = false;
      if (mergeable) pairs.push_back({p, q});
      i = j;
    }
    std::vector<double> mergeCost(pairs.size());
    parallelFor(pairs.size(), [&](std::size_t i) {
      ProxyMoments m = whole[pairs[i][0]];
      m += whole[pairs[i][1]];
      mergeCost[i] = fittedError(m, part.proxies[pairs[i][0]]) - part.proxies[pairs[i][0]].error -
                     part.proxies[pairs[i][1]].error;
    }, 64);
    int bestMerge = -1;
    for (std::size_t i = 0; i < pairs.size(); ++i)
      if (bestMerge < 0 || mergeCost[i] < mergeCost[bestMerge]) bestMerge = static_cast<int>(i);
    if (bestMerge < 0 || !(mergeCost[bestMerge] < 0.5 * part.proxies[worstProxy].error)) return false;

    // Phase 6: merge q into p; q restarts at the worst face of the worst region.
    const int p = pairs[bestMerge][0], q = pairs[bestMerge][1];
    for (const int* f = buckets.begin(q); f != buckets.end(q); ++f) part.faceProxy[*f] = p;
    const int f = worst[worstProxy];
    part.proxies[q] = proxyAtFace(f, preferred[f]);
    afterRelabel();
    seeds.push_back({f, q, preferred[f]});
    return true;
  }

  // Refit after teleportation's relabelling; the next iteration starts a new energy baseline.
  void afterRelabel() {
    const FaceBuckets buckets = bucketFaces(part.faceProxy, numProxies());
    refitProxies(*metric, buckets, part.faceTransform, part.proxies);
    computeSeeds(buckets);
    part.energy = totalError(part.proxies);
    hasEnergy = false;
    converged = false;
  }
};

VsaPartitioner::VsaPartitioner(const SurfaceMesh& mesh, const std::vector<SymmetryPlane>& planes,
                               const PartitionOptions& options)
    : impl_(std::make_unique<Impl>(mesh, planes, options)) {}
VsaPartitioner::~VsaPartitioner() = default;

void VsaPartitioner::initialize() { impl_->initialize(); }
double VsaPartitioner::iterate() { return impl_->iterate(); }
bool VsaPartitioner::teleport() { return impl_->teleport(); }
void VsaPartitioner::restoreBest() {
  if (impl_->best.energy < impl_->part.energy) impl_->restore(impl_->best);
}
bool VsaPartitioner::converged() const { return impl_->converged; }
double VsaPartitioner::energy() const { return impl_->part.energy; }
int VsaPartitioner::numProxies() const { return impl_->numProxies(); }
const Partition& VsaPartitioner::partition() const { return impl_->part; }
const std::vector<std::string>& VsaPartitioner::warnings() const { return impl_->warnings; }
const std::vector<StageTiming>& VsaPartitioner::timings() const { return impl_->timings; }
const MirrorSummary& VsaPartitioner::mirror() const {
  return impl_->mirror;
}

PartitionResult partitionSurface(const SurfaceMesh& mesh, const std::vector<SymmetryPlane>& planes,
                                 const PartitionOptions& options, const ProgressCallback& progress) {
  PartitionResult result;
  // Phase 1: split, maps, supports; seeding.
  reportProgress(progress, "partition setup", 0.0);
  VsaPartitioner vsa(mesh, planes, options);
  if (vsa.partition().split.mesh.number_of_faces() == 0)
    throw InputError("the mesh to partition has no faces");
  vsa.initialize();
  result.energyPerIteration.push_back(vsa.energy());

  // Phase 2: Lloyd iterations; teleport when the energy stops dropping, stop when that fails or
  // when the iterations came back to a state they teleported from before. The teleport is a
  // function of the state, so it would go round the same cycle again (the energies of a cycle
  // repeat exactly, and so does its best state).
  const auto start = std::chrono::steady_clock::now();
  std::vector<double> teleportedFrom;
  for (int i = 0; i < options.iterations; ++i) {
    reportProgress(progress, "lloyd", static_cast<double>(i) / options.iterations);
    result.energyPerIteration.push_back(vsa.iterate());
    ++result.iterations;
    if (!vsa.converged()) continue;
    const double energy = vsa.energy();
    if (std::find(teleportedFrom.begin(), teleportedFrom.end(), energy) != teleportedFrom.end())
      break;
    if (options.teleport && i + 1 < options.iterations && vsa.teleport()) {
      teleportedFrom.push_back(energy);
      ++result.teleports;
      continue;
    }
    break;
  }
  vsa.restoreBest();
  reportProgress(progress, "lloyd", 1.0);

  // Phase 3: the result.
  result.timings = vsa.timings();
  result.timings.push_back({"lloyd", secondsSince(start)});
  result.warnings = vsa.warnings();
  result.mirror = vsa.mirror();
  result.partition = vsa.partition();
  return result;
}

Partition partitionFromLabels(const SurfaceMesh& mesh, const std::vector<int>& faceProxy, int numProxies) {
  const std::size_t n = mesh.number_of_faces();
  if (faceProxy.size() != n) throw UsageError("partitionFromLabels: one label per face is needed");
  if (numProxies < 1) throw UsageError("partitionFromLabels: at least one proxy is needed");
  for (int label : faceProxy)
    if (label < 0 || label >= numProxies) throw UsageError("partitionFromLabels: a label is out of range");
  Partition p;
  p.split.mesh = mesh;
  p.split.originalFace.resize(n);
  for (std::size_t f = 0; f < n; ++f) p.split.originalFace[f] = static_cast<int>(f);
  p.split.vertexOnPlane.assign(mesh.number_of_vertices(), -1);
  p.faceProxy = faceProxy;
  p.faceTransform.assign(n, 0);
  p.faceSymmetry.assign(n, -1);
  p.proxies.resize(numProxies);
  const FaceGeometry geometry = computeFaceGeometry(mesh);
  const VsaMetric metric(geometry, {}, 0.0);
  refitProxies(metric, bucketFaces(p.faceProxy, numProxies), p.faceTransform, p.proxies);
  p.energy = totalError(p.proxies);
  return p;
}

}  // namespace symremesh
