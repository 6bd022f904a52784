// The error metrics of the symmetric VSA partition: L2,1 (Cohen-Steiner et al. 2004) and the
// paper's combined metric (§3.6), evaluated on a face mapped into its proxy's frame by the patch
// transform T_t (T_0 = identity, T_k = reflection in plane k-1; §3.2).
//
//   E(f, P, t) = A_f · ( α ‖T_t(c_f) − c_P‖² + (1 − α) A_avg ‖T_t(n_f) − n_P‖² )
//
// A_f face area, c_f centroid, n_f unit normal, A_avg the mean face area. The face area factor is
// VSA's integral over the face (the paper writes the per-triangle term only); A_avg makes both
// terms length⁴, so the metric is scale invariant up to a global factor and α = 0 is exactly
// A_avg times L2,1. The optimal proxy of a region is closed form for every α: c_P = area-weighted
// mean of T_t(c_f), n_P = normalise(Σ A_f T_t(n_f)) (see proxy_fit.h).
#pragma once

#include "symremesh/core/plane.h"
#include "symremesh/remesh/partition.h"

#include <Eigen/Geometry>

#include <vector>

namespace symremesh {

// Area, centroid and unit normal of every face of a triangle mesh (index = face index).
struct FaceGeometry {
  std::vector<double> area;
  std::vector<Vec3> centroid;
  std::vector<Vec3> normal;   // zero for degenerate faces
  double averageArea = 0.0;   // mean face area (0 for an empty mesh)
  double totalArea = 0.0;
  double diagonal = 0.0;      // bounding-box diagonal of the vertices
  Vec3 origin = Vec3::Zero(); // bounding-box centre: the reference point of the proxy moments

  std::size_t size() const { return area.size(); }
};

FaceGeometry computeFaceGeometry(const SurfaceMesh& mesh);

// Sufficient statistics of a set of (transformed) faces, relative to FaceGeometry::origin: the
// optimal proxy and its error follow in O(1), and the statistics of a union are the sums.
struct ProxyMoments {
  double area = 0.0;                    // Σ A
  Vec3 areaCentroid = Vec3::Zero();     // Σ A c
  double areaCentroidSq = 0.0;          // Σ A ‖c‖²
  Vec3 areaNormal = Vec3::Zero();       // Σ A n

  ProxyMoments& operator+=(const ProxyMoments& o);
  ProxyMoments& operator-=(const ProxyMoments& o);
};

class VsaMetric {
 public:
  // alpha in [0, 1]: weight of the position term (0 = L2,1).
  VsaMetric(const FaceGeometry& faces, const std::vector<Plane>& planes, double alpha);

  double alpha() const { return alpha_; }
  int numTransforms() const { return 1 + static_cast<int>(planes_.size()); }

  // Face f's centroid / normal mapped by transform t.
  Vec3 centroid(int f, int t) const {
    return t == 0 ? faces_.centroid[f] : planes_[t - 1].reflectPoint(faces_.centroid[f]);
  }
  Vec3 normal(int f, int t) const {
    return t == 0 ? faces_.normal[f] : planes_[t - 1].reflectVector(faces_.normal[f]);
  }
  // E(f, P, t) as above (inline: the flood calls it for every queue push).
  double error(int f, int t, const Proxy& proxy) const {
    const FaceTerms& face = terms_[f];
    const Vec3 n = t == 0 ? face.normal : planes_[t - 1].reflectVector(face.normal);
    const double orientation = (n - proxy.normal).squaredNorm();
    double position = 0.0;
    if (alpha_ > 0.0) {
      const Vec3 c = t == 0 ? face.centroid : planes_[t - 1].reflectPoint(face.centroid);
      position = (c - proxy.center).squaredNorm();
    }
    return face.area * (alpha_ * position + normalWeight_ * orientation);
  }
  // Moments of face f mapped by t.
  ProxyMoments moments(int f, int t) const;
  // Σ_f E(f, P, t_f) over the faces summarised by `m` (up to rounding in the moments).
  double error(const ProxyMoments& m, const Proxy& proxy) const;

  const FaceGeometry& faces() const { return faces_; }

 private:
  // A face's terms of the error side by side (FaceGeometry keeps them in three arrays): the
  // flood evaluates the error of faces in no cache-friendly order.
  struct FaceTerms {
    Vec3 normal;
    double area;
    Vec3 centroid;
  };
  const FaceGeometry& faces_;
  std::vector<FaceTerms> terms_;
  std::vector<Plane> planes_;
  double alpha_;
  double normalWeight_;  // (1 − α) A_avg
};

}  // namespace symremesh
