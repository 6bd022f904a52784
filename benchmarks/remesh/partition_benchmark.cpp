// Partition benchmark: one Lloyd iteration of our symmetric VSA (one plane, 50 proxies) beside
// CGAL 5.5's Variational_shape_approximation (L2,1, 100 proxies, run(1)) on the same mesh, and
// the cost curve over midpoint-subdivided meshes (about 10K ... 1M faces), all as medians.
//
//   partition_benchmark [--mesh FILE] [--plane nx,ny,nz,d] [--proxies 50] [--cgal-proxies 100]
//                       [--repeat 7] [--threads 0] [--scaling] [--max-faces 1200000]
//
// Without --plane the mesh's approximate mirror plane is found by a brute-force search: planes
// through the area-weighted centroid with normals on a Fibonacci hemisphere, scored by the mean
// (capped) distance from reflected face centroids to the surface, then refined by a pattern
// search over normal and offset (docs/remesh.md records the bunny's plane).
#include "symremesh/core/errors.h"
#include "symremesh/core/parallel.h"
#include "symremesh/pipeline/mesh_io.h"
#include "symremesh/pipeline/repair.h"
#include "symremesh/remesh/mirror_map.h"
#include "symremesh/remesh/vsa_partition.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CLI/CLI.hpp>
#include <Eigen/Geometry>

#include "symremesh/bench/cgal_vsa.h"
#include "symremesh/bench/stats.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

using namespace symremesh;
using bench::median;

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}


// ---- brute-force mirror plane search ----
class PlaneSearch {
 public:
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<SurfaceMesh>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

  explicit PlaneSearch(const SurfaceMesh& mesh) : tree_(faces(mesh).first, faces(mesh).second, mesh) {
    tree_.build();
    tree_.accelerate_distance_queries();
    const FaceGeometry g = computeFaceGeometry(mesh);
    diagonal_ = g.diagonal;
    Vec3 c = Vec3::Zero();
    for (std::size_t f = 0; f < g.size(); ++f) c += g.area[f] * g.centroid[f];
    centroid_ = c / g.totalArea;
    const std::size_t stride = std::max<std::size_t>(1, g.size() / 600);
    for (std::size_t f = 0; f < g.size(); f += stride) samples_.push_back(g.centroid[f]);
  }

  // Mean distance (capped at 2 % of the diagonal) from reflected samples to the surface.
  double score(const Plane& plane) const {
    const double cap = 0.02 * diagonal_;
    return parallelSum<double>(samples_.size(), [&](std::size_t i) {
             const Vec3 r = plane.reflectPoint(samples_[i]);
             const double d = std::sqrt(tree_.squared_distance(toPoint3(r)));
             return std::min(d, cap);
           }, 64) / (samples_.size() * diagonal_);
  }

  Plane search() const {
    // Phase 1: a Fibonacci hemisphere of normals, planes through the centroid.
    const int kDirections = 400;
    const double golden = 3.14159265358979323846 * (3.0 - std::sqrt(5.0));
    Plane best(Vec3::UnitX(), centroid_.x());
    double bestScore = score(best);
    for (int i = 0; i < kDirections; ++i) {
      const double z = 1.0 - (i + 0.5) / kDirections;
      const double r = std::sqrt(1.0 - z * z);
      const Vec3 n(r * std::cos(golden * i), r * std::sin(golden * i), z);
      const Plane p(n, n.dot(centroid_));
      const double s = score(p);
      if (s < bestScore) {
        bestScore = s;
        best = p;
      }
    }
    // Phase 2: pattern search on (normal, offset) with shrinking steps.
    double angle = 0.05, shift = 0.01 * diagonal_;
    while (angle > 1e-4) {
      bool improved = false;
      const Vec3 n = best.normal();
      const Vec3 u = n.unitOrthogonal(), v = n.cross(u);
      const Plane candidates[] = {
          Plane(n + angle * u, best.offset()), Plane(n - angle * u, best.offset()),
          Plane(n + angle * v, best.offset()), Plane(n - angle * v, best.offset()),
          Plane(n, best.offset() + shift), Plane(n, best.offset() - shift)};
      for (const Plane& c : candidates) {
        // Keep the plane through the same region when the normal turns.
        const double s = score(c);
        if (s < bestScore) {
          bestScore = s;
          best = c;
          improved = true;
        }
      }
      if (!improved) {
        angle *= 0.5;
        shift *= 0.5;
      }
    }
    score_ = bestScore;
    return best;
  }
  double bestScore() const { return score_; }

