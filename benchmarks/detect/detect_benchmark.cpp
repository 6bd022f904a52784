// detect_benchmark: measures the detect stage against the targets of issue 3 (docs/detect.md).
//   detect_benchmark [--mesh FILE] [--grids 32,64,128,256] [--repeats R] [--seeds S] [--threads T]
//                    [--sections timing,sweep,accuracy,real,shapenet]
// timing    whole detect on --mesh (default: the shared Stanford bunny) at grid 128: median time per
//           stage, per level and per direction, over R runs
// sweep     grid 32 ... 256 on exactly symmetric procedural meshes: time and accuracy of the top plane
// accuracy  the procedural targets (exact, 0.2 % noise, differently tessellated halves, two parts)
// real      the shared real meshes: top planes under a random rigid motion of the input
// shapenet  every ShapeNet soup: no crash, number of planes, time
#include "symremesh/core/parallel.h"
#include "symremesh/detect/detect.h"
#include "symremesh/pipeline/mesh_io.h"
#include "shapes.h"
#include "symmetry_shapes.h"

#include "symremesh/bench/stats.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace symremesh;
using bench::maxOf;
using bench::median;

namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;


double seconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::vector<int> parseList(const std::string& s) {
  std::vector<int> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(std::stoi(item));
  return out;
}

double diagonalOf(const IndexedMesh& mesh) { return boundingBox(mesh.positions).diagonal(); }

struct PlaneError {
  double angleDeg = 1e9;
  double offsetFraction = 1e9;
  int rank = -1;  // rank of the closest detected plane (0 = top)
};

// Error of detected plane `index` (or the best match among the first `among`) against `truth`.
PlaneError errorAgainst(const DetectResult& r, const Plane& truth, double diagonal, int among) {
  PlaneError best;
  for (int i = 0; i < std::min<int>(among, r.planes.size()); ++i) {
    const Plane& p = r.planes[i].plane;
    const double a = p.angleTo(truth) / kDegree;
    const double o = p.offsetDistanceTo(truth) / diagonal;
    if (a + 100.0 * o < best.angleDeg + 100.0 * best.offsetFraction) best = {a, o, i};
  }
  return best;
}

void timingSection(const std::string& path, int repeats) {
  std::printf("== timing: %s at grid 128, %d runs (median) ==\n", path.c_str(), repeats);
  const IndexedMesh mesh = readMeshFile(path);
  std::printf("faces %zu, threads %d\n", mesh.numFaces(), hardwareThreads());
  std::map<std::string, std::vector<double>> stages;
  std::map<int, std::vector<double>> levelSeconds;
  std::map<int, int> levelDirections;
  std::vector<double> totals, cpu;
  DetectResult last;
  for (int r = 0; r < repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    const std::clock_t cpuStart = std::clock();
    last = detectSymmetries(mesh, DetectOptions{});
    totals.push_back(seconds(start));
    cpu.push_back(static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC);
    for (const StageTiming& t : last.timings) stages[t.stage].push_back(t.seconds);
    for (const TransformLevelStats& l : last.levels) {
      levelSeconds[l.gridSize].push_back(l.seconds);
      levelDirections[l.gridSize] = l.directions;
    }
  }
  for (const StageTiming& t : last.timings) std::printf("  %-10s %8.3f s\n", t.stage.c_str(), median(stages[t.stage]));
  std::printf("  %-10s %8.3f s wall, %.3f s CPU (all threads; the machine is shared: CPU / 2 is\n"
              "             the wall time on two idle cores)\n", "total", median(totals), median(cpu));
  for (const auto& [size, secs] : levelSeconds) {
    const double s = median(secs);
    std::printf("  level %3d^3: %5d directions, %7.3f s, %7.3f ms per direction\n", size,
                levelDirections[size], s, 1e3 * s / std::max(1, levelDirections[size]));
  }
  for (std::size_t i = 0; i < last.planes.size(); ++i) {
    const SymmetryPlane& p = last.planes[i];
    std::printf("  plane %zu: n = (%+.4f %+.4f %+.4f) d = %+.5f score %.3f support %.3f residual %.5f\n", i,
                p.plane.normal().x(), p.plane.normal().y(), p.plane.normal().z(), p.plane.offset(),
                p.score, p.support, p.residual);
  }
}

// Exactly symmetric procedural mesh under a random rigid motion and scale; the planted plane.
struct Planted {
  IndexedMesh mesh;
  Plane plane;
};

