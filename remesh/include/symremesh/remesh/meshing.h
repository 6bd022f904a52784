// Symmetric meshing of a partition: anchors and their mirror correspondences, chords and
// secondary points, the per-proxy Dijkstra dual triangulation, per-proxy edge flips and the
// validity repair. Paper §3.3-§3.5; REFERENCE.md §3.
#pragma once

#include "symremesh/core/progress.h"
#include "symremesh/remesh/partition.h"
#include "symremesh/remesh/vertex_fit.h"

#include <cstdint>
#include <string>
#include <vector>

namespace symremesh {

struct MeshingOptions {
  double chordError = 0.02;    // secondary points: a chord splits at its farthest vertex while
                               // that vertex is farther than this x the bbox diagonal from it.
                               // Absolute, as CGAL's default (5 x the mean edge length): relative
                               // to the chord length (0.2 before) short zigzag chords split down to
                               // single edges and long curved ones not at all (bunny, 30 proxies,
                               // CGAL's partition: 406 faces, RMSD 1.12e-2; now 230, 8.8e-3)
  bool dihedralWeight = true;  // weight the split distance by sin of the dihedral angle
  bool flipEdges = true;       // per-proxy edge flips after the dual triangulation
  double needleAngle = 10.0;   // edge removal (edge_removal.h): an edge shorter than sin(this
                               // angle, degrees) x the other two edges of a face of the valid
                               // dual collapses, with its mirror image, where the output stays
                               // valid; before the vertex fit and again after it (then one more
                               // fit step). 12 meshes x {50, 200} proxies: 8 % fewer faces,
                               // 43 % fewer needles, RMSD 0.988x; at a given face count 0.91x;
                               // 0 = off
  bool planeAnchors = false;   // every split vertex on a plane between two patches becomes an
                               // anchor (§3.5). Off: the chord along the plane already lies in
                               // it and its points are their own mirror images; on, the dense
                               // anchors along the plane give slivers (bunny: 5,767 faces at 50
                               // proxies instead of 779)
  bool mirrorLabels = true;    // the negative side of each plane takes the positive side's patch
                               // layout where both proxies are symmetric and the faces fit
                               // (patch_mesh.h). table meshes, 3 seeds each: symmetry error
                               // 0.81 ... 0.99x, RMSD 0.95 ... 1.01x
  double minPatchFraction = 0.1;  // patches with fewer faces than this x the mean per patch (and
                                  // at least 4) merge into a neighbour before meshing, a mirror
                                  // pair of them into mirror neighbours; 0 = never
  double anchorMatchDistance = 0.03;  // max distance of a corresponding anchor (or chord point)
                                      // from the reflected one, fraction of the bounding-box
                                      // diagonal (the configurations must reflect too). At 0.01
                                      // corners of exactly symmetric halves a few edges apart went
                                      // unpaired (face.obj, 50 proxies, seed 0: 172 of 180 paired,
                                      // symmetry error 6.3e-4; now 176, 4.1e-5); twice this
                                      // where the patches around are mirror images
                                      // (kMirroredPatchOffset, patch_mesh.h)
  double anchorClusterLength = 4.0;   // unpaired anchors joined by chords at most this x the mean
                                      // edge length long (and at most 0.4 x the mean patch size)
                                      // form clusters; corresponding clusters merge into one point
                                      // each (anchor_clusters.h). Planted halves tessellated
                                      // differently, 50 proxies: seeds 1 ... 60 exact (10 of 24
                                      // within 1e-4 without); 0 = none
  double maxProjection = 0.02;  // an anchor or secondary point moves onto its patch planes (the
                                // mean of its projections) by at most this x the diagonal. A
                                // patch far from planar carried its junctions off the surface:
                                // ShapeNet afa80697 at 50 proxies, a strip bending round a rim,
                                // 0.15 of the diagonal, RMSD 2.2e-3 (7.8e-4 limited). Validity
                                // sweep (66 runs): RMSD 0.83x (soups 0.73x, shared meshes 1.00x),
                                // symmetry error 0.84x. At 0.01 the soups gain more (0.69x) but
                                // fandisk's creases lose (50 proxies, seed 1: RMSD 1.48e-3 ->
                                // 1.96e-3); 0 = the points stay at their vertices
  double maxDeviation = 0.05;  // a mesh vertex farther than this x the diagonal from the output
                               // marks a lost feature (an ear cut at its base): its patch gets a
                               // point there; 0 = not checked
  int maxRepairRounds = 60;    // validity repair rounds before falling back to the input mesh
  bool checkSelfIntersections = true;  // CGAL PMP self-intersection test of the output
  VertexFitOptions fit;        // least-squares fit of the valid output's vertices to the input,
                               // mirror images kept exact (vertex_fit.h); fit.iterations = 0: the
                               // positions VSA gives (on the proxy planes)

  void validate() const;       // throws UsageError
};

struct MeshingReport {
  int anchors = 0;
  int mirroredAnchors = 0;         // anchors placed as exact mirror images of a partner
  int mergedAnchors = 0;           // anchors merged into a corresponding cluster's point
  bool clustersDropped = false;    // the repair failed with the merged clusters: meshed again
                                   // without them (mergedAnchors is then 0)
  int secondaryPoints = 0;
  int limitedProjections = 0;           // anchors and secondary points moved the full maxProjection
  bool projectionLimitDropped = false;  // the repair needed whole patches (or fell back to the
                                        // input) with the limit: meshed again without it
  int flips = 0;
  int collapses = 0;               // degenerate faces removed by an edge collapse
  int removedEdges = 0;            // needle edges removed (points merged) by the edge removal
  int removedAfterFit = 0;         // of them, by its second pass, on the needles the fit made
  int mirroredRemovals = 0;        // of them, pairs removed together with their mirror image
  int needlesLeft = 0;             // needle edges the last pass left (its conditions failed)
  bool edgeRemovalUndone = false;  // the removal made the output invalid: it was undone
  int repairsAddedPoints = 0;      // points added by the validity repair
  int repairsRetriangulated = 0;   // proxies re-triangulated by the validity repair
  int repairRounds = 0;            // rounds of check + repair until the output was valid
  int fullFallbacks = 0;           // patches that fell back to all their vertices
  VertexFitReport fit;             // the vertex fit's steps, groups and objective before/after
  bool inputSelfIntersects = false;  // the input self-intersects near an output self-intersection;
                                     // then they are not repaired (the output cannot do better)
  bool fellBackToInput = false;    // the repair did not converge: the output is the (split) input
  bool valid = false;              // 2-manifold, oriented, no degenerate faces, (checked) no
                                   // self-intersections, input topology per component
  std::vector<std::string> notes;
  std::vector<StageTiming> timings;
};

struct MeshingResult {
  SurfaceMesh mesh;
  MeshingReport report;
  // Per face of `mesh`: bit k set where the face's patch has a mirror patch in plane k, i.e. the
  // face lies in a proxy that pairs across that plane (all 0 after a fallback to the input).
  std::vector<std::uint32_t> facePairedPlanes;
};

// Meshes a partition: anchors and correspondences, chords and secondary points, the Dijkstra
// dual, per-proxy flips, then check and local repair until the output is valid.
MeshingResult extractMesh(const Partition& partition, const MeshingOptions& options,
                          const ProgressCallback& progress = {});

}  // namespace symremesh
