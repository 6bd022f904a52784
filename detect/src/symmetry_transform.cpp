// Per-direction FFT self-convolution of the resampled grid (REFERENCE.md §1, Podolak et al. 2006).
// Cost per direction is O(N^3 log N) at worst; in practice only the lines that cross the support
// sphere of f are resampled (stepping incrementally along the line, skipping empty cells) and only
// the lines that carry a non-zero sample are transformed. FFTW (single precision) plans are created
// once per thread with FFTW_ESTIMATE (the same algorithm in every thread, hence the same bits) and
// reused through the new-array execute functions; no plan is created in the hot loop.
#include "symremesh/detect/symmetry_transform.h"

#include "symremesh/core/parallel.h"

#include <fftw3.h>
#include <tbb/enumerable_thread_specific.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <mutex>

namespace symremesh {

std::vector<Vec3> hemisphereDirections(int count) {
  // Fibonacci lattice on z in (0, 1]: z uniform (area-uniform on the hemisphere), golden-angle longitude.
  const double kGoldenAngle = 3.14159265358979323846 * (3.0 - std::sqrt(5.0));
  std::vector<Vec3> dirs;
  dirs.reserve(count);
  for (int i = 0; i < count; ++i) {
    const double z = 1.0 - (i + 0.5) / count;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double phi = kGoldenAngle * i;
    dirs.emplace_back(r * std::cos(phi), r * std::sin(phi), z);
  }
  return dirs;
}

double hemisphereSpacing(int count) {
  return std::sqrt(2.0 * 3.14159265358979323846 / std::max(1, count));
}

namespace {

std::mutex& plannerMutex() {
  static std::mutex m;  // FFTW's planner is not thread-safe; execution is.
  return m;
}

// An orthonormal frame (e1, e2, n) chosen deterministically from n.
void frameOf(const Vec3& n, Vec3& e1, Vec3& e2) {
  Eigen::Index axis = 0;
  n.cwiseAbs().minCoeff(&axis);
  e1 = n.cross(Vec3::Unit(axis)).normalized();
  e2 = n.cross(e1);
}

}  // namespace

// Per-thread buffers and plans (RAII over fftwf_malloc / fftwf_plan).
struct SymmetryTransform::Workspace {
  int length = 0;  // 2N: zero padding makes the cyclic convolution linear
  float* line = nullptr;
  fftwf_complex* spectrum = nullptr;
  float* result = nullptr;
  std::vector<std::complex<double>> accumulated;
  fftwf_plan forward = nullptr;
  fftwf_plan backward = nullptr;

