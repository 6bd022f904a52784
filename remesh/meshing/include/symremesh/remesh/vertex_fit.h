// Least-squares fit of the output's vertex positions to the input surface, symmetry kept exact.
// Not in the paper: VSA places every anchor on its proxy planes, which for a curved patch lie off
// the surface (outside it at the patch rims). The fit moves the vertices of the output mesh to
// lower the two-sided squared distance to the input (the RMSD's two halves: area-uniform points of the
// input to the output; quadrature points of the output triangles to the input, by the
// triangle areas), by damped Gauss-Newton steps with point-to-plane residuals (point-to-point too
// where a mirror pair's two sides of the input disagree). Vertices that are
// each other's exact mirror image in a plane (or their own: on the plane) move as one: a group of
// them shares one displacement mapped by the reflections, restricted to the subspace every
// reflection cycle of the group leaves fixed. A step that would break the output (the caller's
// check, or a face turning by more than 80 degrees) is halved for the groups of the offending
// vertices, down to no move at all. An optional symmetry term (symmetryWeight) also pulls the
// output towards its own mirror image in the first plane, where the image lands near it: the
// vertices outside mirror groups (patches without a mirror partner) then trade distance to an
// asymmetric input for symmetry.
#pragma once

#include "symremesh/core/plane.h"
#include "symremesh/core/types.h"

#include <array>
#include <functional>
#include <memory>
#include <vector>

namespace symremesh {

struct VertexFitOptions {
  int iterations = 10;       // Gauss-Newton steps at most; 0 = no fit. The fit stops sooner, at
                             // the first step that lowers the squared objective by less than 1 %
                             // (bunny at 500 faces: 4 steps; the cow at 200, thin legs whose
                             // moves are halved: 9)
  double damping = 0.01;     // weight of the pull back to the starting positions, relative to the
                             // mean diagonal of the data term per vertex (keeps the tangential
                             // drift that point-to-plane residuals leave free in check; 0.01
                             // fits closer than 0.05, smaller values are no better overall)
  double pointWeight = 1.0;  // on faces of mirrored vertices where the input is not its own
                             // mirror image (the reflection of a vertex's nearest input point
                             // lies 2e-3 … 4e-3 of the diagonal or more off the input: fading in),
                             // the output-to-input distances count along the input's tangents too,
                             // with this weight (point-to-point): a mirror pair is pulled by two
                             // input sheets whose tangent planes may meet far off (Igea at 2,000
                             // faces: RMSD 4.14e-3 -> 3.82e-3); 0 = point-to-plane only
  double mirrorTolerance = 1e-9;  // vertices within this x the diagonal of another's reflection
                                  // (or their own) are kept mirrored; 0 = none is
  int maxHalvings = 6;       // per step and group: halvings of a move that breaks the output
                             // before the group stays where it is
  double symmetryWeight = 0.0;  // weight of the symmetry term against the distance (0 = none):
                                // the output's points reflected in the first plane, pulled to
                                // the output where they land near it
  double symmetryCutoff = 0.01;  // x the diagonal: a reflected point farther from the output has
                                 // no partner there (partial symmetry) and is left out

  void validate() const;     // throws UsageError
};

struct VertexFitReport {
  int steps = 0;                // Gauss-Newton steps taken
  int mirrorGroups = 0;         // groups of two or more mirrored vertices (or one on a plane)
  int halvedMoves = 0;          // group moves halved because they broke the output
  double objectiveBefore = 0.0; // RMS two-sided point-to-surface distance, x diagonal
  double objectiveAfter = 0.0;
  double symmetryBefore = 0.0;  // RMS distance of the reflected output to itself (points that
  double symmetryAfter = 0.0;   // land within the cutoff; the others count 0), x diagonal;
                                // 0 without the symmetry term
};

// Returns the vertices (indices into `positions`) of the faces a candidate position set breaks.
using BrokenVertices = std::function<std::vector<int>(const std::vector<Vec3>& positions)>;

// The input surface prepared for a fit: a copy of it, its AABB tree, its area-weighted vertex
// normals and its samples. On a large input this costs about one fit step, so the meshing builds
// it on a thread of its own while it triangulates.
class VertexFitTarget {
 public:
  explicit VertexFitTarget(IndexedMesh surface);
  ~VertexFitTarget();
  VertexFitTarget(const VertexFitTarget&) = delete;
  VertexFitTarget& operator=(const VertexFitTarget&) = delete;

  struct Data;
  const Data& data() const { return *data_; }

 private:
  std::unique_ptr<Data> data_;
};

// Moves `positions` (the vertices of the triangles `faces`) towards `surface`, keeping the mirror
// groups of `planes` exact; `broken` vets every step (may be empty: only the turn check then).
// A fit that does not lower the objective leaves `positions` unchanged.
VertexFitReport fitVertexPositions(const VertexFitTarget& surface, const std::vector<Plane>& planes,
                                   const std::vector<std::array<int, 3>>& faces,
                                   std::vector<Vec3>& positions, const VertexFitOptions& options,
                                   const BrokenVertices& broken = {});
// The same with the target built on the spot.
VertexFitReport fitVertexPositions(const IndexedMesh& surface, const std::vector<Plane>& planes,
                                   const std::vector<std::array<int, 3>>& faces,
                                   std::vector<Vec3>& positions, const VertexFitOptions& options,
                                   const BrokenVertices& broken = {});

}  // namespace symremesh
