// Evaluation on known cases: a mesh against itself is 0; a shifted copy gives the shift; an exact
// mirror-symmetric mesh has zero symmetry error; validity flags.
#include "shapes.h"

#include "symremesh/core/errors.h"
#include "symremesh/pipeline/evaluate.h"

#include <gtest/gtest.h>

using namespace symremesh;

TEST(Evaluate, MeshAgainstItselfIsZero) {
  const IndexedMesh m = test::symmetricBlob(3);
  EvaluateOptions o;
  o.samples = 5000;
  const EvaluateResult r = evaluate(m, m, {Plane(Vec3::UnitX(), 0.0)}, o);
  EXPECT_LT(r.rmsd, 1e-12);
  EXPECT_LT(r.hausdorff, 1e-12);
  EXPECT_LT(r.symmetryErrorResult[0], 1e-9);  // exactly symmetric about x = 0
  EXPECT_TRUE(r.result.manifold);
  EXPECT_TRUE(r.result.closed);
  ASSERT_TRUE(r.result.selfIntersecting.has_value());
  EXPECT_FALSE(*r.result.selfIntersecting);
}

TEST(Evaluate, ShiftedCopyGivesTheShift) {
  // An open flat patch shifted along its normal: every distance equals the shift.
  const IndexedMesh a = test::gridPatch(20);
  IndexedMesh b = a;
  const double shift = 0.01;
  for (Vec3& p : b.positions) p.z() += shift;
  EvaluateOptions o;
  o.samples = 4000;
  const EvaluateResult r = evaluate(a, b, {}, o);
  EXPECT_NEAR(r.rmsd * r.diagonal, shift, 1e-9);
  EXPECT_NEAR(r.hausdorff * r.diagonal, shift, 1e-9);
  EXPECT_FALSE(r.result.closed);
}

TEST(Evaluate, AsymmetryIsMeasured) {
  const IndexedMesh m = test::symmetricBlob(3);
  EvaluateOptions o;
  o.samples = 4000;
  const double e = symmetryError(m, Plane(Vec3(1, 0.3, 0), 0.0), o.samples, 1);
  EXPECT_GT(e, 1e-3);
}

// On selected faces: 0 on an exact mirror image; a moved vertex of a selected face shows in the
// maximum at its full distance and in the RMS; a moved vertex elsewhere in neither (beyond the
// samples whose image lands near it); no selected face gives none; a selection of the wrong size
// is refused.
TEST(Evaluate, SymmetryErrorOnSelectedFaces) {
  IndexedMesh m = test::symmetricBlob(3);
  const Plane plane(Vec3::UnitX(), 0.0);
  const double diagonal = boundingBox(m.positions).diagonal();
  std::vector<char> front(m.numFaces(), 0), back(m.numFaces(), 0);
  for (std::size_t f = 0; f < m.numFaces(); ++f) {
    double y = 0.0;
    for (int v : m.triangles[f]) y += m.positions[v].y();
    (y > 0.0 ? front : back)[f] = 1;
  }
  EvaluateOptions o;
  o.samples = 4000;
  o.selfIntersections = false;
  const auto exact = evaluate(m, m, {plane}, o, {front}).symmetryErrorSelected;
  ASSERT_EQ(exact.size(), 1u);
  ASSERT_TRUE(exact[0].has_value());
  EXPECT_LT(exact[0]->rms, 1e-12);
  EXPECT_LT(exact[0]->max, 1e-12);
  EXPECT_NEAR(exact[0]->faceFraction, 0.5, 0.1);
  EXPECT_TRUE(evaluate(m, m, {plane}, o).symmetryErrorSelected.empty());
  // Move a vertex on the front, well off the plane, outwards by 1 % of the diagonal.
  int moved = -1;
  for (std::size_t v = 0; v < m.numVertices() && moved < 0; ++v)
    if (m.positions[v].y() > 0.5 && m.positions[v].x() > 0.3) moved = static_cast<int>(v);
  ASSERT_GE(moved, 0);
  m.positions[moved] += 0.01 * diagonal * m.positions[moved].normalized();
  const auto both = evaluate(m, m, {plane, plane}, o, {front, back}).symmetryErrorSelected;
  ASSERT_EQ(both.size(), 2u);
  ASSERT_TRUE(both[0] && both[1]);
  EXPECT_GT(both[0]->max, 0.005);
  EXPECT_GT(both[0]->rms, 1e-5);
  EXPECT_LT(both[1]->max, 1e-12);
  const auto none =
      evaluate(m, m, {plane}, o, {std::vector<char>(m.numFaces(), 0)}).symmetryErrorSelected;
  ASSERT_EQ(none.size(), 1u);
  EXPECT_FALSE(none[0].has_value());
  EXPECT_THROW(evaluate(m, m, {plane}, o, {std::vector<char>(3, 1)}), UsageError);
  EXPECT_THROW(evaluate(m, m, {plane}, o, {front, back}), UsageError);
}

