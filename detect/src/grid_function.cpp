// Grid function f = G_sigma * (surface area density) on an N^3 grid (REFERENCE.md §1).
// Phases: (1) frame: the bounding sphere maps to radius fillFraction * N about the grid centre, so
// any rotation of the grid about its centre keeps the shape and its blur inside; (2) splat each
// area-uniform sample trilinearly with weight 1 (samples are area-uniform, so this is area
// weighting); (3) separable Gaussian blur along x, y, z, each pass parallel over lines and limited
// to the band of non-empty lines (narrow band). Splatting is serial: it is a scatter, cheap next to
// the blur, and serial order keeps the sums bit-identical for any thread count.
#include "symremesh/detect/grid_function.h"

#include "symremesh/core/errors.h"
#include "symremesh/core/parallel.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace symremesh {

void GridFunctionOptions::validate() const {
  if (gridSize < 8 || gridSize > 1024) {
    throw UsageError("grid size must be in [8, 1024], got " + std::to_string(gridSize));
  }
  if (!(sigmaVoxels >= 0.5 && sigmaVoxels <= 8.0)) {
    throw UsageError("grid function sigma must be in [0.5, 8] voxels");
  }
  if (!(fillFraction >= 0.1 && fillFraction <= 0.45)) {
    throw UsageError("grid fill fraction must be in [0.1, 0.45]");
  }
}

namespace {

// One blur pass along the axis with stride `stride` (1, N or N^2). Lines that are all zero stay
// zero and are skipped.
void blurAxis(std::vector<float>& values, int n, int axis, const std::vector<float>& kernel) {
  const int radius = static_cast<int>(kernel.size() / 2);
  const std::size_t nn = static_cast<std::size_t>(n) * n;
  const std::size_t stride = axis == 0 ? 1 : (axis == 1 ? n : nn);
  parallelFor(nn, [&](std::size_t line) {
    // The line's first voxel: the two other coordinates come from `line`.
    const std::size_t a = line % n, b = line / n;
    std::size_t base = 0;
    if (axis == 0) base = a * n + b * nn;
    if (axis == 1) base = a + b * nn;
    if (axis == 2) base = a + b * n;
    thread_local std::vector<float> in;
    in.assign(n, 0.0f);
    int first = n, last = -1;
    for (int i = 0; i < n; ++i) {
      in[i] = values[base + i * stride];
      if (in[i] != 0.0f) {
        first = std::min(first, i);
        last = i;
      }
    }
    if (last < 0) return;
    const int lo = std::max(0, first - radius), hi = std::min(n - 1, last + radius);
    for (int i = lo; i <= hi; ++i) {
      float acc = 0.0f;
      const int k0 = std::max(-radius, first - i), k1 = std::min(radius, last - i);
      for (int k = k0; k <= k1; ++k) acc += kernel[k + radius] * in[i + k];
      values[base + i * stride] = acc;
    }
  }, 64);
}

}  // namespace

GridFunction computeGridFunction(const SurfaceSamples& samples, const Vec3& center, double radius,
                                 const GridFunctionOptions& options) {
  options.validate();

  // Phase 1: the frame.
  GridFunction f;
  f.size = options.gridSize;
  f.center = center;
  const int n = f.size;
  // The support of f (sphere + truncated blur) must stay one voxel inside the grid, so that the
  // rotated resampling needs no bounds checks and nothing is clipped: small grids get a smaller fill.
  const int kernelRadius = static_cast<int>(std::ceil(3.0 * options.sigmaVoxels));
  const double sphereVoxels =
      std::min(options.fillFraction * n, 0.5 * (n - 1) - 1.5 - kernelRadius);
  if (!(sphereVoxels >= 2.0)) {
    throw UsageError("grid of " + std::to_string(n) + " voxels is too small for sigma " +
                     std::to_string(options.sigmaVoxels));
  }
  f.scale = radius > 0.0 ? sphereVoxels / radius : 1.0;
  f.sigmaVoxels = options.sigmaVoxels;
  f.radiusVoxels = sphereVoxels + kernelRadius + 0.5;
  f.values.assign(static_cast<std::size_t>(n) * n * n, 0.0f);

  // Phase 2: trilinear splat.
  for (const Vec3& p : samples.points) {
    const Vec3 g = f.toGrid(p);
    const int i = static_cast<int>(std::floor(g.x()));
    const int j = static_cast<int>(std::floor(g.y()));
    const int k = static_cast<int>(std::floor(g.z()));
    if (i < 0 || j < 0 || k < 0 || i + 1 >= n || j + 1 >= n || k + 1 >= n) continue;
    const float fx = static_cast<float>(g.x() - i), fy = static_cast<float>(g.y() - j),
                fz = static_cast<float>(g.z() - k);
    const std::size_t base = (static_cast<std::size_t>(k) * n + j) * n + i;
    const std::size_t dy = n, dz = static_cast<std::size_t>(n) * n;
    f.values[base] += (1 - fx) * (1 - fy) * (1 - fz);
    f.values[base + 1] += fx * (1 - fy) * (1 - fz);
    f.values[base + dy] += (1 - fx) * fy * (1 - fz);
    f.values[base + dy + 1] += fx * fy * (1 - fz);
    f.values[base + dz] += (1 - fx) * (1 - fy) * fz;
    f.values[base + dz + 1] += fx * (1 - fy) * fz;
    f.values[base + dz + dy] += (1 - fx) * fy * fz;
    f.values[base + dz + dy + 1] += fx * fy * fz;
  }

  // Phase 3: separable Gaussian, truncated at 3 sigma.
  std::vector<float> kernel(2 * kernelRadius + 1);
  double sum = 0.0;
  for (int k = -kernelRadius; k <= kernelRadius; ++k) {
    const double w = std::exp(-0.5 * k * k / (options.sigmaVoxels * options.sigmaVoxels));
    kernel[k + kernelRadius] = static_cast<float>(w);
    sum += w;
  }
  for (float& w : kernel) w = static_cast<float>(w / sum);
  for (int axis = 0; axis < 3; ++axis) blurAxis(f.values, n, axis, kernel);
  return f;
}

}  // namespace symremesh
