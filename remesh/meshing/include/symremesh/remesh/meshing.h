// The step from partition to mesh: the split input mesh simplified by mirror-paired edge
// collapses constrained to the partition's patch structure (edge_collapse.h), stopped at a face
// budget or at the structure itself (one vertex per anchor and secondary point, the paper's
// triangulation of §3.3-§3.4), then the vertex fit (vertex_fit.h). Every collapse keeps the mesh a
// valid 2-manifold with the input's topology, so there is nothing to repair.
#pragma once

#include "symremesh/core/progress.h"
#include "symremesh/remesh/edge_collapse.h"
#include "symremesh/remesh/partition.h"
#include "symremesh/remesh/vertex_fit.h"

#include <cstdint>
#include <string>
#include <vector>

namespace symremesh {

struct MeshingOptions {
  int targetFaces = 0;         // the face budget; 0 = the partition's structure
  double chordError = 0.02;    // structure only: a chord gets secondary points (split at its
                               // farthest vertex) while that vertex is farther than this x the
                               // bbox diagonal from the chord
  bool dihedralWeight = true;  // weight that distance by the sine of the dihedral angle
  bool mirrorLabels = true;    // the negative side of each plane takes the positive side's patch
                               // layout where both proxies are symmetric (patch_mesh.h)
  double minPatchFraction = 0.1;      // patches below this x the mean faces per patch merge into
                                      // a neighbour before meshing; 0 = never
  double anchorMatchDistance = 0.03;  // x diagonal: the farthest a chord point pairs with the
                                      // reflection of its partner chord's point
  CollapseOptions collapse;    // the collapses' checks and weights (targetFaces is set from above)
  VertexFitOptions fit;        // least-squares fit of the output's vertices to the input, mirror
                               // images kept exact; fit.iterations = 0: the collapses' positions

  void validate() const;       // throws UsageError
};

struct MeshingReport {
  int anchors = 0;             // vertices where three or more patch borders (or a border) meet
  int secondaryPoints = 0;     // structure only: chord points kept
  int pairedVertices = 0;      // output vertices with a mirror partner in a plane (or on it)
  CollapseReport collapse;
  VertexFitReport fit;
  std::vector<std::string> notes;
  std::vector<StageTiming> timings;
};

struct MeshingResult {
  SurfaceMesh mesh;            // 2-manifold, oriented, the input's topology
  MeshingReport report;
  std::vector<int> faceProxy;  // per face of `mesh`: the proxy of the input face it continues
  // Per face of `mesh`: bit k set where the face's patch has a mirror patch in plane k.
  std::vector<std::uint32_t> facePairedPlanes;
};

// `fitSurface` is the surface the vertex fit approaches (the partition's split mesh when null): the
// input as given when the partition ran on its midway surface, so that mirror pairs settle where
// they fit the input best.
MeshingResult extractMesh(const Partition& partition, const MeshingOptions& options,
                          const ProgressCallback& progress = {}, const SurfaceMesh* fitSurface = nullptr);

}  // namespace symremesh
