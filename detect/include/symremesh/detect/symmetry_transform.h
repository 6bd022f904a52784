// The planar reflective symmetry transform S(n, rho) = <f, f o gamma> / <f, f> of a grid function,
// for many parallel planes at once. Paper: Podolak et al. 2006 §4.2 (via Golovinskiy et al. 2007
// §3.1); REFERENCE.md §1 "FFT evaluation".
// For a direction n the grid is resampled in a frame whose third axis is n; each line g_y along n
// gives sum_y (g_y * g_y)(2 rho), a self-convolution, evaluated by FFT for all 2N - 1 offsets
// rho_m = (m - (N - 1)) / 2 voxels (half-voxel steps about the grid centre), and normalised by the
// resampled grid's own norm sum_y |g_y|^2 (so that rotated, interpolation-smoothed grids are not
// penalised against axis-aligned ones).
#pragma once

#include "symremesh/core/plane.h"
#include "symremesh/core/types.h"
#include "symremesh/detect/grid_function.h"

#include <memory>
#include <vector>

namespace symremesh {

// Directions on the hemisphere z >= 0, a Fibonacci lattice: `count` nearly uniform unit vectors.
std::vector<Vec3> hemisphereDirections(int count);

// Angular spacing (radians) of `count` uniform directions on a hemisphere: sqrt(2 pi / count).
double hemisphereSpacing(int count);

class SymmetryTransform {
 public:
  // Keeps a reference to `f`, which must outlive the transform.
  explicit SymmetryTransform(const GridFunction& f);
  ~SymmetryTransform();
  SymmetryTransform(const SymmetryTransform&) = delete;
  SymmetryTransform& operator=(const SymmetryTransform&) = delete;

  const GridFunction& function() const { return f_; }
  int numOffsets() const { return 2 * f_.size - 1; }
  // Offset of sample m from the grid centre along the direction, input units.
  double relativeOffset(int m) const { return 0.5 * (m - (f_.size - 1)) / f_.scale; }
  // Offset index (fractional) of a relative offset in input units.
  double offsetIndex(double relative) const { return 2.0 * relative * f_.scale + (f_.size - 1); }
  // Plane offset in input coordinates of (direction, sample m): n . center + relativeOffset(m).
  double planeOffset(const Vec3& direction, int m) const {
    return direction.dot(f_.center) + relativeOffset(m);
  }

  // S for every direction (unit vectors) and offset: row-major, directions.size() * numOffsets().
  // Parallel over directions; each row is computed by one thread, so results are identical for any
  // thread count. lineStride > 1 uses every lineStride-th line in both cross directions: a coarser
  // quadrature of the inner products (f is smooth over sigma), lineStride^2 times cheaper.
  std::vector<float> evaluate(const std::vector<Vec3>& directions, int lineStride = 1) const;

  // S at `plane` from the row evaluated for its normal, linearly interpolated in the offset.
  double interpolate(const float* row, const Plane& plane) const;

 private:
  struct Workspace;
  void evaluateDirection(const Vec3& direction, int lineStride, Workspace& ws, float* row) const;

  static constexpr int kBrickShift = 2;  // bricks of 4^3 voxels (measured faster than 8^3)
  const GridFunction& f_;
  int bricksPerAxis_ = 0;
  std::vector<unsigned char> brickOccupied_;  // brick has a non-zero value within a cell's reach
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace symremesh
