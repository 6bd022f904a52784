// Table 1 of the paper (Golovinskiy, Podolak, Funkhouser, "Symmetry-Enhanced Remeshing of
// Surfaces", SGP 2007, §4): the time of the proxy-growing stage per model, reproduced on the shared
// meshes beside CGAL 5.5's Variational_shape_approximation (plain L2,1 VSA, sequential) with the
// same and twice the proxies, together with the accuracy (RMSD) and the symmetry error of every
// output and whether it is a valid 2-manifold. docs/benchmarks.md records the latest tables.
//
//   table1 [--meshes DIR] [--out FILE.md] [--runs 3] [--max-planes 1]
//          [--rows table1|beyond|all|bunny,...] [--threads 0] [--samples 100000]
//          [--symmetry -1] [--support-distance 0.01]
//          [--blend 0] [--blend-cutoff 0.1] [--seeds 1]
//
// Facts a reader needs:
// - The paper's figure is the proxy-growing stage ("the clustering part"): here the partition
//   stage of remeshSurface, i.e. split faces + mirror maps + seeding + Lloyd. The whole remesh adds
//   the meshing (anchors, chords, triangulation, flips, validity repair).
// - Both sides run 30 Lloyd iterations (ours: convergence threshold 0, so it stops early only when
//   an iteration cannot lower the energy and no teleportation helps). CGAL: HIERARCHICAL seeding
//   with max_number_of_proxies, run(30), extract_mesh with its defaults.
// - Ours uses every hardware thread; CGAL VSA runs sequentially (its Sequential_tag default).
// - Times are medians of --runs runs; accuracy figures come from the first run (both methods are
//   deterministic). RMSD and symmetry error are relative to the repaired input's bbox diagonal;
//   the symmetry error uses the top plane detectSymmetries finds on the input.
// - The paper's 605K sacrum is not available: the "sacrum-sized" row is max-planck-decimated.obj
//   (10,540 faces) after three 1-to-4 midpoint subdivisions, 674,560 faces, the closest to 605K of
//   the subdivisions of the shared meshes (nefertiti x4 = 400K, face x16 = 827K, Igea x4 = 1.07M).
#include "symremesh/core/errors.h"
#include "symremesh/core/parallel.h"
#include "symremesh/core/surface_mesh.h"
#include "symremesh/detect/detect.h"
#include "symremesh/pipeline/evaluate.h"
#include "symremesh/pipeline/mesh_io.h"
#include "symremesh/pipeline/repair.h"
#include "symremesh/remesh/remesh.h"
#include "symremesh/remesh/vsa_partition.h"

#include <CGAL/version.h>
#include <CLI/CLI.hpp>

#include "symremesh/bench/cgal_vsa.h"
#include "symremesh/bench/stats.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

#include <sys/resource.h>

using namespace symremesh;
using bench::format;
using bench::geometricMean;
using bench::median;

