// detect: the planar reflective symmetry transform of a mesh and its principal planes.
// One call for the common case; the stages live in their own file pairs (grid_function,
// symmetry_transform, principal_planes, plane_refinement, plane_support).
// Paper: Podolak et al. 2006 (PRST) as used by Golovinskiy et al. 2007 §3.1; REFERENCE.md §1.
#pragma once

#include "symremesh/core/plane.h"
#include "symremesh/core/progress.h"
#include "symremesh/core/types.h"

#include <iosfwd>
#include <vector>

namespace symremesh {

struct DetectOptions {
  int gridSize = 128;    // N of the N^3 grid of the symmetry transform (16 ... 512)
  int maxPlanes = 4;     // principal planes kept after non-maximum suppression (1 ... 64)
  bool keepTransform = false;  // keep the transform in the result (for --dump-transform)

  // Throws UsageError naming the offending field.
  void validate() const;
};

// The transform sampled on the directions and offsets that were evaluated at the finest level,
// for inspection. Format written by writeTransform is documented in docs/detect.md.
struct TransformDump {
  std::vector<Vec3> directions;   // unit normals on a hemisphere
  std::vector<double> offsets;    // plane offsets in input coordinates, one row per direction
  std::vector<float> values;      // directions.size() * offsets.size(), row-major
};

struct DetectResult {
  std::vector<SymmetryPlane> planes;  // sorted by score, best first; faceSupport filled
  std::vector<StageTiming> timings;   // voxelise, transform, maxima, refine, support
  TransformDump transform;            // filled when DetectOptions::keepTransform
};

// Detects the principal symmetry planes of `mesh` (any triangle mesh; soups are fine).
// Throws InputError for an empty mesh or one with zero area.
DetectResult detectSymmetries(const IndexedMesh& mesh, const DetectOptions& options,
                              const ProgressCallback& progress = {});

// Writes the dump in the binary format documented in docs/detect.md.
void writeTransform(const TransformDump& dump, std::ostream& out);

}  // namespace symremesh
