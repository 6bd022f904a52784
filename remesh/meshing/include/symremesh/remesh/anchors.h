// Anchors and their symmetric correspondences (paper §3.3, §3.5; REFERENCE.md §3). An anchor is a
// vertex where three or more patch boundaries or borders meet (three or more boundary edges: three
// patches, or a region boundary meeting a border), or a split vertex on a symmetry plane whose two
// sides went to different patches. Its position is the average of its projections onto the planes
// of its incident patches (moved at most PatchMesh::maxProjection). v_i <-> v_j correspond when the
// patches around v_i reflect onto exactly the patches around v_j; corresponding points are then
// placed as exact mirror images.
#pragma once

#include "symremesh/remesh/patch_mesh.h"

#include <vector>

namespace symremesh {

enum class PointKind { kAnchor, kSecondary, kInterior };

// A vertex of the output: a mesh vertex carried to a new position.
struct MeshPoint {
  int vertex = -1;
  Vec3 position = Vec3::Zero();
  PointKind kind = PointKind::kAnchor;
  int partner = -1;  // the corresponding point (may be itself: on the plane), or -1
  int plane = -1;    // the plane that maps it onto its partner
  bool atVertex = false;  // moved back onto its mesh vertex by the repair
};

struct MeshPoints {
  std::vector<MeshPoint> points;
  std::vector<int> pointOfVertex;  // per mesh vertex: its point or -1

  int size() const { return static_cast<int>(points.size()); }
  int add(int vertex, const Vec3& position, PointKind kind);
  void pair(int a, int b, int plane);
  // Tie-break order shared by corresponding points, so mirrored floods break ties alike.
  int rank(int p) const { return points[p].partner >= 0 ? std::min(p, points[p].partner) : p; }
};

// Number of boundary edges (border edges and edges between two patches) at every vertex.
std::vector<int> boundaryDegree(const PatchMesh& mesh);

// The sorted patches around a vertex.
std::vector<int> incidentPatches(const PatchMesh& mesh, int vertex);

// Average of the projections of `p` onto the planes of `patches`, moved at most
// mesh.maxProjection from `p` (along the same direction): a patch far from planar, such as a strip
// bending round a rounded edge, would otherwise carry its junctions off the surface.
Vec3 meanProjection(const PatchMesh& mesh, const std::vector<int>& patches, const Vec3& p);

// meanProjection of a vertex onto its incident patches.
Vec3 projectedPosition(const PatchMesh& mesh, int vertex);

// Anchor flags per vertex: boundary degree >= 3, and (when `planeVertices`) split vertices on a
// plane that lie between two patches.
std::vector<char> findAnchorVertices(const PatchMesh& mesh, bool planeVertices);

// Makes the anchors points at their projected positions and pairs those whose patch configurations
// are mirror images (mutually nearest within `matchDistance` x diagonal of the reflected position,
// twice that where every patch around lies within kMirroredPatchOffset of its mirror patch).
MeshPoints placeAnchors(const PatchMesh& mesh, const std::vector<char>& isAnchor, double matchDistance);

// Moves every pair of corresponding points onto exact mirror images (the lower index leads).
void mirrorPartners(const PatchMesh& mesh, MeshPoints& points);

}  // namespace symremesh
