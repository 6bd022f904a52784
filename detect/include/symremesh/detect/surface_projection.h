// Closest points on the mesh itself, not on its samples: the target of the surface refinement and
// of the symmetry error that ranks the planes (surface_refinement.h). The distance to the nearest
// *sample* cannot tell an exact symmetry from one off by 1e-4 of the diagonal (it is bounded below
// by the sample spacing, and point-to-tangent-plane distances by the curvature between samples),
// and it depends on where the samples fell. The query starts from a face near the point (the face
// of its nearest sample) and walks to a neighbouring face while that is strictly nearer: about
// two steps and twenty triangle tests, several times cheaper than an AABB tree here (CGAL's tree
// takes 0.08 s to build on the bunny and 4 µs a query). The walk finds the closest
// point of the surface around the start, which is the closest point overall whenever the start
// lies within the reach of the point's nearest surface sheet.
#pragma once

#include "symremesh/core/types.h"

#include <array>
#include <limits>
#include <vector>

namespace symremesh {

class SurfaceProjection {
 public:
  struct Closest {
    int face = -1;  // -1 when the start was not a usable face
    Vec3 point = Vec3::Zero();
    double squaredDistance = std::numeric_limits<double>::infinity();
  };

  // Faces are connected through vertices at equal positions (so soups walk too); faces with zero
  // area or invalid indices are never visited.
  explicit SurfaceProjection(const IndexedMesh& mesh);

  // The closest point to p reached from face `start` by moving to a strictly nearer face around
  // the vertices of the closest feature (edge or vertex) while there is one.
  Closest closest(const Vec3& p, int start) const;

  // Unit normal of face f (zero for the faces never visited).
  const Vec3& normal(int f) const { return normals_[f]; }
  std::size_t numFaces() const { return normals_.size(); }

 private:
  Closest measure(const Vec3& p, int f, Vec3& barycentric) const;

  std::vector<std::array<Vec3, 3>> corners_;    // per face
  std::vector<Vec3> normals_;                   // per face, zero when unusable
  std::vector<std::array<int, 3>> vertexIds_;   // per face: its corners' position classes
  std::vector<int> ringStart_, ringFaces_;      // position class -> usable faces around it (CSR)
};

}  // namespace symremesh
