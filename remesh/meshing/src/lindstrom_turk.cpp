// Lindstrom-Turk placement and cost (lindstrom_turk.h): up to three linear constraints a·v = b
// gathered in priority order, each kept only when alpha-compatible with those before, then solved.
#include "symremesh/remesh/lindstrom_turk.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace symremesh {
namespace {

const double kSquaredCosAlpha = std::pow(std::cos(M_PI / 180.0), 2.0);  // one degree
const double kSquaredSinAlpha = std::pow(std::sin(M_PI / 180.0), 2.0);

class Constraints {
 public:
  int count() const { return n_; }

  // Adds a·v = b when a is far enough from the span of those taken.
  void add(const Vec3& a, double b) {
    if (n_ == 3) return;
    const double aa = a.squaredNorm();
    if (!(aa > 0.0) || !std::isfinite(aa)) return;
    if (n_ == 1) {
      const double d = a.dot(a_[0]);
      if (d * d >= kSquaredCosAlpha * aa * a_[0].squaredNorm()) return;
    } else if (n_ == 2) {
      const Vec3 normal = a_[0].cross(a_[1]);
      const double d = a.dot(normal);
      if (d * d <= kSquaredSinAlpha * aa * normal.squaredNorm()) return;
    }
    a_[n_] = a;
    b_[n_] = b;
    ++n_;
  }

  // The least of ½vᵀHv − cᵀv in the directions the constraints taken leave free.
  void addFromGradient(const Mat3& H, const Vec3& c) {
    if (n_ == 0) {
      for (int k = 0; k < 3; ++k) add(H.row(k).transpose(), c[k]);
    } else if (n_ == 1) {
      const Vec3 u = a_[0].normalized();
      const Vec3 helper = std::abs(u.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
      const Vec3 q0 = u.cross(helper).normalized();
      const Vec3 q1 = u.cross(q0);
      add(H.transpose() * q0, q0.dot(c));
      add(H.transpose() * q1, q1.dot(c));
    } else if (n_ == 2) {
      const Vec3 q = a_[0].cross(a_[1]);
      add(H.transpose() * q, q.dot(c));
    }
  }

  bool solve(Vec3& v) const {
    if (n_ < 3) return false;
    Mat3 A;
    for (int k = 0; k < 3; ++k) A.row(k) = a_[k].transpose();
    const Vec3 b(b_[0], b_[1], b_[2]);
    Eigen::FullPivLU<Mat3> lu(A);
    if (!lu.isInvertible()) return false;
    v = lu.solve(b);
    return v.allFinite();
  }

 private:
  int n_ = 0;
  std::array<Vec3, 3> a_;
  std::array<double, 3> b_{};
};

Vec3 areaNormal(const std::array<Vec3, 3>& t) { return (t[1] - t[0]).cross(t[2] - t[0]); }

// |e × (v − a)|² = (v − a)ᵀ(|e|²I − eeᵀ)(v − a): twice the area v sweeps over the line a + s e.
Mat3 lineHessian(const Vec3& e) { return e.squaredNorm() * Mat3::Identity() - e * e.transpose(); }

}  // namespace

void EdgeStar::clear(const Vec3& newOrigin) {
  origin = newOrigin;
  normalSquares.setZero();
  normalOffsets.setZero();
  offsetSquares = 0.0;
  normalSum.setZero();
  offsetSum = 0.0;
  lines.clear();
  linkSum.setZero();
  linkCount = 0;
  planes.clear();
  squaredLength = 0.0;
}

void EdgeStar::addTriangle(const std::array<Vec3, 3>& t, double sign) {
  const Vec3 n = areaNormal(t);
  const double offset = n.dot(t[0] - origin);
  normalSquares += sign * n * n.transpose();
  normalOffsets += sign * offset * n;
  offsetSquares += sign * offset * offset;
  normalSum += sign * n;
  offsetSum += sign * offset;
}

void EdgeStar::addFan(const Mat3& squares, const Vec3& sum, const Vec3& through) {
  // Every face of the fan has offset n·d, d = through − origin.
  const Vec3 d = through - origin;
  const Vec3 Sd = squares * d;
  normalSquares += squares;
  normalOffsets += Sd;
  offsetSquares += d.dot(Sd);
  normalSum += sum;
  offsetSum += sum.dot(d);
}

void EdgeStar::addLinkVertex(const Vec3& l) {
  linkSum += l - origin;
  ++linkCount;
}

// Solved about the star's origin y = v − origin; the position returned is v.
LindstromTurkPlacement lindstromTurkPlacement(const EdgeStar& star) {
  const Vec3& o = star.origin;
  Constraints constraints;
  for (const Plane& plane : star.planes) constraints.add(plane.normal(), plane.offset() - plane.normal().dot(o));
  // Volume preservation, then volume optimisation.
  constraints.add(star.normalSum, star.offsetSum);
  constraints.addFromGradient(star.normalSquares, star.normalOffsets);
  // Lines: the area swept over them.
  if (!star.lines.empty()) {
    Mat3 L = Mat3::Zero();
    Vec3 l = Vec3::Zero();
    for (const auto& [end, other] : star.lines) {
      const Mat3 h = lineHessian(other - end);
      L += h;
      l += h * (other - o);
    }
    constraints.addFromGradient(L, l);
  }
  // Shape: the link's centroid.
  if (star.linkCount > 0)
    constraints.addFromGradient(static_cast<double>(star.linkCount) * Mat3::Identity(), star.linkSum);
  LindstromTurkPlacement placement;
  Vec3 y = Vec3::Zero();
  placement.ok = constraints.solve(y);
  placement.position = y + o;
  return placement;
}

double lindstromTurkCost(const EdgeStar& star, const Vec3& v, const LindstromTurkWeights& weights) {
  // Σ (n·y − offset)² = yᵀ(Σ n nᵀ)y − 2 y·Σ offset n + Σ offset².
  const Vec3 y = v - star.origin;
  const double volume = std::max(
      0.0, y.dot(star.normalSquares * y) - 2.0 * y.dot(star.normalOffsets) + star.offsetSquares);
  double boundary = 0.0;
  for (const auto& [end, other] : star.lines) boundary += (other - end).cross(v - other).squaredNorm();
  return weights.volume * volume / 36.0 + weights.boundary * boundary / 4.0 * star.squaredLength;
}

}  // namespace symremesh