  explicit Workspace(int n) : length(2 * n) {
    const int bins = length / 2 + 1;
    std::lock_guard<std::mutex> lock(plannerMutex());
    line = fftwf_alloc_real(length);
    result = fftwf_alloc_real(length);
    spectrum = fftwf_alloc_complex(bins);
    forward = fftwf_plan_dft_r2c_1d(length, line, spectrum, FFTW_ESTIMATE);
    backward = fftwf_plan_dft_c2r_1d(length, spectrum, result, FFTW_ESTIMATE);
    std::fill(line, line + length, 0.0f);
    accumulated.resize(bins);
  }
  ~Workspace() {
    std::lock_guard<std::mutex> lock(plannerMutex());
    fftwf_destroy_plan(forward);
    fftwf_destroy_plan(backward);
    fftwf_free(line);
    fftwf_free(result);
    fftwf_free(spectrum);
  }
  Workspace(const Workspace&) = delete;
  Workspace& operator=(const Workspace&) = delete;
};

struct SymmetryTransform::Impl {
  // enumerable_thread_specific copies an exemplar into each thread: the exemplar holds only N, and
  // each thread builds its Workspace (buffers and plans) on first use.
  struct Slot {
    explicit Slot(int size) : n(size) {}
    Slot(const Slot& other) : n(other.n) {}
    int n;
    std::unique_ptr<Workspace> ws;
    Workspace& get() {
      if (!ws) ws = std::make_unique<Workspace>(n);
      return *ws;
    }
  };
  explicit Impl(int n) : workspaces(Slot(n)) {}
  tbb::enumerable_thread_specific<Slot> workspaces;
};

SymmetryTransform::SymmetryTransform(const GridFunction& f) : f_(f) {
  const int n = f.size;
  impl_ = std::make_unique<Impl>(n);
  // Bricks of 2^kBrickShift voxels per axis, flagged when a trilinear cell starting in them touches
  // a non-zero value: the flags fit in L1 and let the resampling skip empty space without touching
  // the grid (the band holds ~15 % of a 128^3 grid).
  const int brick = 1 << kBrickShift;
  bricksPerAxis_ = (n + brick - 1) / brick;
  const int nb = bricksPerAxis_;
  brickOccupied_.assign(static_cast<std::size_t>(nb) * nb * nb, 0);
  parallelFor(static_cast<std::size_t>(nb) * nb, [&](std::size_t yz) {
    const int by = static_cast<int>(yz % nb), bz = static_cast<int>(yz / nb);
    for (int bx = 0; bx < nb; ++bx) {
      bool any = false;
      for (int z = bz * brick; z <= std::min(n - 1, bz * brick + brick) && !any; ++z) {
        for (int y = by * brick; y <= std::min(n - 1, by * brick + brick) && !any; ++y) {
          for (int x = bx * brick; x <= std::min(n - 1, bx * brick + brick); ++x) {
            if (f.values[(static_cast<std::size_t>(z) * n + y) * n + x] != 0.0f) {
              any = true;
              break;
            }
          }
        }
      }
      brickOccupied_[(static_cast<std::size_t>(bz) * nb + by) * nb + bx] = any ? 1 : 0;
    }
  }, 1);
}

SymmetryTransform::~SymmetryTransform() = default;

void SymmetryTransform::evaluateDirection(const Vec3& direction, int lineStride, Workspace& ws,
                                          float* row) const {
  const int n = f_.size;
  const double c = f_.gridCentre();
  const double radius = std::min(f_.radiusVoxels, c - 1.0);
  const std::size_t dy = n, dz = static_cast<std::size_t>(n) * n;
  const float* v = f_.values.data();
  Vec3 e1, e2;
  frameOf(direction, e1, e2);
  const Vec3 centre = Vec3::Constant(c);
  const int bins = ws.length / 2 + 1;
  std::fill(ws.accumulated.begin(), ws.accumulated.end(), std::complex<double>(0.0, 0.0));
  double norm = 0.0;

  // Phase 1: every line of the rotated grid that crosses the support sphere. The sphere lies at
  // least one voxel inside the grid (GridFunction guarantees it), so no sample needs a bounds check,
  // and positions are non-negative, so truncation is floor. Single precision positions: the
  // incremental step drifts by < 1e-4 voxels over a line.
  const int bricks = bricksPerAxis_;
  const float dxs = static_cast<float>(direction.x()), dys = static_cast<float>(direction.y()),
              dzs = static_cast<float>(direction.z());
  for (int j = 0; j < n; j += lineStride) {
    const double b = j - c;
    for (int i = 0; i < n; i += lineStride) {
      const double a = i - c;
      const double r2 = a * a + b * b;
      if (r2 > radius * radius) continue;
      const double half = std::sqrt(radius * radius - r2);
      const int k0 = std::max(0, static_cast<int>(std::ceil(c - half)));
      const int k1 = std::min(n - 1, static_cast<int>(std::floor(c + half)));
      // Phase 1a: trilinear resampling, stepping along the line.
      const Vec3 start = centre + a * e1 + b * e2 + (k0 - c) * direction;
      float px = static_cast<float>(start.x()), py = static_cast<float>(start.y()),
            pz = static_cast<float>(start.z());
      float lineNorm = 0.0f;
      for (int k = k0; k <= k1; ++k, px += dxs, py += dys, pz += dzs) {
        const int x = static_cast<int>(px), y = static_cast<int>(py), z = static_cast<int>(pz);
        if (!brickOccupied_[((z >> kBrickShift) * bricks + (y >> kBrickShift)) * bricks + (x >> kBrickShift)]) {
          ws.line[k] = 0.0f;
          continue;
        }
        const std::size_t base = (static_cast<std::size_t>(z) * n + y) * n + x;
        const float fx = px - x, fy = py - y, fz = pz - z;
        const float c00 = v[base] + fx * (v[base + 1] - v[base]);
        const float c10 = v[base + dy] + fx * (v[base + dy + 1] - v[base + dy]);
        const float c01 = v[base + dz] + fx * (v[base + dz + 1] - v[base + dz]);
        const float c11 = v[base + dz + dy] + fx * (v[base + dz + dy + 1] - v[base + dz + dy]);
        const float c0 = c00 + fy * (c10 - c00), c1 = c01 + fy * (c11 - c01);
        const float value = c0 + fz * (c1 - c0);
        ws.line[k] = value;
        lineNorm += value * value;
      }
      const bool any = lineNorm > 0.0f;
      if (!any) continue;
      // Phase 1b: G = FFT(g); accumulate G^2 (the square: a self-convolution, not a correlation).
      norm += static_cast<double>(lineNorm);
      fftwf_execute_dft_r2c(ws.forward, ws.line, ws.spectrum);
      for (int q = 0; q < bins; ++q) {
        const std::complex<double> g(ws.spectrum[q][0], ws.spectrum[q][1]);
        ws.accumulated[q] += g * g;
      }
      std::fill(ws.line + k0, ws.line + k1 + 1, 0.0f);
    }
  }

  // Phase 2: one inverse FFT gives sum_y (g_y * g_y)(m) for m = 0 ... 2N - 2; normalise.
  const int offsets = numOffsets();
  if (!(norm > 0.0)) {
    std::fill(row, row + offsets, 0.0f);
    return;
  }
  for (int q = 0; q < bins; ++q) {
    ws.spectrum[q][0] = static_cast<float>(ws.accumulated[q].real());
    ws.spectrum[q][1] = static_cast<float>(ws.accumulated[q].imag());
  }
  fftwf_execute_dft_c2r(ws.backward, ws.spectrum, ws.result);
  const double normaliser = 1.0 / (norm * ws.length);
  for (int m = 0; m < offsets; ++m) {
    row[m] = static_cast<float>(std::max(0.0, ws.result[m] * normaliser));
  }
}

std::vector<float> SymmetryTransform::evaluate(const std::vector<Vec3>& directions,
                                               int lineStride) const {
  const int offsets = numOffsets();
  std::vector<float> values(directions.size() * offsets, 0.0f);
  parallelFor(directions.size(), [&](std::size_t d) {
    Workspace& ws = impl_->workspaces.local().get();
    evaluateDirection(directions[d].normalized(), std::max(1, lineStride), ws,
                      values.data() + d * offsets);
  }, 1);
  return values;
}

double SymmetryTransform::interpolate(const float* row, const Plane& plane) const {
  const double t = offsetIndex(plane.offset() - plane.normal().dot(f_.center));
  const int m = static_cast<int>(std::floor(t));
  if (m < 0 || m + 1 >= numOffsets()) return 0.0;
  const double w = t - m;
  return (1.0 - w) * row[m] + w * row[m + 1];
}

}  // namespace symremesh