namespace {

using Clock = std::chrono::steady_clock;

double sumSeconds(const std::vector<StageTiming>& timings) {
  double s = 0.0;
  for (const StageTiming& t : timings) s += t.seconds;
  return s;
}

// Seconds to the millisecond under 1 s, then two decimals, then one.
std::string seconds(double s) {
  return s < 1.0 ? format("%.3f", s) : s < 10.0 ? format("%.2f", s) : format("%.1f", s);
}
std::string sci(double v) { return format("%.2e", v); }

// ---- the rows ----

struct RowSpec {
  std::string key;         // for --rows
  std::string model;       // as printed
  std::string file;        // in --meshes
  int subdivisions = 0;    // 1-to-4 midpoint subdivisions applied after the repair
  int proxies = 0;
  std::string paperModel;  // the paper's triangles / proxies, as printed
  std::optional<double> paperSeconds;
  bool inTable1 = true;  // false: a row beyond the paper's table, run only when --rows names it
};

std::vector<RowSpec> table1Rows() {
  return {
      {"bunny", "Bunny", "stanford-bunny.obj", 0, 30, "69K / 30", 49.0},
      {"igea", "Igea", "igea.ply", 0, 50, "130K / 50", 99.0},
      {"teapot", "Teapot", "teapot.obj", 0, 100, "8.5K / 100", 7.0},
      {"maxplanck", "Max Planck (decimated)", "max-planck-decimated.obj", 0, 600, "98K / 600", 85.0},
      {"mask", "Mask (face.obj)", "face.obj", 0, 50, "62K / 50", 62.0},
      {"nefertiti", "Nefertiti", "nefertiti.obj", 0, 200, "—", std::nullopt},
      {"sacrum", "Sacrum-sized (Max Planck, 3× subdivided)", "max-planck-decimated.obj", 3, 200,
       "605K / 200", 491.0},
      // Beyond Table 1: the other near-symmetric shared meshes, for the remesh issue's symmetry
      // target (symmetric VSA at K against CGAL at 2K); --rows beyond selects all of them.
      {"spot", "Spot", "spot.obj", 0, 50, "—", std::nullopt, false},
      {"cow", "Cow", "cow.obj", 0, 50, "—", std::nullopt, false},
      {"suzanne", "Suzanne", "suzanne.obj", 0, 50, "—", std::nullopt, false},
      {"cheburashka", "Cheburashka", "cheburashka.obj", 0, 50, "—", std::nullopt, false},
      {"homer", "Homer", "homer.obj", 0, 50, "—", std::nullopt, false},
      {"fandisk", "Fandisk", "fandisk.obj", 0, 50, "—", std::nullopt, false},
  };
}


// ---- CGAL 5.5 VSA, the baseline ----

struct CgalRun {
  double partitionSeconds = 0.0;  // initialize_seeds + run(iterations)
  double wholeSeconds = 0.0;      // + extract_mesh
  std::size_t proxies = 0;        // as CGAL reports them
  bool polygonMesh = false;       // extract_mesh's own verdict (is_polygon_soup_a_polygon_mesh)
  IndexedMesh output;             // anchors and indexed triangles
  std::vector<int> faceProxy;     // CGAL's partition, per face
};

CgalRun runCgalVsa(const SurfaceMesh& mesh, int proxies, int iterations) {
  CgalRun r;
  const auto start = Clock::now();
  bench::CgalVsa approximation(mesh);
  approximation.seed(proxies);
  approximation.run(iterations);
  r.partitionSeconds = secondsSince(start);
  r.polygonMesh = approximation.extractMesh();
  r.wholeSeconds = secondsSince(start);
  r.proxies = approximation.proxies();
  r.output = approximation.output();
  r.faceProxy = approximation.faceProxies();
  return r;
}

// ---- one row ----

struct MethodFigures {
  bool ran = false;
  std::string failure;       // non-empty when the method threw
  double growingSeconds = 0.0;  // median: proxy growing / CGAL partition
  double wholeSeconds = 0.0;    // median: partition + meshing
  long proxies = 0;
  long outputFaces = 0;
  std::string remark;        // appended to the validity cell, e.g. a meshing fallback
  std::optional<EvaluateResult> evaluation;
  // Ours only: RMSD and symmetry error of seeds 0 ... --seeds - 1 (seed 0 is `evaluation`'s).
  std::vector<double> seedRmsd, seedSymmetry;
  // CGAL only: our meshing (extractMesh) of CGAL's partition, the meshing compared alone.
  std::optional<EvaluateResult> oursOnPartition;
  long oursOnPartitionFaces = 0;
  double oursOnPartitionSeconds = 0.0;
  std::string oursOnPartitionRemark;
};

struct RowResult {
  RowSpec spec;
  std::string skipped;       // non-empty when the mesh is missing or unreadable
  long inputFaces = 0;
  double detectSeconds = 0.0;
  std::vector<SymmetryPlane> planes;
  double inputSymmetryError = 0.0;
  int iterationsRun = 0;
  int teleports = 0;
  std::vector<StageTiming> stages;  // ours, first run: partition stages then meshing stages
  MethodFigures ours, cgalSame, cgalDouble;
  std::vector<std::string> notes;
};

struct BenchOptions {
  std::string meshes = SYMREMESH_SHARED_MESHES;
  std::string out;
  int runs = 3;
  int maxPlanes = 1;
  int iterations = 30;
  int threads = 0;
  int samples = 100000;
  std::string rows;  // comma-separated keys or table1 / beyond / all; empty = table1
  int proxies = 0;   // > 0: every selected row at this proxy count (CGAL at it and twice it)
  double symmetry = -1.0;  // ours: --symmetry's amount, -1 = auto (remesh.h)
  // Ours: how far a mirror image may lie; given, it replaces detection's per-face support.
  std::optional<double> supportDistance;
  int seeds = 1;  // ours: accuracy over seeds 0 ... seeds - 1 (geometric means in the targets)
};

void progress(const std::string& line) { std::cerr << "[table1] " << line << std::endl; }

MethodFigures measureCgal(const SurfaceMesh& mesh, const IndexedMesh& input, int proxies,
                          const std::vector<Plane>& planes, const BenchOptions& o,
                          const EvaluateOptions& eval) {
  MethodFigures m;
  std::vector<double> growing, whole;
  try {
    for (int run = 0; run < o.runs; ++run) {
      CgalRun r = runCgalVsa(mesh, proxies, o.iterations);
      growing.push_back(r.partitionSeconds);
      whole.push_back(r.wholeSeconds);
      progress("  CGAL VSA " + std::to_string(proxies) + " proxies, run " + std::to_string(run + 1) +
               ": " + format("%.2f s", r.wholeSeconds));
      if (run == 0) {
        m.proxies = static_cast<long>(r.proxies);
        m.outputFaces = static_cast<long>(r.output.numFaces());
        if (r.output.numFaces() > 0) m.evaluation = evaluate(input, r.output, planes, eval);
        const auto start = Clock::now();
        const MeshingResult ours =
            extractMesh(partitionFromLabels(mesh, r.faceProxy, static_cast<int>(r.proxies)), MeshingOptions{});
        m.oursOnPartitionSeconds = secondsSince(start);
        m.oursOnPartitionFaces = static_cast<long>(ours.mesh.number_of_faces());
        m.oursOnPartition = evaluate(input, toIndexedMesh(ours.mesh), planes, eval);
      }
    }
    m.ran = true;
  } catch (const std::exception& e) {
    m.failure = e.what();
  }
  m.growingSeconds = median(growing);
  m.wholeSeconds = median(whole);
  return m;
}

RowResult measureRow(const RowSpec& spec, const BenchOptions& o) {
  RowResult row;
  row.spec = spec;
  const std::string path = o.meshes + "/" + spec.file;
  progress(spec.model + ": " + path);

  // Phase 1: the input, repaired (and subdivided for the sacrum-sized row).
  IndexedMesh input;
  SurfaceMesh mesh;
  try {
    const RepairResult repaired = repairMesh(readMeshFile(path));
    input = toIndexedMesh(repaired.mesh);
    if (spec.subdivisions == 0) {
      mesh = repaired.mesh;
    } else {
      for (int i = 0; i < spec.subdivisions; ++i) input = subdivideMidpoint(input);
      mesh = toSurfaceMesh(input);
    }
  } catch (const Error& e) {
    row.skipped = e.what();
    return row;
  }
  row.inputFaces = static_cast<long>(input.numFaces());

  // Phase 2: the symmetry planes of the input (the top one measures the symmetry error).
  DetectOptions detect;
  detect.maxPlanes = o.maxPlanes;
  auto start = Clock::now();
  row.planes = detectSymmetries(input, detect).planes;
  row.detectSeconds = secondsSince(start);
  std::vector<Plane> errorPlanes;
  if (!row.planes.empty()) errorPlanes.push_back(row.planes.front().plane);
  else row.notes.push_back("no plane detected: ours ran as plain VSA, no symmetry error");
  EvaluateOptions eval;
  eval.samples = o.samples;
  if (!errorPlanes.empty())
    row.inputSymmetryError = symmetryError(input, errorPlanes.front(), o.samples, eval.seed);

  // Phase 3: ours, whole remesh, N runs.
  RemeshOptions remesh;
  remesh.partition.proxies = spec.proxies;
  remesh.partition.iterations = o.iterations;
  remesh.partition.convergence = 0.0;
  if (o.symmetry >= 0.0) {
    remesh.symmetry.mode = SymmetryOptions::Mode::kAmount;
    remesh.symmetry.amount = o.symmetry;
  }
  if (o.supportDistance) {
    remesh.partition.supportDistance = *o.supportDistance;
    remesh.partition.supportFromPlanes = false;
  }
  std::vector<double> growing, whole;
  try {
    for (int run = 0; run < o.runs; ++run) {
      start = Clock::now();
      RemeshResult r = remeshSurface(mesh, row.planes, remesh);
      whole.push_back(secondsSince(start));
      growing.push_back(sumSeconds(r.partition.timings));
      progress("  ours run " + std::to_string(run + 1) + ": proxy growing " +
               format("%.2f s", growing.back()) + ", whole " + format("%.2f s", whole.back()));
      if (run == 0) {
        row.iterationsRun = r.partition.iterations;
        row.teleports = r.partition.teleports;
        row.stages = r.timings;
        row.ours.proxies = static_cast<long>(r.partition.partition.proxies.size());
        row.ours.outputFaces = static_cast<long>(r.mesh.number_of_faces());
        row.ours.evaluation = evaluate(input, toIndexedMesh(r.mesh), errorPlanes, eval);
        for (const std::string& w : r.partition.warnings) row.notes.push_back("ours: " + w);
        for (const std::string& n : r.meshing.notes) row.notes.push_back("meshing: " + n);
      }
    }
    row.ours.ran = true;
  } catch (const std::exception& e) {
    row.ours.failure = e.what();
  }
  row.ours.growingSeconds = median(growing);
  row.ours.wholeSeconds = median(whole);
  // Accuracy over seeds: the partition is a local minimum that moves with the seeding.
  if (row.ours.evaluation) {
    auto record = [&](const EvaluateResult& e) {
      row.ours.seedRmsd.push_back(e.rmsd);
      if (!e.symmetryErrorResult.empty())
        row.ours.seedSymmetry.push_back(e.symmetryErrorResult.front());
    };
    record(*row.ours.evaluation);
    try {
      for (int seed = 1; seed < o.seeds; ++seed) {
        RemeshOptions seeded = remesh;
        seeded.partition.seed = static_cast<std::uint64_t>(seed);
        const RemeshResult r = remeshSurface(mesh, row.planes, seeded);
        record(evaluate(input, toIndexedMesh(r.mesh), errorPlanes, eval));
        progress("  ours seed " + std::to_string(seed) + ": RMSD " + sci(row.ours.seedRmsd.back()));
      }
    } catch (const std::exception& e) {
      row.notes.push_back(std::string("ours, another seed failed: ") + e.what());
    }
  }

  // Phase 4: CGAL VSA with the same and twice the proxies (sequential).
  row.cgalSame = measureCgal(mesh, input, spec.proxies, errorPlanes, o, eval);
  row.cgalDouble = measureCgal(mesh, input, 2 * spec.proxies, errorPlanes, o, eval);
  return row;
}

// ---- the report ----

std::string readFirstMatch(const std::string& file, const std::string& key) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (line.compare(0, key.size(), key) == 0) {
      const std::size_t colon = line.find(':');
      if (colon == std::string::npos) continue;
      std::string value = line.substr(colon + 1);
      value.erase(0, value.find_first_not_of(" \t"));
      return value;
    }
  }
  return "unknown";
}

