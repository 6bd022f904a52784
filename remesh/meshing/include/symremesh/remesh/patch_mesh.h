// The partition flattened for the meshing stages: the split mesh as arrays with per-face patches
// (a patch is one (proxy, transform) pair, paper §3.2), corner adjacency, length-weighted vertex
// neighbourhoods, the patch and vertex mirror maps of every plane (near-exact partners moved onto
// exact mirror images), and the per-component topology the output must keep. Built once in O(n log n); every later stage reads it.
#pragma once

#include "symremesh/core/plane.h"
#include "symremesh/remesh/partition.h"

#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace symremesh {

// One patch: the faces of `proxy` labelled with `transform`; its plane in mesh coordinates has
// the proxy's normal mapped by T_transform and passes through the patch's own area centroid.
struct Patch {
  int proxy = 0;
  int transform = 0;
  Vec3 center = Vec3::Zero();   // the patch's area centroid (on its plane), mesh coordinates
  Vec3 normal = Vec3::UnitZ();  // unit normal of the patch plane, mesh coordinates
  std::vector<int> mirror;      // per plane: the patch its faces reflect onto, or -1

  Vec3 project(const Vec3& p) const { return p - (p - center).dot(normal) * normal; }
};

struct PatchMesh {
  std::vector<Vec3> positions;
  std::vector<std::array<int, 3>> triangles;
  std::vector<int> facePatch;                      // per face: patch index
  std::vector<Patch> patches;
  std::vector<Plane> planes;                       // the partition's symmetry planes
  std::vector<int> vertexOnPlane;                  // per vertex: plane index it was split on, or -1
  std::vector<std::array<int, 3>> oppositeFace;    // per face corner k: face across edge (k, k+1), -1 on a border
  std::vector<int> vertexFaceStart;                // CSR of the faces around each vertex (size V + 1)
  std::vector<int> vertexFaces;
  std::vector<int> neighborStart;                  // CSR of vertex neighbours (size V + 1)
  std::vector<int> neighbors;
  std::vector<double> neighborLength;              // length of the edge to each neighbour
  std::vector<std::vector<int>> vertexMirror;      // per plane, per vertex: its mirror partner or -1;
                                                   // exact in the planes perpendicular to all earlier ones
  std::vector<int> vertexComponent;                // connected component of each vertex
  std::vector<int> componentEuler;                 // V - E + F of each component
  std::vector<int> componentBorderEdges;           // border edges of each component
  double diagonal = 1.0;                           // bounding-box diagonal
  // The farthest an output point moves onto its patch planes (absolute; the meshing sets
  // MeshingOptions::maxProjection x diagonal).
  double maxProjection = std::numeric_limits<double>::infinity();

  int numVertices() const { return static_cast<int>(positions.size()); }
  int numFaces() const { return static_cast<int>(triangles.size()); }
  int numComponents() const { return static_cast<int>(componentEuler.size()); }
  // Reflection of a point in plane k.
  Vec3 reflect(int plane, const Vec3& p) const { return planes[plane].reflectPoint(p); }
};

// The mirror partner of every vertex in `plane`, or -1: pairs (a vertex on the plane is its own
// partner) whose reflection lies within `tolerance`, one partner each, the closest pairs first;
// by hashing quantised positions.
std::vector<int> mirrorVertices(const std::vector<Vec3>& positions, const Plane& plane, double tolerance);

// Relative tolerance (of the diagonal) under which a reflected vertex is taken to be a vertex (its
// mirror partner, made exact by buildPatchMesh): a detected plane lies within about 1e-6 of the
// diagonal of an exact one, and exactly mirrored meshes pair within 1e-5 ... 1e-4.
constexpr double kMirrorVertexTolerance = 1e-4;

// Relative tolerance (of the diagonal) under which two mirror patches are taken as mirror images,
// the input symmetric there: the plane of one (through its area centroid) passes this close to the
// other's reflected centroid. The median offset of mirror patch pairs is ~1e-5 on symmetric
// inputs, up to ~1e-3 on halves tessellated differently and 1.3e-3 ... 1.9e-3 on scans whose halves
// differ.
constexpr double kMirroredPatchOffset = 1e-3;

// How far two mirror patches are from being mirror images in `plane`: the distance of the twin's
// plane (through `twinCenter`, normal `twinNormal`) from the reflection of the patch's `center`.
inline double mirrorOffset(const Plane& plane, const Vec3& center, const Vec3& twinCenter,
                           const Vec3& twinNormal) {
  return std::abs(twinNormal.dot(twinCenter - plane.reflectPoint(center)));
}

// Flattens a partition. With `mirrorLabels`, the supported faces on the negative side of each plane
// first take the mirror patch of their mirror face's patch, where both proxies involved are
// symmetric and the face's normal fits the new patch's plane about as well (squared normal
// deviation at most 2x the current one, or 0.01), so mirror-paired patches meet their neighbours at
// corresponding junctions; each patch then keeps its largest connected piece. Patches with fewer
// than `minPatchFraction` x the mean faces per patch (at least 4 faces) are merged into their
// neighbour (the one sharing most edges); a small patch and its mirror patch (small too, or below
// twice the minimum and a mirror image within 2 x kMirroredPatchOffset) merge together, first,
// into mirror neighbours where those are each side's best. Throws ProcessingError when the labels
// do not match the mesh.
PatchMesh buildPatchMesh(const Partition& partition, double minPatchFraction = 0.0, bool mirrorLabels = false);

}  // namespace symremesh
