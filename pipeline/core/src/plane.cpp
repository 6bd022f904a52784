#include "symremesh/core/plane.h"

#include "symremesh/core/errors.h"

#include <algorithm>
#include <cmath>

namespace symremesh {

Plane::Plane(const Vec3& normal, double offset) {
  const double len = normal.norm();
  if (!std::isfinite(len) || !std::isfinite(offset) || len == 0.0) {
    throw InputError("plane normal must be a finite non-zero vector and the offset finite");
  }
  normal_ = normal / len;
  offset_ = offset / len;
}

Plane Plane::canonical() const {
  Eigen::Index axis = 0;
  normal_.cwiseAbs().maxCoeff(&axis);
  if (normal_[axis] >= 0.0) return *this;
  Plane flipped;
  flipped.normal_ = -normal_;
  flipped.offset_ = -offset_;
  return flipped;
}

double Plane::angleTo(const Plane& other) const {
  const double c = std::min(1.0, std::abs(normal_.dot(other.normal_)));
  return std::acos(c);
}

double Plane::offsetDistanceTo(const Plane& other) const {
  const double sign = normal_.dot(other.normal_) >= 0.0 ? 1.0 : -1.0;
  return std::abs(offset_ - sign * other.offset_);
}

}  // namespace symremesh
