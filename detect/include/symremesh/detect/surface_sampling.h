// Area-uniform points on a triangle mesh: the tessellation-independent representation that the
// grid function, the ISP refinement and the support measure are built on (REFERENCE.md §1:
// "weight by area, never by vertex count").
//
// The points depend on the surface alone, not on how it is posed or listed: a rigid motion or a
// uniform scaling of the mesh moves them with it, and another order of the faces or vertices,
// another starting corner or the reverse orientation of a face gives the same set (the repair
// orders faces along a Morton curve of their pose, so face-indexed random streams would move the
// refined plane of a partial symmetry from one pose to the next). Construction: face f gets
// floor(e_f) points plus one with probability frac(e_f), e_f = count A_f / A, at uniform
// barycentric positions, from a random stream seeded by a hash of
// the seed and of the face's rigid invariants (its sorted squared edge lengths and the squared
// distance of its centroid from the surface's area centroid, both over the total area, rounded to
// 20 bits of mantissa). The barycentric weights go to the corners in the order of their own
// invariant (squared distance from the area centroid over the area, rounded alike); corners that
// tie (mirror images of each other across a symmetry plane through the centroid, or all three on
// a sphere about it) get every permutation of each draw, so the face's points do not depend on
// which of them is listed first. Faces no invariant tells apart (mirror images across a symmetry
// plane through the centroid) get mirror-image points: an exactly symmetric mesh has an exactly
// symmetric sample set.
#pragma once

#include "symremesh/core/types.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace symremesh {

struct SurfaceSamples {
  std::vector<Vec3> points;
  std::vector<Vec3> normals;   // unit normal of the face each point lies on (orientation as given)
  std::vector<int> faces;      // index of that face in the input mesh
  double areaPerSample = 0.0;  // total area / points.size(), input units squared
};

// About `count` points, area-uniform (see above), grouped by face in face order.
// Deterministic for a seed and independent of the thread count. Faces with zero area or invalid
// indices receive no points.
SurfaceSamples sampleSurface(const IndexedMesh& mesh, std::size_t count, std::uint64_t seed);

// Unit normal of face f (zero for a degenerate face).
Vec3 faceNormal(const IndexedMesh& mesh, std::size_t f);

}  // namespace symremesh
