#include "symremesh/detect/plane_refinement.h"

#include "symremesh/core/errors.h"
#include "shapes.h"
#include "symmetry_shapes.h"

#include <gtest/gtest.h>

namespace symremesh {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

struct IspSetup {
  IndexedMesh mesh;
  SurfaceSamples samples, queries;
  std::unique_ptr<NearestSampleIndex> index;
  double diagonal;
  explicit IspSetup(IndexedMesh m) : mesh(std::move(m)) {
    samples = sampleSurface(mesh, 20000, 1);
    for (std::size_t i = 0; i < samples.points.size(); i += 4) {
      queries.points.push_back(samples.points[i]);
      queries.normals.push_back(samples.normals[i]);
      queries.faces.push_back(samples.faces[i]);
    }
    index = std::make_unique<NearestSampleIndex>(samples.points);
    diagonal = boundingBox(mesh.positions).diagonal();
  }
  RefinedPlane refine(const Plane& start) const {
    return refinePlane(start, queries, *index, samples.normals, samples.areaPerSample, diagonal, {});
  }
};

TEST(PlaneRefinement, ConvergesToTheExactPlaneFromAFewDegreesOff) {
  const test::RigidMotion motion = test::randomRigidMotion(3, 1.0, 2.0);
  const IspSetup s(test::transformed(test::mirrorTessellated(test::MirrorSymmetricShape(8), 4), motion));
  const Plane truth = motion.apply(test::MirrorSymmetricShape::symmetryPlane());
  const Vec3 tilted = (truth.normal() + 0.06 * truth.normal().unitOrthogonal()).normalized();
  const RefinedPlane r = s.refine(Plane(tilted, truth.offset() + 0.01 * s.diagonal));
  EXPECT_LT(r.plane.angleTo(truth), 0.01 * kDegree);
  EXPECT_LT(r.plane.offsetDistanceTo(truth), 1e-4 * s.diagonal);
  EXPECT_TRUE(r.converged);
  EXPECT_GT(r.support, 0.95);
  EXPECT_LT(r.residual, 1e-3);
}

TEST(PlaneRefinement, WrongPlaneHasLowSupport) {
  const IspSetup s(test::mirrorTessellated(test::MirrorSymmetricShape(8), 4));
  const RefinedPlane r = s.refine(Plane(Vec3::UnitY(), 0.0));
  const RefinedPlane t = s.refine(test::MirrorSymmetricShape::symmetryPlane());
  EXPECT_LT(r.support, t.support - 0.2);
}

TEST(PlaneRefinement, ValidateRejectsBadOptions) {
  RefinementOptions o;
  o.finalBound = 0.1;
  o.initialBound = 0.01;
  EXPECT_THROW(o.validate(), UsageError);
  o = {};
  o.shrink = 0.0;
  EXPECT_THROW(o.validate(), UsageError);
}

}  // namespace
}  // namespace symremesh