Planted plantedCase(const std::string& kind, std::uint64_t seed) {
  const test::MirrorSymmetricShape shape(seed);
  IndexedMesh mesh;
  if (kind == "jittered") {
    mesh = test::jitteredHalfTessellated(shape, 5, 0.35, seed + 7);
  } else {
    mesh = test::mirrorTessellated(shape, 5);
  }
  if (kind == "noise") mesh = test::withNormalNoise(mesh, 0.002, seed + 11);
  const test::RigidMotion motion = test::randomRigidMotion(seed + 101, 2.0, 0.5 + 0.1 * (seed % 10));
  return {test::transformed(mesh, motion), motion.apply(test::MirrorSymmetricShape::symmetryPlane())};
}

void sweepSection(const std::vector<int>& grids, int seeds) {
  std::printf("== grid sweep: exact mirror-symmetric meshes (20,480 faces), %d seeds, random motion;\n"
              "   coarse level = grid / 2 (at least 24) ==\n", seeds);
  std::printf("  grid   median time   median angle   max angle   median offset   max offset\n");
  for (int grid : grids) {
    std::vector<double> times, angles, offsets;
    for (int s = 0; s < seeds; ++s) {
      const Planted c = plantedCase("exact", 1000 + s);
      DetectOptions options;
      options.gridSize = grid;
      options.coarseGridSize = std::max(24, grid / 2);  // the whole search scales with the grid
      const auto start = std::chrono::steady_clock::now();
      const DetectResult r = detectSymmetries(c.mesh, options);
      times.push_back(seconds(start));
      const PlaneError e = errorAgainst(r, c.plane, diagonalOf(c.mesh), 1);
      angles.push_back(e.angleDeg);
      offsets.push_back(e.offsetFraction);
    }
    std::printf("  %4d   %9.3f s   %10.4f°   %8.4f°   %11.4f %%   %8.4f %%\n", grid, median(times),
                median(angles), maxOf(angles), 100 * median(offsets), 100 * maxOf(offsets));
  }
}

void accuracySection(int seeds) {
  std::printf("== accuracy targets at grid 128, %d seeds each ==\n", seeds);
  for (const std::string kind : {"exact", "noise", "jittered"}) {
    std::vector<double> angles, offsets;
    int top = 0;
    for (int s = 0; s < seeds; ++s) {
      const Planted c = plantedCase(kind, 2000 + s);
      const DetectResult r = detectSymmetries(c.mesh, DetectOptions{});
      const PlaneError e = errorAgainst(r, c.plane, diagonalOf(c.mesh), 1);
      angles.push_back(e.angleDeg);
      offsets.push_back(e.offsetFraction);
      top += e.angleDeg < 1.0 ? 1 : 0;
    }
    std::printf("  %-9s top plane: angle median %.4f° max %.4f°, offset median %.4f %% max %.4f %% (%d/%d top)\n",
                kind.c_str(), median(angles), maxOf(angles), 100 * median(offsets), 100 * maxOf(offsets),
                top, seeds);
  }
  // Two differently symmetric parts side by side: both planes among the top four.
  int both = 0;
  std::vector<double> angles;
  for (int s = 0; s < seeds; ++s) {
    const test::MirrorSymmetricShape a(3000 + s), b(4000 + s);
    const IndexedMesh ma = test::mirrorTessellated(a, 5);
    test::RigidMotion place = test::randomRigidMotion(5000 + s, 0.0, 1.0);
    place.translation = Vec3(3.2, 0.0, 0.0);
    const IndexedMesh mb = test::transformed(test::mirrorTessellated(b, 5), place);
    const test::RigidMotion motion = test::randomRigidMotion(6000 + s, 1.0, 1.0);
    const IndexedMesh mesh = test::transformed(test::combined(ma, mb), motion);
    const Plane pa = motion.apply(test::MirrorSymmetricShape::symmetryPlane());
    const Plane pb = motion.apply(place.apply(test::MirrorSymmetricShape::symmetryPlane()));
    const DetectResult r = detectSymmetries(mesh, DetectOptions{});
    const double diag = diagonalOf(mesh);
    const PlaneError ea = errorAgainst(r, pa, diag, 4), eb = errorAgainst(r, pb, diag, 4);
    const bool ok = ea.angleDeg < 0.5 && ea.offsetFraction < 0.005 && eb.angleDeg < 0.5 &&
                    eb.offsetFraction < 0.005;
    both += ok ? 1 : 0;
    angles.push_back(std::max(ea.angleDeg, eb.angleDeg));
    if (std::getenv("SYMREMESH_DEBUG_DETECT")) {
      for (const Plane& t : {pa, pb}) {
        const Plane c = t.canonical();
        std::printf("  truth n (%.3f %.3f %.3f) d %.4f\n", c.normal().x(), c.normal().y(), c.normal().z(), c.offset());
      }
    }
    std::printf("  two parts seed %d: part A rank %d (%.3f°, %.3f %%), part B rank %d (%.3f°, %.3f %%)\n", s,
                ea.rank, ea.angleDeg, 100 * ea.offsetFraction, eb.rank, eb.angleDeg, 100 * eb.offsetFraction);
  }
  std::printf("  two parts: both planes within 0.5°/0.5 %% among the top four in %d/%d\n", both, seeds);
}

