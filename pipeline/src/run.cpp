// The pipeline. Phases: check outputs → read → repair → planes → remesh → write → evaluate →
// report. Outputs are written only after every computation succeeded, each atomically.
#include "symremesh/pipeline/run.h"

#include "symremesh/core/errors.h"
#include "symremesh/core/surface_mesh.h"
#include "symremesh/pipeline/atomic_file.h"
#include "symremesh/pipeline/mesh_io.h"
#include "symremesh/pipeline/planes_file.h"
#include "symremesh/pipeline/report.h"

#include <chrono>
#include <filesystem>
#include <set>

namespace symremesh {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

void checkOutputs(const RunOptions& o) {
  std::vector<std::string> outputs;
  if (o.remesh) {
    if (o.output.empty()) throw UsageError("an output mesh is required (-o FILE)");
    if (meshFormatFromPath(o.output) == MeshFormat::kStl) {
      throw UsageError(o.output + ": STL output is not supported; use .ply, .obj or .off");
    }
    outputs.push_back(o.output);
  }
  for (const std::string* p : {&o.planesOut, &o.reportPath, &o.proxyMap, &o.transformDump})
    if (!p->empty()) outputs.push_back(*p);
  if (!o.proxyMap.empty() && meshFormatFromPath(o.proxyMap) != MeshFormat::kPly) {
    throw UsageError(o.proxyMap + ": the proxy map is written as PLY (use a .ply name)");
  }
  std::set<std::string> seen;
  std::error_code ec;
  const std::string input = std::filesystem::weakly_canonical(o.input, ec).string();
  for (const std::string& p : outputs) {
    const std::string canon = std::filesystem::weakly_canonical(p, ec).string();
    if (canon == input) throw OutputError(p + ": refusing to overwrite the input file");
    if (!seen.insert(canon).second) throw UsageError(p + ": given for two different outputs");
    checkOutputPath(p, o.overwrite);
  }
}

nlohmann::json planesDocument(const std::vector<SymmetryPlane>& planes, const RunOptions& o,
                              const std::vector<StageTiming>& timings, long faces) {
  nlohmann::json doc;
  doc["planes"] = planesToJson(planes);
  doc["input"] = o.input;
  doc["faces"] = faces;
  doc["grid"] = o.detect.gridSize;
  doc["timings"] = toJson(timings);
  doc["generator"] = "symremesh";
  return doc;
}

std::vector<Plane> plainPlanes(const std::vector<SymmetryPlane>& planes) {
  std::vector<Plane> out;
  for (const auto& p : planes) out.push_back(p.plane);
  return out;
}

}  // namespace

