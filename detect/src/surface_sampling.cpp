// Area-uniform surface points that depend on the surface alone (surface_sampling.h). Phases:
// (1) face areas, the total and the area centroid; (2) per face its rigid-invariant key, its
// corners in key order, their ties and its count; a serial prefix sum of the counts; (3) the
// points, in parallel over faces.
#include "symremesh/detect/surface_sampling.h"

#include "symremesh/core/parallel.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace symremesh {
namespace {

// SplitMix64's finaliser: a good 64-bit mixing function.
std::uint64_t mix(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

std::uint64_t combine(std::uint64_t h, std::uint64_t v) { return mix(h ^ mix(v)); }

// A non-negative number rounded to 20 bits of mantissa, as an integer: two poses of one face give
// the same key unless their rounding differences (up to ~1e-12 relative, for small faces far from
// the origin) straddle a rounding boundary 2^-21 apart: a chance of ~2e-6 per value.
std::uint64_t quantised(double x) {
  if (!(x > 0.0) || !std::isfinite(x)) return 0;
  int exponent = 0;
  const double mantissa = std::frexp(x, &exponent);  // in [0.5, 1)
  const auto q = static_cast<std::uint64_t>(std::llround(std::ldexp(mantissa, 21)));
  return (static_cast<std::uint64_t>(exponent + 4096) << 24) | q;
}

bool validFace(const IndexedMesh& mesh, std::size_t f) {
  for (int v : mesh.triangles[f]) {
    if (v < 0 || static_cast<std::size_t>(v) >= mesh.numVertices()) return false;
  }
  return true;
}

// A counter-based random stream (SplitMix64) started from a face's key.
struct Stream {
  std::uint64_t state;
  double uniform() {
    state += 0x9E3779B97F4A7C15ull;
    std::uint64_t z = state;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * (1.0 / 9007199254740992.0);
  }
};

}  // namespace

Vec3 faceNormal(const IndexedMesh& mesh, std::size_t f) {
  if (!validFace(mesh, f)) return Vec3::Zero();
  const auto& t = mesh.triangles[f];
  const Vec3 n = (mesh.positions[t[1]] - mesh.positions[t[0]])
                     .cross(mesh.positions[t[2]] - mesh.positions[t[0]]);
  const double len = n.norm();
  return len > 0.0 && std::isfinite(len) ? Vec3(n / len) : Vec3::Zero();
}

SurfaceSamples sampleSurface(const IndexedMesh& mesh, std::size_t count, std::uint64_t seed) {
  SurfaceSamples out;
  const std::size_t numFaces = mesh.numFaces();

  // Phase 1: face areas (invalid faces count as zero), the total and the area centroid, in a
  // thread-count-free order.
  std::vector<double> area(numFaces, 0.0);
  parallelFor(numFaces, [&](std::size_t f) {
    if (validFace(mesh, f)) {
      const double a = triangleArea(mesh, f);
      area[f] = std::isfinite(a) ? a : 0.0;
    }
  });
  auto centroidOf = [&mesh](std::size_t f) {
    const auto& t = mesh.triangles[f];
    return Vec3((mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]) / 3.0);
  };
  const double total = parallelSum<double>(numFaces, [&](std::size_t f) { return area[f]; });
  if (!(total > 0.0) || count == 0) return out;
  Vec3 centre;
  for (int k = 0; k < 3; ++k) {
    centre[k] = parallelSum<double>(numFaces, [&](std::size_t f) {
      return area[f] > 0.0 ? area[f] * centroidOf(f)[k] : 0.0;
    }) / total;
  }

  // Phase 2: each face's key (its random stream), its corners in the order of their keys, the
  // corner permutations no key tells apart (their orbit size), and the number of draws: e_f over
  // the orbit size, rounded stochastically; every draw gives one point per permutation.
  const double density = static_cast<double>(count) / total;
  std::vector<std::uint64_t> key(numFaces, 0);
  std::vector<std::array<int, 3>> corners(numFaces);
  std::vector<int> orbit(numFaces, 1);  // 1, 2 (corners 0 and 1 tie), -2 (1 and 2) or 6 (all)
  std::vector<std::size_t> perFace(numFaces, 0);
  parallelFor(numFaces, [&](std::size_t f) {
    if (!(area[f] > 0.0)) return;
    const auto& t = mesh.triangles[f];
    const Vec3 &a = mesh.positions[t[0]], &b = mesh.positions[t[1]], &c = mesh.positions[t[2]];
    std::array<double, 3> edges{(b - c).squaredNorm(), (c - a).squaredNorm(), (a - b).squaredNorm()};
    std::sort(edges.begin(), edges.end());
    std::uint64_t h = mix(seed);
    for (double e : edges) h = combine(h, quantised(e / total));
    h = combine(h, quantised((centroidOf(f) - centre).squaredNorm() / total));
    key[f] = h;
    std::array<std::uint64_t, 3> k{};
    for (int i = 0; i < 3; ++i) k[i] = quantised((mesh.positions[t[i]] - centre).squaredNorm() / total);
    std::array<int, 3> order{0, 1, 2};
    std::sort(order.begin(), order.end(), [&k](int x, int y) { return k[x] < k[y]; });
    for (int i = 0; i < 3; ++i) corners[f][i] = t[order[i]];
    const bool low = k[order[0]] == k[order[1]], high = k[order[1]] == k[order[2]];
    orbit[f] = low && high ? 6 : (low ? 2 : (high ? -2 : 1));  // -2: corners 1 and 2 tie
    const double expected = area[f] * density / std::abs(orbit[f]);
    const double whole = std::floor(expected);
    Stream rng{h};
    perFace[f] = std::abs(orbit[f]) *
                 (static_cast<std::size_t>(whole) + (rng.uniform() < expected - whole ? 1u : 0u));
  }, 256);
  std::vector<std::size_t> start(numFaces + 1, 0);
  for (std::size_t f = 0; f < numFaces; ++f) start[f + 1] = start[f] + perFace[f];

  // Phase 3: uniform barycentric points on the ordered corners, continuing each face's stream,
  // with their images under the orbit's permutations.
  const std::size_t n = start[numFaces];
  out.points.resize(n);
  out.normals.resize(n);
  out.faces.resize(n);
  parallelFor(numFaces, [&](std::size_t f) {
    if (perFace[f] == 0) return;
    const Vec3& a = mesh.positions[corners[f][0]];
    const Vec3& b = mesh.positions[corners[f][1]];
    const Vec3& c = mesh.positions[corners[f][2]];
    const Vec3 normal = faceNormal(mesh, f);
    Stream rng{key[f]};
    rng.uniform();
    std::size_t s = start[f];
    auto emit = [&](double wa, double wb, double wc) {
      out.points[s] = wa * a + wb * b + wc * c;
      out.normals[s] = normal;
      out.faces[s] = static_cast<int>(f);
      ++s;
    };
    while (s < start[f + 1]) {
      double u = rng.uniform(), v = rng.uniform();
      if (u + v > 1.0) {
        u = 1.0 - u;
        v = 1.0 - v;
      }
      const double w = 1.0 - u - v;  // weights (w, u, v) on (a, b, c)
      emit(w, u, v);
      if (orbit[f] == 2) emit(u, w, v);
      if (orbit[f] == -2) emit(w, v, u);
      if (orbit[f] == 6) {
        emit(w, v, u);
        emit(u, w, v);
        emit(u, v, w);
        emit(v, w, u);
        emit(v, u, w);
      }
    }
  }, 256);
  out.areaPerSample = n > 0 ? total / static_cast<double>(n) : 0.0;
  return out;
}

}  // namespace symremesh