TEST(Evaluate, FlagsNonManifoldAndMisoriented) {
  IndexedMesh m = test::icosphere(1);
  std::swap(m.triangles[0][0], m.triangles[0][1]);
  MeshStats s = meshStats(m, true);
  EXPECT_TRUE(s.manifold);
  EXPECT_FALSE(s.oriented);
  EXPECT_FALSE(s.selfIntersecting.has_value());
  IndexedMesh fan;
  fan.positions = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, 0}, {0.5, 0, 1}};
  fan.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  s = meshStats(fan, false);
  EXPECT_EQ(s.nonManifoldEdges, 1);
  EXPECT_FALSE(s.manifold);
}

TEST(Evaluate, DetectsSelfIntersections) {
  const IndexedMesh a = test::icosphere(2);
  IndexedMesh b = a;
  for (Vec3& p : b.positions) p += Vec3(0.5, 0, 0);
  const MeshStats s = meshStats(test::combined(a, b), true);
  ASSERT_TRUE(s.selfIntersecting.has_value());
  EXPECT_TRUE(*s.selfIntersecting);
  EXPECT_EQ(s.components, 2);
}

TEST(Evaluate, MidpointSubdivisionKeepsSurfaceAndTopology) {
  const IndexedMesh m = test::icosphere(2);
  const IndexedMesh s = subdivideMidpoint(m);
  EXPECT_EQ(s.numFaces(), 4 * m.numFaces());
  EXPECT_NEAR(surfaceArea(s), surfaceArea(m), 1e-12 * surfaceArea(m));
  const MeshStats stats = meshStats(s, false);
  EXPECT_TRUE(stats.oriented);
  EXPECT_TRUE(stats.closed);
  EXPECT_EQ(stats.vertices, static_cast<long>(m.numVertices() + 3 * m.numFaces() / 2));
  const EvaluateResult r = evaluate(m, s, {}, EvaluateOptions{});
  EXPECT_LT(r.hausdorff, 1e-12);
}

// Exact mirror partners: every vertex of an exact mirror-symmetric mesh has one, also after a
// rigid motion and scaling (the tolerance is relative to the diagonal); the vertices off the
// plane are not their own partners in another plane.
TEST(Evaluate, ExactMirrorImageIsFullyPaired) {
  const IndexedMesh m = test::symmetricBlob(3);
  const Plane plane(Vec3::UnitX(), 0.0);
  EvaluateOptions o;
  o.samples = 2000;
  o.selfIntersections = false;
  const EvaluateResult r = evaluate(m, m, {plane, Plane(Vec3::UnitY(), 0.0)}, o);
  ASSERT_EQ(r.pairedVertices.size(), 2u);
  EXPECT_EQ(r.pairedVertices[0].pairedFraction, 1.0);
  EXPECT_EQ(r.pairedVertices[0].supportedVertexFraction, 1.0);
  ASSERT_TRUE(r.pairedVertices[0].supportedPairedFraction.has_value());
  EXPECT_EQ(*r.pairedVertices[0].supportedPairedFraction, 1.0);
  EXPECT_LT(r.pairedVertices[1].pairedFraction, 0.2);  // the blob is not symmetric about y = 0
  const test::RigidMotion motion = test::randomRigidMotion(7, 100.0, 1e6);
  const IndexedMesh moved = test::transformed(m, motion);
  const EvaluateResult s = evaluate(moved, moved, {motion.apply(plane)}, o);
  EXPECT_EQ(s.pairedVertices[0].pairedFraction, 1.0);
}

