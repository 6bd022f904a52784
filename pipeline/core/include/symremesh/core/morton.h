// The order of points along a Morton (Z-order) curve over their bounding box: points in a row lie
// near each other, so a closest-point query can start from its predecessor's answer (evaluate,
// the vertex fit's first evaluation), and faces sorted by their centroids' codes are read in an
// order that keeps nearby faces near in memory (the repair).
#pragma once

#include "symremesh/core/parallel.h"
#include "symremesh/core/types.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace symremesh {

// The 63-bit Morton code of every point: 21 bits per axis of the points' bounding box,
// interleaved. Non-finite coordinates count as the box's minimum.
std::vector<std::uint64_t> mortonCodes(const std::vector<Vec3>& points);

// Indices of `points` sorted by their Morton code (ties by index).
std::vector<int> mortonOrder(const std::vector<Vec3>& points);

// Calls previous = query(i, previous) for every point i along its Morton order, in chunks of at
// most `grain` points that may run concurrently; `previous` is -1 at a chunk's start (the chunks
// depend on the size and the grain only, as in parallelForChunks). For closest-point queries,
// `query` returns its answer's triangle, the next query's hint.
template <class Query>
void alongMortonOrder(const std::vector<Vec3>& points, std::size_t grain, Query&& query) {
  const std::vector<int> order = mortonOrder(points);
  parallelForChunks(points.size(), grain, [&](std::size_t begin, std::size_t end) {
    int previous = -1;
    for (std::size_t k = begin; k < end; ++k) previous = query(static_cast<std::size_t>(order[k]), previous);
  });
}

}  // namespace symremesh
