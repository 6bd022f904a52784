// Symmetric Variational Shape Approximation: Lloyd iterations with one global priority queue over
// (error, face, proxy, transform), refits, teleportation. Paper §3.2, §3.6; REFERENCE.md §2.
// With no planes it is plain VSA (Cohen-Steiner et al. 2004).
#pragma once

#include "symremesh/core/progress.h"
#include "symremesh/remesh/partition.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace symremesh {

struct PartitionOptions {
  int proxies = 50;          // requested proxy count K (>= 1); clamped to the face count (warning)
  int iterations = 30;       // maximum Lloyd iterations
  double alpha = 0.002;      // weight of the position term of the combined metric; 0 = pure L2,1
  std::uint64_t seed = 0;    // seeding is deterministic for a given seed
  bool teleport = true;      // merge the cheapest adjacent pair and re-seed in the worst region
  double convergence = 1e-4; // stop when the relative energy drop of an iteration is below this

  void validate() const;     // throws UsageError
};

struct PartitionResult {
  Partition partition;
  std::vector<double> energyPerIteration;
  std::vector<std::string> warnings;  // clamped proxy counts, components without a proxy, ...
  std::vector<StageTiming> timings;
};

// Splits faces at the planes, grows the symmetric partition and returns it. `planes` may be
// empty (plain VSA). Per-face support, when present on the planes, selects each face's strongest
// symmetry.
PartitionResult partitionSurface(const SurfaceMesh& mesh, const std::vector<SymmetryPlane>& planes,
                                 const PartitionOptions& options,
                                 const ProgressCallback& progress = {});

}  // namespace symremesh