// One vertex moved off its mirror image: it and its partner lose their pairs, by any distance
// above the tolerance and by none below it.
TEST(Evaluate, MovedVertexLosesItsPartner) {
  const IndexedMesh m = test::symmetricBlob(3);
  const Plane plane(Vec3::UnitX(), 0.0);
  const double diagonal = boundingBox(m.positions).diagonal();
  int vertex = -1;
  for (std::size_t v = 0; v < m.numVertices() && vertex < 0; ++v)
    if (m.positions[v].x() > 0.3) vertex = static_cast<int>(v);
  ASSERT_GE(vertex, 0);
  EvaluateOptions o;
  o.samples = 2000;
  o.selfIntersections = false;
  const double n = static_cast<double>(m.numVertices());
  for (const double shift : {1e-3, 1e-8, 1e-10}) {
    IndexedMesh b = m;
    b.positions[vertex].y() += shift * diagonal;
    const PairedVertices p = evaluate(m, b, {plane}, o).pairedVertices.at(0);
    const double expected = shift > o.pairTolerance ? (n - 2.0) / n : 1.0;
    EXPECT_DOUBLE_EQ(p.pairedFraction, expected) << shift;
    EXPECT_EQ(p.supportedVertexFraction, 1.0) << shift;  // every reflection is near the original
    EXPECT_DOUBLE_EQ(*p.supportedPairedFraction, expected) << shift;
  }
}

// A partially symmetric mesh: one corner of the blob pushed outwards by 5 % of the diagonal. Its
// vertices and their mirror images lose their partners; measured against itself, neither has its
// reflection near the surface, so the supported region (the rest) stays fully paired. Measured
// against the symmetric original, the mirror images of the pushed vertices are supported but
// unpaired.
TEST(Evaluate, PartialSymmetryIsPairedInTheSupportedRegion) {
  const IndexedMesh m = test::symmetricBlob(3);
  const Plane plane(Vec3::UnitX(), 0.0);
  const double diagonal = boundingBox(m.positions).diagonal();
  IndexedMesh partial = m;
  long pushed = 0;
  for (Vec3& p : partial.positions) {
    if (p.x() > 0.2 && p.y() > 0.3) {
      p += 0.05 * diagonal * p.normalized();
      ++pushed;
    }
  }
  ASSERT_GT(pushed, 10);
  EvaluateOptions o;
  o.samples = 2000;
  o.selfIntersections = false;
  const double n = static_cast<double>(m.numVertices());
  const double unpaired = 2.0 * static_cast<double>(pushed) / n;
  const PairedVertices self = evaluate(partial, partial, {plane}, o).pairedVertices.at(0);
  EXPECT_DOUBLE_EQ(self.pairedFraction, 1.0 - unpaired);
  EXPECT_NEAR(self.supportedVertexFraction, 1.0 - unpaired, 0.02);
  EXPECT_LT(self.supportedVertexFraction, 1.0);
  ASSERT_TRUE(self.supportedPairedFraction.has_value());
  EXPECT_GT(*self.supportedPairedFraction, 0.99);
  const PairedVertices against = evaluate(m, partial, {plane}, o).pairedVertices.at(0);
  EXPECT_DOUBLE_EQ(against.pairedFraction, 1.0 - unpaired);
  EXPECT_NEAR(against.supportedVertexFraction, 1.0 - 0.5 * unpaired, 0.02);
  EXPECT_NEAR(*against.supportedPairedFraction, (1.0 - unpaired) / against.supportedVertexFraction, 1e-12);
}

// Only the vertices a face uses count; without a supported vertex the supported share is none.
TEST(Evaluate, PairsCountUsedVerticesOnly) {
  IndexedMesh m = test::symmetricBlob(2);
  const Plane plane(Vec3::UnitX(), 0.0);
  EvaluateOptions o;
  o.samples = 1000;
  o.selfIntersections = false;
  IndexedMesh withLoose = m;
  withLoose.positions.emplace_back(0.7, 0.1, 0.2);  // unreferenced, no partner
  EXPECT_EQ(evaluate(m, withLoose, {plane}, o).pairedVertices.at(0).pairedFraction, 1.0);
  IndexedMesh far = m;
  for (Vec3& p : far.positions) p += Vec3(10.0, 0.0, 0.0);
  const PairedVertices p = evaluate(m, far, {plane}, o).pairedVertices.at(0);
  EXPECT_EQ(p.pairedFraction, 0.0);
  EXPECT_EQ(p.supportedVertexFraction, 0.0);
  EXPECT_FALSE(p.supportedPairedFraction.has_value());
  o.supportDistance = 0.0;
  EXPECT_THROW(evaluate(m, m, {plane}, o), UsageError);
}
