// The blend of a surface towards its own mirror image (mirror_blend.h): what it moves, how far,
// and that it never breaks the surface.
#include "symremesh/remesh/mirror_blend.h"

#include "shapes.h"
#include "symmetry_shapes.h"
#include "symremesh/core/errors.h"
#include "symremesh/pipeline/evaluate.h"
#include "symremesh/remesh/face_intersections.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace symremesh {
namespace {

const Plane kMirror = test::MirrorSymmetricShape::symmetryPlane();  // x = 0

// The symmetric test shape sheared in its mirror plane's normal direction's partner: y += a x.
// The reflection of the sheared shape is sheared by -a, so its halves differ by 2 a |x| in y.
IndexedMesh sheared(IndexedMesh mesh, double a, int axis = 1) {
  for (Vec3& p : mesh.positions) p[axis] += a * p.x();
  return mesh;
}

// The symmetric test shape with its x > 0 half bulged radially by 1 + a x: the halves differ by
// about a |x| along the surface normal.
IndexedMesh bulged(IndexedMesh mesh, double a) {
  for (Vec3& p : mesh.positions) p *= 1.0 + a * std::max(p.x(), 0.0);
  return mesh;
}

double maxDistance(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, (a[i] - b[i]).norm());
  return d;
}

IndexedMesh withPositions(IndexedMesh mesh, std::vector<Vec3> positions) {
  mesh.positions = std::move(positions);
  return mesh;
}

TEST(MirrorBlend, ExactMirrorImagesStayWhereTheyAre) {
  const IndexedMesh mesh = test::mirrorTessellated(test::MirrorSymmetricShape(3), 3);
  MirrorBlendOptions options;
  options.amount = 1.0;
  MirrorBlendReport report;
  const std::vector<Vec3> blended = blendTowardsMirror(mesh, kMirror, options, &report);
  const double diagonal = boundingBox(mesh.positions).diagonal();
  EXPECT_LE(maxDistance(blended, mesh.positions), 1e-12 * diagonal);
  EXPECT_LE(report.maxMove, 1e-12);
  EXPECT_EQ(report.limitedVertices, 0);
  // Off: nothing moves, not even by rounding, on any input.
  options.amount = 0.0;
  const IndexedMesh skewed = sheared(mesh, 0.1);
  EXPECT_EQ(blendTowardsMirror(skewed, kMirror, options, &report), skewed.positions);
  EXPECT_EQ(report.movedVertices, 0);
}

TEST(MirrorBlend, TheAmountIsTheShareOfTheAsymmetryTakenAway) {
  const IndexedMesh mesh = sheared(test::mirrorTessellated(test::MirrorSymmetricShape(5), 4), 0.05);
  const double before = symmetryError(mesh, kMirror, 20000, 1);
  ASSERT_GT(before, 5e-3);
  MirrorBlendOptions options;
  double previous = before;
  for (double amount : {0.25, 0.5, 1.0}) {
    options.amount = amount;
    MirrorBlendReport report;
    const IndexedMesh blended =
        withPositions(mesh, blendTowardsMirror(mesh, kMirror, options, &report));
    const double after = symmetryError(blended, kMirror, 20000, 1);
    // Halves that differ by s get within about (1 - amount) s of each other.
    EXPECT_LT(after, previous) << amount;
    EXPECT_NEAR(after / before, 1.0 - amount, 0.15) << amount;
    // Each side moves about amount / 2 of the way: the RMS move is about amount x s / 2.
    EXPECT_NEAR(report.rmsMove / (amount * before / 2.0), 1.0, 0.35) << amount;
    EXPECT_EQ(report.amount, amount);
    EXPECT_GT(report.movedVertices, static_cast<int>(mesh.positions.size()) / 2);
    previous = after;
  }
}

TEST(MirrorBlend, FollowsRigidMotions) {
  const IndexedMesh mesh = sheared(test::mirrorTessellated(test::MirrorSymmetricShape(7), 3), 0.05);
  MirrorBlendOptions options;
  options.amount = 0.7;
  const std::vector<Vec3> blended = blendTowardsMirror(mesh, kMirror, options);
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const test::RigidMotion motion = test::randomRigidMotion(seed, 2.0, 1.7);
    const IndexedMesh moved = test::transformed(mesh, motion);
    const std::vector<Vec3> movedBlend = blendTowardsMirror(moved, motion.apply(kMirror), options);
    std::vector<Vec3> expected;
    for (const Vec3& p : blended) expected.push_back(motion.apply(p));
    EXPECT_LE(maxDistance(movedBlend, expected), 1e-9 * boundingBox(moved.positions).diagonal())
        << seed;
  }
}

