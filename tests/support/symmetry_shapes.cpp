#include "symmetry_shapes.h"

#include "shapes.h"

#include <cmath>
#include <random>

namespace symremesh::test {

MirrorSymmetricShape::MirrorSymmetricShape(std::uint64_t seed, int bumps) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> amplitude(0.2, 0.5), width(0.35, 0.7);
  for (int b = 0; b < bumps; ++b) {
    Vec3 c(gauss(rng), gauss(rng), gauss(rng));
    c.normalize();
    const double a = amplitude(rng), w = width(rng);
    for (const Vec3& centre : {c, Vec3(-c.x(), c.y(), c.z())}) {
      centres_.push_back(centre);
      amplitudes_.push_back(a);
      widths_.push_back(w);
    }
  }
}

Vec3 MirrorSymmetricShape::point(const Vec3& u) const {
  // A base that breaks every plane but x = 0 (it depends on x only through the bumps' symmetric
  // placement): y z breaks y = 0 and z = 0, y^3 breaks y = +-z.
  double r = 1.0 + 0.3 * u.y() * u.z() + 0.25 * u.y() * u.y() * u.y();
  for (std::size_t b = 0; b < centres_.size(); ++b) {
    r += amplitudes_[b] * std::exp(-(u - centres_[b]).squaredNorm() / (widths_[b] * widths_[b]));
  }
  const Vec3 p = r * u;
  return Vec3(0.8 * p.x(), 1.1 * p.y(), 0.9 * p.z());
}

IndexedMesh mirrorTessellated(const MirrorSymmetricShape& shape, int levels) {
  IndexedMesh m = icosphere(levels);
  for (Vec3& p : m.positions) p = shape.point(p.normalized());
  return m;
}

IndexedMesh jitteredHalfTessellated(const MirrorSymmetricShape& shape, int levels, double jitter,
                                    std::uint64_t seed) {
  IndexedMesh m = icosphere(levels);
  const double edge = 1.1 / (1 << levels);  // icosahedron edge ~1.05 on the unit sphere, halved per level
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  for (Vec3& p : m.positions) {
    Vec3 u = p.normalized();
    const double dx = uni(rng), dy = uni(rng), dz = uni(rng);
    if (u.x() > 1e-9) {
      Vec3 moved = (u + jitter * edge * Vec3(dx, dy, dz)).normalized();
      if (moved.x() > 1e-9) u = moved;
    }
    p = shape.point(u);
  }
  return m;
}

}  // namespace symremesh::test
