// The CGAL half-edge mesh used by remesh/ and pipeline/. Include it only where connectivity is
// needed: CGAL headers are heavy, keep them in few translation units.
#pragma once

#include "symremesh/core/types.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

namespace symremesh {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point3 = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point3>;

inline Vec3 toVec3(const Point3& p) { return Vec3(p.x(), p.y(), p.z()); }
inline Point3 toPoint3(const Vec3& v) { return Point3(v.x(), v.y(), v.z()); }

// Vertices and triangles of a triangle mesh, indices in the order of the mesh's iterators.
IndexedMesh toIndexedMesh(const SurfaceMesh& mesh);

// Builds a Surface_mesh from an oriented, manifold indexed mesh; throws ProcessingError if a face
// cannot be added (the caller must have repaired the mesh first).
SurfaceMesh toSurfaceMesh(const IndexedMesh& mesh);

}  // namespace symremesh
