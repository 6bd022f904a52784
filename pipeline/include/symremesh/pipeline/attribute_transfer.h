// Per-vertex colours and normals carried from the input to the simplified output: each output
// vertex takes the barycentric interpolation of the input's values at its closest point on the
// input surface. Output vertices that are exact mirror images of each other across a symmetry
// plane get normals that are exact reflections of each other (their mean, mirrored), so a
// symmetric output shades symmetrically; colours stay as the input has them (a scan's texture
// need not be symmetric). Also: the attributes of a soup carried through repairMesh's weld.
#pragma once

#include "symremesh/core/plane.h"
#include "symremesh/core/types.h"
#include "symremesh/pipeline/mesh_io.h"
#include "symremesh/pipeline/repair.h"

#include <vector>

namespace symremesh {

struct AttributeTransferOptions {
  double mirrorTolerance = 1e-9;  // output vertices within this fraction of the bbox diagonal of
                                  // another's mirror image are mirror partners, in [0, 1e-3]
  void validate() const;          // throws UsageError
};

struct AttributeTransferResult {
  MeshAttributes attributes;  // vertexColors and vertexNormals of the output (those the input has)
  long mirroredNormals = 0;   // output vertices whose normal was set from a mirror partner
};

// The input's vertex colours and normals (attributes.vertexColors / vertexNormals, one per input
// vertex, either may be empty) at the output's vertices. `planes` are the symmetry planes the
// output was made with (may be empty).
AttributeTransferResult transferAttributes(const IndexedMesh& input,
                                           const MeshAttributes& inputAttributes,
                                           const IndexedMesh& output,
                                           const std::vector<Plane>& planes,
                                           const AttributeTransferOptions& options = {});

// The soup's vertex colours and normals on the repaired mesh (toIndexedMesh(repaired.mesh)'s
// vertices): each repaired vertex takes the mean over the soup vertices welded into it (normals
// renormalized), so that attributes follow the weld.
MeshAttributes repairedAttributes(const MeshAttributes& soupAttributes,
                                  const RepairResult& repaired);

}  // namespace symremesh
