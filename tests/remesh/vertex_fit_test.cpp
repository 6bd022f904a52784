// The vertex fit (vertex_fit.h): it lowers the two-sided distance, keeps mirror images and
// on-plane vertices exact (also when the input is not symmetric), follows rigid motions, honours
// the caller's veto, trades distance for symmetry with its symmetry term, and inside
// remeshSurface lowers the RMSD of a valid, exactly symmetric output.
#include "meshing_checks.h"
#include "shapes.h"
#include "symmetry_shapes.h"

#include "symremesh/core/errors.h"
#include "symremesh/pipeline/evaluate.h"
#include "symremesh/remesh/remesh.h"
#include "symremesh/remesh/vertex_fit.h"

#include <gtest/gtest.h>

#include <cstdlib>

namespace symremesh::test {
namespace {

const Plane kPlaneX(Vec3::UnitX(), 0.0);
const Plane kPlaneY(Vec3::UnitY(), 0.0);

double rmsd(const IndexedMesh& a, const IndexedMesh& b) {
  EvaluateOptions options;
  options.samples = 30000;
  options.selfIntersections = false;
  return evaluate(a, b, {}, options).rmsd;
}

// The vertex at the reflection of each vertex (to `tolerance`), or -1.
std::vector<int> mirrorOf(const std::vector<Vec3>& x, const Plane& plane, double tolerance) {
  std::vector<int> m(x.size(), -1);
  for (std::size_t v = 0; v < x.size(); ++v)
    for (std::size_t w = 0; w < x.size(); ++w)
      if ((plane.reflectPoint(x[v]) - x[w]).norm() <= tolerance) m[v] = static_cast<int>(w);
  return m;
}

// A coarse icosphere (80 faces, vertices on the unit sphere: its faces cut inside) against a fine
// one: the fit moves the vertices out and the distance drops; the mirror pairs of x = 0 and
// y = 0 and the vertices on those planes stay exact.
TEST(VertexFit, LowersTheDistanceAndKeepsMirrorImagesExact) {
  const IndexedMesh fine = icosphere(4);
  IndexedMesh coarse = icosphere(1);
  const std::vector<int> mx = mirrorOf(coarse.positions, kPlaneX, 1e-12);
  const std::vector<int> my = mirrorOf(coarse.positions, kPlaneY, 1e-12);
  const double before = rmsd(fine, coarse);
  const VertexFitReport report = fitVertexPositions(fine, {kPlaneX, kPlaneY}, coarse.triangles,
                                                    coarse.positions, VertexFitOptions{});
  EXPECT_GT(report.steps, 0);
  EXPECT_LT(report.objectiveAfter, 0.6 * report.objectiveBefore);
  EXPECT_LT(rmsd(fine, coarse), 0.6 * before);
  int pairs = 0;
  for (std::size_t v = 0; v < coarse.positions.size(); ++v) {
    for (const auto& [plane, m] : {std::pair{kPlaneX, mx}, std::pair{kPlaneY, my}}) {
      if (m[v] < 0) continue;
      ++pairs;
      EXPECT_LE((plane.reflectPoint(coarse.positions[v]) - coarse.positions[m[v]]).norm(), 1e-12);
    }
  }
  EXPECT_EQ(pairs, 2 * static_cast<int>(coarse.positions.size()));  // every vertex has both mirrors
  EXPECT_GT(report.mirrorGroups, 0);
}

// The input is not symmetric (its x > 0 half bulges): with the plane the output's mirror pairs
// stay exact though each side would fit better alone; without it they part.
TEST(VertexFit, MirrorImagesStayExactOnAnAsymmetricInput) {
  IndexedMesh fine = icosphere(4);
  for (Vec3& p : fine.positions)
    if (p.x() > 0.0) p *= 1.0 + 0.1 * p.x();
  const IndexedMesh start = icosphere(1);
  const std::vector<int> mx = mirrorOf(start.positions, kPlaneX, 1e-12);
  IndexedMesh kept = start, free = start;
  fitVertexPositions(fine, {kPlaneX}, kept.triangles, kept.positions, VertexFitOptions{});
  fitVertexPositions(fine, {}, free.triangles, free.positions, VertexFitOptions{});
  double keptGap = 0.0, freeGap = 0.0;
  for (std::size_t v = 0; v < start.positions.size(); ++v) {
    keptGap = std::max(keptGap, (kPlaneX.reflectPoint(kept.positions[v]) - kept.positions[mx[v]]).norm());
    freeGap = std::max(freeGap, (kPlaneX.reflectPoint(free.positions[v]) - free.positions[mx[v]]).norm());
  }
  EXPECT_LE(keptGap, 1e-12);
  EXPECT_GT(freeGap, 1e-3);
  EXPECT_LT(rmsd(fine, free), rmsd(fine, kept));
  EXPECT_LT(rmsd(fine, kept), rmsd(fine, start));
}

// Moving input and output rigidly moves the fitted output the same way (to rounding). Both are
// free of symmetry (a noisy sphere, a turned coarse one): on a symmetric pair of them a point
// equidistant from two faces picks one by rounding, and the result depends on that pick.
TEST(VertexFit, FollowsARigidMotion) {
  const IndexedMesh fine = withNormalNoise(icosphere(3), 0.01, 5);
  IndexedMesh coarse = icosphere(1);
  const Mat3 turn = Eigen::AngleAxisd(0.7, Vec3(1.0, 2.0, 3.0).normalized()).toRotationMatrix();
  for (Vec3& p : coarse.positions) p = turn * p;
  const RigidMotion motion = randomRigidMotion(11, 2.0, 3.0);
  IndexedMesh moved = transformed(coarse, motion);
  const VertexFitReport a = fitVertexPositions(fine, {}, coarse.triangles, coarse.positions, {});
  const VertexFitReport b = fitVertexPositions(transformed(fine, motion), {}, moved.triangles, moved.positions, {});
  EXPECT_GE(a.steps, 3);
  EXPECT_LE(a.steps, VertexFitOptions{}.iterations);
  EXPECT_EQ(b.steps, a.steps);
  EXPECT_LT(a.objectiveAfter, 0.7 * a.objectiveBefore);
  for (std::size_t v = 0; v < coarse.positions.size(); ++v)
    EXPECT_LE((motion.apply(coarse.positions[v]) - moved.positions[v]).norm(), 1e-9 * motion.scale);
}

// The point term opens only where the input's two sides disagree: on an exact mirror input the fit
// is the point-to-plane one to the bit; with one side of the input pushed out by 2 % it changes it.
TEST(VertexFit, ThePointTermActsOnlyWhereTheInputIsNotItsOwnMirrorImage) {
  const IndexedMesh fine = icosphere(3);
  const IndexedMesh coarse = icosphere(1);
  VertexFitOptions plane, point;
  plane.pointWeight = 0.0;
  point.pointWeight = 1.0;
  auto fitted = [&](const IndexedMesh& input, const VertexFitOptions& options) {
    std::vector<Vec3> x = coarse.positions;
    fitVertexPositions(input, {kPlaneX}, coarse.triangles, x, options);
    return x;
  };
  EXPECT_EQ(fitted(fine, plane), fitted(fine, point));
  IndexedMesh lopsided = fine;
  for (Vec3& p : lopsided.positions)
    if (p.x() > 0.0) p.x() *= 1.02;
  const std::vector<Vec3> a = fitted(lopsided, plane), b = fitted(lopsided, point);
  EXPECT_NE(a, b);
  // Both keep the mirror pairs exact.
  const std::vector<int> partner = mirrorOf(coarse.positions, kPlaneX, 1e-12);
  for (std::size_t v = 0; v < b.size(); ++v)
    if (partner[v] >= 0) EXPECT_LE((kPlaneX.reflectPoint(b[v]) - b[partner[v]]).norm(), 1e-12);
}

// A veto on every move of vertex 0 keeps it, and its mirror image, where they were.
TEST(VertexFit, TheCallersVetoKeepsAVertexAndItsMirror) {
  const IndexedMesh fine = icosphere(3);
  IndexedMesh coarse = icosphere(1);
  const std::vector<Vec3> start = coarse.positions;
  const int mirror = mirrorOf(start, kPlaneX, 1e-12)[0];
  ASSERT_GE(mirror, 0);
  const BrokenVertices veto = [&](const std::vector<Vec3>& x) {
    return x[0] == start[0] ? std::vector<int>{} : std::vector<int>{0};
  };
  const VertexFitReport report = fitVertexPositions(fine, {kPlaneX}, coarse.triangles, coarse.positions, {}, veto);
  EXPECT_GT(report.steps, 0);
  EXPECT_GT(report.halvedMoves, 0);
  EXPECT_EQ(coarse.positions[0], start[0]);
  EXPECT_EQ(coarse.positions[mirror], start[mirror]);
  int moved = 0;
  for (std::size_t v = 0; v < start.size(); ++v) moved += coarse.positions[v] != start[v];
  EXPECT_GE(moved, static_cast<int>(start.size()) - 2);
}

// The symmetry term on an asymmetric input (its x > 0 half bulges by 2 %) and an output without mirror
// pairs (a turned coarse sphere): the fit with it makes the output more symmetric about x = 0
// than the fit without it, at some distance to the input; weight 0 is the plain fit.
TEST(VertexFit, TheSymmetryTermTradesDistanceForSymmetry) {
  IndexedMesh fine = icosphere(4);
  for (Vec3& p : fine.positions)
    if (p.x() > 0.0) p *= 1.0 + 0.02 * p.x();
  IndexedMesh start = icosphere(2);
  const Mat3 turn = Eigen::AngleAxisd(0.3, Vec3(1.0, 2.0, 3.0).normalized()).toRotationMatrix();
  for (Vec3& p : start.positions) p = turn * p;
  ASSERT_EQ(mirrorOf(start.positions, kPlaneX, 1e-6)[0], -1);
  IndexedMesh plain = start, zero = start, symmetric = start;
  VertexFitOptions options;
  options.iterations = 5;
  const VertexFitReport a = fitVertexPositions(fine, {kPlaneX}, plain.triangles, plain.positions, options);
  options.symmetryWeight = 0.0;
  fitVertexPositions(fine, {kPlaneX}, zero.triangles, zero.positions, options);
  options.symmetryWeight = 1.0;
  const VertexFitReport b = fitVertexPositions(fine, {kPlaneX}, symmetric.triangles, symmetric.positions, options);
  EXPECT_EQ(zero.positions, plain.positions);
  EXPECT_EQ(a.symmetryBefore, 0.0);
  EXPECT_EQ(a.symmetryAfter, 0.0);
  EXPECT_GT(b.steps, 0);
  const double plainSymmetry = symmetryError(plain, kPlaneX, 20000, 1);
  const double symmetricSymmetry = symmetryError(symmetric, kPlaneX, 20000, 1);
  // The symmetry term trades some distance to the input for less than half the asymmetry.
  EXPECT_GT(b.symmetryBefore, 0.0);
  EXPECT_GT(b.symmetryAfter, 0.0);
  EXPECT_LT(symmetricSymmetry, 0.5 * plainSymmetry);
  EXPECT_GT(rmsd(fine, symmetric), rmsd(fine, plain));
  EXPECT_LT(rmsd(fine, symmetric), rmsd(fine, start));
}

TEST(VertexFit, RejectsBadOptions) {
  IndexedMesh coarse = icosphere(0);
  for (auto set : {+[](VertexFitOptions& o) { o.iterations = -1; }, +[](VertexFitOptions& o) { o.damping = 0.0; },
                   +[](VertexFitOptions& o) { o.mirrorTolerance = -1.0; }, +[](VertexFitOptions& o) { o.maxHalvings = -1; },
                   +[](VertexFitOptions& o) { o.symmetryWeight = -1.0; }, +[](VertexFitOptions& o) { o.symmetryCutoff = 0.0; }}) {
    VertexFitOptions options;
    set(options);
    EXPECT_THROW(fitVertexPositions(coarse, {}, coarse.triangles, coarse.positions, options), UsageError);
  }
}

// remeshSurface with the fit: valid, still an exact mirror image, and closer to the input than
// the positions on the proxy planes.
TEST(VertexFit, InRemeshLowersTheRmsdAndKeepsTheOutputExactlySymmetric) {
  const bool sanitizer = std::getenv("SYMREMESH_SANITIZE") != nullptr;
  const IndexedMesh blob = symmetricBlob(sanitizer ? 3 : 4);
  SymmetryPlane symmetry;
  symmetry.plane = kPlaneX;
  RemeshOptions options;
  options.partition.proxies = 30;
  options.partition.iterations = sanitizer ? 5 : 20;
  RemeshOptions without = options;
  without.meshing.fit.iterations = 0;
  const RemeshResult fitted = remeshSurface(toSurfaceMesh(blob), {symmetry}, options);
  const RemeshResult planar = remeshSurface(toSurfaceMesh(blob), {symmetry}, without);
  expectValidOutput(blob, fitted.mesh);
  EXPECT_GT(fitted.meshing.fit.steps, 0);
  EXPECT_EQ(planar.meshing.fit.steps, 0);
  // The fit moves vertices only.
  EXPECT_EQ(fitted.mesh.number_of_faces(), planar.mesh.number_of_faces());
  const double diagonal = boundingBox(blob.positions).diagonal();
  EXPECT_EQ(mirroredFaceFraction(fitted.mesh, kPlaneX, 1e-9 * diagonal), 1.0);
  EXPECT_LT(rmsd(blob, toIndexedMesh(fitted.mesh)), 0.9 * rmsd(blob, toIndexedMesh(planar.mesh)));
}

}  // namespace
}  // namespace symremesh::test
