// Lindstrom-Turk placement and cost (lindstrom_turk.h): up to three linear constraints a·v = b
// gathered in priority order, each kept only when alpha-compatible with those before, then solved.
#include "symremesh/remesh/lindstrom_turk.h"

#include <Eigen/Dense>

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

// The vertex's volume term for triangle t: n_t·v − n_t·t₀ (six times the swept volume).
Vec3 areaNormal(const std::array<Vec3, 3>& t) { return (t[1] - t[0]).cross(t[2] - t[0]); }

// |e × (v − a)|² = (v − a)ᵀ(|e|²I − eeᵀ)(v − a): twice the area v sweeps over the line a + s e.
Mat3 lineHessian(const Vec3& e) { return e.squaredNorm() * Mat3::Identity() - e * e.transpose(); }

}  // namespace

LindstromTurkPlacement lindstromTurkPlacement(const EdgeStar& star) {
  Constraints constraints;
  for (const Plane& plane : star.planes) constraints.add(plane.normal(), plane.offset());
  // Volume preservation, then volume optimisation.
  Vec3 normalSum = Vec3::Zero();
  double volumeSum = 0.0;
  Mat3 H = Mat3::Zero();
  Vec3 c = Vec3::Zero();
  for (const auto& t : star.triangles) {
    const Vec3 n = areaNormal(t);
    const double d = n.dot(t[0]);
    normalSum += n;
    volumeSum += d;
    H += n * n.transpose();
    c += d * n;
  }
  constraints.add(normalSum, volumeSum);
  constraints.addFromGradient(H, c);
  // Lines: the area swept over them.
  if (!star.lines.empty()) {
    Mat3 L = Mat3::Zero();
    Vec3 l = Vec3::Zero();
    for (const auto& [end, other] : star.lines) {
      const Mat3 h = lineHessian(other - end);
      L += h;
      l += h * other;
    }
    constraints.addFromGradient(L, l);
  }
  // Shape: the link's centroid.
  if (!star.link.empty()) {
    Vec3 sum = Vec3::Zero();
    for (const Vec3& p : star.link) sum += p;
    constraints.addFromGradient(static_cast<double>(star.link.size()) * Mat3::Identity(), sum);
  }
  LindstromTurkPlacement placement;
  placement.ok = constraints.solve(placement.position);
  return placement;
}

double lindstromTurkCost(const EdgeStar& star, const Vec3& v, const LindstromTurkWeights& weights) {
  double volume = 0.0;
  for (const auto& t : star.triangles) {
    const Vec3 n = areaNormal(t);
    const double swept = n.dot(v) - n.dot(t[0]);
    volume += swept * swept;
  }
  double boundary = 0.0;
  for (const auto& [end, other] : star.lines) boundary += (other - end).cross(v - other).squaredNorm();
  double shape = 0.0;
  if (weights.shape > 0.0)
    for (const Vec3& p : star.link) shape += (v - p).squaredNorm();
  const double L2 = star.squaredLength;
  return weights.volume * volume / 36.0 + weights.boundary * boundary / 4.0 * L2 +
         weights.shape * shape * L2 * L2;
}

}  // namespace symremesh
