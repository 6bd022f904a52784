// Procedural inputs for the symmetry detection tests and benchmarks: smooth star-shaped surfaces
// that are exactly mirror-symmetric about x = 0 with no other symmetry, tessellated either
// mirror-for-mirror or differently on the two halves. Rigid motions, noise and combination come
// from shapes.h. Everything is deterministic for a given seed.
#pragma once

#include "symremesh/core/plane.h"
#include "symremesh/core/types.h"

#include <cstdint>
#include <vector>

namespace symremesh::test {

// r(u) = 1 + 0.3 u_y u_z + 0.25 u_y^3 + Gaussian bumps placed at random directions *and their
// mirror images*, then an anisotropic scale (0.8, 1.1, 0.9): the surface {scale * r(u) u} is
// symmetric about x = 0 only.
class MirrorSymmetricShape {
 public:
  explicit MirrorSymmetricShape(std::uint64_t seed, int bumps = 8);
  Vec3 point(const Vec3& unitDirection) const;
  static Plane symmetryPlane() { return Plane(Vec3::UnitX(), 0.0); }

 private:
  std::vector<Vec3> centres_;
  std::vector<double> amplitudes_;
  std::vector<double> widths_;
};

// The shape over an icosphere of `levels` subdivisions (20 * 4^levels faces): vertex for vertex
// mirror-symmetric (the icosphere is).
IndexedMesh mirrorTessellated(const MirrorSymmetricShape& shape, int levels);

// The same surface, but the vertices of the x > 0 half slide on the sphere by up to `jitter` edge
// lengths before being mapped: both halves lie on the same symmetric surface, tessellated
// differently.
IndexedMesh jitteredHalfTessellated(const MirrorSymmetricShape& shape, int levels, double jitter,
                                    std::uint64_t seed);

// The shape over an icosphere of `levels` subdivisions with flat faces (a faceted CAD-like model),
// each face then triangulated within its plane: on the x > 0 side and on the plane into four by
// its edge midpoints, on the x < 0 side into six around its centroid. Both sides are exactly the
// same surface, mirrored, with different triangles.
IndexedMesh facetedHalvesTriangulatedApart(const MirrorSymmetricShape& shape, int levels);

// A box of half-extents 1, floor(3n / 5) / n and floor(2n / 5) / n (1, 0.6, 0.4 for n a multiple
// of 5) with a grid of n x n quads per unit length, each quad split along a diagonal chosen so that
// no triangle of the x < 0 side is the mirror image of one of the x > 0 side: a CAD-like model
// whose flat faces are triangulated apart, symmetric about x = 0.
IndexedMesh boxWithSidesTriangulatedApart(int n);

}  // namespace symremesh::test