std::string loadAverage() {
  std::ifstream in("/proc/loadavg");
  std::string load1, load5;
  in >> load1 >> load5;
  return load1 + " / " + load5;
}

// User + system CPU seconds of this process so far.
double processCpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_utime.tv_sec + 1e-6 * usage.ru_utime.tv_usec + usage.ru_stime.tv_sec +
         1e-6 * usage.ru_stime.tv_usec;
}

// What the run got of the machine: with nothing else running, CPU / wall is between 1 (CGAL,
// sequential) and the thread count (ours); much less means other work shared the cores.
struct RunLoad {
  std::string loadAtStart;
  std::string loadAtEnd;
  double wallSeconds = 0.0;
  double cpuSeconds = 0.0;
};

std::string machineDescription(int threads, const RunLoad& load) {
  std::ostringstream s;
  const std::string memKb = readFirstMatch("/proc/meminfo", "MemTotal");
  double memGb = 0.0;
  std::sscanf(memKb.c_str(), "%lf", &memGb);
  memGb /= 1024.0 * 1024.0;
  std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  s << "- CPU: " << readFirstMatch("/proc/cpuinfo", "model name") << ", " << hardwareThreads()
    << " hardware threads (ours used " << (threads > 0 ? threads : hardwareThreads())
    << ", CGAL VSA runs sequentially)\n";
  s << "- memory: " << format("%.1f", memGb) << " GB; load average (1 / 5 min) " << load.loadAtStart
    << " at the start, " << load.loadAtEnd << " at the end (the machine is shared); this run used "
    << format("%.0f", load.cpuSeconds) << " CPU s in " << format("%.0f", load.wallSeconds)
    << " wall s (CPU / wall " << format("%.2f", load.cpuSeconds / std::max(load.wallSeconds, 1e-9))
    << "; about 1 … " << hardwareThreads() << " when the machine is otherwise idle)\n";
  s << "- date: " << date << "; compiler: " << __VERSION__ << "; CGAL " << CGAL_VERSION_STR << "\n";
  return s.str();
}

