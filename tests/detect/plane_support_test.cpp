#include "symremesh/detect/plane_support.h"

#include "symremesh/core/errors.h"
#include "test_paths.h"
#include "shapes.h"
#include "symmetry_shapes.h"
#include "symremesh/pipeline/mesh_io.h"

#include <gtest/gtest.h>

namespace symremesh {
namespace {

TEST(PlaneSupport, FullForTheMirrorPlanePartialForHalfASymmetricScene) {
  const IndexedMesh a = test::mirrorTessellated(test::MirrorSymmetricShape(5), 4);
  const SurfaceSamples sa = sampleSurface(a, 20000, 1);
  const NearestSampleIndex ia(sa.points);
  const double diag = boundingBox(a.positions).diagonal();
  const PlaneSupport full = measureSupport(a, test::MirrorSymmetricShape::symmetryPlane(), sa, ia, diag, {});
  EXPECT_GT(full.support, 0.97);
  ASSERT_EQ(full.faceSupport.size(), a.numFaces());
  for (float v : full.faceSupport) {
    EXPECT_GE(v, 0.0f);
    EXPECT_LE(v, 1.0f);
  }

  // The same shape next to a non-symmetric torus: about the shape's share of the area.
  test::RigidMotion place;
  place.translation = Vec3(3.0, 0.0, 0.0);
  place.rotation = Eigen::AngleAxisd(0.7, Vec3(0.3, 1.0, 0.2).normalized()).toRotationMatrix();
  IndexedMesh bent = test::torus(40, 16);
  for (Vec3& p : bent.positions) p.z() += 0.3 * p.x() * p.x() * p.y();
  const IndexedMesh scene = test::combined(a, test::transformed(bent, place));
  const SurfaceSamples ss = sampleSurface(scene, 30000, 1);
  const NearestSampleIndex is(ss.points);
  const PlaneSupport part = measureSupport(scene, test::MirrorSymmetricShape::symmetryPlane(), ss, is,
                                           boundingBox(scene.positions).diagonal(), {});
  const double share = surfaceArea(a) / surfaceArea(scene);
  EXPECT_NEAR(part.support, share, 0.1);
  // Faces of the symmetric part are supported, faces of the torus are not.
  double onA = 0.0, onB = 0.0;
  for (std::size_t f = 0; f < scene.numFaces(); ++f) (f < a.numFaces() ? onA : onB) += part.faceSupport[f];
  EXPECT_GT(onA / a.numFaces(), 0.9);
  EXPECT_LT(onB / (scene.numFaces() - a.numFaces()), 0.1);
}

// The seeded walks of SupportMeasure give measureSupport's answer on almost every face, for an
// exact plane and for the bunny's partial planes (most reflections far from the surface).
TEST(PlaneSupport, SupportMeasureAgreesWithTheTree) {
  auto compare = [](const IndexedMesh& mesh, const std::vector<Plane>& planes) {
    const SurfaceSamples samples = sampleSurface(mesh, 40000, 1), seeds = sampleSurface(mesh, 5000, 2);
    const NearestSampleIndex index(samples.points);
    const double diag = boundingBox(mesh.positions).diagonal();
    const SupportMeasure fast(mesh, samples, index, seeds, diag, {});
    for (const Plane& plane : planes) {
      const PlaneSupport tree = measureSupport(mesh, plane, samples, index, diag, {});
      const PlaneSupport walked = fast.measure(plane);
      std::size_t same = 0;
      for (std::size_t f = 0; f < mesh.numFaces(); ++f) same += tree.faceSupport[f] == walked.faceSupport[f];
      EXPECT_GE(same, mesh.numFaces() * 99 / 100);
      EXPECT_NEAR(walked.support, tree.support, 0.005);
    }
  };
  compare(test::mirrorTessellated(test::MirrorSymmetricShape(5), 4), {test::MirrorSymmetricShape::symmetryPlane()});
  const std::string bunny = test::sharedMesh("stanford-bunny.obj");
  if (!bunny.empty()) {
    compare(readMeshFile(bunny), {Plane(Vec3(0.015, 0.002, 1.0), 0.0116), Plane(Vec3(0.577, 0.689, 0.437), 0.058)});
  }
}

TEST(PlaneSupport, ValidateRejectsBadOptions) {
  SupportOptions o;
  o.distanceBound = 0.0;
  EXPECT_THROW(o.validate(), UsageError);
}

}  // namespace
}  // namespace symremesh
