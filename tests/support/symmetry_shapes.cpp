#include "symmetry_shapes.h"

#include "shapes.h"

#include <algorithm>
#include <cmath>
#include <map>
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

IndexedMesh facetedHalvesTriangulatedApart(const MirrorSymmetricShape& shape, int levels) {
  const IndexedMesh coarse = mirrorTessellated(shape, levels);
  IndexedMesh m;
  m.positions = coarse.positions;
  std::map<std::pair<int, int>, int> midpoints;
  auto midpoint = [&](int a, int b) {
    const auto key = std::minmax(a, b);
    const auto found = midpoints.find(key);
    if (found != midpoints.end()) return found->second;
    const int index = static_cast<int>(m.positions.size());
    m.positions.push_back(0.5 * (coarse.positions[a] + coarse.positions[b]));
    midpoints.emplace(key, index);
    return index;
  };
  for (const auto& t : coarse.triangles) {
    const int a = t[0], b = t[1], c = t[2];
    const int ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
    const Vec3 centroid = (coarse.positions[a] + coarse.positions[b] + coarse.positions[c]) / 3.0;
    if (centroid.x() >= -1e-12) {
      for (const std::array<int, 3>& u :
           {std::array<int, 3>{a, ab, ca}, {ab, b, bc}, {ca, bc, c}, {ab, bc, ca}})
        m.triangles.push_back(u);
    } else {
      const int g = static_cast<int>(m.positions.size());
      m.positions.push_back(centroid);
      for (const std::array<int, 3>& u : {std::array<int, 3>{a, ab, g},
                                          {ab, b, g},
                                          {b, bc, g},
                                          {bc, c, g},
                                          {c, ca, g},
                                          {ca, a, g}})
        m.triangles.push_back(u);
    }
  }
  return m;
}

IndexedMesh boxWithSidesTriangulatedApart(int n) {
  IndexedMesh m;
  std::map<std::array<long, 3>, int> vertexAt;  // on the grid of step 1 / n, exact
  auto vertex = [&](const std::array<long, 3>& g) {
    const auto found = vertexAt.find(g);
    if (found != vertexAt.end()) return found->second;
    const int index = static_cast<int>(m.positions.size());
    m.positions.emplace_back(double(g[0]) / n, double(g[1]) / n, double(g[2]) / n);
    vertexAt.emplace(g, index);
    return index;
  };
  const std::array<long, 3> half{n, (3 * n) / 5, (2 * n) / 5};
  // Each of the six faces: axis a fixed at +-half, spanned by axes u and v (u, v, a right-handed
  // so the quads face outwards for the + side).
  for (int a = 0; a < 3; ++a) {
    const int u = (a + 1) % 3, v = (a + 2) % 3;
    for (int sign : {1, -1}) {
      for (long i = -half[u]; i < half[u]; ++i)
        for (long j = -half[v]; j < half[v]; ++j) {
          auto at = [&](long di, long dj) {
            std::array<long, 3> g{};
            g[a] = sign * half[a];
            g[u] = i + di;
            g[v] = j + dj;
            return vertex(g);
          };
          int q[4] = {at(0, 0), at(1, 0), at(1, 1), at(0, 1)};
          if (sign < 0) std::swap(q[1], q[3]);
          // The diagonal through the quad's lexicographically first corner on the x > 0 side,
          // the other one on the x < 0 side (the first there by (-x, y, z) would make twins).
          double centreX = 0.0;
          for (int k : q) centreX += m.positions[k].x();
          const double flip = centreX > 0.0 ? 1.0 : -1.0;
          auto key = [&](int k) {
            const Vec3& p = m.positions[k];
            return std::array<double, 3>{flip * p.x(), p.y(), p.z()};
          };
          int first = 0;
          for (int k = 1; k < 4; ++k)
            if (key(q[k]) < key(q[first])) first = k;
          if (centreX < 0.0) first = (first + 1) % 4;
          const int a = q[first], b = q[(first + 1) % 4], c = q[(first + 2) % 4],
                    d = q[(first + 3) % 4];
          m.triangles.push_back({a, b, c});
          m.triangles.push_back({a, c, d});
        }
    }
  }
  return m;
}

}  // namespace symremesh::test
