// Exact nearest-neighbour queries among surface samples: the correspondence search of the ISP
// refinement and of the support measure. A single FLANN kd-tree (exact in 3-D with unlimited
// checks; REFERENCE.md §5), hidden behind this small class so FLANN stays in one .cpp.
#pragma once

#include "symremesh/core/types.h"

#include <array>
#include <memory>
#include <mutex>
#include <vector>

namespace symremesh {

class NearestSampleIndex {
 public:
  // Indexes `points` (copied, in single precision relative to their centroid).
  explicit NearestSampleIndex(const std::vector<Vec3>& points);
  ~NearestSampleIndex();
  NearestSampleIndex(const NearestSampleIndex&) = delete;
  NearestSampleIndex& operator=(const NearestSampleIndex&) = delete;

  std::size_t size() const { return points_.size(); }
  const Vec3& point(int i) const { return points_[i]; }

  // For every query the index of its nearest point within `maxDistance` (-1 when there is none)
  // and the distance to it (double precision, recomputed from the original points). The bound
  // prunes the kd-tree search: queries far from every point cost little. Parallel over chunks of
  // queries; per-query results do not depend on the chunking.
  void nearest(const std::vector<Vec3>& queries, double maxDistance, std::vector<int>& index,
               std::vector<double>& distance) const;

  // For queries that moved a little since `index` was filled for them: where index[i] >= 0, a
  // walk from that point to a nearer neighbour (among its kGraphNeighbours nearest points) while
  // there is one, about 15 times cheaper than the tree. The walk's end is returned whatever its
  // distance (the caller compares it with its bound, and starts from it next time); it can be a
  // point that is nearest only among its neighbours (a few answers in a thousand; looking one ring
  // further would cost a quarter of detect's time). Where index[i] < 0 the tree answers within
  // maxDistance (-1 when none). The neighbour graph is built on the first call.
  void nearestFrom(const std::vector<Vec3>& queries, double maxDistance, std::vector<int>& index,
                   std::vector<double>& distance) const;
  static constexpr int kGraphNeighbours = 10;

 private:
  void buildGraph() const;

  std::vector<Vec3> points_;
  Vec3 origin_ = Vec3::Zero();
  mutable std::once_flag graphBuilt_;
  mutable std::vector<std::array<int, kGraphNeighbours>> graph_;  // nearest other points
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace symremesh
