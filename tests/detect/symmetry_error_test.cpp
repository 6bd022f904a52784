#include "symremesh/detect/symmetry_error.h"

#include "symremesh/core/errors.h"
#include "symremesh/detect/surface_refinement.h"
#include "shapes.h"
#include "symmetry_shapes.h"

#include <gtest/gtest.h>

#include <memory>

namespace symremesh {
namespace {

struct MeasureSetup {
  IndexedMesh mesh;
  SurfaceSamples samples, queries;
  std::unique_ptr<NearestSampleIndex> index;
  std::unique_ptr<SurfaceProjection> surface;
  std::unique_ptr<SymmetryMeasure> measure;
  double diagonal;
  explicit MeasureSetup(IndexedMesh m) : mesh(std::move(m)) {
    samples = sampleSurface(mesh, 20000, 1);
    queries = sampleSurface(mesh, 4000, 2);
    index = std::make_unique<NearestSampleIndex>(samples.points);
    surface = std::make_unique<SurfaceProjection>(mesh);
    diagonal = boundingBox(mesh.positions).diagonal();
    measure = std::make_unique<SymmetryMeasure>(queries, *index, samples.faces, std::sqrt(samples.areaPerSample),
                                                *surface, diagonal, SymmetryErrorOptions{});
  }
};

// An exact symmetry measures exact on the surface itself; the same plane moved by 1e-4 of the
// diagonal keeps its support but loses most of its strength (k = 0.42 at 1.4e-4).
TEST(SymmetryError, ExactSymmetryIsExactAndANearOneIsNot) {
  const test::RigidMotion motion = test::randomRigidMotion(2, 1.0, 1.7);
  const MeasureSetup s(test::transformed(test::mirrorTessellated(test::MirrorSymmetricShape(3), 4), motion));
  const Plane truth = motion.apply(test::MirrorSymmetricShape::symmetryPlane());
  const SymmetryError exact = s.measure->measure(truth);
  EXPECT_LT(exact.error, 1e-12 * s.diagonal);
  EXPECT_GT(exact.support, 0.97);
  EXPECT_GT(exact.strength, 0.97);
  const SymmetryError near = s.measure->measure(Plane(truth.normal(), truth.offset() + 1e-4 * s.diagonal));
  EXPECT_GT(near.support, 0.97);
  EXPECT_GT(near.error, 1e-5 * s.diagonal);
  EXPECT_LT(near.strength, 0.6 * exact.strength);
}

// A flat face reflects onto itself in every plane perpendicular to it: such planes are supported
// but certify nothing (their strength is zero), where an unweighted grade would call them exact.
TEST(SymmetryError, PlanesAcrossAFlatFaceHaveNoStrength) {
  const MeasureSetup s(test::gridPatch(20));
  const SymmetryError across = s.measure->measure(Plane(Vec3::UnitX(), 0.5));  // an exact symmetry
  EXPECT_GT(across.support, 0.97);
  EXPECT_LT(across.error, 1e-12);
  EXPECT_EQ(across.strength, 0.0);
  const SymmetryError oblique = s.measure->measure(Plane(Vec3(1.0, 0.3, 0.0), 0.6));
  EXPECT_GT(oblique.support, 0.5);
  EXPECT_EQ(oblique.strength, 0.0);
}

TEST(SymmetryError, ValidateRejectsBadOptions) {
  SymmetryErrorOptions o;
  o.exactBound = 0.01;
  EXPECT_THROW(o.validate(), UsageError);
  o = {};
  o.minNormalCosine = 2.0;
  EXPECT_THROW(o.validate(), UsageError);
  SurfaceRefinementOptions r;
  r.shrink = 1.0;
  EXPECT_THROW(r.validate(), UsageError);
}

// The refinement on the surface takes a plane a little off an exact symmetry to it (the ISP on
// samples stops ~1e-5 of the diagonal off where only part of a mesh is exact).
TEST(SurfaceRefinement, ConvergesOnTheExactPlane) {
  const test::RigidMotion motion = test::randomRigidMotion(4, 1.0, 0.6);
  const MeasureSetup s(test::transformed(test::mirrorTessellated(test::MirrorSymmetricShape(7), 4), motion));
  const Plane truth = motion.apply(test::MirrorSymmetricShape::symmetryPlane());
  const Vec3 tilted = (truth.normal() + 2e-4 * truth.normal().unitOrthogonal()).normalized();
  const Plane start(tilted, truth.offset() + 3e-5 * s.diagonal);
  const SurfaceRefinedPlane r = refineOnSurface(start, *s.measure, SurfaceRefinementOptions{});
  EXPECT_LT(r.plane.angleTo(truth), 1e-9);
  EXPECT_LT(r.plane.offsetDistanceTo(truth), 1e-10 * s.diagonal);
  EXPECT_GT(r.error.strength, 0.97);
  EXPECT_GT(r.error.strength, s.measure->measure(start).strength);
}

// On an approximate symmetry the refinement never returns a weaker plane than it started from.
TEST(SurfaceRefinement, NeverWeakensAnApproximatePlane) {
  const MeasureSetup s(test::withNormalNoise(test::mirrorTessellated(test::MirrorSymmetricShape(9), 4), 0.002, 3));
  const Plane start = test::MirrorSymmetricShape::symmetryPlane();
  const SurfaceRefinedPlane r = refineOnSurface(start, *s.measure, SurfaceRefinementOptions{});
  EXPECT_GE(r.error.strength, s.measure->measure(start).strength - 1e-12);
  EXPECT_LT(r.plane.angleTo(start), 0.5 * 3.14159265358979323846 / 180.0);
}

}  // namespace
}  // namespace symremesh
