// One Gauss-Newton step of ISP's point-to-plane energy, shared by the refinement on samples
// (plane_refinement.cpp) and on the surface (surface_refinement.cpp), which differ only in what a
// query is matched to:
//   E(n, rho) = sum_i w_i (nq_i . (gamma(p_i) - q_i))^2,
// with n = normalise(n0 + alpha a + beta b) (a, b span the tangent plane of n0) and rho = rho0 +
// eps, points relative to `origin` for conditioning. d gamma(p) / d(alpha) = -2((a.p) n0 +
// (n0.p - rho0) a), likewise for b, and d gamma / d eps = 2 n0. (The closed form of REFERENCE.md
// is the point-to-point optimum; it converges only linearly, ~0.95 per round on rounded shapes,
// because a rotation error of the plane moves the mirror points mostly tangentially; this step
// converges in a few rounds.)
#pragma once

#include "symremesh/core/plane.h"
#include "symremesh/core/types.h"

#include <Eigen/Cholesky>

#include <optional>
#include <vector>

namespace symremesh {

struct PlaneStep {
  Plane next;         // the plane after the step
  Vec3 normal;        // its normal as computed (before the plane's own normalisation)
  Vec3 n0;            // the normal before it
  double rho0 = 0.0;  // the offset before it, relative to the origin
  Vec3 step;          // (alpha, beta, eps): the rotations about the two tangent axes, the offset
};

// The step from `plane` over the queries `points` with weights `weight` (zero: not used), points
// relative to `origin` for conditioning; `normalOf(i)` and `pointOf(i)` are query i's match, its
// normal and its point. No step when the normal equations give no finite solution.
template <class NormalOf, class PointOf>
std::optional<PlaneStep> gaussNewtonPlaneStep(const Plane& plane, const Vec3& origin,
                                              const std::vector<Vec3>& points,
                                              const std::vector<double>& weight,
                                              const NormalOf& normalOf, const PointOf& pointOf) {
  const Vec3 n0 = plane.normal();
  const double rho0 = plane.offset() - n0.dot(origin);
  Eigen::Index axis = 0;
  n0.cwiseAbs().minCoeff(&axis);
  const Vec3 a = n0.cross(Vec3::Unit(axis)).normalized();
  const Vec3 b = n0.cross(a);
  Mat3 normalMatrix = Mat3::Zero();
  Vec3 rhs = Vec3::Zero();
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (weight[i] == 0.0) continue;
    const Vec3 p = points[i] - origin;
    const Vec3& nq = normalOf(i);
    const Vec3 q = pointOf(i) - origin;
    const double side = n0.dot(p) - rho0;
    const Vec3 mirrored = p - 2.0 * side * n0;
    const double r = nq.dot(mirrored - q);
    const double nqn = nq.dot(n0);
    const Vec3 jac(-2.0 * (a.dot(p) * nqn + side * nq.dot(a)),
                   -2.0 * (b.dot(p) * nqn + side * nq.dot(b)), 2.0 * nqn);
    normalMatrix += weight[i] * jac * jac.transpose();
    rhs -= weight[i] * r * jac;
  }
  normalMatrix.diagonal().array() += 1e-12 * normalMatrix.trace() + 1e-300;
  const Vec3 step = normalMatrix.ldlt().solve(rhs);
  if (!step.allFinite()) return std::nullopt;
  const Vec3 normal = (n0 + step[0] * a + step[1] * b).normalized();
  return PlaneStep{Plane(normal, rho0 + step[2] + normal.dot(origin)), normal, n0, rho0, step};
}

}  // namespace symremesh
