#include "shapes.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>

namespace symremesh::test {

IndexedMesh icosphere(int levels) {
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
  IndexedMesh m;
  m.positions = {{-1, phi, 0}, {1, phi, 0},  {-1, -phi, 0}, {1, -phi, 0},
                 {0, -1, phi}, {0, 1, phi},  {0, -1, -phi}, {0, 1, -phi},
                 {phi, 0, -1}, {phi, 0, 1},  {-phi, 0, -1}, {-phi, 0, 1}};
  for (Vec3& p : m.positions) p.normalize();
  m.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                 {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                 {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                 {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      Vec3 p = 0.5 * (m.positions[a] + m.positions[b]);
      p.normalize();
      m.positions.push_back(p);
      const int id = static_cast<int>(m.positions.size()) - 1;
      mid.emplace(key, id);
      return id;
    };
    std::vector<std::array<int, 3>> next;
    next.reserve(m.triangles.size() * 4);
    for (const auto& t : m.triangles) {
      const int ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
      next.push_back({t[0], ab, ca});
      next.push_back({t[1], bc, ab});
      next.push_back({t[2], ca, bc});
      next.push_back({ab, bc, ca});
    }
    m.triangles = std::move(next);
  }
  return m;
}

IndexedMesh symmetricBlob(int levels) {
  IndexedMesh m = icosphere(levels);
  for (Vec3& p : m.positions) {
    const double x2 = p.x() * p.x();
    const double r = 1.0 + 0.25 * std::exp(-8.0 * ((p.y() - 0.5) * (p.y() - 0.5) + x2)) +
                     0.15 * std::sin(3.0 * p.z() + 1.0) * std::cos(2.0 * x2) + 0.2 * p.y() * p.z() +
                     0.3 * std::exp(-10.0 * (x2 - 0.3) * (x2 - 0.3) - 6.0 * (p.z() + 0.4) * (p.z() + 0.4));
    p = Vec3(0.8 * p.x(), 1.1 * p.y(), 0.9 * p.z()) * r;
  }
  return m;
}

IndexedMesh torus(int ring, int tube) {
  IndexedMesh m;
  const double kPi = 3.14159265358979323846;
  for (int i = 0; i < ring; ++i) {
    const double u = 2.0 * kPi * i / ring;
    for (int j = 0; j < tube; ++j) {
      const double v = 2.0 * kPi * j / tube;
      m.positions.emplace_back((1.0 + 0.3 * std::cos(v)) * std::cos(u),
                               (1.0 + 0.3 * std::cos(v)) * std::sin(u), 0.3 * std::sin(v));
    }
  }
  for (int i = 0; i < ring; ++i) {
    for (int j = 0; j < tube; ++j) {
      const int a = i * tube + j, b = ((i + 1) % ring) * tube + j;
      const int c = ((i + 1) % ring) * tube + (j + 1) % tube, d = i * tube + (j + 1) % tube;
      m.triangles.push_back({a, b, c});
      m.triangles.push_back({a, c, d});
    }
  }
  return m;
}

IndexedMesh gridPatch(int n) {
  IndexedMesh m;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) m.positions.emplace_back(double(i) / n, double(j) / n, 0.0);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const int a = i * (n + 1) + j, b = (i + 1) * (n + 1) + j;
      m.triangles.push_back({a, b, b + 1});
      m.triangles.push_back({a, b + 1, a + 1});
    }
  }
  return m;
}

Plane RigidMotion::apply(const Plane& plane) const {
  const Vec3 n = rotation * plane.normal();
  const Vec3 point = apply(plane.offset() * plane.normal());
  return Plane(n, n.dot(point));
}

RigidMotion randomRigidMotion(std::uint64_t seed, double maxShift, double scale) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> uni(-maxShift, maxShift);
  Eigen::Quaterniond q(gauss(rng), gauss(rng), gauss(rng), gauss(rng));
  q.normalize();
  RigidMotion m;
  m.rotation = q.toRotationMatrix();
  m.translation = Vec3(uni(rng), uni(rng), uni(rng));
  m.scale = scale;
  return m;
}

IndexedMesh transformed(const IndexedMesh& mesh, const RigidMotion& motion) {
  IndexedMesh out = mesh;
  for (Vec3& p : out.positions) p = motion.apply(p);
  return out;
}

IndexedMesh withNormalNoise(const IndexedMesh& mesh, double fractionOfDiagonal, std::uint64_t seed) {
  std::vector<Vec3> normals(mesh.numVertices(), Vec3::Zero());
  for (const auto& t : mesh.triangles) {
    const Vec3 n = (mesh.positions[t[1]] - mesh.positions[t[0]])
                       .cross(mesh.positions[t[2]] - mesh.positions[t[0]]);
    for (int v : t) normals[v] += n;
  }
  const double sigma = fractionOfDiagonal * boundingBox(mesh.positions).diagonal();
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss(0.0, sigma);
  IndexedMesh out = mesh;
  for (std::size_t v = 0; v < out.numVertices(); ++v) {
    const double len = normals[v].norm();
    if (len > 0) out.positions[v] += gauss(rng) * normals[v] / len;
  }
  return out;
}

IndexedMesh combined(const IndexedMesh& a, const IndexedMesh& b) {
  IndexedMesh out = a;
  const int base = static_cast<int>(a.numVertices());
  out.positions.insert(out.positions.end(), b.positions.begin(), b.positions.end());
  for (const auto& t : b.triangles) out.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  return out;
}

IndexedMesh reordered(const IndexedMesh& mesh, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<int> newIndex(mesh.numVertices());
  std::iota(newIndex.begin(), newIndex.end(), 0);
  std::shuffle(newIndex.begin(), newIndex.end(), rng);
  IndexedMesh out;
  out.positions.resize(mesh.numVertices());
  for (std::size_t v = 0; v < mesh.numVertices(); ++v)
    out.positions[newIndex[v]] = mesh.positions[v];
  for (const auto& t : mesh.triangles) {
    const int r = static_cast<int>(rng() % 3);
    out.triangles.push_back({newIndex[t[r]], newIndex[t[(r + 1) % 3]], newIndex[t[(r + 2) % 3]]});
  }
  std::shuffle(out.triangles.begin(), out.triangles.end(), rng);
  return out;
}

}  // namespace symremesh::test
