// Area-uniform surface sampling (REFERENCE.md §1). Each face gets its expected number of points,
// rounded stochastically, from a per-face counter-based random stream: deterministic and parallel.
#include "symremesh/detect/surface_sampling.h"

#include "symremesh/core/parallel.h"

#include <cmath>

namespace symremesh {
namespace {

// SplitMix64: a counter-based generator, so that face f's stream is a pure function of (seed, f).
struct SplitMix {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0); }
};

SplitMix faceStream(std::uint64_t seed, std::size_t f) {
  SplitMix s{seed * 0x2545F4914F6CDD1Dull + f};
  s.next();
  return s;
}

bool validFace(const IndexedMesh& mesh, std::size_t f) {
  for (int v : mesh.triangles[f]) {
    if (v < 0 || static_cast<std::size_t>(v) >= mesh.numVertices()) return false;
  }
  return true;
}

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

  // Phase 1: face areas (invalid faces count as zero) and the total, in a thread-count-free order.
  std::vector<double> area(numFaces, 0.0);
  parallelFor(numFaces, [&](std::size_t f) {
    if (validFace(mesh, f)) {
      const double a = triangleArea(mesh, f);
      area[f] = std::isfinite(a) ? a : 0.0;
    }
  });
  const double total = parallelSum<double>(numFaces, [&](std::size_t f) { return area[f]; });
  if (!(total > 0.0) || count == 0) return out;

  // Phase 2: stochastic rounding of each face's expected count, then offsets by a serial prefix sum.
  std::vector<std::size_t> start(numFaces + 1, 0);
  std::vector<std::uint32_t> perFace(numFaces, 0);
  const double density = static_cast<double>(count) / total;
  parallelFor(numFaces, [&](std::size_t f) {
    const double expected = area[f] * density;
    const double whole = std::floor(expected);
    SplitMix rng = faceStream(seed, f);
    perFace[f] = static_cast<std::uint32_t>(whole) + (rng.uniform() < expected - whole ? 1u : 0u);
  });
  for (std::size_t f = 0; f < numFaces; ++f) start[f + 1] = start[f] + perFace[f];

  // Phase 3: uniform barycentric points, continuing each face's stream after its rounding draw.
  const std::size_t n = start[numFaces];
  out.points.resize(n);
  out.normals.resize(n);
  out.faces.resize(n);
  parallelFor(numFaces, [&](std::size_t f) {
    if (perFace[f] == 0) return;
    SplitMix rng = faceStream(seed, f);
    rng.uniform();
    const auto& t = mesh.triangles[f];
    const Vec3& a = mesh.positions[t[0]];
    const Vec3& b = mesh.positions[t[1]];
    const Vec3& c = mesh.positions[t[2]];
    const Vec3 normal = faceNormal(mesh, f);
    for (std::size_t s = start[f]; s < start[f + 1]; ++s) {
      double u = rng.uniform(), v = rng.uniform();
      if (u + v > 1.0) {
        u = 1.0 - u;
        v = 1.0 - v;
      }
      out.points[s] = a + u * (b - a) + v * (c - a);
      out.normals[s] = normal;
      out.faces[s] = static_cast<int>(f);
    }
  }, 256);
  out.areaPerSample = n > 0 ? total / static_cast<double>(n) : 0.0;
  return out;
}

}  // namespace symremesh
