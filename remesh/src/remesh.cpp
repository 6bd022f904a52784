// One call: the symmetric VSA partition, then the symmetric meshing (paper §3).
#include "symremesh/remesh/remesh.h"

#include "symremesh/core/surface_mesh.h"

#include <chrono>

namespace symremesh {

RemeshResult remeshSurface(const SurfaceMesh& mesh, const std::vector<SymmetryPlane>& planes,
                           const RemeshOptions& options, const ProgressCallback& progress) {
  options.validate();
  RemeshResult result;
  // The blend towards the mirror image in the first plane, on a copy with the same connectivity
  // (detection's per-face support stays valid for its faces).
  const bool blend = options.blend.amount > 0.0 && !planes.empty();
  SurfaceMesh blended;
  double blendSeconds = 0.0;
  if (blend) {
    const auto start = std::chrono::steady_clock::now();
    reportProgress(progress, "mirror blend", 0.0);
    const IndexedMesh indexed = toIndexedMesh(mesh);
    const std::vector<Vec3> moved =
        blendTowardsMirror(indexed, planes.front().plane, options.blend, &result.blend);
    blended = mesh;
    std::size_t i = 0;
    for (const auto v : blended.vertices()) blended.point(v) = toPoint3(moved[i++]);
    blendSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  // Detection measured its per-face support on the input; the blended surface pairs more of it,
  // so its support is the mirror maps' (PartitionOptions::supportDistance) instead.
  PartitionOptions partitionOptions = options.partition;
  if (blend) partitionOptions.supportFromPlanes = false;
  result.partition = partitionSurface(blend ? blended : mesh, planes, partitionOptions, progress);
  if (options.blend.amount > 0.0 && planes.empty())
    result.partition.warnings.push_back(
        "the blend towards the mirror image needs a plane; without one it did not run");
  MeshingResult meshing = extractMesh(result.partition.partition, options.meshing, progress);
  result.mesh = std::move(meshing.mesh);
  result.meshing = std::move(meshing.report);
  result.faceProxy = std::move(meshing.faceProxy);
  result.facePairedPlanes = std::move(meshing.facePairedPlanes);
  if (blend) result.timings.push_back({"mirror blend", blendSeconds});
  result.timings.insert(result.timings.end(), result.partition.timings.begin(),
                        result.partition.timings.end());
  result.timings.insert(result.timings.end(), result.meshing.timings.begin(), result.meshing.timings.end());
  return result;
}

}  // namespace symremesh
