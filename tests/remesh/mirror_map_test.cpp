// Nearest-mirror-face maps and supports: an involution on exactly symmetric meshes, moving with a
// rigid motion, low support for a plane that is not a symmetry, independent of the thread count.
#include "symremesh/remesh/mirror_map.h"

#include "shapes.h"
#include "symremesh/core/errors.h"
#include "symremesh/core/parallel.h"
#include "symremesh/core/triangle_tree.h"

#include <gtest/gtest.h>

namespace symremesh {
namespace {

struct Maps {
  SurfaceMesh mesh;
  FaceGeometry faces;
  MirrorMaps maps;
};

Maps computeFor(const IndexedMesh& indexed, const Plane& plane) {
  Maps m;
  m.mesh = toSurfaceMesh(indexed);
  m.faces = computeFaceGeometry(m.mesh);
  m.maps = computeMirrorMaps(m.mesh, m.faces, {plane});
  return m;
}

// Fraction of faces f with map(map(f)) == f, and the area-weighted mean support.
std::pair<double, double> involutionAndSupport(const Maps& m) {
  int involutive = 0;
  double support = 0.0;
  const auto& face = m.maps.face[0];
  for (std::size_t f = 0; f < face.size(); ++f) {
    involutive += face[face[f]] == static_cast<int>(f);
    support += m.faces.area[f] * m.maps.support[0][f];
  }
  return {double(involutive) / face.size(), support / m.faces.totalArea};
}

TEST(MirrorMap, IsAnInvolutionOnAnExactlySymmetricBlob) {
  const Maps m = computeFor(test::symmetricBlob(3), Plane(Vec3::UnitX(), 0.0));
  const auto [involutive, support] = involutionAndSupport(m);
  EXPECT_EQ(involutive, 1.0);
  EXPECT_GT(support, 0.99);
  for (double d : m.maps.distance[0]) EXPECT_LT(d, 1e-9);
}

TEST(MirrorMap, MovesWithARigidMotion) {
  const test::RigidMotion motion = test::randomRigidMotion(11, 2.0, 0.7);
  const Maps m = computeFor(test::transformed(test::symmetricBlob(3), motion),
                            motion.apply(Plane(Vec3::UnitX(), 0.0)));
  const Maps reference = computeFor(test::symmetricBlob(3), Plane(Vec3::UnitX(), 0.0));
  const auto [involutive, support] = involutionAndSupport(m);
  EXPECT_GT(involutive, 0.99);
  EXPECT_GT(support, 0.99);
  int same = 0;
  for (std::size_t f = 0; f < m.maps.face[0].size(); ++f) same += m.maps.face[0][f] == reference.maps.face[0][f];
  EXPECT_GT(same, 0.99 * m.maps.face[0].size());
}

TEST(MirrorMap, APlaneThatIsNoSymmetryHasLittleSupport) {
  // The blob's bumps depend on x², not on z: z = 0.1 is far from a symmetry.
  const Maps m = computeFor(test::symmetricBlob(3), Plane(Vec3::UnitZ(), 0.1));
  const auto [involutive, support] = involutionAndSupport(m);
  (void)involutive;
  EXPECT_LT(support, 0.5);
}

TEST(MirrorMap, IdenticalForAnyThreadCount) {
  const IndexedMesh blob = test::withNormalNoise(test::symmetricBlob(4), 0.002, 5);
  const Plane plane(Vec3(1.0, 0.05, 0.0), 0.01);
  Maps serial, parallel;
  {
    ThreadLimit one(1);
    serial = computeFor(blob, plane);
  }
  parallel = computeFor(blob, plane);
  EXPECT_EQ(serial.maps.face, parallel.maps.face);
  EXPECT_EQ(serial.maps.distance, parallel.maps.distance);
  EXPECT_EQ(serial.maps.support, parallel.maps.support);
}

// The maps are the answers of the tree's queries without a start, ties included: which face wins
// a tie (an image nearest to an edge or a corner) moves the partition, so a faster query that
// starts from a neighbour's answer must give the same faces (tried with hints from the previous
// image along a Morton curve, ties not re-run, fail here).
TEST(MirrorMap, EqualQueriesWithoutAStartTiesIncluded) {
  for (const IndexedMesh& indexed : {test::symmetricBlob(3), test::withNormalNoise(test::symmetricBlob(3), 0.004, 5),
                                     test::transformed(test::torus(40, 16), test::randomRigidMotion(3, 1.0, 1.3))}) {
    // A plane that is no symmetry of the shapes, and the blobs' own (images on the surface).
    for (const Plane& plane :
         {Plane(Vec3(1.0, 0.2, 0.1).normalized(), 0.05), Plane(Vec3::UnitX(), 0.0)}) {
      const Maps m = computeFor(indexed, plane);
      const TriangleTree tree(toIndexedMesh(m.mesh));
      for (std::size_t f = 0; f < m.faces.size(); ++f) {
        const TriangleTree::Closest c = tree.closest(plane.reflectPoint(m.faces.centroid[f]));
        ASSERT_EQ(m.maps.face[0][f], c.triangle) << "face " << f;
      }
    }
  }
}

TEST(MirrorMap, RejectsBadOptions) {
  MirrorMapOptions o;
  o.supportDistance = 0.0;
  EXPECT_THROW(o.validate(), UsageError);
  o = {};
  o.supportAngle = 200.0;
  EXPECT_THROW(o.validate(), UsageError);
}

}  // namespace
}  // namespace symremesh
