// detect: the planar reflective symmetry transform of a mesh and its principal planes.
// One call for the common case; the stages live in their own file pairs (principal_frame,
// surface_sampling, grid_function, symmetry_transform, principal_planes, plane_refinement,
// surface_refinement, symmetry_error, plane_support). The result depends on the surface alone:
// a rigidly moved, scaled or reordered copy of a mesh gives the moved planes (docs/detect.md).
// Paper: Podolak et al. 2006 (PRST) as used by Golovinskiy et al. 2007 §3.1; REFERENCE.md §1.
#pragma once

#include "symremesh/core/plane.h"
#include "symremesh/core/progress.h"
#include "symremesh/core/types.h"

#include <iosfwd>
#include <vector>

namespace symremesh {

struct DetectOptions {
  int gridSize = 128;    // N of the N^3 grid of the symmetry transform (32 ... 512)
  int maxPlanes = 4;     // principal planes kept after non-maximum suppression (1 ... 64)
  bool keepTransform = false;  // keep the transform in the result (for --dump-transform)

  // Coarse-to-fine search (docs/detect.md): the whole hemisphere at coarseGridSize, then caps of
  // directions around the candidates at doubling grid sizes up to gridSize.
  int coarseGridSize = 64;        // grid of the full-hemisphere level (24 ... gridSize)
  int coarseDirections = 1000;    // directions of that level, a Fibonacci hemisphere (16 ... 100000)
  int coarseLineStride = 3;       // that level integrates every k-th line in each cross axis (1 ... 4)
  int candidatesPerPlane = 3;     // coarse maxima followed per requested plane (1 ... 16)
  double sigmaVoxels = 2.0;       // Gaussian of the grid function, voxels of each level (0.5 ... 8)
  int surfaceSamples = 40000;     // area-uniform samples for ISP and support (1000 ... 10^7)
  double minScoreFraction = 0.25; // drop maxima scoring below this fraction of the best, and
                                  // candidates supported below it of the best (0 ... 1)

  // Throws UsageError naming the offending field.
  void validate() const;
};

// The transform over the whole hemisphere (the coarse level, the one level evaluated everywhere),
// for inspection. Sample (i, m) is the plane {x : directions[i] . x = directions[i] . center +
// offsets[m]}. Format written by writeTransform is documented in docs/detect.md.
struct TransformDump {
  int gridSize = 0;               // N of the level the values come from
  Vec3 center = Vec3::Zero();     // grid centre, input coordinates
  std::vector<Vec3> directions;   // unit normals on a hemisphere
  std::vector<double> offsets;    // offsets from the centre along the normal, input units
  std::vector<float> values;      // directions.size() * offsets.size(), row-major
};

// Work done at one level of the coarse-to-fine search (for the benchmarks).
struct TransformLevelStats {
  int gridSize = 0;
  int directions = 0;   // directions evaluated at this level (each gives all 2N - 1 offsets)
  double seconds = 0.0;  // wall-clock time of those evaluations
};

struct DetectResult {
  std::vector<SymmetryPlane> planes;  // sorted by strength, strongest first; faceSupport filled
  std::vector<StageTiming> timings;   // voxelise, transform, maxima, refine, support
  std::vector<TransformLevelStats> levels;  // coarse first
  TransformDump transform;            // filled when DetectOptions::keepTransform
};

// Detects the principal symmetry planes of `mesh` (any triangle mesh; soups are fine). Each
// plane's residual is its symmetry error as a fraction of the diagonal of the mesh's bounding box
// in its principal frame (the same in every pose), strength the ranking measure (symmetry_error.h).
// Throws InputError for an empty mesh or one with zero area.
DetectResult detectSymmetries(const IndexedMesh& mesh, const DetectOptions& options,
                              const ProgressCallback& progress = {});

// Writes the dump in the binary format documented in docs/detect.md.
void writeTransform(const TransformDump& dump, std::ostream& out);

}  // namespace symremesh
