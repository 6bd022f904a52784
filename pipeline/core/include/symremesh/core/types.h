// Basic geometric types shared by every module: points, an indexed triangle mesh, bounding boxes.
// Deliberately free of CGAL so that detect/ and the tests that do not need it compile fast.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <vector>

namespace symremesh {

using Vec3 = Eigen::Vector3d;
using Vec3f = Eigen::Vector3f;
using Mat3 = Eigen::Matrix3d;

// An indexed triangle mesh: the exchange format between modules that do not need connectivity.
struct IndexedMesh {
  std::vector<Vec3> positions;
  std::vector<std::array<int, 3>> triangles;

  std::size_t numVertices() const { return positions.size(); }
  std::size_t numFaces() const { return triangles.size(); }
};

struct BoundingBox {
  Vec3 min = Vec3::Constant(0.0);
  Vec3 max = Vec3::Constant(0.0);

  Vec3 center() const { return 0.5 * (min + max); }
  Vec3 extent() const { return max - min; }
  double diagonal() const { return (max - min).norm(); }
};

// Bounding box of a point set (all zero for an empty set).
BoundingBox boundingBox(const std::vector<Vec3>& points);

// Area of triangle f of `mesh`.
double triangleArea(const IndexedMesh& mesh, std::size_t f);

// Total surface area.
double surfaceArea(const IndexedMesh& mesh);

// 1-to-4 midpoint subdivision: 4x the faces, the same surface, manifoldness and orientation kept
// (the benchmarks' way to make 600K ... 1M-face meshes from the shared ones).
IndexedMesh subdivideMidpoint(const IndexedMesh& mesh);

}  // namespace symremesh
