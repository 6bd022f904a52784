// ISP refinement (REFERENCE.md §1). Each round: (1) reflect the query samples in the current plane
// and find their nearest target samples (the tree in the first round, then walks from the last
// match; queries known to be farther than tau are skipped); (2) robust weights: Tukey's biweight
// of the match distance with bound tau, zero when the reflected normal disagrees with the matched
// one (partial symmetries: only the matched part of the surface steers the plane); (3) a
// Gauss-Newton step of the point-to-plane energy; (4) shrink tau towards its final value.
// Converged when tau is final and the plane moves less than the tolerances. All sums are serial
// over the query order: identical for any thread count.
#include "symremesh/detect/plane_refinement.h"

#include "plane_step.h"

#include "symremesh/core/errors.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace symremesh {
namespace {

constexpr double kClearanceBounds = 3.0;

}  // namespace

void RefinementOptions::validate() const {
  if (maxIterations < 1) throw UsageError("refinement maxIterations must be >= 1");
  if (!(angleTolerance > 0.0)) throw UsageError("refinement angleTolerance must be > 0");
  if (!(offsetTolerance > 0.0)) throw UsageError("refinement offsetTolerance must be > 0");
  if (!(finalBound > 0.0 && initialBound >= finalBound)) {
    throw UsageError("refinement bounds must satisfy 0 < finalBound <= initialBound");
  }
  if (!(shrink > 0.0 && shrink <= 1.0)) throw UsageError("refinement shrink must be in (0, 1]");
  if (!(minNormalCosine >= 0.0 && minNormalCosine <= 1.0)) {
    throw UsageError("refinement minNormalCosine must be in [0, 1]");
  }
  if (!(supportBound > 0.0)) throw UsageError("refinement supportBound must be > 0");
}

