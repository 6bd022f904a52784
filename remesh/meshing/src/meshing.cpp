// The step from partition to mesh (meshing.h), one call over the phases: the flattened partition,
// the structure's corners (anchors, and secondary points when there is no budget), the
// constrained mirror-paired collapses, the vertex fit, the output.
#include "symremesh/remesh/meshing.h"

#include "symremesh/core/errors.h"
#include "symremesh/remesh/anchors.h"
#include "symremesh/remesh/chords.h"
#include "symremesh/remesh/face_intersections.h"
#include "symremesh/remesh/patch_mesh.h"

#include <algorithm>
#include <chrono>
#include <future>
#include <memory>
#include <set>
#include <utility>

namespace symremesh {

void MeshingOptions::validate() const {
  if (targetFaces < 0) throw UsageError("meshing: targetFaces must be >= 0");
  if (!(chordError > 0.0)) throw UsageError("meshing: chordError must be > 0");
  if (!(anchorMatchDistance >= 0.0)) throw UsageError("meshing: anchorMatchDistance must be >= 0");
  if (!(minPatchFraction >= 0.0 && minPatchFraction < 1.0))
    throw UsageError("meshing: minPatchFraction must be in [0, 1)");
  collapse.validate();
  fit.validate();
}

namespace {

// A fit step breaks the output where it makes a face degenerate or makes two faces intersect
// that did not before the fit.
constexpr double kDegenerateQuality = 1e-4;

class FitCheck {
 public:
  FitCheck(const IndexedMesh& mesh, bool intersections)
      : triangles_(mesh.triangles), intersections_(mesh.triangles), checkIntersections_(intersections) {
    if (checkIntersections_) {
      const auto& pairs = intersections_.update(mesh.positions);
      before_.insert(pairs.begin(), pairs.end());
    }
  }

  std::vector<int> operator()(const std::vector<Vec3>& x) {
    std::vector<int> bad;
    for (const auto& t : triangles_) {
      const Vec3 &a = x[t[0]], &b = x[t[1]], &c = x[t[2]];
      const double squares = (b - a).squaredNorm() + (c - b).squaredNorm() + (a - c).squaredNorm();
      const double quality = squares > 0.0 ? 2.0 * std::sqrt(3.0) * (b - a).cross(c - a).norm() / squares : 0.0;
      if (quality < kDegenerateQuality) bad.insert(bad.end(), t.begin(), t.end());
    }
    if (bad.empty() && checkIntersections_)
      for (const auto& pair : intersections_.update(x))
        if (!before_.count(pair)) {
          for (int f : {pair.first, pair.second}) bad.insert(bad.end(), triangles_[f].begin(), triangles_[f].end());
        }
    std::sort(bad.begin(), bad.end());
    bad.erase(std::unique(bad.begin(), bad.end()), bad.end());
    return bad;
  }

