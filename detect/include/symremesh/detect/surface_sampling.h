// Area-uniform random points on a triangle mesh: the tessellation-independent representation that
// the grid function, the ISP refinement and the support measure are built on (REFERENCE.md §1:
// "weight by area, never by vertex count").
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

// About `count` points, area-uniform: face f receives floor(count * A_f / A) points plus one more
// with probability equal to the fractional part, at uniform barycentric positions. Every face draws
// from its own random stream (seed, f), so the result does not depend on the thread count.
// Faces with zero area or invalid indices receive no points.
SurfaceSamples sampleSurface(const IndexedMesh& mesh, std::size_t count, std::uint64_t seed);

// Unit normal of face f (zero for a degenerate face).
Vec3 faceNormal(const IndexedMesh& mesh, std::size_t f);

}  // namespace symremesh
