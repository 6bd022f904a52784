// Test partitions for the meshing tests, independent of the VSA partition: faces clustered by the
// nearest of K seed directions around the mesh centre. With a plane, the seeds lie on one side of
// it and a face on the other side takes the cluster of its mirror image with transform 1, so an
// exactly mirror-symmetric mesh gets an exactly mirror-consistent partition. Proxies are fitted by
// area-weighted normal and centroid averaging in the proxy frame.
#pragma once

#include "symremesh/core/plane.h"
#include "symremesh/core/types.h"
#include "symremesh/remesh/partition.h"

#include <optional>

namespace symremesh::test {

Partition clusteredPartition(const IndexedMesh& mesh, int proxies, const std::optional<Plane>& plane);

// The same on the vertices and faces of a Surface_mesh (e.g. a repaired real mesh).
Partition clusteredPartition(const SurfaceMesh& mesh, int proxies, const std::optional<Plane>& plane);

}  // namespace symremesh::test
