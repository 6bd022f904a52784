// Splitting the faces that a symmetry plane crosses, at the plane, before the partition: every
// new vertex lies on the plane, so patches and triangulations can follow it (paper §3.5, Fig. 6).
#pragma once

#include "symremesh/core/plane.h"
#include "symremesh/remesh/partition.h"

#include <vector>

namespace symremesh {

struct SplitOptions {
  // Vertices closer than this to a plane count as lying on it and are never split off
  // (fraction of the bounding-box diagonal).
  double planeTolerance = 1e-9;
  // Vertices closer to a plane than this x their shortest edge move onto it (and are marked on
  // it), unless that would turn one of their faces over; 0 = never. Without it a column of
  // vertices a hair off the plane (a scanned midline) leaves a strip of slivers on one side that
  // has no mirror image on the other, and every patch corner on it goes unpaired.
  double snapFraction = 0.05;
  // A vertex whose reflection in another plane lies within this x the diagonal of a vertex (its
  // mirror partner there, itself when it lies on that plane) moves only if it and its partner
  // stay mirror images within it after the snap, both moving as their planes say. Without it a
  // weak plane's snap can move vertices by more than the tolerance of MirrorHalvesOptions and
  // break the exact mirror image in the top plane. 0 = no such check.
  double partnerTolerance = 1e-4;

  void validate() const;  // throws UsageError
};

// First moves the vertices within snapFraction of one plane onto it, keeping the mirror partners
// other planes have (see SplitOptions). Then
// splits, plane after plane, every triangle with vertices strictly on both sides of the plane:
// a triangle with one vertex on the plane becomes two, any other crossed triangle three (the
// quadrilateral side split along its shorter diagonal). New vertices are the edge/plane
// intersections projected onto the plane; an edge shared by two faces gets one new vertex.
// Faces that no plane crosses keep their vertices, moved only by the snap. The result keeps the
// map back to the input faces (in the order of `mesh.faces()`) and marks the vertices created or
// snapped onto each plane.
SplitMesh splitFacesAtPlanes(const SurfaceMesh& mesh, const std::vector<Plane>& planes,
                             const SplitOptions& options = {});

}  // namespace symremesh
