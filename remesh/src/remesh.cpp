// One call: the symmetric VSA partition, then the symmetric meshing (paper §3).
#include "symremesh/remesh/remesh.h"

namespace symremesh {

RemeshResult remeshSurface(const SurfaceMesh& mesh, const std::vector<SymmetryPlane>& planes,
                           const RemeshOptions& options, const ProgressCallback& progress) {
  options.validate();
  RemeshResult result;
  result.partition = partitionSurface(mesh, planes, options.partition, progress);
  MeshingResult meshing = extractMesh(result.partition.partition, options.meshing, progress);
  result.mesh = std::move(meshing.mesh);
  result.meshing = std::move(meshing.report);
  result.facePairedPlanes = std::move(meshing.facePairedPlanes);
  result.timings = result.partition.timings;
  result.timings.insert(result.timings.end(), result.meshing.timings.begin(), result.meshing.timings.end());
  return result;
}

}  // namespace symremesh
