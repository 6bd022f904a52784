// Symmetric meshing of a partition: anchors and their mirror correspondences, chords and
// secondary points, the per-proxy Dijkstra dual triangulation, per-proxy edge flips and the
// validity repair. Paper §3.3-§3.5; REFERENCE.md §3.
#pragma once

#include "symremesh/core/progress.h"
#include "symremesh/remesh/partition.h"

#include <string>
#include <vector>

namespace symremesh {

struct MeshingOptions {
  double chordError = 0.2;     // secondary point split threshold, relative to the chord length
  bool dihedralWeight = true;  // weight the split distance by sin of the dihedral angle
  bool flipEdges = true;       // per-proxy edge flips after the dual triangulation

  void validate() const;       // throws UsageError
};

struct MeshingReport {
  int anchors = 0;
  int mirroredAnchors = 0;         // anchors placed as exact mirror images of a partner
  int secondaryPoints = 0;
  int flips = 0;
  int repairsAddedPoints = 0;      // points added by the validity repair
  int repairsRetriangulated = 0;   // proxies re-triangulated by the validity repair
  bool valid = false;              // 2-manifold, oriented, no degenerate faces
  std::vector<std::string> notes;
  std::vector<StageTiming> timings;
};

struct MeshingResult {
  SurfaceMesh mesh;
  MeshingReport report;
};

MeshingResult extractMesh(const Partition& partition, const MeshingOptions& options,
                          const ProgressCallback& progress = {});

}  // namespace symremesh