 private:
  Tree tree_;
  double diagonal_ = 1.0;
  Vec3 centroid_ = Vec3::Zero();
  std::vector<Vec3> samples_;
  mutable double score_ = 0.0;
};

// ---- timings ----
struct OurTiming {
  double setupMs = 0.0, seedMs = 0.0, iterationMs = 0.0;
  double mirroredFaceArea = 0.0;
  std::size_t splitFaces = 0;
};

OurTiming timeOurs(const SurfaceMesh& mesh, const std::vector<SymmetryPlane>& planes, int proxies, int repeat) {
  OurTiming t;
  PartitionOptions o;
  o.proxies = proxies;
  auto start = Clock::now();
  VsaPartitioner vsa(mesh, planes, o);
  t.setupMs = msSince(start);
  start = Clock::now();
  vsa.initialize();
  t.seedMs = msSince(start);
  std::vector<double> times;
  for (int i = 0; i < repeat; ++i) {
    start = Clock::now();
    vsa.iterate();
    times.push_back(msSince(start));
  }
  t.iterationMs = median(times);
  t.splitFaces = vsa.partition().split.mesh.number_of_faces();
  if (!planes.empty()) t.mirroredFaceArea = mirrorConsistency(vsa.partition()).mirroredFaceArea;
  return t;
}

struct CgalTiming {
  double seedMs = 0.0, iterationMs = 0.0;
};

CgalTiming timeCgal(const SurfaceMesh& mesh, int proxies, int repeat) {
  CgalTiming t;
  bench::CgalVsa approx(mesh);
  auto start = Clock::now();
  approx.seed(proxies);
  t.seedMs = msSince(start);
  std::vector<double> times;
  for (int i = 0; i < repeat; ++i) {
    start = Clock::now();
    approx.run(1);
    times.push_back(msSince(start));
  }
  t.iterationMs = median(times);
  return t;
}

Plane parsePlane(const std::string& text) {
  double v[4];
  if (std::sscanf(text.c_str(), "%lf,%lf,%lf,%lf", &v[0], &v[1], &v[2], &v[3]) != 4)
    throw UsageError("--plane expects nx,ny,nz,d");
  return Plane(Vec3(v[0], v[1], v[2]), v[3]);
}

