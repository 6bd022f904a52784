// Reflection planes {x : n·x = d} with a unit normal n, and the symmetry planes that detect
// produces and remesh consumes (the contract written to the planes file, docs/planes-file.md).
#pragma once

#include "symremesh/core/types.h"

#include <vector>

namespace symremesh {

class Plane {
 public:
  Plane() = default;
  // Normalises `normal`; throws InputError when it is zero or not finite.
  Plane(const Vec3& normal, double offset);

  const Vec3& normal() const { return normal_; }
  double offset() const { return offset_; }

  double signedDistance(const Vec3& p) const { return normal_.dot(p) - offset_; }
  Vec3 reflectPoint(const Vec3& p) const { return p - 2.0 * signedDistance(p) * normal_; }
  Vec3 reflectVector(const Vec3& v) const { return v - 2.0 * normal_.dot(v) * normal_; }

  // The same plane with the normal's sign fixed so that its largest |component| is positive:
  // (n, d) and (-n, -d) describe one plane; this picks one representative.
  Plane canonical() const;

  // Angle between the planes' normals in radians, sign-insensitive (in [0, pi/2]).
  double angleTo(const Plane& other) const;
  // |d - d'| after aligning the normals' signs (meaningful when the normals are close).
  double offsetDistanceTo(const Plane& other) const;

 private:
  Vec3 normal_ = Vec3::UnitX();
  double offset_ = 0.0;
};

// One detected (or user-given) symmetry plane with its measures. Only `plane` is required; the
// rest is filled by detect and carried through the planes file.
struct SymmetryPlane {
  Plane plane;
  double score = 1.0;     // symmetry transform value S(n, d) in [0, 1]
  double support = 1.0;   // fraction of the surface area the reflection maps onto the surface
  double residual = 0.0;  // RMS ISP residual of the supported samples, fraction of the bbox diagonal
  double strength = 1.0;  // detect's ranking measure: support graded by exactness, in [0, support]
  // Per-face support in [0, 1] for the faces of the mesh detect ran on (empty when unknown).
  std::vector<float> faceSupport;
};

}  // namespace symremesh
