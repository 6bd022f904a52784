// The symmetric VSA partition: the data contract between the proxy growing (vsa_partition) and
// the meshing (anchors, chords, triangulate). Paper §3.2, §3.5; REFERENCE.md §2.
#pragma once

#include "symremesh/core/plane.h"
#include "symremesh/core/surface_mesh.h"

#include <vector>

namespace symremesh {

// The input mesh with every face that a symmetry plane crosses split at that plane (new vertices
// exactly on it), so partitions and triangulations can follow the plane (paper §3.5).
struct SplitMesh {
  SurfaceMesh mesh;
  std::vector<int> originalFace;   // per face of `mesh`: the input face it came from
  std::vector<int> vertexOnPlane;  // per vertex of `mesh`: plane index it was created on, or -1
};

// A proxy: a plane (centre, unit normal) in the frame of its identity patch. The patch of a proxy
// for transform t is the region of faces mapped into the proxy's frame by T_t (T_0 = identity,
// T_k = reflection in plane k-1); its plane in mesh coordinates is T_t applied to the proxy's.
struct Proxy {
  Vec3 center = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();
  double error = 0.0;  // sum of the face errors of all its patches
};

struct Partition {
  SplitMesh split;                  // the mesh the labels refer to
  std::vector<Plane> planes;        // the symmetry planes, transform t >= 1 is planes[t - 1]
  std::vector<Proxy> proxies;
  std::vector<int> faceProxy;       // per face of split.mesh: proxy index
  std::vector<int> faceTransform;   // per face of split.mesh: transform index of its patch
  double energy = 0.0;              // total error of the partition
  // Per face of split.mesh: the plane index of the face's strongest supported symmetry (the only
  // reflection its patch may use besides the identity), or -1 where no plane supports it.
  std::vector<int> faceSymmetry;
  // mirrorFace[k][f]: the face of split.mesh nearest to the reflection of f's centroid in
  // planes[k] (for every face, supported or not).
  std::vector<std::vector<int>> mirrorFace;

  int numTransforms() const { return 1 + static_cast<int>(planes.size()); }
  // Maps a point / vector of transform t's patch into the proxy frame (an involution).
  Vec3 transformPoint(int t, const Vec3& p) const { return t == 0 ? p : planes[t - 1].reflectPoint(p); }
  Vec3 transformVector(int t, const Vec3& v) const { return t == 0 ? v : planes[t - 1].reflectVector(v); }
};

}  // namespace symremesh
