// Nearest-mirror-face maps and per-face plane support for the symmetric partition (paper §3.2,
// Fig. 4b: "the triangles across the plane of reflection are added as well"; §4.2: each face
// considers only its strongest symmetry). One AABB tree over the faces, queried in parallel.
#pragma once

#include "symremesh/core/plane.h"
#include "symremesh/remesh/partition.h"
#include "symremesh/remesh/vsa_metric.h"

#include <vector>

namespace symremesh {

struct MirrorMapOptions {
  // A face is supported by a plane when the reflection of its centroid lies within this distance
  // of the surface (fraction of the bounding-box diagonal) ...
  double supportDistance = 0.01;
  // ... and the reflected normal is within this angle of the normal of the face it lands on
  // (degrees).
  double supportAngle = 30.0;

  void validate() const;  // throws UsageError
};

struct MirrorMaps {
  // face[k][f]: the face nearest to the reflection of f's centroid in plane k.
  std::vector<std::vector<int>> face;
  // distance[k][f]: that distance, as a fraction of the bounding-box diagonal.
  std::vector<std::vector<double>> distance;
  // support[k][f] in [0, 1]: 1 − distance / supportDistance when the normals agree, else 0.
  std::vector<std::vector<float>> support;
};

// Computes the maps for every plane (in parallel over faces; identical for any thread count).
MirrorMaps computeMirrorMaps(const SurfaceMesh& mesh, const FaceGeometry& faces,
                             const std::vector<Plane>& planes, const MirrorMapOptions& options = {});

// Whether face g is face f's mirror image in `plane` where the input is symmetric at the face: g's
// reflected centroid lies on f's plane within kMirrorImageOffset of the diagonal and g's reflected
// unit normal is within kMirrorImageNormalDeviation (squared distance, about 6 degrees) of f's:
// nearly every face of an exactly mirrored mesh passes, a few percent of those of a scan
// whose halves differ.
constexpr double kMirrorImageOffset = 1e-4;
constexpr double kMirrorImageNormalDeviation = 0.01;
bool isMirrorImage(const Plane& plane, const Vec3& centroidF, const Vec3& normalF,
                   const Vec3& centroidG, const Vec3& normalG, double diagonal);

// Mirror consistency of a partition with planes. A face f with transform 0 and symmetry k (or
// with transform k+1) is mirrored when the face nearest to its reflection in plane k belongs to
// the same proxy with the other of the two transforms {0, k+1}. A proxy is mirrored when it has
// several patches and at most `proxyTolerance` of its area is on faces that are not mirrored
// (0: its patches are exact mirror images, face for face; a tessellation that is not itself
// symmetric needs a small tolerance).
struct MirrorConsistency {
  double mirroredFaceArea = 0.0;   // fraction of the area on mirrored faces
  double mirroredProxyArea = 0.0;  // fraction of the area in mirrored proxies
  int mirroredProxies = 0;
  int proxiesWithSeveralPatches = 0;
};
MirrorConsistency mirrorConsistency(const Partition& partition, double proxyTolerance = 0.0);

}  // namespace symremesh
