// Symmetric meshing of a partition, one call over the stages: anchors + correspondences (§3.3,
// §3.5), chords + secondary points (§3.3), the Dijkstra dual (§3.4), per-proxy edge flips (§3.4),
// then validity checks with local repair until the output is a valid mesh (issue 5).
#include "symremesh/remesh/meshing.h"

#include "symremesh/core/errors.h"
#include "symremesh/remesh/anchor_clusters.h"
#include "symremesh/remesh/anchors.h"
#include "symremesh/remesh/chords.h"
#include "symremesh/remesh/edge_flips.h"
#include "symremesh/remesh/edge_removal.h"
#include "symremesh/remesh/face_intersections.h"
#include "symremesh/remesh/mesh_validity.h"
#include "symremesh/remesh/patch_mesh.h"
#include "symremesh/remesh/triangulate.h"
#include "symremesh/remesh/vertex_fit.h"

#include <chrono>
#include <future>
#include <limits>
#include <memory>
#include <optional>
#include <utility>

namespace symremesh {
namespace {

constexpr int kDeviationRounds = 8;  // refinement rounds spent on lost features at most
constexpr int kEdgeRemovalAttempts = 4;  // edge removals tried, freezing what broke the last one
constexpr int kFallbackDominance = 20;   // repair points per placed point that make the output a
                                         // fallback (the retry without the projection limit)
// Input faces this close (x diagonal) to an output self-intersection are tested for their own: an
// output triangle lies within the approximation error of the faces it replaces.
constexpr double kInputIntersectionMargin = 0.02;

SurfaceMesh outputMesh(const MeshPoints& points, const DualMesh& dual) {
  IndexedMesh out;
  std::vector<int> index(points.size(), -1);
  for (const auto& t : dual.faces) {
    std::array<int, 3> face{};
    for (int k = 0; k < 3; ++k) {
      if (index[t[k]] < 0) {
        index[t[k]] = static_cast<int>(out.positions.size());
        out.positions.push_back(points.points[t[k]].position);
      }
      face[k] = index[t[k]];
    }
    out.triangles.push_back(face);
  }
  return toSurfaceMesh(out);
}

}  // namespace

void MeshingOptions::validate() const {
  if (!(chordError > 0.0)) throw UsageError("meshing: chordError must be > 0");
  if (!(anchorMatchDistance >= 0.0)) throw UsageError("meshing: anchorMatchDistance must be >= 0");
  if (!(anchorClusterLength >= 0.0)) throw UsageError("meshing: anchorClusterLength must be >= 0");
  if (!(needleAngle >= 0.0 && needleAngle <= 30.0))
    throw UsageError("meshing: needleAngle must be in [0, 30] degrees");
  if (!(minPatchFraction >= 0.0 && minPatchFraction < 1.0))
    throw UsageError("meshing: minPatchFraction must be in [0, 1)");
  if (maxRepairRounds < 0) throw UsageError("meshing: maxRepairRounds must be >= 0");
  if (!(maxDeviation >= 0.0)) throw UsageError("meshing: maxDeviation must be >= 0");
  if (!(maxProjection >= 0.0)) throw UsageError("meshing: maxProjection must be >= 0");
  fit.validate();
}

namespace {

// Edge removal on a valid dual, checked: the points of what a removal broke are frozen and the
// removal runs again from the valid dual, a few times, then not at all.
void removeNeedles(const PatchMesh& mesh, const ChordSet& chords, const MeshPoints& points,
                   const MeshingOptions& options, bool checkIntersections, double maxDeviation,
                   DualMesh& dual, MeshingReport& report) {
  const DualMesh before = dual;
  std::vector<char> frozen(points.size(), 0);
  ValidityCheck check;
  for (int attempt = 0; attempt < kEdgeRemovalAttempts; ++attempt) {
    dual = before;
    const EdgeRemovalReport removal = removeNeedleEdges(
        mesh, points, options.needleAngle, options.chordError * mesh.diagonal, frozen, dual);
    if (removal.removed == 0) {
      report.needlesLeft = removal.left;
      return;
    }
    check = checkDualMesh(mesh, chords, points, dual, checkIntersections, maxDeviation);
    if (check.valid()) {
      report.removedEdges += removal.removed;
      report.mirroredRemovals += removal.mirroredPairs;
      report.needlesLeft = removal.left;
      return;
    }
    std::vector<char> bad(points.size(), 0);
    for (int p : check.badPoints) bad[p] = 1;
    for (int p : check.intersectingPoints) bad[p] = 1;
    int newlyFrozen = 0;
    for (int p = 0; p < points.size(); ++p)
      if (bad[dual.resolve(p)] && !frozen[p]) frozen[p] = 1, ++newlyFrozen;
    if (newlyFrozen == 0) break;
  }
  dual = before;
  report.edgeRemovalUndone = true;
  report.notes.push_back("edge removal undone, it broke the output: " + check.summary());
}

MeshingResult meshOnce(const Partition& partition, const MeshingOptions& options,
                       const ProgressCallback& progress) {
  MeshingResult result;
  MeshingReport& report = result.report;
  StageClock clock(report.timings);

  // The fit's target (tree, normals, samples of the input) is built on a thread of its own
  // meanwhile: on a large input it costs as much as a fit step.
  std::future<std::unique_ptr<VertexFitTarget>> fitTarget;
  if (options.fit.iterations > 0) {
    fitTarget = std::async(std::launch::async, [&partition] {
      return std::make_unique<VertexFitTarget>(toIndexedMesh(partition.split.mesh));
    });
  }

  // Phase 1: the flattened partition.
  reportProgress(progress, "meshing", 0.0);
  const PatchMesh mesh = [&] {
    PatchMesh m = buildPatchMesh(partition, options.minPatchFraction, options.mirrorLabels);
    m.maxProjection = options.maxProjection * m.diagonal;
    return m;
  }();
  clock.lap("meshing: patches");

  // Phase 2: anchors, chords, correspondences, secondary points.
  std::vector<char> isAnchor = findAnchorVertices(mesh, options.planeAnchors);
  ChordSet chords = traceChords(mesh, isAnchor);
  MeshPoints points = placeAnchors(mesh, isAnchor, options.anchorMatchDistance);
  if (options.anchorClusterLength > 0.0) {
    report.mergedAnchors = mergeAnchorClusters(mesh, chords, points, options.anchorClusterLength,
                                               options.anchorMatchDistance);
  }
  matchChords(mesh, points, chords, options.anchorMatchDistance);
  report.anchors = points.size();
  for (const MeshPoint& p : points.points) report.mirroredAnchors += p.partner >= 0 ? 1 : 0;
  placeSecondaryPoints(mesh, options.chordError, options.dihedralWeight, chords, points);
  report.secondaryPoints = points.size() - report.anchors;
  for (const MeshPoint& p : points.points)
    if (mesh.maxProjection > 0.0 &&
        (p.position - mesh.positions[p.vertex]).norm() >= (1.0 - 1e-9) * mesh.maxProjection)
      report.limitedProjections += 1;
  clock.lap("meshing: anchors and chords");
  reportProgress(progress, "meshing", 0.3);

  // Phase 3: dual triangulation, flips, check; repair locally until valid. Self-intersections
  // that persist are excused once the input itself turns out to self-intersect.
  RepairState repair;
  DualMesh dual;
  bool checkIntersections = options.checkSelfIntersections;
  // A follower that breaks while its lead does not stops copying the lead.
  std::vector<char> replayAllowed(mesh.patches.size(), 1);
  std::optional<std::pair<MeshPoints, DualMesh>> lastValid;  // valid but for lost features
  int deviationRounds = 0;
  for (int round = 0;; ++round) {
    mirrorPartners(mesh, points);
    const VertexLabels labels = labelVertices(mesh, chords, points);
    dual = dualTriangles(mesh, labels);
    mirrorFollowingPatches(mesh, chords, points, dual, replayAllowed);
    if (options.flipEdges) report.flips += flipEdgesPerPatch(mesh, points, dual);
    report.collapses += collapseDegenerateFaces(mesh, points, dual);
    ValidityCheck check = checkDualMesh(mesh, chords, points, dual, checkIntersections, options.maxDeviation);
    report.repairRounds = round;
    if (check.valid()) {
      report.valid = true;
      break;
    }
    // Valid but for a lost feature: keep this mesh, refine a few rounds, and come back to it if
    // the refinement breaks what the repair cannot mend.
    ValidityCheck withoutDeviation = check;
    withoutDeviation.deviatingPatches = 0;
    if (withoutDeviation.valid()) {
      lastValid.emplace(points, dual);
      if (++deviationRounds > kDeviationRounds) break;
    }
    {
      std::vector<char> bad(mesh.patches.size(), 0);
      for (int p : check.badPatches) bad[p] = 1;
      for (int a = 0; a < static_cast<int>(mesh.patches.size()); ++a)
        for (int b : mesh.patches[a].mirror)
          if (b > a && bad[b] && !bad[a]) replayAllowed[a] = 0;
    }
    if (round == 0) {
      report.notes.push_back("dual triangulation needed repair: " + check.summary());
    }
    // Checked at every self-intersecting round, near the intersecting triangles only: repairs of
    // intersections the input has too (points off the mirror image, teapot: 236 in two rounds)
    // would break the symmetry for nothing.
    if (check.selfIntersections > 0 &&
        selfIntersectsNear(partition.split.mesh, check.intersectionBoxes,
                           kInputIntersectionMargin * mesh.diagonal)) {
      report.inputSelfIntersects = true;
      report.notes.push_back(
          "the input self-intersects where the output does: self-intersections of the output are "
          "not repaired");
      checkIntersections = false;
      continue;
    }
    if (round >= options.maxRepairRounds ||
        repairAtDefects(mesh, labels, check, chords, points, repair) == 0) {
      if (lastValid) break;
      report.notes.push_back("repair did not converge (" + check.summary() +
                             "): the output is the input mesh");
      report.fellBackToInput = true;
      break;
    }
    reportProgress(progress, "meshing", 0.3 + 0.6 * round / (options.maxRepairRounds + 1.0));
  }
  bool deviationExcused = false;
  if (!report.valid && !report.fellBackToInput && lastValid) {
    points = std::move(lastValid->first);
    dual = std::move(lastValid->second);
    report.valid = true;
    deviationExcused = true;
    report.notes.push_back("some patches stay farther than maxDeviation from the input");
  }
  report.repairsAddedPoints = repair.addedPoints;
  report.repairsRetriangulated = repair.retriangulated;
  report.fullFallbacks = repair.fullFallbacks;
  clock.lap("meshing: triangulate and repair");

  // Phase 3b: edge removal of the needles (a lost feature the repair excused stays excused).
  const bool removeEdges = report.valid && !report.fellBackToInput && options.needleAngle > 0.0;
  const double removalDeviation = deviationExcused ? 0.0 : options.maxDeviation;
  if (removeEdges) {
    removeNeedles(mesh, chords, points, options, checkIntersections, removalDeviation, dual,
                  report);
    clock.lap("meshing: edge removal");
  }

  // Phase 4: the vertex fit, each step vetted by the geometric checks (degenerate faces, and
  // self-intersections where they are checked); then the edge removal once more, on the needles
  // the fit made, and one more fit step if it removed any.
  if (report.valid && !report.fellBackToInput && options.fit.iterations > 0) {
    std::vector<Vec3> positions(points.size());
    for (int p = 0; p < points.size(); ++p) positions[p] = points.points[p].position;
    const std::unique_ptr<VertexFitTarget> surface = fitTarget.get();
    auto fit = [&](int iterations) {
      MeshPoints trial = points;
      // Moves keep the connectivity, so only the geometric checks can fail; a retry moves a few
      // groups back, so the intersection test re-tests only their faces.
      IncrementalIntersections intersections(dual.faces);
      const BrokenVertices broken = [&](const std::vector<Vec3>& candidate) {
        for (int p = 0; p < trial.size(); ++p) trial.points[p].position = candidate[p];
        return geometricDefectPoints(trial, dual, mesh.diagonal,
                                     checkIntersections ? &intersections : nullptr);
      };
      VertexFitOptions steps = options.fit;
      steps.iterations = iterations;
      const VertexFitReport r =
          fitVertexPositions(*surface, mesh.planes, dual.faces, positions, steps, broken);
      for (int p = 0; p < points.size(); ++p) points.points[p].position = positions[p];
      return r;
    };
    report.fit = fit(options.fit.iterations);
    clock.lap("meshing: vertex fit");
    if (removeEdges) {
      const int before = report.removedEdges;
      removeNeedles(mesh, chords, points, options, checkIntersections, removalDeviation, dual,
                    report);
      report.removedAfterFit = report.removedEdges - before;
      if (report.removedAfterFit > 0) {
        const VertexFitReport again = fit(1);
        report.fit.steps += again.steps;
        report.fit.halvedMoves += again.halvedMoves;
        if (again.steps > 0) {
          report.fit.objectiveAfter = again.objectiveAfter;
          report.fit.symmetryAfter = again.symmetryAfter;
        }
      }
      clock.lap("meshing: edge removal after the fit");
    }
  }

  // Phase 5: the output mesh.
  if (report.fellBackToInput) {
    result.mesh = partition.split.mesh;
    result.facePairedPlanes.assign(result.mesh.number_of_faces(), 0);
  } else {
    result.mesh = outputMesh(points, dual);
    result.facePairedPlanes.reserve(dual.faces.size());
    for (int patch : dual.facePatch) {
      std::uint32_t bits = 0;
      for (std::size_t k = 0; k < mesh.planes.size() && k < 32; ++k)
        if (mesh.patches[patch].mirror[k] >= 0) bits |= std::uint32_t{1} << k;
      result.facePairedPlanes.push_back(bits);
    }
  }
  reportProgress(progress, "meshing", 1.0);
  return result;
}

}  // namespace

MeshingResult extractMesh(const Partition& partition, const MeshingOptions& options,
                          const ProgressCallback& progress) {
  options.validate();
  MeshingResult result = meshOnce(partition, options, progress);
  MeshingOptions used = options;
  // Meshes again with `relaxed` options, called `what`; the retry replaces `result` where `better`
  // holds for it, its report then starting with the earlier attempts' time and `note`. A retry
  // that is not better is dropped, its time kept in the report.
  auto retry = [&](const MeshingOptions& relaxed, const std::string& what, const std::string& note,
                   auto better) {
    MeshingResult again = meshOnce(partition, relaxed, progress);
    auto seconds = [](const MeshingReport& r) {
      double total = 0.0;
      for (const StageTiming& t : r.timings) total += t.seconds;
      return total;
    };
    if (!better(again.report)) {
      result.report.timings.push_back(
          {"meshing: attempt " + what + " (dropped)", seconds(again.report)});
      return false;
    }
    again.report.timings.insert(
        again.report.timings.begin(),
        {"meshing: earlier attempts (then " + what + ")", seconds(result.report)});
    again.report.notes.insert(again.report.notes.begin(), note);
    result = std::move(again);
    used = relaxed;
    return true;
  };
  // A merged anchor cluster the repair cannot mend must not cost the simplification: mesh again
  // without the clusters (5 of the 40 ShapeNet soups at 100 proxies, 2 of which fell back to the
  // input without this retry, a non-manifold vertex left).
  if (result.report.fellBackToInput && result.report.mergedAnchors > 0) {
    MeshingOptions separate = used;
    separate.anchorClusterLength = 0.0;
    const std::string note = "the repair did not converge with " +
                             std::to_string(result.report.mergedAnchors) +
                             " anchors merged into clusters: meshed again without them";
    if (retry(separate, "without anchor clusters", note,
              [](const MeshingReport& r) { return !r.fellBackToInput; }))
      result.report.clustersDropped = true;
  }
  // Neither may a limited projection: points moved part of the way onto huge curved patches can
  // leave self-intersections the repair mends only with all of a patch's vertices (face.obj at 2
  // proxies over its 3 planes: a patch, 16,589 points added to 27, 32,496 faces; unlimited,
  // 1,668). Only where the fallback is most of the output: on the ShapeNet soups the repair's
  // points are 0.1 ... 17x the meshing's own where patches fall back, the same unlimited, and a
  // second meshing there cost up to 5 s for nothing.
  const MeshingReport& done = result.report;
  if ((done.fellBackToInput ||
       (done.fullFallbacks > 0 &&
        done.repairsAddedPoints > kFallbackDominance * (done.anchors + done.secondaryPoints))) &&
      done.limitedProjections > 0) {
    MeshingOptions unlimited = used;
    unlimited.maxProjection = std::numeric_limits<double>::infinity();
    const MeshingReport first = result.report;
    const std::string failure = first.fellBackToInput
                                    ? "the repair did not converge"
                                    : "the repair needed every vertex of " +
                                          std::to_string(first.fullFallbacks) +
                                          (first.fullFallbacks == 1 ? " patch" : " patches");
    const std::string note = failure + " with " + std::to_string(first.limitedProjections) +
                             " projections limited: meshed again without the limit";
    if (retry(unlimited, "without the projection limit", note, [&first](const MeshingReport& r) {
          return !r.fellBackToInput &&
                 (first.fellBackToInput || r.fullFallbacks < first.fullFallbacks);
        }))
      result.report.projectionLimitDropped = true;
  }
  return result;
}

}  // namespace symremesh