TEST(MirrorBlend, VerticesWithoutAMirrorPartnerStay) {
  // A sheared shape and, off to one side, a ball whose reflection lands far from any surface.
  IndexedMesh ball = test::icosphere(2);
  for (Vec3& p : ball.positions) p = 0.3 * p + Vec3(6.0, 0.0, 0.0);
  const IndexedMesh shape = bulged(test::mirrorTessellated(test::MirrorSymmetricShape(9), 3), 0.1);
  const IndexedMesh mesh = test::combined(shape, ball);
  MirrorBlendOptions options;
  options.amount = 1.0;
  MirrorBlendReport report;
  const std::vector<Vec3> blended = blendTowardsMirror(mesh, kMirror, options, &report);
  for (std::size_t i = shape.positions.size(); i < mesh.positions.size(); ++i)
    EXPECT_EQ(blended[i], mesh.positions[i]) << i;
  EXPECT_GT(report.movedVertices, static_cast<int>(shape.positions.size()) / 2);
  EXPECT_LE(report.movedVertices, static_cast<int>(shape.positions.size()));
  // A cutoff below the halves' distance leaves the shape too, but for a strip along the plane
  // where the halves are within it (0.1 |x| |p| < cutoff x the diagonal).
  options.cutoff = 1e-4;
  const double diagonal = boundingBox(mesh.positions).diagonal();
  const std::vector<Vec3> strip = blendTowardsMirror(mesh, kMirror, options, &report);
  for (std::size_t i = 0; i < mesh.positions.size(); ++i)
    if (std::abs(mesh.positions[i].x()) > 1e-2 * diagonal) {
      EXPECT_EQ(strip[i], mesh.positions[i]) << i;
    }
}

TEST(MirrorBlend, NeverFoldsOrMakesTheSurfaceIntersectItself) {
  // A slab 0.02 thick whose x > 0 half bends up by 0.3 x^2, up to 15 times its thickness. Past
  // the bend's first 0.2 the nearest point of a reflected bottom vertex lies on the top sheet,
  // before it on the bottom one: the moves of neighbours there disagree by the thickness, more
  // than an edge, and taken as they are fold faces and cross the slab.
  IndexedMesh mesh = test::icosphere(5);
  for (Vec3& p : mesh.positions) {
    const double bend = std::max(p.x(), 0.0);
    p = Vec3(p.x(), p.y(), 0.01 * p.z() + 0.3 * bend * bend);
  }
  const std::vector<std::pair<int, int>> before =
      intersectingTriangles(mesh.positions, mesh.triangles);
  MirrorBlendOptions options;
  options.amount = 1.0;
  options.cutoff = 1.0;
  MirrorBlendReport report;
  const std::vector<Vec3> blended = blendTowardsMirror(mesh, kMirror, options, &report);
  EXPECT_GT(report.limitedVertices, 0);
  for (const auto& pair : intersectingTriangles(blended, mesh.triangles))
    EXPECT_TRUE(std::binary_search(before.begin(), before.end(), pair))
        << pair.first << " " << pair.second;
  const double diagonal = boundingBox(mesh.positions).diagonal();
  for (const auto& t : mesh.triangles) {
    const Vec3 a = (mesh.positions[t[1]] - mesh.positions[t[0]])
                       .cross(mesh.positions[t[2]] - mesh.positions[t[0]]);
    const Vec3 b = (blended[t[1]] - blended[t[0]]).cross(blended[t[2]] - blended[t[0]]);
    if (a.norm() <= 1e-12 * diagonal * diagonal) continue;
    EXPECT_GT(b.norm(), 1e-12 * diagonal * diagonal);
    EXPECT_GT(a.dot(b), 0.5 * a.norm() * b.norm());
  }
  // It still takes most of the asymmetry away.
  EXPECT_LT(symmetryError(withPositions(mesh, blended), kMirror, 20000, 1),
            0.7 * symmetryError(mesh, kMirror, 20000, 1));
}

TEST(MirrorBlend, RejectsBadOptions) {
  const IndexedMesh mesh = test::icosphere(1);
  for (auto set :
       {+[](MirrorBlendOptions& o) { o.amount = -0.1; },
        +[](MirrorBlendOptions& o) { o.amount = 1.5; },
        +[](MirrorBlendOptions& o) { o.amount = std::numeric_limits<double>::quiet_NaN(); },
        +[](MirrorBlendOptions& o) { o.cutoff = 0.0; },
        +[](MirrorBlendOptions& o) { o.cutoff = std::numeric_limits<double>::infinity(); }}) {
    MirrorBlendOptions options;
    set(options);
    EXPECT_THROW(options.validate(), UsageError);
    EXPECT_THROW(blendTowardsMirror(mesh, kMirror, options), UsageError);
  }
}

}  // namespace
}  // namespace symremesh
