// FLANN single kd-tree over the surface samples (REFERENCE.md §1, §5): KDTreeSingleIndexParams and
// SearchParams(-1) (unlimited checks) make the 1-NN query exact. FLANN's headers are noisy: they
// are included here only.
#include "symremesh/detect/nearest_samples.h"

#include "symremesh/core/parallel.h"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wall"
#pragma GCC diagnostic ignored "-Wextra"
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
#pragma GCC diagnostic ignored "-Wdeprecated-copy"
#pragma GCC diagnostic ignored "-Wclass-memaccess"
#include <flann/flann.hpp>
#pragma GCC diagnostic pop

#include <algorithm>
#include <cmath>

namespace symremesh {

// The tree holds floats: beyond about 1e38 they overflow (and FLANN's build recurses without end on
// the infinities), below about 1e-38 they vanish. Coordinates of a farther scale are multiplied by
// a power of two (exact) that brings them near 1; any other scale is left as it is.
constexpr int kMaxFloatExponent = 64;

struct NearestSampleIndex::Impl {
  std::vector<float> coords;  // row-major n x 3, (p - origin_) * scale
  double scale = 1.0;
  std::unique_ptr<flann::Index<flann::L2_Simple<float>>> index;

  float coordinate(const Vec3& p, const Vec3& origin, int a) const {
    return static_cast<float>((p[a] - origin[a]) * scale);
  }
};

NearestSampleIndex::NearestSampleIndex(const std::vector<Vec3>& points)
    : points_(points), impl_(std::make_unique<Impl>()) {
  if (points_.empty()) return;
  Vec3 sum = Vec3::Zero();
  for (const Vec3& p : points_) sum += p;
  origin_ = sum / static_cast<double>(points_.size());
  double largest = 0.0;
  for (const Vec3& p : points_) largest = std::max(largest, (p - origin_).cwiseAbs().maxCoeff());
  int exponent = 0;
  std::frexp(largest, &exponent);
  if (largest > 0.0 && std::abs(exponent) > kMaxFloatExponent) impl_->scale = std::ldexp(1.0, -exponent);
  impl_->coords.resize(points_.size() * 3);
  for (std::size_t i = 0; i < points_.size(); ++i) {
    for (int a = 0; a < 3; ++a) impl_->coords[3 * i + a] = impl_->coordinate(points_[i], origin_, a);
  }
  flann::Matrix<float> data(impl_->coords.data(), points_.size(), 3);
  impl_->index = std::make_unique<flann::Index<flann::L2_Simple<float>>>(
      data, flann::KDTreeSingleIndexParams(10));
  impl_->index->buildIndex();
}

NearestSampleIndex::~NearestSampleIndex() = default;

void NearestSampleIndex::nearest(const std::vector<Vec3>& queries, double maxDistance,
                                 std::vector<int>& index, std::vector<double>& distance) const {
  index.assign(queries.size(), -1);
  distance.assign(queries.size(), 0.0);
  if (points_.empty() || queries.empty()) return;
  constexpr std::size_t kChunk = 1024;
  parallelForChunks(queries.size(), kChunk, [&](std::size_t begin, std::size_t end) {
    const std::size_t count = end - begin;
    std::vector<float> q(count * 3);
    for (std::size_t i = 0; i < count; ++i) {
      for (int a = 0; a < 3; ++a) q[3 * i + a] = impl_->coordinate(queries[begin + i], origin_, a);
    }
    std::vector<std::size_t> idx(count);
    std::vector<float> d2(count);
    flann::Matrix<float> qm(q.data(), count, 3);
    flann::Matrix<std::size_t> im(idx.data(), count, 1);
    flann::Matrix<float> dm(d2.data(), count, 1);
    flann::SearchParams params(-1);  // unlimited checks: exact
    params.cores = 1;                // the parallelism is ours
    params.max_neighbors = 1;
    const double radius = maxDistance * impl_->scale;
    const float radius2 = static_cast<float>(radius * radius);  // FLANN L2 is squared
    impl_->index->radiusSearch(qm, im, dm, radius2, params);
    for (std::size_t i = 0; i < count; ++i) {
      if (idx[i] == static_cast<std::size_t>(-1) || idx[i] >= points_.size()) continue;
      const int j = static_cast<int>(idx[i]);
      const double d = (queries[begin + i] - points_[j]).norm();
      if (d > maxDistance) continue;
      index[begin + i] = j;
      distance[begin + i] = d;
    }
  });
}

void NearestSampleIndex::buildGraph() const {
  // Exact k nearest other points of every point (the tree with k + 1, the point itself first).
  const std::size_t n = points_.size();
  graph_.assign(n, {});
  constexpr std::size_t kChunk = 1024;
  constexpr int k = kGraphNeighbours + 1;
  parallelForChunks(n, kChunk, [&](std::size_t begin, std::size_t end) {
    const std::size_t count = end - begin;
    std::vector<std::size_t> idx(count * k);
    std::vector<float> d2(count * k);
    flann::Matrix<float> qm(impl_->coords.data() + 3 * begin, count, 3);
    flann::Matrix<std::size_t> im(idx.data(), count, k);
    flann::Matrix<float> dm(d2.data(), count, k);
    flann::SearchParams params(-1);
    params.cores = 1;
    impl_->index->knnSearch(qm, im, dm, k, params);
    for (std::size_t i = 0; i < count; ++i) {
      int filled = 0;
      for (int j = 0; j < k && filled < kGraphNeighbours; ++j) {
        const std::size_t other = idx[i * k + j];
        if (other == begin + i || other >= n) continue;
        graph_[begin + i][filled++] = static_cast<int>(other);
      }
      while (filled < kGraphNeighbours) graph_[begin + i][filled++] = static_cast<int>(begin + i);
    }
  });
}

void NearestSampleIndex::nearestFrom(const std::vector<Vec3>& queries, double maxDistance,
                                     std::vector<int>& index, std::vector<double>& distance) const {
  if (points_.empty()) {
    index.assign(queries.size(), -1);
    distance.assign(queries.size(), 0.0);
    return;
  }
  std::call_once(graphBuilt_, [this] { buildGraph(); });
  index.resize(queries.size(), -1);
  distance.assign(queries.size(), 0.0);
  // Phase 1: walks from the previous answers.
  std::vector<unsigned char> lost(queries.size(), 0);
  parallelFor(queries.size(), [&](std::size_t i) {
    int j = index[i];
    if (j < 0 || static_cast<std::size_t>(j) >= points_.size()) {
      lost[i] = 1;
      return;
    }
    const Vec3& q = queries[i];
    double best = (points_[j] - q).squaredNorm();
    for (;;) {
      int next = j;
      for (int other : graph_[j]) {
        const double d = (points_[other] - q).squaredNorm();
        if (d < best) best = d, next = other;
      }
      if (next == j) break;
      j = next;
    }
    index[i] = j;
    distance[i] = std::sqrt(best);
  }, 512);
  // Phase 2: the tree for the rest.
  std::vector<Vec3> rest;
  std::vector<std::size_t> where;
  for (std::size_t i = 0; i < queries.size(); ++i) {
    if (!lost[i]) continue;
    rest.push_back(queries[i]);
    where.push_back(i);
  }
  if (rest.empty()) return;
  std::vector<int> restIndex;
  std::vector<double> restDistance;
  nearest(rest, maxDistance, restIndex, restDistance);
  for (std::size_t r = 0; r < rest.size(); ++r) {
    index[where[r]] = restIndex[r];
    distance[where[r]] = restDistance[r];
  }
}

}  // namespace symremesh
