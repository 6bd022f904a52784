// Scaling of the symmetric VSA partition (paper §4: "O(m · n log n) time for m iterations on a
// mesh with n triangles"): the time of one Lloyd iteration over meshes from ~10K to ~1M faces
// (1-to-4 midpoint subdivisions of shared meshes) and 30 … 600 proxies, set against n log2 n.
// Uses VsaPartitioner's stepwise API: construction (split faces, mirror maps), initialize()
// (hierarchical seeding), then iterate() timed one call at a time (median). docs/benchmarks.md.
//
//   scaling_benchmark [--meshes DIR] [--models max-planck-decimated.obj,stanford-bunny.obj]
//                     [--proxies 30,100,200,600] [--iterations 5] [--max-faces 1200000]
//                     [--threads 0] [--out FILE.md]
//
// One plane per model, detected on the unsubdivided mesh (subdivision does not move the surface,
// so the plane stays valid); every face is split at it first, so n counts the split faces.
#include "symremesh/core/errors.h"
#include "symremesh/core/parallel.h"
#include "symremesh/core/surface_mesh.h"
#include "symremesh/detect/detect.h"
#include "symremesh/pipeline/mesh_io.h"
#include "symremesh/pipeline/repair.h"
#include "symremesh/remesh/vsa_partition.h"

#include <CLI/CLI.hpp>

#include "symremesh/bench/stats.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

using namespace symremesh;
using bench::format;
using bench::median;

namespace {

using Clock = std::chrono::steady_clock;


template <class T>
std::vector<T> parseList(const std::string& text) {
  std::vector<T> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (item.empty()) continue;
    std::istringstream value(item);
    T v{};
    if (!(value >> v)) throw UsageError("cannot parse list item '" + item + "'");
    out.push_back(v);
  }
  return out;
}

struct Measurement {
  std::string model;
  int subdivisions = 0;
  long faces = 0;        // input faces
  long splitFaces = 0;   // after the split at the plane: the n of the flood
  int proxies = 0;
  double setupSeconds = 0.0;    // split faces + mirror maps + supports
  double seedingSeconds = 0.0;  // initialize()
  double iterationSeconds = 0.0;  // median of the timed iterate() calls
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("time per Lloyd iteration of the symmetric VSA against n log n");
  std::string meshes = SYMREMESH_SHARED_MESHES;
  std::string models = "max-planck-decimated.obj,stanford-bunny.obj";
  std::string proxyText = "30,100,200,600";
  std::string outPath;
  int iterations = 5, threads = 0;
  long maxFaces = 1200000;
  app.add_option("--meshes", meshes, "folder of the shared meshes")->capture_default_str();
  app.add_option("--models", models, "comma-separated base meshes")->capture_default_str();
  app.add_option("--proxies", proxyText, "comma-separated proxy counts")->capture_default_str();
  app.add_option("--iterations", iterations, "timed iterate() calls per measurement (median)")
      ->capture_default_str()->check(CLI::Range(1, 100));
  app.add_option("--max-faces", maxFaces, "largest subdivided mesh")->capture_default_str();
  app.add_option("--threads", threads, "worker threads (0 = all)")->capture_default_str();
  app.add_option("--out", outPath, "also write the Markdown table to this file");
  CLI11_PARSE(app, argc, argv);

  std::string command;
  for (int i = 0; i < argc; ++i) command += (i ? " " : "") + std::string(argv[i]);

  try {
    ThreadLimit limit(threads);
    const std::vector<int> proxyCounts = parseList<int>(proxyText);
    std::vector<Measurement> rows;
    for (const std::string& model : parseList<std::string>(models)) {
      // Phase 1: the base mesh and its plane.
      const RepairResult repaired = repairMesh(readMeshFile(meshes + "/" + model));
      IndexedMesh mesh = toIndexedMesh(repaired.mesh);
      DetectOptions detect;
      detect.maxPlanes = 1;
      const std::vector<SymmetryPlane> planes = detectSymmetries(mesh, detect).planes;

      // Phase 2: every subdivision level up to --max-faces, every proxy count.
      for (int level = 0; static_cast<long>(mesh.numFaces()) <= maxFaces; ++level) {
        const SurfaceMesh surface = toSurfaceMesh(mesh);
        for (int proxies : proxyCounts) {
          Measurement m;
          m.model = model;
          m.subdivisions = level;
          m.faces = static_cast<long>(mesh.numFaces());
          m.proxies = proxies;
          PartitionOptions options;
          options.proxies = proxies;
          auto start = Clock::now();
          VsaPartitioner vsa(surface, planes, options);
          m.setupSeconds = secondsSince(start);
          m.splitFaces = static_cast<long>(vsa.partition().split.mesh.number_of_faces());
          start = Clock::now();
          vsa.initialize();
          m.seedingSeconds = secondsSince(start);
          std::vector<double> times;
          for (int i = 0; i < iterations; ++i) {
            start = Clock::now();
            vsa.iterate();
            times.push_back(secondsSince(start));
          }
          m.iterationSeconds = median(times);
          std::cerr << "[scaling] " << model << " x" << level << ": " << m.splitFaces << " faces, "
                    << proxies << " proxies: " << format("%.1f ms", 1e3 * m.iterationSeconds)
                    << " per iteration" << std::endl;
          rows.push_back(m);
        }
        mesh = subdivideMidpoint(mesh);
      }
    }

    // Phase 3: the table. ns per n log2 n stays flat when an iteration costs O(n log n).
    std::ostringstream s;
    std::time_t now = std::time(nullptr);
    char date[64];
    std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
    s << "### Time per Lloyd iteration against n log n\n\n";
    s << "- " << date << ", " << (threads > 0 ? threads : hardwareThreads())
      << " threads; command: `" << command << "`\n";
    s << "- one detected plane; n = faces after the split at the plane; median of " << iterations
      << " iterate() calls after initialize()\n\n";
    s << "| model | subdivisions | input faces | n (split faces) | proxies | setup s | seeding s"
         " | ms per iteration | ns per n·log2 n |\n";
    s << "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const Measurement& m : rows) {
      const double n = static_cast<double>(m.splitFaces);
      s << "| " << m.model << " | " << m.subdivisions << " | " << m.faces << " | " << m.splitFaces
        << " | " << m.proxies << " | " << format("%.2f", m.setupSeconds) << " | "
        << format("%.2f", m.seedingSeconds) << " | " << format("%.1f", 1e3 * m.iterationSeconds)
        << " | " << format("%.2f", 1e9 * m.iterationSeconds / (n * std::log2(n))) << " |\n";
    }
    std::cout << s.str() << std::flush;
    if (!outPath.empty()) {
      std::ofstream out(outPath);
      out << s.str();
      if (!out) throw OutputError("cannot write " + outPath);
    }
  } catch (const Error& e) {
    std::cerr << "error: " << e.what() << std::endl;
    return static_cast<int>(e.exitCode());
  }
  return 0;
}
