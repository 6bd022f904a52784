// Symmetric Variational Shape Approximation: Lloyd iterations with one global priority queue over
// (error, face, proxy, transform), refits, teleportation. Paper §3.2, §3.6; REFERENCE.md §2.
// With no planes it is plain VSA (Cohen-Steiner et al. 2004). docs/remesh.md describes the
// algorithm as implemented.
#pragma once

#include "symremesh/core/progress.h"
#include "symremesh/remesh/mirror_halves.h"
#include "symremesh/remesh/partition.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace symremesh {

struct PartitionOptions {
  int proxies = 50;          // requested proxy count K (>= 1); clamped to the face count (warning)
  int iterations = 30;       // maximum Lloyd iterations
  double alpha = 0.002;      // weight of the position term of the combined metric; 0 = pure L2,1
  std::uint64_t seed = 0;    // seeding is deterministic for a given seed
  bool teleport = true;      // merge the cheapest adjacent pair and re-seed in the worst region
  double convergence = 1e-4; // stop when the relative energy drop of an iteration is below this
  // Per-face support of planes that come without one (user-typed planes, planes files), or of
  // every plane when supportFromPlanes is false: a face is supported when the reflection of its
  // centroid lies within supportDistance (fraction of the bounding-box diagonal) of the surface and
  // the normals agree within supportAngle (degrees).
  double supportDistance = 0.01;
  double supportAngle = 30.0;
  bool supportFromPlanes = true;  // use the per-face support a plane carries (detection's), if any
  double minSupport = 0.5;   // a face uses its strongest plane only when its support is >= this
  // After the split: components that are their own (or each other's) mirror image in a plane
  // within mirror.tolerance of the diagonal have one side replaced by the other's reflection
  // (mirror_halves.h), so both sides are triangulated alike; mirror.tolerance = 0 = never.
  MirrorHalvesOptions mirror;

  void validate() const;     // throws UsageError
};

// What the construction's mirroring did (mirror_halves.h, MirroredHalves).
struct MirrorSummary {
  int plane = -1;               // the plane mirrored in, or -1
  std::vector<int> components;  // per plane: the components that qualified
  std::vector<double> area;     // per plane: the fraction of the surface area they cover
  std::vector<double> twinned;  // per plane: the fraction of the area whose faces had twins
  int totalComponents = 0;
  std::string rejected;  // why no plane was used though some components qualified
  double tolerance = 0.0;  // the options used (MirrorHalvesOptions)
  double coverage = 0.0;
};

struct PartitionResult {
  Partition partition;
  std::vector<double> energyPerIteration;  // after seeding, then after each Lloyd iteration
  std::vector<std::string> warnings;  // clamped proxy counts, components without a proxy, ...
  std::vector<StageTiming> timings;
  int iterations = 0;                 // Lloyd iterations run
  int teleports = 0;                  // teleportations applied (proxy merges and patch deletions)
  MirrorSummary mirror;               // what the mirroring before the split did
};

// The stepwise form (CGAL's two-level API): construction splits the faces and computes the
// mirror maps and supports; initialize() seeds; iterate() runs one Lloyd iteration; teleport()
// moves one proxy or deletes one patch. For tests and benchmarks; partitionSurface() is the one
// call.
class VsaPartitioner {
 public:
  VsaPartitioner(const SurfaceMesh& mesh, const std::vector<SymmetryPlane>& planes,
                 const PartitionOptions& options);
  ~VsaPartitioner();
  VsaPartitioner(const VsaPartitioner&) = delete;
  VsaPartitioner& operator=(const VsaPartitioner&) = delete;

  // Hierarchical seeding (one seed per connected component, then doubling the proxy count into
  // the worst regions, two Lloyd iterations per level) followed by one flood and refit.
  void initialize();
  // One Lloyd iteration: flood from the seeds, refit, new seeds. The energy never increases: an
  // iteration that would raise it is undone (and converged() becomes true). Returns the energy.
  double iterate();
  // Teleportation: deletes the single patch whose removal lowers the energy most, if any does;
  // otherwise merges the adjacent proxy pair that costs least and re-seeds the freed proxy at the
  // worst face of the worst region, if the merge costs less than half that region's error.
  // Returns whether it changed the partition (call iterate() next).
  bool teleport();
  // Returns to the lowest-energy state seen.
  void restoreBest();

  bool converged() const;  // the last iteration's relative drop was below options.convergence
  double energy() const;
  int numProxies() const;
  const Partition& partition() const;  // labels refer to partition().split.mesh
  const std::vector<std::string>& warnings() const;
  const std::vector<StageTiming>& timings() const;
  const MirrorSummary& mirror() const;  // what the construction's mirroring did

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Splits faces at the planes, grows the symmetric partition and returns it. `planes` may be
// empty (plain VSA). Per-face support, when present on the planes, selects each face's strongest
// symmetry; planes without it get a support computed from the mirror maps.
PartitionResult partitionSurface(const SurfaceMesh& mesh, const std::vector<SymmetryPlane>& planes,
                                 const PartitionOptions& options,
                                 const ProgressCallback& progress = {});

// A plain partition (no planes) from per-face proxy labels in [0, numProxies), e.g. another VSA's
// (CGAL's proxy map), with L2,1-fitted proxies, so extractMesh() can triangulate it: the meshing
// compared on the same partition. Throws UsageError on a label out of range or a size mismatch.
Partition partitionFromLabels(const SurfaceMesh& mesh, const std::vector<int>& faceProxy, int numProxies);

}  // namespace symremesh
