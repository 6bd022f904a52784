// remesh: the symmetric VSA partition followed by the symmetric meshing, in one call.
#pragma once

#include "symremesh/core/progress.h"
#include "symremesh/remesh/meshing.h"
#include "symremesh/remesh/vsa_partition.h"

namespace symremesh {

struct RemeshOptions {
  PartitionOptions partition;
  MeshingOptions meshing;
  void validate() const { partition.validate(); meshing.validate(); }
};

struct RemeshResult {
  SurfaceMesh mesh;              // the simplified mesh: 2-manifold, oriented
  PartitionResult partition;
  MeshingReport meshing;
  std::vector<std::uint32_t> facePairedPlanes;  // per face of `mesh` (MeshingResult)
  std::vector<StageTiming> timings;  // partition stages then meshing stages
};

RemeshResult remeshSurface(const SurfaceMesh& mesh, const std::vector<SymmetryPlane>& planes,
                           const RemeshOptions& options, const ProgressCallback& progress = {});

}  // namespace symremesh