void realSection(const std::string& dir) {
  std::printf("== real meshes at grid 128: top planes under a random rigid motion ==\n");
  const std::vector<std::string> names = {"stanford-bunny.obj", "igea.ply", "nefertiti.obj", "face.obj",
                                          "max-planck-decimated.obj", "spot.obj", "cow.obj",
                                          "fandisk.obj", "cheburashka.obj", "homer.obj"};
  for (const std::string& name : names) {
    const std::string path = dir + "/" + name;
    if (!std::filesystem::exists(path)) continue;
    const IndexedMesh mesh = readMeshFile(path);
    const auto start = std::chrono::steady_clock::now();
    const DetectResult r = detectSymmetries(mesh, DetectOptions{});
    const double t = seconds(start);
    const test::RigidMotion motion = test::randomRigidMotion(77, 0.5, 1.3);
    const DetectResult moved = detectSymmetries(test::transformed(mesh, motion), DetectOptions{});
    std::printf("  %-26s %7zu faces %6.2f s, %zu planes\n", name.c_str(), mesh.numFaces(), t, r.planes.size());
    const double diag = diagonalOf(mesh);
    for (std::size_t i = 0; i < r.planes.size(); ++i) {
      const SymmetryPlane& p = r.planes[i];
      const Plane image = motion.apply(p.plane);
      const PlaneError e = errorAgainst(moved, image, diag * motion.scale, 4);
      std::printf("    %zu: n (%+.3f %+.3f %+.3f) score %.3f support %.3f residual %.4f | moved: rank %d, %.3f°, %.3f %%\n",
                  i, p.plane.normal().x(), p.plane.normal().y(), p.plane.normal().z(), p.score, p.support,
                  p.residual, e.rank, e.angleDeg, 100 * e.offsetFraction);
    }
  }
}

void shapenetSection(const std::string& dir) {
  std::printf("== ShapeNet soups at grid 128 ==\n");
  std::vector<std::string> files;
  if (std::filesystem::exists(dir)) {
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      if (e.path().extension() == ".obj") files.push_back(e.path().string());
    }
  }
  std::sort(files.begin(), files.end());
  int ok = 0;
  std::vector<double> times;
  for (const std::string& f : files) {
    try {
      const IndexedMesh mesh = readMeshFile(f);
      const auto start = std::chrono::steady_clock::now();
      const DetectResult r = detectSymmetries(mesh, DetectOptions{});
      times.push_back(seconds(start));
      if (!r.planes.empty()) ++ok;
      std::printf("  %s: %zu faces, %zu planes, top score %.3f support %.3f, %.2f s\n",
                  std::filesystem::path(f).filename().c_str(), mesh.numFaces(), r.planes.size(),
                  r.planes.empty() ? 0.0 : r.planes[0].score, r.planes.empty() ? 0.0 : r.planes[0].support,
                  times.back());
    } catch (const std::exception& e) {
      std::printf("  %s: error: %s\n", f.c_str(), e.what());
    }
  }
  std::printf("  planes for %d/%zu soups, median %.2f s\n", ok, files.size(), median(times));
}

}  // namespace

int main(int argc, char** argv) {
  const std::string shared = SYMREMESH_SHARED_MESHES;
  std::string mesh = shared + "/stanford-bunny.obj";
  std::vector<int> grids = {32, 64, 128, 256};
  std::string sections = "timing,sweep,accuracy,real,shapenet";
  int repeats = 5, seeds = 5, threads = 0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i], value = argv[i + 1];
    if (key == "--mesh") mesh = value;
    else if (key == "--grids") grids = parseList(value);
    else if (key == "--repeats") repeats = std::stoi(value);
    else if (key == "--seeds") seeds = std::stoi(value);
    else if (key == "--threads") threads = std::stoi(value);
    else if (key == "--sections") sections = value;
    else {
      std::fprintf(stderr, "unknown option %s\n", key.c_str());
      return 2;
    }
  }
  const ThreadLimit limit(threads);
  auto want = [&sections](const char* s) { return sections.find(s) != std::string::npos; };
  if (want("timing")) timingSection(mesh, repeats);
  if (want("sweep")) sweepSection(grids, seeds);
  if (want("accuracy")) accuracySection(seeds);
  if (want("real")) realSection(shared);
  if (want("shapenet")) shapenetSection(shared + "/shapenet");
  return 0;
}