RefinedPlane refinePlane(const Plane& initial, const SurfaceSamples& queries,
                         const NearestSampleIndex& index, const std::vector<Vec3>& targetNormals,
                         double areaPerTargetSample, double diagonal,
                         const RefinementOptions& options) {
  options.validate();
  RefinedPlane result;
  result.plane = initial;
  const std::size_t n = queries.points.size();
  if (n == 0 || index.size() == 0 || !(diagonal > 0.0)) return result;

  const double finalBound =
      std::max(options.finalBound * diagonal, 2.5 * std::sqrt(std::max(0.0, areaPerTargetSample)));
  double tau = std::max(options.initialBound * diagonal, finalBound);
  std::vector<Vec3> reflected(n);
  std::vector<int> match;
  std::vector<double> distance;
  std::vector<double> weight(n);
  Plane plane = initial;
  Vec3 origin = Vec3::Zero();
  for (const Vec3& p : queries.points) origin += p;
  origin /= static_cast<double>(n);
  double reach = 0.0;  // of the queries from their centroid
  for (const Vec3& p : queries.points) reach = std::max(reach, (p - origin).norm());
  // clearance[i]: a lower bound on the distance of query i's reflection to every sample (0 when
  // it has a match). A query whose clearance is at least tau has no sample within tau and is not
  // searched; the bound shrinks by the most any reflection can move when the plane moves.
  std::vector<double> clearance(n, 0.0);
  std::vector<std::size_t> active;
  std::vector<Vec3> activeReflected;
  std::vector<int> activeMatch;
  std::vector<double> activeDistance;
  match.assign(n, -1);
  distance.assign(n, 0.0);

  for (int iteration = 1; iteration <= options.maxIterations; ++iteration) {
    result.iterations = iteration;
    // Phase 1: symmetric points, searched where a sample may be within tau: walked from the
    // previous match after the first round (the plane moved a little), from the tree otherwise.
    active.clear();
    activeReflected.clear();
    activeMatch.clear();
    for (std::size_t i = 0; i < n; ++i) {
      if (clearance[i] >= tau) continue;  // match[i] is -1
      active.push_back(i);
      activeReflected.push_back(plane.reflectPoint(queries.points[i]));
      activeMatch.push_back(match[i]);
    }
    // The tree looks three bounds far, so that a query it finds nothing for is not searched
    // again until the plane has moved by two bounds.
    const double searched = kClearanceBounds * tau;
    if (iteration == 1) {
      index.nearest(activeReflected, searched, activeMatch, activeDistance);
    } else {
      index.nearestFrom(activeReflected, searched, activeMatch, activeDistance);
    }
    for (std::size_t a = 0; a < active.size(); ++a) {
      const std::size_t i = active[a];
      match[i] = activeMatch[a];  // kept as the next walk's start even when beyond tau
      distance[i] = activeDistance[a];
      clearance[i] = match[i] < 0 ? searched : 0.0;
    }

    // Phase 2: robust weights.
    double weightSum = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      weight[i] = 0.0;
      if (match[i] < 0 || distance[i] >= tau) continue;
      const Vec3 mirroredNormal = plane.reflectVector(queries.normals[i]);
      if (std::abs(mirroredNormal.dot(targetNormals[match[i]])) < options.minNormalCosine) continue;
      const double r = distance[i] / tau;
      weight[i] = (1.0 - r * r) * (1.0 - r * r);
      weightSum += weight[i];
    }
    if (!(weightSum > 0.0)) break;

    // Phase 3: one Gauss-Newton step of the point-to-plane energy (plane_step.h).
    const std::optional<PlaneStep> taken = gaussNewtonPlaneStep(
        plane, origin, queries.points, weight,
        [&](std::size_t i) -> const Vec3& { return targetNormals[match[i]]; },
        [&](std::size_t i) -> const Vec3& { return index.point(match[i]); });
    if (!taken) break;
    const Plane next = taken->next;
    const double rho0 = taken->rho0;
    const Vec3 step = taken->step;

    // Phase 4: convergence and the bound schedule.
    const double turned = next.angleTo(plane);
    const double moved = next.offsetDistanceTo(plane) / diagonal;
    // |gamma'(p) - gamma(p)| <= 2 (|n' - n| (2 |p| + |rho'|) + |rho' - rho|), p and rho relative
    // to the origin.
    const double chord = (next.normal() - plane.normal()).norm();
    const double shift = 2.0 * (chord * (2.0 * reach + std::abs(rho0) + std::abs(step[2])) + std::abs(step[2]));
    for (double& c : clearance) c = std::max(0.0, c - shift);
    const bool atFinalBound = tau <= finalBound;
    plane = next;
    if (atFinalBound && turned < options.angleTolerance && moved < options.offsetTolerance) {
      result.converged = true;
      break;
    }
    tau = std::max(finalBound, tau * options.shrink);
  }

  // Residual and support of the final plane: a query is supported when its reflection lies within
  // finalBound of a sample and within supportBound of that sample's tangent plane, with agreeing
  // normals (the criterion of plane_support); the residual is the RMS point-to-plane distance.
  // The matches are walked from the last round's (the plane moved by one step since); queries
  // known to be farther than finalBound are not searched.
  for (std::size_t i = 0; i < n; ++i) reflected[i] = plane.reflectPoint(queries.points[i]);
  active.clear();
  activeReflected.clear();
  activeMatch.clear();
  for (std::size_t i = 0; i < n; ++i) {
    if (clearance[i] >= finalBound) {
      match[i] = -1;
      continue;
    }
    active.push_back(i);
    activeReflected.push_back(reflected[i]);
    activeMatch.push_back(match[i]);
  }
  index.nearestFrom(activeReflected, finalBound, activeMatch, activeDistance);
  for (std::size_t a = 0; a < active.size(); ++a) {
    match[active[a]] = activeMatch[a];
    distance[active[a]] = activeDistance[a];
  }
  const double supportBound = options.supportBound * diagonal;
  double sum2 = 0.0;
  std::size_t supported = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (match[i] < 0 || distance[i] > finalBound) continue;
    const Vec3& nq = targetNormals[match[i]];
    const double normalDistance = std::abs(nq.dot(reflected[i] - index.point(match[i])));
    if (normalDistance >= supportBound) continue;
    if (std::abs(plane.reflectVector(queries.normals[i]).dot(nq)) < options.minNormalCosine) continue;
    sum2 += normalDistance * normalDistance;
    ++supported;
  }
  result.plane = plane;
  result.support = static_cast<double>(supported) / static_cast<double>(n);
  result.residual = supported > 0 ? std::sqrt(sum2 / supported) / diagonal : 0.0;
  return result;
}

}  // namespace symremesh
