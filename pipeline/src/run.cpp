// The pipeline. Phases: check outputs → read → repair → planes → remesh → attributes → write →
// evaluate → report. Outputs are written only after every computation succeeded, each atomically.
#include "symremesh/pipeline/run.h"

#include "symremesh/core/errors.h"
#include "symremesh/core/surface_mesh.h"
#include "symremesh/pipeline/atomic_file.h"
#include "symremesh/pipeline/attribute_transfer.h"
#include "symremesh/pipeline/mesh_io.h"
#include "symremesh/pipeline/pictures.h"
#include "symremesh/pipeline/planes_file.h"
#include "symremesh/pipeline/report.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <set>

namespace symremesh {
namespace {

// Faces of the budget per proxy of its partition.
constexpr int kFacesPerProxy = 16;
// An error target's first budget, and the margin of its one correction.
constexpr int kFirstErrorBudget = 1000;
constexpr double kErrorMargin = 1.05;

using Clock = std::chrono::steady_clock;

void checkOutputs(const RunOptions& o, bool outputRequired) {
  std::vector<std::string> outputs;
  if (o.remesh && (outputRequired || !o.output.empty())) {
    if (o.output.empty()) throw UsageError("an output mesh is required (-o FILE)");
    if (meshFormatFromPath(o.output) == MeshFormat::kStl) {
      throw UsageError(o.output + ": STL output is not supported; use .ply, .obj, .off, .gltf or .glb");
    }
    outputs.push_back(o.output);
  }
  for (const std::string* p : {&o.planesOut, &o.reportPath, &o.proxyMap, &o.transformDump})
    if (!p->empty()) outputs.push_back(*p);
  if (!o.renderFolder.empty()) {
    for (const char* name : {"input.png", "proxies.png", "result.png", "symmetry.png"})
      outputs.push_back((std::filesystem::path(o.renderFolder) / name).string());
  }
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

// The proxy count for a budget of `faces` (the proxy map's patches; the collapses to a budget do
// not keep the patch borders).
int proxiesForFaces(int faces, int inputFaces) {
  return std::clamp(faces / kFacesPerProxy, 1, std::max(1, inputFaces));
}

std::vector<Plane> plainPlanes(const std::vector<SymmetryPlane>& planes) {
  std::vector<Plane> out;
  for (const auto& p : planes) out.push_back(p.plane);
  return out;
}

// Whether the run shows the partition itself or asks for its Lloyd iterations (RunOptions::
// lloydWithBudget): with a budget, only then do they run.
bool partitionShown(const RunOptions& o) {
  return o.lloydWithBudget || !o.proxyMap.empty() || !o.renderFolder.empty();
}

// A face budget: one partition with a proxy count the budget leaves room for, then collapses
// that stop at the budget (the meshing's targetFaces).
RemeshResult remeshToFaces(const SurfaceMesh& mesh, const std::vector<SymmetryPlane>& planes,
                           const RunOptions& o, const ProgressCallback& progress, nlohmann::json& record) {
  RemeshOptions ro = o.remeshOptions;
  // A budget above the input's face count asks for no simplification: the output has at most the
  // input's faces (the split at the planes adds some).
  const int inputFaces = static_cast<int>(mesh.number_of_faces());
  const int budget = std::min(o.targetFaces, inputFaces);
  ro.partition.proxies = proxiesForFaces(budget, inputFaces);
  ro.meshing.targetFaces = budget;
  if (!partitionShown(o)) ro.partition.iterations = 0;
  RemeshResult r = remeshSurface(mesh, planes, ro, progress);
  record = {{"kind", "faces"},
            {"requested", o.targetFaces},
            {"budget", budget},
            {"proxies", ro.partition.proxies},
            {"faces", static_cast<int>(r.mesh.number_of_faces())},
            {"reached", r.meshing.collapse.reachedTarget}};
  return r;
}

// An error target: one partition; the collapses to a first budget, then at most one correction
// of the budget from the RMSD reached (an approximation's error falls about as 1 / faces), on the
// same partition. The fewer faces of the two that meet the target win.
RemeshResult remeshToError(const SurfaceMesh& mesh, const IndexedMesh& input,
                           const std::vector<SymmetryPlane>& planes, const RunOptions& o,
                           const ProgressCallback& progress, const std::function<void(const std::string&)>& say,
                           nlohmann::json& record) {
  EvaluateOptions quick = o.evaluation;
  quick.samples = std::min(quick.samples, 20000);
  quick.selfIntersections = false;
  const std::vector<Plane> plain = plainPlanes(planes);
  const int inputFaces = static_cast<int>(mesh.number_of_faces());
  int faces = std::min(inputFaces, kFirstErrorBudget);
  RemeshOptions ro = o.remeshOptions;
  ro.partition.proxies = proxiesForFaces(faces, inputFaces);
  ro.meshing.targetFaces = faces;
  if (!partitionShown(o)) ro.partition.iterations = 0;
  RemeshResult r = remeshSurface(mesh, planes, ro, progress);
  double rmsd = evaluate(input, toIndexedMesh(r.mesh), plain, quick).rmsd;
  nlohmann::json steps = nlohmann::json::array({{{"faces", r.mesh.number_of_faces()}, {"rmsd", rmsd}}});
  say("error target: " + std::to_string(r.mesh.number_of_faces()) + " faces -> RMSD " + std::to_string(rmsd));
  const int corrected = std::clamp(static_cast<int>(std::ceil(faces * rmsd / o.targetError * kErrorMargin)), 4, inputFaces);
  if (corrected != faces && (rmsd > o.targetError || corrected < faces)) {
    // The same partition, another budget: only the meshing runs again.
    MeshingOptions meshing = ro.meshing;
    meshing.targetFaces = corrected;
    const bool paired = r.symmetry.amount > 0.0 && r.partition.mirror.plane >= 0;
    MeshingResult again = extractMesh(r.partition.partition, meshing, progress, paired ? &mesh : nullptr);
    const double again_rmsd = evaluate(input, toIndexedMesh(again.mesh), plain, quick).rmsd;
    steps.push_back({{"faces", again.mesh.number_of_faces()}, {"rmsd", again_rmsd}});
    say("error target: " + std::to_string(again.mesh.number_of_faces()) + " faces -> RMSD " +
        std::to_string(again_rmsd));
    const bool firstMeets = rmsd <= o.targetError, againMeets = again_rmsd <= o.targetError;
    if (againMeets || !firstMeets) {
      r.mesh = std::move(again.mesh);
      r.timings.insert(r.timings.end(), again.report.timings.begin(), again.report.timings.end());
      r.meshing = std::move(again.report);
      r.faceProxy = std::move(again.faceProxy);
      r.facePairedPlanes = std::move(again.facePairedPlanes);
      rmsd = again_rmsd;
      faces = corrected;
    }
  }
  record = {{"kind", "error"},
            {"requested", o.targetError},
            {"proxies", ro.partition.proxies},
            {"faces", static_cast<int>(r.mesh.number_of_faces())},
            {"rmsd", rmsd},
            {"reached", rmsd <= o.targetError},
            {"steps", steps}};
  return r;
}

RemeshResult remeshToTarget(const SurfaceMesh& mesh, const IndexedMesh& input,
                            const std::vector<SymmetryPlane>& planes, const RunOptions& o,
                            const ProgressCallback& progress, const std::function<void(const std::string&)>& say,
                            nlohmann::json& record) {
  if (o.target == TargetKind::kFaces) return remeshToFaces(mesh, planes, o, progress, record);
  if (o.target == TargetKind::kError) return remeshToError(mesh, input, planes, o, progress, say, record);
  return remeshSurface(mesh, planes, o.remeshOptions, progress);
}

void validateRunOptions(const RunOptions& o) {
  o.repair.validate();
  if (o.planeSource == PlaneSource::kDetect) o.detect.validate();
  if (o.remesh) o.remeshOptions.validate();
  if (o.target == TargetKind::kFaces && o.targetFaces < 4) throw UsageError("--faces must be at least 4");
  if (o.target == TargetKind::kError && !(o.targetError > 0.0 && o.targetError < 1.0)) {
    throw UsageError("--error must be in (0, 1) (a fraction of the bounding-box diagonal)");
  }
  if (o.evaluate) o.evaluation.validate();
}

// Everything after the read: repair → planes → remesh → evaluate → pictures → write → report.
// `timings` holds the stages before (the read, for a file).
RunResult runOnSoup(const IndexedMesh& soup, const MeshAttributes& soupAttributes, const RunOptions& o,
                    Clock::time_point start,
                    std::vector<StageTiming> timings, const ProgressCallback& progress,
                    const LogCallback& log) {
  auto say = [&log](const std::string& line) {
    if (log) log(line);
  };
  RunResult result;
  nlohmann::json& report = result.report;
  report["input"] = o.input;
  Clock::time_point t0;

  // Repair.
  for (const std::string& w : soupAttributes.warnings) say("warning: " + o.input + ": " + w);
  t0 = Clock::now();
  reportProgress(progress, "repair", 0.0);
  RepairResult repaired = [&] {
    try {
      RepairResult r = repairMesh(soup, o.repair);
      if (o.remesh) checkFacesAtOnePoint(r.mesh);  // before the detection's time is spent
      return r;
    } catch (const InputError& e) {
      throw InputError(o.input + ": " + e.what());
    }
  }();
  reportProgress(progress, "repair", 1.0);
  timings.push_back({"repair", secondsSince(t0)});
  say(repaired.report.summary());
  report["repair"] = toJson(repaired.report);
  const IndexedMesh input = toIndexedMesh(repaired.mesh);
  const MeshAttributes inputAttributes = o.attributes ? repairedAttributes(soupAttributes, repaired) : MeshAttributes{};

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
    nlohmann::json target;
    remeshed = remeshToTarget(repaired.mesh, input, planes, o, progress, say, target);
    if (!target.is_null()) report["target"] = target;
    timings.push_back({"remesh", secondsSince(t0)});
    output = toIndexedMesh(remeshed.mesh);
    std::vector<std::string> warnings = remeshed.partition.warnings;
    // Not a simplification: too many proxies for this mesh (a coarse soup, or one of many
    // components, each of which needs a proxy).
    if (output.numFaces() >= input.numFaces())
      warnings.push_back("the output has " + std::to_string(output.numFaces()) +
                         " faces, no fewer than the input's " + std::to_string(input.numFaces()) +
                         ": fewer proxies would simplify it");
    for (const std::string& w : warnings) say("warning: " + w);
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
    report["remesh"] = {{"proxies_requested", o.target == TargetKind::kProxies
                                                  ? o.remeshOptions.partition.proxies
                                                  : report["target"]["proxies"].get<int>()},
                        {"proxies", proxies},
                        {"symmetric_proxies", symmetric},
                        {"patches_per_proxy", patchCounts},
                        {"iterations", remeshed.partition.iterations},
                        {"teleports", remeshed.partition.teleports},
                        {"energy", remeshed.partition.energyPerIteration},
                        {"alpha", o.remeshOptions.partition.alpha},
                        {"support_distance", o.remeshOptions.partition.supportDistance},
                        // The move towards the midway surface computes its support on the moved surface.
                        {"support_from_planes", o.remeshOptions.partition.supportFromPlanes &&
                                                    !(remeshed.symmetry.amount > 0.0)},
                        {"symmetry",
                         {{"amount", remeshed.symmetry.amount},
                          {"planes_used", remeshed.symmetry.planesUsed},
                          {"reason", remeshed.symmetry.reason},
                          {"moved_vertices", remeshed.blend.movedVertices},
                          {"limited_vertices", remeshed.blend.limitedVertices},
                          {"rms_move", remeshed.blend.rmsMove},
                          {"max_move", remeshed.blend.maxMove}}},
                        {"mirror",
                         {{"tolerance", remeshed.partition.mirror.tolerance},
                          {"coverage", remeshed.partition.mirror.coverage},
                          {"plane", remeshed.partition.mirror.plane},
                          {"components", remeshed.partition.mirror.components},
                          {"area", remeshed.partition.mirror.area},
                          {"twinned", remeshed.partition.mirror.twinned},
                          {"total_components", remeshed.partition.mirror.totalComponents},
                          {"rejected", remeshed.partition.mirror.rejected}}},
                        {"warnings", warnings},
                        {"timings", toJson(remeshed.timings)}};
    const MeshingReport& m = remeshed.meshing;
    const CollapseReport& c = m.collapse;
    report["meshing"] = {{"target_faces", o.remeshOptions.meshing.targetFaces},
                         {"chord_error", o.remeshOptions.meshing.chordError},
                         {"anchors", m.anchors},
                         {"secondary_points", m.secondaryPoints},
                         {"paired_vertices", m.pairedVertices},
                         {"collapse",
                          {{"input_faces", c.inputFaces},
                           {"output_faces", c.outputFaces},
                           {"collapses", c.collapses},
                           {"mirrored_operations", c.mirroredOperations},
                           {"structure_faces", c.structureFaces},
                           {"reached_target", c.reachedTarget},
                           {"refused_topology", c.refusedTopology},
                           {"refused_geometry", c.refusedGeometry},
                           {"refused_intersection", c.refusedIntersection}}},
                         {"fit",
                          {{"steps", m.fit.steps},
                           {"mirror_groups", m.fit.mirrorGroups},
                           {"halved_moves", m.fit.halvedMoves},
                           {"objective_before", m.fit.objectiveBefore},
                           {"objective_after", m.fit.objectiveAfter}}},
                         {"notes", m.notes}};
  }

  // Evaluate.
  if (o.remesh && o.evaluate) {
    t0 = Clock::now();
    reportProgress(progress, "evaluate", 0.0);
    // The faces of proxies that pair across each plane (the 1e-6 target is on them).
    std::vector<std::vector<char>> paired(planes.size(), std::vector<char>(output.numFaces(), 0));
    for (std::size_t k = 0; k < planes.size() && k < 32; ++k)
      for (std::size_t f = 0; f < output.numFaces() && f < remeshed.facePairedPlanes.size(); ++f)
        paired[k][f] = remeshed.facePairedPlanes[f] >> k & 1;
    report["evaluate"] = toJson(evaluate(input, output, plainPlanes(planes), o.evaluation, paired));
    timings.push_back({"evaluate", secondsSince(t0)});
  }

  // Pictures: plain VSA at twice the proxies beside the symmetric result (paper Figure 1).
  std::vector<std::string> pictures;
  if (o.remesh && !o.renderFolder.empty()) {
    t0 = Clock::now();
    reportProgress(progress, "pictures", 0.0);
    RemeshOptions plainOptions = o.remeshOptions;
    plainOptions.partition.proxies = 2 * static_cast<int>(remeshed.partition.partition.proxies.size());
    const RemeshResult plain = remeshSurface(repaired.mesh, {}, plainOptions, {});
    RenderOptions view;
    view.view = RenderView::named("front");
    pictures = writeRunPictures(o.renderFolder, input, plainPlanes(planes), remeshed, plain, o.overwrite, view);
    report["pictures"] = pictures;
    timings.push_back({"pictures", secondsSince(t0)});
  }

  // Vertex colours and normals, from the input at the output's vertices.
  AttributeTransferResult carried;
  if (o.remesh && (!inputAttributes.vertexColors.empty() || !inputAttributes.vertexNormals.empty())) {
    t0 = Clock::now();
    reportProgress(progress, "attributes", 0.0);
    carried = transferAttributes(input, inputAttributes, output, plainPlanes(planes));
    timings.push_back({"attributes", secondsSince(t0)});
  }
  report["attributes"] = {{"colors", !carried.attributes.vertexColors.empty()},
                          {"normals", !carried.attributes.vertexNormals.empty()},
                          {"mirrored_normals", carried.mirroredNormals},
                          {"dropped", !o.attributes && (!soupAttributes.vertexColors.empty() ||
                                                        !soupAttributes.vertexNormals.empty())}};

  // Write (each atomically; only now that everything has succeeded).
  t0 = Clock::now();
  if (o.remesh && !o.output.empty()) writeMeshFile(o.output, output, carried.attributes);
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
  result.output = std::move(output);
  result.faceProxy = std::move(remeshed.faceProxy);
  return result;
}

}  // namespace

RunResult runPipeline(const RunOptions& o, const ProgressCallback& progress, const LogCallback& log) {
  const Clock::time_point start = Clock::now();
  // Validate everything before any work.
  validateRunOptions(o);
  checkOutputs(o, true);
  const Clock::time_point t0 = Clock::now();
  reportProgress(progress, "read", 0.0);
  MeshAttributes soupAttributes;
  const IndexedMesh soup = readMeshFile(o.input, soupAttributes);
  return runOnSoup(soup, soupAttributes, o, start, {{"read", secondsSince(t0)}}, progress, log);
}

RunResult runPipelineOnMesh(const IndexedMesh& soup, const RunOptions& o, const ProgressCallback& progress,
                            const LogCallback& log) {
  const Clock::time_point start = Clock::now();
  validateRunOptions(o);
  checkOutputs(o, false);
  return runOnSoup(soup, MeshAttributes{}, o, start, {}, progress, log);
}

void resolveDependentOptions(RunOptions& o) {
  o.detect.coarseGridSize = std::min(o.detect.coarseGridSize, o.detect.gridSize);
  o.evaluation.supportDistance = o.remeshOptions.partition.supportDistance;
}

}  // namespace symremesh
