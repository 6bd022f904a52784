// The demo mask. A (longitude λ, latitude β) grid over the front of an ellipsoid is displaced
// along the shell normal by facial features that depend on λ only through |λ|, so the shape is
// mirror-symmetric about x = 0; the grid points are jittered independently (an asymmetric
// tessellation, as a scanner produces), vertex noise is added, holes are cut, and a gash is
// carved on one side of the chin.
#include "symremesh/pipeline/demo_model.h"

#include "symremesh/core/errors.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace symremesh {
namespace {

double gauss2(double x, double y, double cx, double cy, double sx, double sy) {
  const double dx = (x - cx) / sx, dy = (y - cy) / sy;
  return std::exp(-0.5 * (dx * dx + dy * dy));
}

// Displacement of the shell at (λ, β) along its normal: symmetric in λ.
double features(double lam, double beta, bool gash) {
  const double a = std::abs(lam);
  double h = 0.0;
  h += 0.22 * gauss2(lam, beta, 0.0, -0.08, 0.07, 0.22) * (beta < 0.2 ? 1.0 : std::exp(-20 * (beta - 0.2) * (beta - 0.2)));  // nose ridge
  h += 0.06 * gauss2(lam, beta, 0.0, -0.28, 0.09, 0.05);    // nose tip
  h -= 0.13 * gauss2(a, beta, 0.33, 0.17, 0.12, 0.08);      // eye sockets
  h += 0.03 * gauss2(a, beta, 0.33, 0.17, 0.05, 0.03);      // eyeballs
  h += 0.07 * gauss2(a, beta, 0.28, 0.33, 0.22, 0.045);     // brow ridge
  h += 0.04 * gauss2(a, beta, 0.5, -0.18, 0.12, 0.12);      // cheekbones
  h -= 0.05 * gauss2(lam, beta, 0.0, -0.46, 0.2, 0.02);     // mouth
  h += 0.025 * gauss2(lam, beta, 0.0, -0.42, 0.17, 0.025);  // upper lip
  h += 0.025 * gauss2(lam, beta, 0.0, -0.51, 0.15, 0.025);  // lower lip
  h += 0.07 * gauss2(lam, beta, 0.0, -0.72, 0.16, 0.08);    // chin
  h -= 0.03 * gauss2(a, beta, 0.85, 0.05, 0.06, 0.2);       // temples
  if (gash) {
    // A slanted cut on the right side of the chin (x > 0).
    const double t = (beta + 0.72) * 0.8 + (lam - 0.2) * 0.6;
    const double across = (lam - 0.2) * 0.8 - (beta + 0.72) * 0.6;
    h -= 0.06 * std::exp(-0.5 * (across / 0.015) * (across / 0.012)) * std::exp(-0.5 * (t / 0.07) * (t / 0.07));
  }
  return h;
}

// An ellipsoidal shell whose lower half narrows into a jaw, so the head has no up-down symmetry.
Vec3 shell(double lam, double beta) {
  const double jaw = beta < 0.0 ? 1.0 - 0.28 * std::sin(-beta) * std::sin(-beta) : 1.0;
  return Vec3(0.75 * jaw * std::sin(lam) * std::cos(beta), 1.0 * std::sin(beta),
              0.8 * (0.85 + 0.15 * jaw) * std::cos(lam) * std::cos(beta));
}

}  // namespace

void DemoModelOptions::validate() const {
  if (faces < 1000 || faces > 2000000) throw UsageError("demo model faces must be in [1000, 2e6]");
  if (!(noise >= 0.0 && noise < 0.05)) throw UsageError("demo model noise must be in [0, 0.05)");
  if (!(jitter >= 0.0 && jitter <= 0.45)) throw UsageError("demo model jitter must be in [0, 0.45]");
}

