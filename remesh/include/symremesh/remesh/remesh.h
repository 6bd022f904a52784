// remesh: the symmetric VSA partition followed by the symmetric meshing, in one call.
#pragma once

#include "symremesh/core/progress.h"
#include "symremesh/remesh/meshing.h"
#include "symremesh/remesh/mirror_blend.h"
#include "symremesh/remesh/vsa_partition.h"

namespace symremesh {

struct RemeshOptions {
  MirrorBlendOptions blend;  // with planes: the input moved towards its mirror image in the first
                             // plane before the partition (off by default); the meshing's vertex
                             // fit then fits the moved surface
  PartitionOptions partition;
  MeshingOptions meshing;
  void validate() const {
    blend.validate();
    partition.validate();
    meshing.validate();
  }
};

struct RemeshResult {
  SurfaceMesh mesh;              // the simplified mesh: 2-manifold, oriented
  PartitionResult partition;
  MeshingReport meshing;
  MirrorBlendReport blend;                      // what the blend moved (amount 0: it did not run)
  std::vector<int> faceProxy;                   // per face of `mesh` (MeshingResult)
  std::vector<std::uint32_t> facePairedPlanes;  // per face of `mesh` (MeshingResult)
  std::vector<StageTiming> timings;  // partition stages then meshing stages
};

RemeshResult remeshSurface(const SurfaceMesh& mesh, const std::vector<SymmetryPlane>& planes,
                           const RemeshOptions& options, const ProgressCallback& progress = {});

}  // namespace symremesh