RunResult runPipeline(const RunOptions& o, const ProgressCallback& progress, const LogCallback& log) {
  auto say = [&log](const std::string& line) {
    if (log) log(line);
  };
  const Clock::time_point start = Clock::now();
  // Validate everything before any work.
  o.repair.validate();
  if (o.planeSource == PlaneSource::kDetect) o.detect.validate();
  if (o.remesh) o.remeshOptions.validate();
  if (o.evaluate) o.evaluation.validate();
  checkOutputs(o);

  RunResult result;
  nlohmann::json& report = result.report;
  std::vector<StageTiming> timings;
  report["input"] = o.input;

  // Read and repair.
  Clock::time_point t0 = Clock::now();
  reportProgress(progress, "read", 0.0);
  const IndexedMesh soup = readMeshFile(o.input);
  timings.push_back({"read", secondsSince(t0)});
  t0 = Clock::now();
  reportProgress(progress, "repair", 0.0);
  RepairResult repaired = [&] {
    try {
      return repairMesh(soup, o.repair);
    } catch (const InputError& e) {
      throw InputError(o.input + ": " + e.what());
    }
  }();
  reportProgress(progress, "repair", 1.0);
  timings.push_back({"repair", secondsSince(t0)});
  say(repaired.report.summary());
  report["repair"] = toJson(repaired.report);
  const IndexedMesh input = toIndexedMesh(repaired.mesh);

  // Planes.
  std::vector<SymmetryPlane> planes;
  std::vector<StageTiming> detectTimings;
  DetectResult detected;
  if (o.planeSource == PlaneSource::kDetect) {
    t0 = Clock::now();
    DetectOptions d = o.detect;
    d.keepTransform = !o.transformDump.empty();
    detected = detectSymmetries(input, d, progress);
    planes = detected.planes;
    detectTimings = detected.timings;
    timings.push_back({"detect", secondsSince(t0)});
  } else if (o.planeSource == PlaneSource::kGiven) {
    planes = o.givenPlanes;
  }
  report["planes"] = planesToJson(planes);
  report["plane_source"] = o.planeSource == PlaneSource::kDetect ? "detect"
                           : o.planeSource == PlaneSource::kGiven ? "given" : "none";
  report["detect_timings"] = toJson(detectTimings);

  // Remesh.
  RemeshResult remeshed;
  IndexedMesh output;
  if (o.remesh) {
    t0 = Clock::now();
    remeshed = remeshSurface(repaired.mesh, planes, o.remeshOptions, progress);
    timings.push_back({"remesh", secondsSince(t0)});
    for (const std::string& w : remeshed.partition.warnings) say("warning: " + w);
    output = toIndexedMesh(remeshed.mesh);
    const Partition& part = remeshed.partition.partition;
    // Proxies and patches.
    const int proxies = static_cast<int>(part.proxies.size());
    std::vector<std::set<int>> patches(proxies);
    for (std::size_t f = 0; f < part.faceProxy.size(); ++f)
      if (part.faceProxy[f] >= 0) patches[part.faceProxy[f]].insert(part.faceTransform[f]);
    int symmetric = 0;
    std::vector<int> patchCounts;
    for (const auto& s : patches) {
      patchCounts.push_back(static_cast<int>(s.size()));
      symmetric += s.size() > 1;
    }
    report["remesh"] = {{"proxies_requested", o.remeshOptions.partition.proxies},
                        {"proxies", proxies},
                        {"symmetric_proxies", symmetric},
                        {"patches_per_proxy", patchCounts},
                        {"iterations", remeshed.partition.iterations},
                        {"teleports", remeshed.partition.teleports},
                        {"energy", remeshed.partition.energyPerIteration},
                        {"alpha", o.remeshOptions.partition.alpha},
                        {"warnings", remeshed.partition.warnings},
                        {"timings", toJson(remeshed.timings)}};
    const MeshingReport& m = remeshed.meshing;
    report["meshing"] = {{"anchors", m.anchors},
                         {"mirrored_anchors", m.mirroredAnchors},
                         {"secondary_points", m.secondaryPoints},
                         {"flips", m.flips},
                         {"repairs_added_points", m.repairsAddedPoints},
                         {"repairs_retriangulated", m.repairsRetriangulated},
                         {"repair_rounds", m.repairRounds},
                         {"fell_back_to_input", m.fellBackToInput},
                         {"valid", m.valid},
                         {"notes", m.notes}};
  }

  // Evaluate.
  if (o.remesh && o.evaluate) {
    t0 = Clock::now();
    reportProgress(progress, "evaluate", 0.0);
    report["evaluate"] = toJson(evaluate(input, output, plainPlanes(planes), o.evaluation));
    timings.push_back({"evaluate", secondsSince(t0)});
  }

  // Write (each atomically; only now that everything has succeeded).
  t0 = Clock::now();
  if (o.remesh) writeMeshFile(o.output, output);
  if (!o.proxyMap.empty() && o.remesh) {
    const Partition& part = remeshed.partition.partition;
    MeshAttributes a;
    a.faceIdName = "proxy";
    a.faceIds = part.faceProxy;
    for (int p : part.faceProxy) a.faceColors.push_back(idColor(p));
    writeMeshFile(o.proxyMap, toIndexedMesh(part.split.mesh), a);
  }
  if (!o.transformDump.empty()) {
    writeFileAtomically(o.transformDump, [&](std::ostream& out) { writeTransform(detected.transform, out); });
  }
  if (!o.planesOut.empty()) {
    writeTextFileAtomically(o.planesOut,
                            planesDocument(planes, o, detectTimings, repaired.report.outputFaces).dump(2) + "\n");
  }
  timings.push_back({"write", secondsSince(t0)});
  timings.push_back({"total", secondsSince(start)});
  report["timings"] = toJson(timings);
  if (o.remesh) report["output"] = {{"path", o.output}, {"vertices", output.numVertices()}, {"faces", output.numFaces()}};
  if (!o.reportPath.empty()) writeTextFileAtomically(o.reportPath, report.dump(2) + "\n");
  result.planes = std::move(planes);
  return result;
}

}  // namespace symremesh