IndexedMesh makeDemoMask(const DemoModelOptions& options) {
  options.validate();
  const double lam0 = 1.75, beta0 = -1.05, beta1 = 1.1;  // extent of the mask
  // Grid resolution for ~faces triangles with an aspect close to the surface's.
  const double aspect = (2 * lam0 * 0.7) / (beta1 - beta0);
  const int nb = std::max(8, static_cast<int>(std::sqrt(options.faces / (2.0 * aspect))));
  const int nl = std::max(8, static_cast<int>(nb * aspect));
  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);

  // Phase 1: jittered parameter grid (the border rows and columns stay straight).
  IndexedMesh mesh;
  const double dl = 2 * lam0 / nl, db = (beta1 - beta0) / nb;
  std::vector<std::pair<double, double>> params;
  for (int j = 0; j <= nb; ++j) {
    for (int i = 0; i <= nl; ++i) {
      double lam = -lam0 + i * dl, beta = beta0 + j * db;
      if (i > 0 && i < nl && j > 0 && j < nb) {
        lam += options.jitter * dl * uni(rng);
        beta += options.jitter * db * uni(rng);
      }
      params.emplace_back(lam, beta);
    }
  }
  // Phase 2: displaced shell positions (normal by central differences of the shell).
  const double eps = 1e-5;
  for (const auto& [lam, beta] : params) {
    const Vec3 p = shell(lam, beta);
    const Vec3 n = (shell(lam + eps, beta) - shell(lam - eps, beta))
                       .cross(shell(lam, beta + eps) - shell(lam, beta - eps)).normalized();
    mesh.positions.push_back(p + features(lam, beta, options.gash) * n);
  }
  // Phase 3: triangles, alternating the diagonal pseudo-randomly; skip the holes.
  struct Hole { double lam, beta, r; };
  const Hole holes[] = {{-0.75, 0.62, 0.06}, {0.95, -0.5, 0.05}, {0.12, 0.8, 0.04}};
  auto inHole = [&](double lam, double beta) {
    if (!options.holes) return false;
    for (const Hole& h : holes)
      if ((lam - h.lam) * (lam - h.lam) + (beta - h.beta) * (beta - h.beta) < h.r * h.r) return true;
    return false;
  };
  std::uniform_int_distribution<int> coin(0, 1);
  for (int j = 0; j < nb; ++j) {
    for (int i = 0; i < nl; ++i) {
      const int a = j * (nl + 1) + i, b = a + 1, c = a + nl + 2, d = a + nl + 1;
      const double cl = -lam0 + (i + 0.5) * dl, cb = beta0 + (j + 0.5) * db;
      const bool diag = coin(rng) == 1;
      if (inHole(cl, cb)) continue;
      if (diag) {
        mesh.triangles.push_back({a, b, c});
        mesh.triangles.push_back({a, c, d});
      } else {
        mesh.triangles.push_back({a, b, d});
        mesh.triangles.push_back({b, c, d});
      }
    }
  }
  // Phase 4: scan noise along the vertex normals.
  std::vector<Vec3> normals(mesh.numVertices(), Vec3::Zero());
  for (const auto& t : mesh.triangles) {
    const Vec3 n = (mesh.positions[t[1]] - mesh.positions[t[0]]).cross(mesh.positions[t[2]] - mesh.positions[t[0]]);
    for (int v : t) normals[v] += n;
  }
  const double sigma = options.noise * boundingBox(mesh.positions).diagonal();
  for (std::size_t v = 0; v < mesh.numVertices(); ++v) {
    const double len = normals[v].norm();
    if (len > 0.0) mesh.positions[v] += sigma * gauss(rng) * normals[v] / len;
  }
  // Drop vertices no face uses (inside the holes).
  std::vector<int> remap(mesh.numVertices(), -1);
  IndexedMesh out;
  for (auto& t : mesh.triangles) {
    for (int& v : t) {
      if (remap[v] < 0) {
        remap[v] = static_cast<int>(out.positions.size());
        out.positions.push_back(mesh.positions[v]);
      }
      v = remap[v];
    }
  }
  out.triangles = std::move(mesh.triangles);
  return out;
}

std::vector<std::array<std::uint8_t, 3>> demoMaskColors(const IndexedMesh& mask) {
  const BoundingBox box = boundingBox(mask.positions);
  const Vec3 centre = box.center();
  const Vec3 half = 0.5 * box.extent().cwiseMax(Vec3::Constant(1e-300));
  std::vector<std::array<std::uint8_t, 3>> colors;
  colors.reserve(mask.numVertices());
  for (const Vec3& p : mask.positions) {
    // Coordinates in [-1, 1] of the box; |x| keeps the paint symmetric.
    const double x = std::abs(p.x() - centre.x()) / half.x(), y = (p.y() - centre.y()) / half.y();
    const double rim = std::min(1.0, std::sqrt(x * x + y * y));
    Vec3 c = Vec3(190, 130, 70) * (1.0 - 0.45 * rim * rim);                         // bronze
    const double lips = gauss2(x, y, 0.0, -0.55, 0.22, 0.07);
    const double shadow = gauss2(x, y, 0.42, 0.3, 0.16, 0.1);
    c = (1.0 - lips) * c + lips * Vec3(170, 30, 40);                                // lips
    c = (1.0 - shadow) * c + shadow * Vec3(50, 80, 160);                            // eye shadow
    colors.push_back({static_cast<std::uint8_t>(std::clamp(c.x(), 0.0, 255.0)),
                      static_cast<std::uint8_t>(std::clamp(c.y(), 0.0, 255.0)),
                      static_cast<std::uint8_t>(std::clamp(c.z(), 0.0, 255.0))});
  }
  return colors;
}

}  // namespace symremesh
