// Principal frame of a triangle mesh's area (principal_frame.h). Phases: (1) area centroid;
// (2) second moments about it, exact per triangle: the integral of x x^T over a triangle with
// corners v_i (relative to the centroid) is A/12 (sum_i v_i v_i^T + s s^T), s = sum_i v_i;
// (3) eigenvectors, largest moment first; (4) signs by the third moment along each axis, exact
// per triangle: with t_i the corners' coordinates along the axis, the integral of t^3 is
// A/10 (sum_i t_i^3 + sum_{i != j} t_i^2 t_j + t_1 t_2 t_3). The third axis is the cross product
// of the first two (a rotation).
#include "symremesh/detect/principal_frame.h"

#include <Eigen/Eigenvalues>

#include <cmath>

namespace symremesh {

Plane PrincipalFrame::planeToInput(const Plane& framePlane) const {
  // n' . R (x - o) = d'  <=>  (R^T n') . x = d' + (R^T n') . o
  const Vec3 normal = rotation.transpose() * framePlane.normal();
  return Plane(normal, framePlane.offset() + normal.dot(origin));
}

PrincipalFrame principalFrame(const IndexedMesh& mesh) {
  PrincipalFrame frame;
  const std::size_t numVertices = mesh.numVertices();
  auto usable = [&](const std::array<int, 3>& t) {
    for (int v : t) {
      if (v < 0 || static_cast<std::size_t>(v) >= numVertices) return false;
    }
    return true;
  };

  // Phase 1: area centroid.
  double area = 0.0;
  Vec3 moment = Vec3::Zero();
  for (const auto& t : mesh.triangles) {
    if (!usable(t)) continue;
    const Vec3 &a = mesh.positions[t[0]], &b = mesh.positions[t[1]], &c = mesh.positions[t[2]];
    const double A = 0.5 * (b - a).cross(c - a).norm();
    if (!(A > 0.0) || !std::isfinite(A)) continue;
    area += A;
    moment += A * (a + b + c) / 3.0;
  }
  if (!(area > 0.0)) {
    if (numVertices > 0) frame.origin = mesh.positions.front();
    return frame;
  }
  frame.origin = moment / area;

  // Phase 2: second moments about the centroid.
  Mat3 second = Mat3::Zero();
  for (const auto& t : mesh.triangles) {
    if (!usable(t)) continue;
    const Vec3 a = mesh.positions[t[0]] - frame.origin, b = mesh.positions[t[1]] - frame.origin,
               c = mesh.positions[t[2]] - frame.origin;
    const double A = 0.5 * (b - a).cross(c - a).norm();
    if (!(A > 0.0) || !std::isfinite(A)) continue;
    const Vec3 s = a + b + c;
    second += (A / 12.0) * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }

  // Phase 3: axes, largest moment first (the solver sorts ascending).
  const Eigen::SelfAdjointEigenSolver<Mat3> solver(second);
  Vec3 axes[3] = {solver.eigenvectors().col(2), solver.eigenvectors().col(1), solver.eigenvectors().col(0)};

  // Phase 4: signs of the first two axes by the third moment; the third completes a rotation.
  for (int k = 0; k < 2; ++k) {
    double third = 0.0;
    for (const auto& tri : mesh.triangles) {
      if (!usable(tri)) continue;
      const Vec3 &a = mesh.positions[tri[0]], &b = mesh.positions[tri[1]], &c = mesh.positions[tri[2]];
      const double A = 0.5 * (b - a).cross(c - a).norm();
      if (!(A > 0.0) || !std::isfinite(A)) continue;
      const double t0 = axes[k].dot(a - frame.origin), t1 = axes[k].dot(b - frame.origin),
                   t2 = axes[k].dot(c - frame.origin);
      third += (A / 10.0) * (t0 * t0 * t0 + t1 * t1 * t1 + t2 * t2 * t2 + t0 * t0 * (t1 + t2) +
                             t1 * t1 * (t0 + t2) + t2 * t2 * (t0 + t1) + t0 * t1 * t2);
    }
    if (third < 0.0) axes[k] = -axes[k];
  }
  axes[2] = axes[0].cross(axes[1]).normalized();
  for (int k = 0; k < 3; ++k) frame.rotation.row(k) = axes[k].transpose();
  return frame;
}

IndexedMesh inFrame(const IndexedMesh& mesh, const PrincipalFrame& frame) {
  IndexedMesh out;
  out.triangles = mesh.triangles;
  out.positions.reserve(mesh.positions.size());
  for (const Vec3& p : mesh.positions) out.positions.push_back(frame.toFrame(p));
  return out;
}

}  // namespace symremesh
