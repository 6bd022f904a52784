// detect_benchmark: measures the detect stage against its targets (docs/detect.md).
//   detect_benchmark [--mesh FILE] [--grids 32,64,128,256] [--repeats R] [--seeds S] [--threads T]
//                    [--sections timing,sweep,accuracy,real,motions,planted,shapenet]
//                    [--motions M] [--only NAME]
// timing    whole detect on --mesh (default: the shared Stanford bunny) at grid 128: median time per
//           stage, per level and per direction, over R runs
// sweep     grid 32 ... 256 on exactly symmetric procedural meshes: time and accuracy of the top plane
// accuracy  the procedural targets (exact, 0.2 % noise, differently tessellated halves, two parts)
// real      the shared real meshes: top planes under a random rigid motion of the input
// motions   the shared meshes with a symmetry, repaired like the CLI, in M random poses
//           (scale 1.5) at each of --grids (96,128,160 in docs/detect.md): worst angle and offset
//           of the top plane against the moved top plane of the file's pose, median detection time
// planted   each shared mesh made exactly symmetric about a plane perpendicular to its
//           natural top plane: the planted plane must rank first
// shapenet  every ShapeNet soup: no crash, number of planes, time
#include "symremesh/core/parallel.h"
#include "symremesh/detect/detect.h"
#include "symremesh/pipeline/mesh_io.h"
#include "symremesh/pipeline/repair.h"
#include "symremesh/core/surface_mesh.h"
#include "shapes.h"
#include "symmetry_shapes.h"

#include "symremesh/bench/stats.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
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


// What the CLI gives detect for a file in some pose: the repaired mesh (the repair reorders faces
// along a Morton curve of the pose, so the surface samples differ from pose to pose).
IndexedMesh repairedIndexed(const IndexedMesh& soup) { return toIndexedMesh(repairMesh(soup).mesh); }

// The motion sweep: on every shared mesh with a symmetry, the top plane of the
// repaired mesh in `motions` random poses (rotation, translation, scale 1.5) against the image of
// the top plane in the file's own pose, at every grid; worst angle and offset over poses x grids.
void motionsSection(const std::string& dir, const std::vector<int>& grids, int motions,
                    const std::string& only) {
  std::printf("== motions: top plane in %d random poses (scale 1.5) vs the moved top plane of the\n"
              "   file's pose, repaired like the CLI, grids", motions);
  for (int g : grids) std::printf(" %d", g);
  std::printf(" ==\n");
  const std::vector<std::string> names = {"stanford-bunny.obj", "igea.ply", "nefertiti.obj",
                                          "max-planck-decimated.obj", "spot.obj", "cow.obj",
                                          "cheburashka.obj", "homer.obj", "face.obj", "fandisk.obj"};
  std::printf("  %-26s %8s %10s %12s %10s %12s\n", "mesh", "faces", "worst °", "worst off %",
              "median s", "cross-grid °");
  std::vector<double> allAngles, allOffsets;
  for (const std::string& name : names) {
    if (!only.empty() && name.find(only) == std::string::npos) continue;
    const std::string path = dir + "/" + name;
    if (!std::filesystem::exists(path)) continue;
    const IndexedMesh soup = readMeshFile(path);
    std::vector<test::RigidMotion> poses(1);  // the identity first
    for (int k = 0; k < motions; ++k) poses.push_back(test::randomRigidMotion(9100 + k, 0.5, 1.5));
    std::vector<IndexedMesh> meshes;
    for (const test::RigidMotion& m : poses) meshes.push_back(repairedIndexed(test::transformed(soup, m)));
    const double diag = diagonalOf(meshes.front());
    double worstAngle = 0.0, worstOffset = 0.0, crossGrid = 0.0;
    std::vector<double> times;
    std::vector<Plane> references;
    for (int grid : grids) {
      DetectOptions options;
      options.gridSize = grid;
      std::vector<Plane> tops;
      DetectResult identity;
      for (std::size_t k = 0; k < poses.size(); ++k) {
        const auto start = std::chrono::steady_clock::now();
        const DetectResult r = detectSymmetries(meshes[k], options);
        times.push_back(seconds(start));
        tops.push_back(r.planes.empty() ? Plane() : r.planes.front().plane);
        if (k == 0) identity = r;
        if (std::getenv("SYMREMESH_DEBUG_DETECT")) {
          for (std::size_t i = 0; i < r.planes.size(); ++i) {
            const SymmetryPlane& p = r.planes[i];
            // Which plane of the file's pose this is.
            int same = -1;
            double sameAngle = 1e9;
            for (std::size_t j = 0; j < identity.planes.size(); ++j) {
              const double a = p.plane.angleTo(poses[k].apply(identity.planes[j].plane)) / kDegree;
              if (a < sameAngle) sameAngle = a, same = static_cast<int>(j);
            }
            std::printf("    grid %d pose %zu plane %zu: strength %.4f score %.4f support %.3f residual %.2e"
                        " ~ plane %d at %.3f°\n", grid, k, i, p.strength, p.score, p.support, p.residual,
                        same, sameAngle);
          }
        }
      }
      for (std::size_t k = 1; k < poses.size(); ++k) {
        const Plane image = poses[k].apply(tops.front());
        worstAngle = std::max(worstAngle, tops[k].angleTo(image) / kDegree);
        worstOffset = std::max(worstOffset, tops[k].offsetDistanceTo(image) / (diag * poses[k].scale));
        if (std::getenv("SYMREMESH_DEBUG_DETECT")) {
          std::printf("    grid %d pose %zu: %.4f° %.4f %%\n", grid, k, tops[k].angleTo(image) / kDegree,
                      100 * tops[k].offsetDistanceTo(image) / (diag * poses[k].scale));
        }
      }
      references.push_back(tops.front());
    }
    for (const Plane& p : references) crossGrid = std::max(crossGrid, p.angleTo(references.front()) / kDegree);
    allAngles.push_back(worstAngle);
    allOffsets.push_back(worstOffset);
    std::printf("  %-26s %8zu %10.1e %12.1e %10.3f %12.4f\n", name.c_str(), meshes.front().numFaces(),
                worstAngle, 100 * worstOffset, median(times), crossGrid);
    std::fflush(stdout);
  }
  std::printf("  worst over all meshes: %.1e°, %.1e %% of the diagonal\n", maxOf(allAngles),
              100 * maxOf(allOffsets));
}