std::string validity(const std::optional<EvaluateResult>& evaluation, const std::string& remark) {
  if (!evaluation) return "—";
  const MeshStats& st = evaluation->result;
  std::string s = st.manifold ? (st.oriented ? "manifold, oriented" : "manifold, not oriented")
                              : "not manifold";
  if (st.selfIntersecting) s += *st.selfIntersecting ? ", self-intersecting" : ", no self-int.";
  s += ", " + std::to_string(st.components) + (st.components == 1 ? " piece" : " pieces");
  if (!remark.empty()) s += "; " + remark;
  return s;
}

std::string validity(const MethodFigures& m) { return validity(m.evaluation, m.remark); }

std::string timeCell(const MethodFigures& m, double value) {
  if (!m.failure.empty()) return "failed";
  return m.ran ? seconds(value) : "—";
}

std::string targetsCell(const RowResult& r) {
  if (!r.ours.ran) return "no (ours failed)";
  std::vector<std::string> missed;
  if (r.spec.paperSeconds && r.ours.growingSeconds * 20.0 > *r.spec.paperSeconds)
    missed.push_back("< 20× paper");
  if (r.cgalDouble.ran && r.ours.wholeSeconds > r.cgalDouble.wholeSeconds)
    missed.push_back("slower than CGAL 2K");
  if (!missed.empty()) {
    std::string s = "**no**: ";
    for (std::size_t i = 0; i < missed.size(); ++i) s += (i ? ", " : "") + missed[i];
    return s;
  }
  return "yes";
}

