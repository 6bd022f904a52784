// Making near-exact mirror images exact before the partition: where a component of the input is
// its own mirror image in a plane within a tolerance, or two components are each other's, but
// the two sides are triangulated differently (a CAD model tessellated after modelling, a mirrored
// asset re-triangulated on export), one side's reflection replaces the other. Both sides then
// have the same triangles, so the partition, the anchors and the triangulation can pair every
// face (Blender's Symmetrize, here only where the surface moves by at most the tolerance).
#pragma once

#include "symremesh/core/plane.h"
#include "symremesh/remesh/mirror_map.h"
#include "symremesh/remesh/partition.h"

#include <string>
#include <vector>

namespace symremesh {

struct MirrorHalvesOptions {
  // A component qualifies when the reflections of its vertices and face centroids lie within this
  // x the bounding-box diagonal of the surface (0 = never mirror) ... Below 1e-3 the two sides
  // are the same surface for a simplification, whose own error is 1e-3 … 1e-2 of the diagonal
  // (halves of one surface triangulated apart differ by their chords: 5e-4 at 20K faces).
  double tolerance = 1e-3;
  // ... for at least this fraction of its faces, then of its vertices and face centroids (the
  // rest, a hair farther, moves onto the reflection too).
  double coverage = 0.995;
  // A plane is used only when the components that qualify cover at least this fraction of the
  // surface area: the mesh is then a mirror image of itself, and the output can be. Mirroring a
  // few small parts of an asymmetric soup moves its output about without making it symmetric.
  double minArea = 0.5;

  void validate() const;  // throws UsageError
};

struct MirroredHalves {
  // The plane mirrored in, or -1: then `split` is empty and the input is to be used as it is.
  int plane = -1;
  // Per plane: the components that qualified (the plane with the most qualifying area is used),
  // and the fraction of the surface area they cover.
  std::vector<int> components;
  std::vector<double> area;
  // Per plane: the fraction of the area on faces that already had their exact mirror image.
  std::vector<double> twinned;
  int totalComponents = 0;
  // Why no plane was used when components qualified (they cover less than minArea, or the
  // mirrored mesh was not a 2-manifold, changed the topology or intersected itself); else empty.
  std::string rejected;
  // The mirrored mesh: faces map to the input faces (originalFace of the split mesh given),
  // vertices carry their plane marks (those on the plane mirrored in are marked with it).
  SplitMesh split;
  std::vector<char> mirroredFace;  // per face of split.mesh: part of a mirrored component
};

// Whether the planes' normals are perpendicular (|n . n'| <= 1e-12): the reflection in either
// then maps the other onto itself, so its cuts and vertex marks hold for the reflected side too.
// The mirrored mesh keeps the marks of, and is cut again only at, the mirror plane and these.
bool perpendicularPlanes(const Plane& a, const Plane& b);

// `split` is the input cut at every plane, `maps` its mirror maps (their centroid distances are
// the first, free test: only components whose faces all pass get their vertices measured),
// `component` the connected component of each of its faces, in [0, count). For
// the plane whose qualifying components cover the most area: a component that is its own image
// keeps its side with more faces (the positive side on a tie), a pair of components keeps the one
// with more faces; the reflection of what is kept, with reversed faces, replaces the rest, sharing
// the vertices on the plane. Reflected vertices are computed once from their kept originals, so
// each is the exact reflection. The result is accepted only if it is a 2-manifold with the input's
// number of components, Euler characteristic and border cycles, and does not intersect itself
// where the input does not.
MirroredHalves mirrorHalves(const SplitMesh& split, const std::vector<Plane>& planes,
                            const MirrorMaps& maps, const std::vector<int>& component, int count,
                            const MirrorHalvesOptions& options = {});

}  // namespace symremesh