// Planted planes on the shared meshes: each made exactly mirror-symmetric about a
// planted plane Q (the faces on one side of Q through the area centroid, and their mirror images:
// symmetry error ~1e-16) perpendicular to its own top plane P, which it keeps as a weaker,
// approximate symmetry. Q must come first.
void plantedSection(const std::string& dir) {
  std::printf("== planted: an exact plane Q perpendicular to the natural top plane P, grid 128 ==\n");
  std::printf("  %-26s %8s %14s %14s %14s %14s\n", "mesh", "faces", "Q rank/angle", "Q strength",
              "P rank/angle", "P strength");
  const std::vector<std::string> names = {"stanford-bunny.obj", "igea.ply", "nefertiti.obj",
                                          "max-planck-decimated.obj", "spot.obj", "cow.obj",
                                          "cheburashka.obj", "homer.obj", "face.obj", "fandisk.obj"};
  int first = 0, total = 0;
  for (const std::string& name : names) {
    const std::string path = dir + "/" + name;
    if (!std::filesystem::exists(path)) continue;
    const IndexedMesh mesh = repairedIndexed(readMeshFile(path));
    const DetectResult natural = detectSymmetries(mesh, DetectOptions{});
    if (natural.planes.empty()) continue;
    const Plane p = natural.planes.front().plane;
    // Q: perpendicular to P, through the area centroid, along the bbox axis least aligned with P.
    double area = 0.0;
    Vec3 centroid = Vec3::Zero();
    for (std::size_t f = 0; f < mesh.numFaces(); ++f) {
      const auto& t = mesh.triangles[f];
      const double a = triangleArea(mesh, f);
      area += a;
      centroid += a * (mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]) / 3.0;
    }
    centroid /= area;
    Eigen::Index axis = 0;
    p.normal().cwiseAbs().minCoeff(&axis);
    const Vec3 qn = p.normal().cross(Vec3::Unit(axis)).normalized();
    const Plane q(qn, qn.dot(centroid));
    IndexedMesh planted;
    for (const auto& t : mesh.triangles) {
      const Vec3 c = (mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]) / 3.0;
      if (q.signedDistance(c) < 0.0) continue;
      const int base = static_cast<int>(planted.positions.size());
      for (int k = 0; k < 3; ++k) planted.positions.push_back(mesh.positions[t[k]]);
      for (int k = 0; k < 3; ++k) planted.positions.push_back(q.reflectPoint(mesh.positions[t[k]]));
      planted.triangles.push_back({base, base + 1, base + 2});
      planted.triangles.push_back({base + 3, base + 5, base + 4});  // reversed: outward again
    }
    const IndexedMesh exact = repairedIndexed(planted);
    const DetectResult r = detectSymmetries(exact, DetectOptions{});
    const double diag = diagonalOf(exact);
    const PlaneError eq = errorAgainst(r, q, diag, 4), ep = errorAgainst(r, p, diag, 4);
    auto strengthOf = [&r](int rank) { return rank >= 0 ? r.planes[rank].strength : 0.0; };
    std::printf("  %-26s %8zu %6d %7.4f° %14.4f %6d %7.4f° %14.4f\n", name.c_str(), exact.numFaces(), eq.rank,
                eq.angleDeg, strengthOf(eq.rank), ep.rank, ep.angleDeg, strengthOf(ep.rank));
    std::fflush(stdout);
    ++total;
    first += eq.rank == 0 && eq.angleDeg < 0.01 ? 1 : 0;
  }
  std::printf("  the planted exact plane first (within 0.01°) on %d of %d meshes\n", first, total);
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
  int repeats = 5, seeds = 5, threads = 0, motions = 5;
  std::string only;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i], value = argv[i + 1];
    if (key == "--mesh") mesh = value;
    else if (key == "--grids") grids = parseList(value);
    else if (key == "--repeats") repeats = std::stoi(value);
    else if (key == "--seeds") seeds = std::stoi(value);
    else if (key == "--threads") threads = std::stoi(value);
    else if (key == "--sections") sections = value;
    else if (key == "--motions") motions = std::stoi(value);
    else if (key == "--only") only = value;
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
  if (want("motions")) motionsSection(shared, grids, motions, only);
  if (want("planted")) plantedSection(shared);
  if (want("shapenet")) shapenetSection(shared + "/shapenet");
  return 0;
}
