// One call: the symmetry decision, the move towards the midway surface, the symmetric VSA
// partition, then the meshing (paper §3).
#include "symremesh/remesh/remesh.h"

#include "symremesh/remesh/mirror_halves.h"

#include "symremesh/core/errors.h"
#include "symremesh/core/surface_mesh.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <unordered_map>

namespace symremesh {

void SymmetryOptions::validate() const {
  if (!(amount >= 0.0 && amount <= 1.0)) throw UsageError("--symmetry must be auto, off or in [0, 1]");
  if (!(autoSupport >= 0.0 && autoSupport <= 1.0)) throw UsageError("symmetry: autoSupport must be in [0, 1]");
  if (!(cutoff > 0.0)) throw UsageError("symmetry: cutoff must be > 0");
  if (!(pairTolerance > 0.0 && pairTolerance < 0.1)) throw UsageError("symmetry: pairTolerance must be in (0, 0.1)");
  if (!(pairCoverage > 0.0 && pairCoverage <= 1.0)) throw UsageError("symmetry: pairCoverage must be in (0, 1]");
}

SymmetryDecision decideSymmetry(const std::vector<SymmetryPlane>& planes, const SymmetryOptions& options) {
  SymmetryDecision d;
  if (options.mode == SymmetryOptions::Mode::kOff) {
    d.reason = "off: plain, no plane used";
    return d;
  }
  if (planes.empty()) {
    d.reason = "no plane";
    return d;
  }
  const double support = planes.front().support;
  char line[200];
  d.planesUsed = options.mode == SymmetryOptions::Mode::kAmount || support >= options.autoSupport;
  if (options.mode == SymmetryOptions::Mode::kAmount) {
    d.amount = options.amount;
    std::snprintf(line, sizeof line, "given: %.3g of the way to the midway surface", d.amount);
  } else if (support >= options.autoSupport) {
    d.amount = 1.0;
    std::snprintf(line, sizeof line,
                  "auto: the first plane supports %.0f %% of the surface (at least %.0f %%): symmetric",
                  100.0 * support, 100.0 * options.autoSupport);
  } else {
    std::snprintf(line, sizeof line,
                  "auto: the first plane supports %.0f %% of the surface (below %.0f %%): plain, no "
                  "plane used",
                  100.0 * support, 100.0 * options.autoSupport);
  }
  d.reason = line;
  return d;
}

void checkFacesAtOnePoint(const SurfaceMesh& mesh) {
  struct PointHash {
    std::size_t operator()(const Point3& p) const {
      const std::hash<double> h;
      return h(p.x()) ^ (h(p.y()) * 0x9e3779b97f4a7c15ULL) ^ (h(p.z()) * 0xc2b2ae3d27d4eb4fULL);
    }
  };
  std::unordered_map<Point3, long, PointHash> facesAt;
  facesAt.reserve(mesh.number_of_vertices());
  for (const auto f : mesh.faces()) {
    for (const auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      const Point3& p = mesh.point(v);
      if (++facesAt[p] <= kMaxFacesAtOnePoint) continue;
      char line[256];
      std::snprintf(line, sizeof line,
                    "more than %ld faces meet at the point (%g, %g, %g), more than remesh takes at one point",
                    kMaxFacesAtOnePoint, p.x(), p.y(), p.z());
      throw InputError(line);
    }
  }
}

RemeshResult remeshSurface(const SurfaceMesh& mesh, const std::vector<SymmetryPlane>& givenPlanes,
                           const RemeshOptions& options, const ProgressCallback& progress) {
  options.validate();
  checkFacesAtOnePoint(mesh);
  RemeshResult result;
  result.symmetry = decideSymmetry(givenPlanes, options.symmetry);
  std::vector<SymmetryPlane> planes = result.symmetry.planesUsed ? givenPlanes : std::vector<SymmetryPlane>{};
  // A face budget drops the patch structure, so a plane that pairs no vertex (one not
  // perpendicular to the stronger ones kept) only splits faces into slivers the collapses must
  // undo: with a budget, the planes are the strongest and those perpendicular to it.
  if (options.meshing.targetFaces > 0 && planes.size() > 1) {
    std::vector<SymmetryPlane> pairing;
    for (const SymmetryPlane& p : planes) {
      bool perpendicular = true;
      for (const SymmetryPlane& q : pairing) perpendicular &= perpendicularPlanes(p.plane, q.plane);
      if (perpendicular) pairing.push_back(p);
    }
    planes = std::move(pairing);
  }
  // The move towards the midway surface of the first plane, on a copy with the same connectivity
  // (detection's per-face support stays valid for its faces).
  const double amount = result.symmetry.amount;
  SurfaceMesh blended;
  double blendSeconds = 0.0;
  if (amount > 0.0) {
    const auto start = std::chrono::steady_clock::now();
    reportProgress(progress, "midway surface", 0.0);
    MirrorBlendOptions blend;
    blend.amount = amount;
    blend.cutoff = options.symmetry.cutoff;
    blend.exact = options.partition.mirror.tolerance;  // what mirroring alone makes exact stays
    const std::vector<Vec3> moved = blendTowardsMirror(toIndexedMesh(mesh), planes.front().plane, blend, &result.blend);
    blended = mesh;
    std::size_t i = 0;
    for (const auto v : blended.vertices()) blended.point(v) = toPoint3(moved[i++]);
    blendSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  // Fully symmetric: the halves within the pair tolerance become one triangulation. Detection
  // measured its per-face support on the input; the moved surface pairs more of it, so its support
  // is the mirror maps' instead.
  PartitionOptions partitionOptions = options.partition;
  if (amount > 0.0) partitionOptions.supportFromPlanes = false;
  if (amount >= 1.0 && partitionOptions.mirror.tolerance > 0.0) {
    partitionOptions.mirror.tolerance = std::max(partitionOptions.mirror.tolerance, options.symmetry.pairTolerance);
    partitionOptions.mirror.coverage = std::min(partitionOptions.mirror.coverage, options.symmetry.pairCoverage);
  }
  result.partition = partitionSurface(amount > 0.0 ? blended : mesh, planes, partitionOptions, progress);
  // Where the halves became one triangulation the output's vertices come in exact pairs: fitted
  // to the input as given, they settle where they approximate it best as a symmetric surface.
  // Elsewhere the fit keeps to the moved surface.
  const bool paired = amount > 0.0 && result.partition.mirror.plane >= 0;
  MeshingResult meshing =
      extractMesh(result.partition.partition, options.meshing, progress, paired ? &mesh : nullptr);
  result.mesh = std::move(meshing.mesh);
  result.meshing = std::move(meshing.report);
  result.faceProxy = std::move(meshing.faceProxy);
  result.facePairedPlanes = std::move(meshing.facePairedPlanes);
  if (amount > 0.0) result.timings.push_back({"midway surface", blendSeconds});
  result.timings.insert(result.timings.end(), result.partition.timings.begin(),
                        result.partition.timings.end());
  result.timings.insert(result.timings.end(), result.meshing.timings.begin(), result.meshing.timings.end());
  return result;
}

}  // namespace symremesh