SymmetryPlane planeFor(const SurfaceMesh& mesh, const std::string& given, double* searchMs) {
  SymmetryPlane s;
  if (!given.empty()) {
    s.plane = parsePlane(given);
    return s;
  }
  const auto start = Clock::now();
  PlaneSearch search(mesh);
  s.plane = search.search();
  if (searchMs) *searchMs = msSince(start);
  std::printf("plane search: n = (%.6f, %.6f, %.6f), d = %.6f, mean capped mirror distance %.5f of the diagonal (%.0f ms)\n",
              s.plane.normal().x(), s.plane.normal().y(), s.plane.normal().z(), s.plane.offset(),
              search.bestScore(), searchMs ? *searchMs : 0.0);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("symmetric VSA partition benchmark (medians on this machine)");
  std::string meshPath = std::string(SYMREMESH_SHARED_MESHES) + "/stanford-bunny.obj";
  std::string planeText;
  int proxies = 50, cgalProxies = 100, repeat = 7, threads = 0;
  bool scaling = false;
  std::size_t maxFaces = 1200000;
  app.add_option("--mesh", meshPath, "mesh file (OBJ/PLY/OFF/STL)");
  app.add_option("--plane", planeText, "mirror plane nx,ny,nz,d (default: brute-force search)");
  app.add_option("--proxies", proxies, "our proxies (one plane)");
  app.add_option("--cgal-proxies", cgalProxies, "CGAL VSA proxies (plain L2,1)");
  app.add_option("--repeat", repeat, "timed iterations per measurement (median)");
  app.add_option("--threads", threads, "worker threads (0 = all)");
  app.add_flag("--scaling", scaling, "also time the subdivided meshes");
  app.add_option("--max-faces", maxFaces, "largest subdivided mesh for --scaling");
  CLI11_PARSE(app, argc, argv);

  try {
    ThreadLimit limit(threads);
    // Phase 1: the mesh, repaired, and its plane.
    const IndexedMesh soup = readMeshFile(meshPath);
    const RepairResult repaired = repairMesh(soup);
    const SurfaceMesh& mesh = repaired.mesh;
    std::printf("mesh %s: %zu faces, %d threads\n", meshPath.c_str(),
                static_cast<std::size_t>(mesh.number_of_faces()), threads > 0 ? threads : hardwareThreads());
    double searchMs = 0.0;
    const SymmetryPlane plane = planeFor(mesh, planeText, &searchMs);

    // Phase 2: our iteration beside CGAL's.
    const OurTiming sym = timeOurs(mesh, {plane}, proxies, repeat);
    std::printf("ours, 1 plane, %d proxies: setup (split + mirror maps) %.1f ms, seeding %.1f ms, "
                "iteration %.2f ms (median of %d), %zu faces after the split, mirrored area %.3f\n",
                proxies, sym.setupMs, sym.seedMs, sym.iterationMs, repeat, sym.splitFaces, sym.mirroredFaceArea);
    const OurTiming plain = timeOurs(mesh, {}, cgalProxies, repeat);
    std::printf("ours, plain VSA, %d proxies: seeding %.1f ms, iteration %.2f ms (median of %d)\n",
                cgalProxies, plain.seedMs, plain.iterationMs, repeat);
    const CgalTiming cgal = timeCgal(mesh, cgalProxies, repeat);
    std::printf("CGAL 5.5 VSA, L21, %d proxies: seeding %.1f ms, run(1) %.2f ms (median of %d)\n",
                cgalProxies, cgal.seedMs, cgal.iterationMs, repeat);
    std::printf("ratio ours(1 plane, %d) / CGAL(%d): %.2f\n", proxies, cgalProxies,
                sym.iterationMs / cgal.iterationMs);

    // Phase 3: the cost curve over subdivided meshes (coarsest first).
    if (scaling) {
      std::printf("\nscaling (1 plane, %d proxies; CGAL %d proxies):\n", proxies, cgalProxies);
      std::printf("%10s %12s %14s %12s %12s\n", "faces", "ours ms/it", "ns/(n log2 n)", "CGAL ms/it", "setup ms");
      std::vector<IndexedMesh> meshes;
      IndexedMesh base = toIndexedMesh(mesh);
      // Coarser than the input: not available; start from the input and subdivide.
      meshes.push_back(base);
      while (meshes.back().numFaces() * 4 <= maxFaces) meshes.push_back(subdivideMidpoint(meshes.back()));
      for (const IndexedMesh& m : meshes) {
        const SurfaceMesh sm = toSurfaceMesh(m);
        const int r = m.numFaces() > 500000 ? 3 : repeat;
        const OurTiming ours = timeOurs(sm, {plane}, proxies, r);
        const CgalTiming theirs = timeCgal(sm, cgalProxies, r);
        const double n = static_cast<double>(ours.splitFaces);
        std::printf("%10zu %12.1f %14.2f %12.1f %12.1f\n", m.numFaces(), ours.iterationMs,
                    1e6 * ours.iterationMs / (n * std::log2(n)), theirs.iterationMs, ours.setupMs);
      }
    }
  } catch (const Error& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return static_cast<int>(e.exitCode());
  }
  return 0;
}