std::string qualityCells(const MethodFigures& m) {
  if (!m.evaluation) return m.failure.empty() ? "— | — | — | —" : "failed | — | — | —";
  const EvaluateResult& e = *m.evaluation;
  return std::to_string(m.outputFaces) + " | " + sci(e.rmsd) + " | " +
         (e.symmetryErrorResult.empty() ? "—" : sci(e.symmetryErrorResult.front())) + " | " +
         validity(m);
}

// The remesh issue's target on a near-symmetric mesh, ours at K against CGAL at 2K: symmetry
// error <= 0.5x and RMSD <= 1.05x CGAL's.
std::string symmetryTargetCells(const RowResult& r) {
  const auto& ours = r.ours.evaluation;
  const auto& cgal = r.cgalDouble.evaluation;
  if (!ours || !cgal || ours->symmetryErrorResult.empty() || cgal->symmetryErrorResult.empty() ||
      !(cgal->rmsd > 0.0) || !(cgal->symmetryErrorResult.front() > 0.0))
    return "— | — | —";
  // Over seeds (geometric means) when --seeds ran more than one.
  const double sym = geometricMean(r.ours.seedSymmetry) / cgal->symmetryErrorResult.front();
  const double rmsd = geometricMean(r.ours.seedRmsd) / cgal->rmsd;
  std::vector<std::string> missed;
  if (sym > 0.5) missed.push_back("sym. err. > 0.5×");
  if (rmsd > 1.05) missed.push_back("RMSD > 1.05×");
  std::string verdict = "yes";
  if (!missed.empty()) {
    verdict = "**no**: ";
    for (std::size_t i = 0; i < missed.size(); ++i) verdict += (i ? ", " : "") + missed[i];
  }
  return format("%.2f×", sym) + " | " + format("%.2f×", rmsd) + " | " + verdict;
}

