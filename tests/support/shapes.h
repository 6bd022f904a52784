// Procedural test shapes (one helper file, as in pmp-library): exact mirror-symmetric meshes,
// rigid motions and noise. Everything deterministic for a given seed.
#pragma once

#include "symremesh/core/plane.h"
#include "symremesh/core/types.h"

#include <cstdint>

namespace symremesh::test {

// Unit icosphere: the icosahedron (vertices (0,±1,±φ) and cyclic permutations, exactly
// symmetric about x = 0, y = 0 and z = 0) subdivided `levels` times, 20·4^levels faces.
IndexedMesh icosphere(int levels);

// An icosphere with a smooth bump field that depends on x only through x², so the mesh is exactly
// mirror-symmetric about x = 0 (vertex for vertex) but has no other symmetry.
IndexedMesh symmetricBlob(int levels);

// A torus with `ring` x `tube` quads split into triangles (major radius 1, minor 0.3, axis z):
// symmetric about every plane through the z axis and about z = 0.
IndexedMesh torus(int ring, int tube);

// A regular grid of (n x n) squares on [0,1]^2 at z = 0, split into triangles: an open surface.
IndexedMesh gridPatch(int n);

// A random rotation (uniform on SO(3)) and translation within `maxShift`, then uniform scaling.
struct RigidMotion {
  Mat3 rotation = Mat3::Identity();
  Vec3 translation = Vec3::Zero();
  double scale = 1.0;
  Vec3 apply(const Vec3& p) const { return scale * (rotation * p) + translation; }
  Plane apply(const Plane& plane) const;  // the image of a plane
};
RigidMotion randomRigidMotion(std::uint64_t seed, double maxShift = 1.0, double scale = 1.0);
IndexedMesh transformed(const IndexedMesh& mesh, const RigidMotion& motion);

// Moves every vertex along its vertex normal by a Gaussian of standard deviation
// `fractionOfDiagonal` times the bounding-box diagonal.
IndexedMesh withNormalNoise(const IndexedMesh& mesh, double fractionOfDiagonal, std::uint64_t seed);

// Appends `b` to `a` (two components).
IndexedMesh combined(const IndexedMesh& a, const IndexedMesh& b);

// `mesh` with its vertices renumbered, its faces shuffled and each face's vertex list rotated
// (orientation kept), from `seed`: the same surface as a file could list it in another order.
IndexedMesh reordered(const IndexedMesh& mesh, std::uint32_t seed);

}  // namespace symremesh::test