 private:
  std::vector<std::array<int, 3>> triangles_;
  IncrementalIntersections intersections_;
  bool checkIntersections_;
  std::set<std::pair<int, int>> before_;
};

// Vertices with an exact partner (within 1e-9 of the diagonal; themselves on a plane) in a plane.
int countPaired(const IndexedMesh& mesh, const std::vector<Plane>& planes) {
  const double tolerance = 1e-9 * boundingBox(mesh.positions).diagonal();
  std::vector<char> paired(mesh.positions.size(), 0);
  for (const Plane& plane : planes) {
    const std::vector<int> partner = mirrorVertices(mesh.positions, plane, tolerance);
    for (std::size_t v = 0; v < partner.size(); ++v) paired[v] |= partner[v] >= 0 ? 1 : 0;
  }
  return static_cast<int>(std::count(paired.begin(), paired.end(), 1));
}

}  // namespace

MeshingResult extractMesh(const Partition& partition, const MeshingOptions& options,
                          const ProgressCallback& progress, const SurfaceMesh* fitSurface) {
  options.validate();
  MeshingResult result;
  MeshingReport& report = result.report;
  StageClock clock(report.timings);

  // The fit's target (tree, normals, samples of the input) is built on a thread of its own
  // meanwhile: on a large input it costs as much as a fit step.
  std::future<std::unique_ptr<VertexFitTarget>> fitTarget;
  if (options.fit.iterations > 0) {
    const SurfaceMesh& surface = fitSurface ? *fitSurface : partition.split.mesh;
    fitTarget = std::async(std::launch::async, [&surface] {
      return std::make_unique<VertexFitTarget>(toIndexedMesh(surface));
    });
  }

  // Phase 1: the flattened partition and its corners.
  reportProgress(progress, "meshing", 0.0);
  const PatchMesh mesh = buildPatchMesh(partition, options.minPatchFraction, options.mirrorLabels);
  std::vector<char> isAnchor = findAnchorVertices(mesh, false);
  CollapseConstraints constraints;
  constraints.faceLabel = mesh.facePatch;
  constraints.planes = mesh.planes;
  constraints.mirror = mesh.vertexMirror;
  if (options.targetFaces == 0) {
    // Without a budget the collapses stop at the structure: anchors and secondary points stay.
    ChordSet chords = traceChords(mesh, isAnchor);
    MeshPoints points = placeAnchors(mesh, isAnchor, options.anchorMatchDistance);
    matchChords(mesh, points, chords, options.anchorMatchDistance);
    const int anchors = points.size();
    placeSecondaryPoints(mesh, options.chordError, options.dihedralWeight, chords, points);
    report.secondaryPoints = points.size() - anchors;
    constraints.fixedVertex.assign(mesh.numVertices(), 0);
    for (const MeshPoint& p : points.points) constraints.fixedVertex[p.vertex] = 1;
  }
  for (char a : isAnchor) report.anchors += a ? 1 : 0;
  clock.lap("meshing: patches and anchors");
  reportProgress(progress, "meshing", 0.2);

  // Phase 2: the collapses.
  IndexedMesh input;
  input.positions = mesh.positions;
  input.triangles = mesh.triangles;
  CollapseOptions collapseOptions = options.collapse;
  collapseOptions.targetFaces = options.targetFaces;
  // A budget is met by the collapses alone: the patch borders would cost accuracy for nothing.
  collapseOptions.keepStructure = options.targetFaces == 0;
  CollapseResult collapsed = collapseEdges(input, constraints, collapseOptions);
  report.collapse = collapsed.report;
  if (!collapsed.report.note.empty()) report.notes.push_back(collapsed.report.note);
  clock.lap("meshing: collapses");
  reportProgress(progress, "meshing", 0.7);

  // Phase 3: the vertex fit, each step vetted for degenerate faces and new intersections.
  IndexedMesh& out = collapsed.mesh;
  if (options.fit.iterations > 0) {
    const std::unique_ptr<VertexFitTarget> surface = fitTarget.get();
    FitCheck check(out, options.collapse.checkSelfIntersections);
    const BrokenVertices broken = [&check](const std::vector<Vec3>& x) { return check(x); };
    report.fit = fitVertexPositions(*surface, mesh.planes, out.triangles, out.positions, options.fit, broken);
    clock.lap("meshing: vertex fit");
  }

  // Phase 4: the output and what each face continues.
  report.pairedVertices = countPaired(out, mesh.planes);
  result.faceProxy.reserve(out.triangles.size());
  result.facePairedPlanes.reserve(out.triangles.size());
  for (int f : collapsed.faceOrigin) {
    const int patch = mesh.facePatch[f];
    result.faceProxy.push_back(mesh.patches[patch].proxy);
    std::uint32_t bits = 0;
    for (std::size_t k = 0; k < mesh.planes.size() && k < 32; ++k)
      if (mesh.patches[patch].mirror[k] >= 0) bits |= std::uint32_t{1} << k;
    result.facePairedPlanes.push_back(bits);
  }
  result.mesh = toSurfaceMesh(out);
  reportProgress(progress, "meshing", 1.0);
  return result;
}

}  // namespace symremesh