std::string markdown(const std::vector<RowResult>& rows, const BenchOptions& o,
                     const std::string& command, const RunLoad& load) {
  std::ostringstream s;
  s << "### Table 1: proxy growing beside the paper and CGAL 5.5 VSA\n\n";
  s << machineDescription(o.threads, load);
  s << "- command: `" << command << "`\n";
  s << "- " << o.iterations << " Lloyd iterations on both sides, " << o.maxPlanes
    << " detected plane(s) max, median of " << o.runs << " run(s); times in seconds";
  if (o.symmetry >= 0.0) s << "; ours with --symmetry " << o.symmetry;
  if (o.supportDistance)
    s << "; ours with the mirror support distance " << *o.supportDistance << " of the diagonal";
  s << "\n\n";

  // Timing table.
  s << "| model | #triangles | #proxies | paper (tri / proxies) | paper s | ours: proxy growing s"
       " | speed-up vs paper | ours: whole remesh s | CGAL K: partition s | CGAL K: whole s"
       " | CGAL 2K: partition s | CGAL 2K: whole s | detect s | targets met |\n";
  s << "|---|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
  for (const RowResult& r : rows) {
    if (!r.skipped.empty()) {
      s << "| " << r.spec.model << " | missing | " << r.spec.proxies << " | " << r.spec.paperModel
        << " | " << (r.spec.paperSeconds ? format("%.1f", *r.spec.paperSeconds) : "—")
        << " | — | — | — | — | — | — | — | — | not run: " << r.skipped << " |\n";
      continue;
    }
    const std::string speedup = r.spec.paperSeconds && r.ours.ran && r.ours.growingSeconds > 0.0
                                    ? format("%.0f×", *r.spec.paperSeconds / r.ours.growingSeconds)
                                    : "—";
    s << "| " << r.spec.model << " | " << r.inputFaces << " | " << r.spec.proxies << " | "
      << r.spec.paperModel << " | "
      << (r.spec.paperSeconds ? format("%.1f", *r.spec.paperSeconds) : "—") << " | "
      << timeCell(r.ours, r.ours.growingSeconds) << " | " << speedup << " | "
      << timeCell(r.ours, r.ours.wholeSeconds) << " | "
      << timeCell(r.cgalSame, r.cgalSame.growingSeconds) << " | "
      << timeCell(r.cgalSame, r.cgalSame.wholeSeconds) << " | "
      << timeCell(r.cgalDouble, r.cgalDouble.growingSeconds) << " | "
      << timeCell(r.cgalDouble, r.cgalDouble.wholeSeconds) << " | " << seconds(r.detectSeconds)
      << " | " << targetsCell(r) << " |\n";
  }

  // Quality table.
  s << "\n### Accuracy, symmetry and validity of the outputs\n\n";
  s << "RMSD and symmetry error relative to the input's bounding-box diagonal; the symmetry error is"
       " measured for the top detected plane (input column: the repaired input's own).";
  if (o.seeds > 1)
    s << " Ours: seed 0; the ours / CGAL 2K columns use the geometric means over seeds 0 … "
      << o.seeds - 1 << " (per seed in the notes).";
  s << "\n\n";
  s << "| model | input sym. err. | ours: faces | ours: RMSD | ours: sym. err. | ours: validity"
       " | CGAL K: faces | CGAL K: RMSD | CGAL K: sym. err. | CGAL K: validity"
       " | CGAL 2K: faces | CGAL 2K: RMSD | CGAL 2K: sym. err. | CGAL 2K: validity"
       " | ours / CGAL 2K: sym. err. | ours / CGAL 2K: RMSD | symmetry target met |\n";
  s << "|---|---:|---:|---:|---:|---|---:|---:|---:|---|---:|---:|---:|---|---:|---:|---|\n";
  for (const RowResult& r : rows) {
    if (!r.skipped.empty()) continue;
    s << "| " << r.spec.model << " | " << (r.planes.empty() ? "—" : sci(r.inputSymmetryError))
      << " | " << qualityCells(r.ours) << " | " << qualityCells(r.cgalSame) << " | "
      << qualityCells(r.cgalDouble) << " | " << symmetryTargetCells(r) << " |\n";
  }

  // Meshing alone: CGAL's partitions meshed by CGAL and by us.
  s << "\n### The meshing alone: CGAL's partitions triangulated by CGAL's `extract_mesh` and by ours\n\n";
  s << "The same CGAL partition (K and 2K proxies, plain L2,1) through both meshers, so the columns"
       " differ only by anchors, secondary points and triangulation. Ours: `extractMesh` with its"
       " defaults, the validity repair included (its seconds are ours alone).\n\n";
  s << "| model | CGAL K partition: CGAL faces | CGAL RMSD | CGAL validity | our faces | our RMSD"
       " | our validity | our meshing s | CGAL 2K partition: CGAL faces | CGAL RMSD | CGAL validity"
       " | our faces | our RMSD | our validity | our meshing s |\n";
  s << "|---|---:|---:|---|---:|---:|---|---:|---:|---:|---|---:|---:|---|---:|\n";
  auto meshingCells = [](const MethodFigures& m) {
    if (!m.evaluation || !m.oursOnPartition) return std::string("— | — | — | — | — | — | —");
    return std::to_string(m.outputFaces) + " | " + sci(m.evaluation->rmsd) + " | " + validity(m) + " | " +
           std::to_string(m.oursOnPartitionFaces) + " | " + sci(m.oursOnPartition->rmsd) + " | " +
           validity(m.oursOnPartition, m.oursOnPartitionRemark) + " | " + seconds(m.oursOnPartitionSeconds);
  };
  for (const RowResult& r : rows) {
    if (!r.skipped.empty()) continue;
    s << "| " << r.spec.model << " | " << meshingCells(r.cgalSame) << " | " << meshingCells(r.cgalDouble)
      << " |\n";
  }

  // Notes per row.
  s << "\nNotes per row:\n\n";
  for (const RowResult& r : rows) {
    if (!r.skipped.empty()) {
      s << "- " << r.spec.model << ": not run (" << r.skipped << ")\n";
      continue;
    }
    s << "- " << r.spec.model << ": " << r.planes.size() << " plane(s) detected";
    if (!r.planes.empty()) {
      const Plane& p = r.planes.front().plane;
      s << " (top: n = (" << format("%.3f", p.normal().x()) << ", " << format("%.3f", p.normal().y())
        << ", " << format("%.3f", p.normal().z()) << "), score " << format("%.3f", r.planes.front().score)
        << ")";
    }
    s << "; ours ran " << r.iterationsRun << " Lloyd iterations, " << r.teleports
      << " teleportations, " << r.ours.proxies << " proxies; CGAL kept " << r.cgalSame.proxies
      << " / " << r.cgalDouble.proxies << " proxies";
    if (!r.stages.empty()) {
      s << "; our stages (first run, s):";
      for (std::size_t i = 0; i < r.stages.size(); ++i)
        s << (i ? ", " : " ") << r.stages[i].stage << " " << format("%.2f", r.stages[i].seconds);
    }
    if (r.ours.seedRmsd.size() > 1) {
      s << "; ours over seeds 0 … " << r.ours.seedRmsd.size() - 1 << ", RMSD";
      for (double v : r.ours.seedRmsd) s << " " << sci(v);
      s << ", sym. err.";
      for (double v : r.ours.seedSymmetry) s << " " << sci(v);
    }
    for (const std::string& n : r.notes) s << "; " << n;
    if (!r.ours.failure.empty()) s << "; ours failed: " << r.ours.failure;
    if (!r.cgalSame.failure.empty()) s << "; CGAL K failed: " << r.cgalSame.failure;
    if (!r.cgalDouble.failure.empty()) s << "; CGAL 2K failed: " << r.cgalDouble.failure;
    s << "\n";
  }
  return s.str();
}

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Table 1 of the paper beside CGAL 5.5 VSA: timing, accuracy, symmetry, validity");
  BenchOptions o;
  app.add_option("--meshes", o.meshes, "folder of the shared meshes")->capture_default_str();
  app.add_option("--out", o.out, "also write the Markdown tables to this file");
  app.add_option("--runs", o.runs, "runs per measurement (the median is reported)")
      ->capture_default_str()->check(CLI::Range(1, 100));
  app.add_option("--max-planes", o.maxPlanes, "planes detected per model (the top one measures symmetry)")
      ->capture_default_str()->check(CLI::Range(1, 8));
  app.add_option("--iterations", o.iterations, "Lloyd iterations on both sides")
      ->capture_default_str()->check(CLI::Range(1, 1000));
  app.add_option("--threads", o.threads, "our worker threads (0 = all)")->capture_default_str();
  app.add_option("--samples", o.samples, "evaluation samples per surface")
      ->capture_default_str()->check(CLI::Range(100, 10000000));
  app.add_option("--rows", o.rows,
                 "comma-separated rows: bunny,igea,teapot,maxplanck,mask,nefertiti,sacrum "
                 "(table1, the default), spot,cow,suzanne,cheburashka,homer,fandisk (beyond), "
                 "or all");
  app.add_option("--seeds", o.seeds,
                 "ours: accuracy over seeds 0 ... N-1 (the target columns use geometric means)")
      ->capture_default_str()->check(CLI::Range(1, 100));
  app.add_option("--support-distance", o.supportDistance,
                 "ours: a face may pair with its mirror image within this x the diagonal "
                 "(given: instead of detection's per-face support)")
      ->check(CLI::Range(1e-6, 1.0));
  app.add_option("--symmetry", o.symmetry,
                 "ours: how far towards the mirror-symmetric surface, in [0, 1] (-1 = auto)")
      ->capture_default_str()
      ->check(CLI::Range(-1.0, 1.0));
  app.add_option("--proxies", o.proxies,
                 "override the rows' proxy counts (ours K, CGAL K and 2K; 0 = Table 1's)")
      ->check(CLI::Range(0, 1000000));
  CLI11_PARSE(app, argc, argv);

  std::string command;
  for (int i = 0; i < argc; ++i) command += (i ? " " : "") + std::string(argv[i]);

  try {
    ThreadLimit limit(o.threads);
    // Phase 1: the selected rows.
    const std::vector<RowSpec> all = table1Rows();
    std::vector<RowSpec> specs;
    for (const std::string& k : splitList(o.rows.empty() ? "table1" : o.rows)) {
      const bool group = k == "table1" || k == "beyond" || k == "all";
      for (const RowSpec& r : all)
        if (group ? k == "all" || r.inTable1 == (k == "table1") : r.key == k) specs.push_back(r);
      if (!group && (specs.empty() || specs.back().key != k))
        throw UsageError("--rows: unknown row '" + k + "'");
    }
    if (o.proxies > 0)
      for (RowSpec& spec : specs) spec.proxies = o.proxies;

    // Phase 2: measure every row.
    RunLoad load;
    load.loadAtStart = loadAverage();
    const auto start = Clock::now();
    std::vector<RowResult> rows;
    for (const RowSpec& spec : specs) rows.push_back(measureRow(spec, o));
    load.wallSeconds = secondsSince(start);
    load.cpuSeconds = processCpuSeconds();
    load.loadAtEnd = loadAverage();

    // Phase 3: print (and write) the tables.
    const std::string text = markdown(rows, o, command, load);
    std::cout << text << std::flush;
    if (!o.out.empty()) {
      std::ofstream out(o.out);
      out << text;
      if (!out) throw OutputError("cannot write " + o.out);
    }
  } catch (const Error& e) {
    std::cerr << "error: " << e.what() << std::endl;
    return static_cast<int>(e.exitCode());
  }
  return 0;
}
