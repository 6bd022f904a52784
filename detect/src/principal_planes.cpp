// Local maxima of S over the direction neighbour graph x offsets, then greedy non-maximum
// suppression (REFERENCE.md §1). Suppression needs closeness in direction AND offset, so partial
// symmetries with a different offset or normal (the bunny's ears, head, body) survive the global
// maximum.
#include "symremesh/detect/principal_planes.h"

#include "symremesh/core/errors.h"
#include "symremesh/core/parallel.h"

#include <algorithm>
#include <cmath>

namespace symremesh {

void PrincipalPlanesOptions::validate() const {
  if (!(minFraction >= 0.0 && minFraction <= 1.0)) throw UsageError("minFraction must be in [0, 1]");
  if (maxCandidates < 1) throw UsageError("maxCandidates must be >= 1");
  if (!(neighbourSpacings >= 1.0)) throw UsageError("neighbourSpacings must be >= 1");
  if (offsetWindow < 1) throw UsageError("offsetWindow must be >= 1");
  if (!(suppressSpacings >= 0.0)) throw UsageError("suppressSpacings must be >= 0");
  if (!(suppressOffsetSamples >= 0.0)) throw UsageError("suppressOffsetSamples must be >= 0");
}

namespace {

struct Neighbour {
  int direction;
  bool flipped;  // across the equator: compare at the mirrored offset
};

// Strict total order on samples: by value, then by lower index (deterministic tie break).
bool better(float a, std::size_t ia, float b, std::size_t ib) { return a > b || (a == b && ia < ib); }

}  // namespace

std::vector<TransformMaximum> findPrincipalPlanes(const std::vector<Vec3>& directions,
                                                  const std::vector<float>& values, int numOffsets,
                                                  double spacing,
                                                  const PrincipalPlanesOptions& options) {
  options.validate();
  const std::size_t numDirs = directions.size();
  if (numDirs == 0 || numOffsets <= 0) return {};

  // Phase 1: direction neighbours (brute force, sign-insensitive: wraps across the equator).
  const double cosLimit = std::cos(options.neighbourSpacings * spacing);
  std::vector<std::vector<Neighbour>> neighbours(numDirs);
  parallelFor(numDirs, [&](std::size_t i) {
    for (std::size_t j = 0; j < numDirs; ++j) {
      if (j == i) continue;
      const double c = directions[i].dot(directions[j]);
      if (std::abs(c) >= cosLimit) neighbours[i].push_back({static_cast<int>(j), c < 0.0});
    }
  }, 16);

  // Phase 2: local maxima above the threshold.
  const float globalMax = *std::max_element(values.begin(), values.end());
  const float threshold = static_cast<float>(options.minFraction) * globalMax;
  std::vector<std::vector<TransformMaximum>> perDirection(numDirs);
  parallelFor(numDirs, [&](std::size_t d) {
    const float* row = values.data() + d * numOffsets;
    for (int m = 0; m < numOffsets; ++m) {
      const float v = row[m];
      if (!(v > 0.0f) || v < threshold) continue;
      const std::size_t self = d * numOffsets + m;
      bool isMax = true;
      auto check = [&](std::size_t dir, int offset) {
        if (offset < 0 || offset >= numOffsets) return;
        const std::size_t other = dir * numOffsets + offset;
        if (better(values[other], other, v, self)) isMax = false;
      };
      for (int w = -options.offsetWindow; w <= options.offsetWindow && isMax; ++w) {
        if (w != 0) check(d, m + w);
      }
      for (const Neighbour& nb : neighbours[d]) {
        if (!isMax) break;
        const int centre = nb.flipped ? numOffsets - 1 - m : m;
        for (int w = -options.offsetWindow; w <= options.offsetWindow; ++w) check(nb.direction, centre + w);
      }
      if (isMax) perDirection[d].push_back({static_cast<int>(d), m, v});
    }
  }, 8);
  std::vector<TransformMaximum> maxima;
  for (const auto& list : perDirection) maxima.insert(maxima.end(), list.begin(), list.end());
  std::sort(maxima.begin(), maxima.end(), [numOffsets](const TransformMaximum& a, const TransformMaximum& b) {
    const std::size_t ia = static_cast<std::size_t>(a.direction) * numOffsets + a.offset;
    const std::size_t ib = static_cast<std::size_t>(b.direction) * numOffsets + b.offset;
    return better(static_cast<float>(a.value), ia, static_cast<float>(b.value), ib);
  });

  // Phase 3: greedy non-maximum suppression (close in direction and in offset).
  const double cosSuppress = std::cos(options.suppressSpacings * spacing);
  std::vector<TransformMaximum> kept;
  for (const TransformMaximum& candidate : maxima) {
    if (static_cast<int>(kept.size()) >= options.maxCandidates) break;
    bool duplicate = false;
    for (const TransformMaximum& k : kept) {
      const double c = directions[candidate.direction].dot(directions[k.direction]);
      if (std::abs(c) < cosSuppress) continue;
      const int mirrored = c < 0.0 ? numOffsets - 1 - candidate.offset : candidate.offset;
      if (std::abs(mirrored - k.offset) <= options.suppressOffsetSamples) {
        duplicate = true;
        break;
      }
    }
    if (!duplicate) kept.push_back(candidate);
  }
  return kept;
}

}  // namespace symremesh
