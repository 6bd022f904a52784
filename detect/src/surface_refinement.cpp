// ISP against the surface towards exactness (surface_refinement.h). Each round: (1) Tukey weights
// of the landed distances with the level's bound, zero for disagreeing normals; (2) one
// Gauss-Newton step of the point-to-plane energy at the closest points (plane_step.h, as in
// plane_refinement.cpp); (3) the landings walked to the new plane, its strength measured, the
// strongest plane so far kept. Sums run serially in query order: identical for any thread count.
#include "symremesh/detect/surface_refinement.h"

#include "plane_step.h"

#include "symremesh/core/errors.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace symremesh {
namespace {

constexpr double kSettled = 1e-3;  // a level has converged when no reflection moves 1e-3 bounds

}  // namespace

void SurfaceRefinementOptions::validate() const {
  if (maxLevels < 1) throw UsageError("surface refinement maxLevels must be >= 1");
  if (!(shrink > 0.0 && shrink < 1.0)) throw UsageError("surface refinement shrink must be in (0, 1)");
  if (roundsPerLevel < 1) throw UsageError("surface refinement roundsPerLevel must be >= 1");
  if (!(minInliers > 0.0 && minInliers <= 1.0)) {
    throw UsageError("surface refinement minInliers must be in (0, 1]");
  }
}

SurfaceRefinedPlane refineOnSurface(const Plane& start, const SymmetryMeasure& measure,
                                    const SurfaceRefinementOptions& options) {
  options.validate();
  const SurfaceSamples& queries = measure.queries();
  const std::size_t n = queries.points.size();
  Landing landing;
  measure.land(start, measure.supportRadius(), landing);
  SurfaceRefinedPlane best;
  best.plane = start;
  best.error = measure.evaluate(start, landing);
  if (n == 0) return best;

  Vec3 origin = Vec3::Zero();
  for (const Vec3& p : queries.points) origin += p;
  origin /= static_cast<double>(n);
  const double exactBound = measure.options().exactBound * measure.diagonal();
  double reach = 0.0;  // of the queries from their centroid
  for (const Vec3& p : queries.points) reach = std::max(reach, (p - origin).norm());
  double tau = measure.options().supportBound * measure.diagonal();
  std::vector<double> weight(n);
  Plane plane = start;
  // Phase 1: robust weights at the bound; the number of inliers.
  auto weigh = [&](double bound) {
    std::size_t inliers = 0;
    for (std::size_t i = 0; i < n; ++i) {
      weight[i] = 0.0;
      if (landing.face[i] < 0 || landing.distance[i] >= bound) continue;
      if (!measure.normalsAgree(plane, landing, i)) continue;
      const double r = landing.distance[i] / bound;
      weight[i] = (1.0 - r * r) * (1.0 - r * r);
      ++inliers;
    }
    return inliers;
  };
  std::size_t firstInliers = 0;
  for (int level = 0; level < options.maxLevels && tau >= exactBound; ++level, tau *= options.shrink) {
    for (int round = 0; round < options.roundsPerLevel; ++round) {
      if (weigh(tau) < 3) return best;

      // Phase 2: one Gauss-Newton step (rotations of n about two tangent axes, and the offset).
      const std::optional<PlaneStep> taken = gaussNewtonPlaneStep(
          plane, origin, queries.points, weight,
          [&](std::size_t i) -> const Vec3& { return measure.surface().normal(landing.face[i]); },
          [&](std::size_t i) -> const Vec3& { return landing.point[i]; });
      if (!taken) return best;
      const Plane next = taken->next;
      const Vec3& normal = taken->normal;
      const Vec3& n0 = taken->n0;
      const double rho0 = taken->rho0;
      const Vec3& step = taken->step;
      // The most any reflection moved (plane_refinement.cpp has the bound).
      const double moved = 2.0 * ((normal - n0).norm() * (2.0 * reach + std::abs(rho0) + std::abs(step[2])) +
                                  std::abs(step[2]));
      plane = next;
      ++best.rounds;

      // Phase 3: the new plane's landings and strength; stronger, or as strong and nearer (the
      // strength saturates within the exact bound), is kept.
      measure.reland(plane, landing);
      const SymmetryError e = measure.evaluate(plane, landing);
      if (e.strength > best.error.strength ||
          (e.strength == best.error.strength && e.error < best.error.error)) {
        best.plane = plane;
        best.error = e;
      }
      if (moved < kSettled * tau) break;  // this level has converged
    }
    // Phase 4: a level that keeps too few of the first level's inliers ends the refinement.
    const std::size_t inliers = weigh(tau);
    if (level == 0) firstInliers = inliers;
    if (static_cast<double>(inliers) < options.minInliers * static_cast<double>(firstInliers)) break;
  }
  return best;
}

}  // namespace symremesh
