// Iterative Symmetric Points (ISP) refinement of a symmetry plane to sub-voxel accuracy.
// Paper: Podolak et al. 2006 §5.2 (Mitra et al. 2007 use the same closed form); REFERENCE.md §1
// "Iterative Symmetric Points refinement". With u_i = p_i - q_i and m_i = (p_i + q_i) / 2, where
// q_i is the sample nearest to the reflection of p_i:
//   |gamma(p_i) - q_i|^2 = |u_i|^2 - (n . u_i)^2 + 4 (n . m_i - rho)^2,
// so for fixed matches and weights w_i the point-to-point optimum is rho = n . mbar (weighted mean)
// and n the eigenvector of the smallest eigenvalue of 4 sum w (m - mbar)(m - mbar)^T - sum w u u^T.
// That update converges only linearly (~0.95 per round on rounded shapes: a rotation error
// of the plane moves mirror points mostly tangentially, which point matching barely sees), so each
// round here takes a Gauss-Newton step of the point-to-plane energy
//   E(n, rho) = sum_i w_i (nq_i . (gamma(p_i) - q_i))^2      (nq_i: normal at the match q_i),
// which converges in a few rounds on exact symmetries (docs/detect.md).
#pragma once

#include "symremesh/core/plane.h"
#include "symremesh/detect/nearest_samples.h"
#include "symremesh/detect/surface_sampling.h"

namespace symremesh {

struct RefinementOptions {
  int maxIterations = 60;          // match/solve rounds (>= 1)
  double angleTolerance = 1e-4;    // converged when the normal turns less than this, radians
  double offsetTolerance = 1e-5;   // ... and the offset moves less than this, fraction of diagonal
  double initialBound = 0.04;      // robust residual bound tau at the start, fraction of diagonal
  double finalBound = 0.01;        // tau shrinks to this (at least 2.5 sample spacings), fraction
  double shrink = 0.7;             // tau <- max(final, shrink * tau) every round (0 ... 1]
  double minNormalCosine = 0.5;    // |cos| between reflected and matched normals to count a match
  double supportBound = 0.005;     // final support: point-to-tangent-plane bound, fraction of diagonal

  // Throws UsageError naming the offending field.
  void validate() const;
};

struct RefinedPlane {
  Plane plane;
  double residual = 0.0;  // RMS point-to-plane distance of the supported matches, fraction of diagonal
  double support = 0.0;   // fraction of the query samples supported (see supportBound)
  int iterations = 0;
  bool converged = false;
};

// Refines `initial` by ISP: `queries` are reflected and matched against the samples indexed by
// `index` (whose normals are `targetNormals`), `diagonal` is the bounding-box diagonal.
RefinedPlane refinePlane(const Plane& initial, const SurfaceSamples& queries,
                         const NearestSampleIndex& index, const std::vector<Vec3>& targetNormals,
                         double areaPerTargetSample, double diagonal,
                         const RefinementOptions& options);

}  // namespace symremesh
