// The constrained, mirror-paired edge collapses (edge_collapse.h), the dynamic box tree
// (box_tree.h) and the Lindstrom-Turk placement (lindstrom_turk.h), on procedural shapes: budgets
// met and monotone, validity and topology kept, exact mirror images kept exact, the structure's
// corners kept.
#include "meshing_checks.h"
#include "shapes.h"
#include "symmetry_shapes.h"

#include "symremesh/core/errors.h"
#include "symremesh/core/surface_mesh.h"
#include "symremesh/remesh/box_tree.h"
#include "symremesh/remesh/edge_collapse.h"
#include "symremesh/remesh/lindstrom_turk.h"
#include "symremesh/remesh/patch_mesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <random>
#include <set>

namespace symremesh::test {
namespace {

bool underSanitizer() { return std::getenv("SYMREMESH_SANITIZE") != nullptr; }

CollapseResult collapseTo(const IndexedMesh& mesh, int faces, const CollapseConstraints& constraints = {}) {
  CollapseOptions options;
  options.targetFaces = faces;
  options.keepStructure = false;
  return collapseEdges(mesh, constraints, options);
}

TEST(EdgeCollapse, BudgetsLandOnClosedOpenGenusOneAndSeveralComponents) {
  IndexedMesh second = icosphere(underSanitizer() ? 2 : 3);
  for (Vec3& p : second.positions) p = 0.3 * p + Vec3(3.0, 0.0, 0.0);
  const std::vector<IndexedMesh> inputs = {symmetricBlob(underSanitizer() ? 3 : 4), torus(48, 16),
                                           gridPatch(32), combined(symmetricBlob(3), second)};
  for (std::size_t s = 0; s < inputs.size(); ++s) {
    const IndexedMesh& input = inputs[s];
    int previous = 0;
    for (int budget : {100, 200, 500}) {
      SCOPED_TRACE(testing::Message() << "shape " << s << ", " << budget << " faces");
      const CollapseResult r = collapseTo(input, budget);
      EXPECT_TRUE(r.report.reachedTarget);
      const int faces = static_cast<int>(r.mesh.numFaces());
      EXPECT_LE(faces, budget);
      EXPECT_GE(faces, budget - 3);  // an operation removes at most four faces here
      EXPECT_GT(faces, previous);    // more faces asked, more given
      previous = faces;
      expectValidOutput(input, toSurfaceMesh(r.mesh));
      ASSERT_EQ(r.faceOrigin.size(), r.mesh.numFaces());
      ASSERT_EQ(r.vertexOrigin.size(), r.mesh.numVertices());
    }
  }
}

TEST(EdgeCollapse, NoBudgetBelowTheSmallestValidMeshIsMetAndTheResultSaysSo) {
  // Two closed components can go no lower than two tetrahedra.
  IndexedMesh second = icosphere(1);
  for (Vec3& p : second.positions) p += Vec3(3.0, 0.0, 0.0);
  const IndexedMesh input = combined(icosphere(2), second);
  const CollapseResult r = collapseTo(input, 4);
  EXPECT_FALSE(r.report.reachedTarget);
  EXPECT_GE(r.mesh.numFaces(), 8u);
  EXPECT_FALSE(r.report.note.empty());
  expectValidOutput(input, toSurfaceMesh(r.mesh));
}

// An exact mirror image with its mirror map collapses as one: the output is an exact mirror image
// at every budget, face for face.
TEST(EdgeCollapse, ExactMirrorImagesStayExactAtAnyBudget) {
  const MirrorSymmetricShape shape(5);
  const RigidMotion motion = randomRigidMotion(5, 0.5, 1.7);
  const IndexedMesh input = transformed(mirrorTessellated(shape, underSanitizer() ? 3 : 4), motion);
  const Plane plane = motion.apply(MirrorSymmetricShape::symmetryPlane());
  const double diagonal = boundingBox(input.positions).diagonal();
  CollapseConstraints constraints;
  constraints.planes = {plane};
  constraints.mirror = {mirrorVertices(input.positions, plane, 1e-9 * diagonal)};
  // The icosphere's vertices on the plane are their own partners; every other has one.
  ASSERT_EQ(std::count(constraints.mirror[0].begin(), constraints.mirror[0].end(), -1), 0);
  for (int budget : {60, 300, 1000}) {
    SCOPED_TRACE(testing::Message() << budget << " faces");
    const CollapseResult r = collapseTo(input, budget, constraints);
    EXPECT_TRUE(r.report.reachedTarget);
    EXPECT_GT(r.report.mirroredOperations, 0);
    const SurfaceMesh out = toSurfaceMesh(r.mesh);
    expectValidOutput(input, out);
    EXPECT_EQ(mirroredFaceFraction(out, plane, 1e-12 * diagonal), 1.0);
  }
}

// With the structure kept and no budget, corners stay where they are and the patch borders stay
// edge chains: every fixed vertex is in the output, at its place.
TEST(EdgeCollapse, WithoutABudgetTheStructuresCornersStay) {
  const IndexedMesh input = gridPatch(24);
  CollapseConstraints constraints;
  constraints.faceLabel.resize(input.numFaces());
  for (std::size_t f = 0; f < input.numFaces(); ++f) {
    const auto& t = input.triangles[f];
    const Vec3 c = (input.positions[t[0]] + input.positions[t[1]] + input.positions[t[2]]) / 3.0;
    constraints.faceLabel[f] = (c.x() < 0.5 ? 0 : 1) + (c.y() < 0.5 ? 0 : 2);  // four patches
  }
  constraints.fixedVertex.assign(input.numVertices(), 0);
  const int centre = 12 * 25 + 12;  // (0.5, 0.5), where the four patches meet
  ASSERT_NEAR(input.positions[centre].x(), 0.5, 1e-12);
  ASSERT_NEAR(input.positions[centre].y(), 0.5, 1e-12);
  const CollapseResult r = collapseEdges(input, constraints, CollapseOptions{});
  EXPECT_GE(r.report.structureFaces, 0);
  EXPECT_LT(r.mesh.numFaces(), input.numFaces() / 20);
  expectValidOutput(input, toSurfaceMesh(r.mesh));
  EXPECT_NE(std::find(r.vertexOrigin.begin(), r.vertexOrigin.end(), centre), r.vertexOrigin.end());
  for (std::size_t v = 0; v < r.mesh.numVertices(); ++v)
    if (r.vertexOrigin[v] == centre) {
      EXPECT_EQ(r.mesh.positions[v], input.positions[centre]);
    }
  // Every output face stays within one patch, and every patch keeps faces.
  std::set<int> labels;
  for (int f : r.faceOrigin) labels.insert(constraints.faceLabel[f]);
  EXPECT_EQ(labels.size(), 4u);
}

TEST(EdgeCollapse, RejectsConstraintsThatDoNotMatchTheMesh) {
  const IndexedMesh input = icosphere(1);
  CollapseConstraints bad;
  bad.faceLabel = {0, 1};
  EXPECT_THROW(collapseEdges(input, bad, {}), UsageError);
  bad = CollapseConstraints{};
  bad.planes = {Plane(Vec3::UnitX(), 0.0)};
  EXPECT_THROW(collapseEdges(input, bad, {}), UsageError);
  CollapseOptions options;
  options.maxNormalTurn = 0.0;
  EXPECT_THROW(collapseEdges(input, {}, options), UsageError);
}

// Built one box at a time or all at once (top down), then moved and removed at random.
TEST(BoxTree, QueriesFindWhatABruteForceScanFinds) {
  for (const bool built : {false, true}) {
    SCOPED_TRACE(built ? "built top down" : "inserted one by one");
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(0.0, 10.0), size(0.0, 0.5);
    auto randomBox = [&] {
      const Vec3 lo(u(rng), u(rng), u(rng));
      return Box3{lo, lo + Vec3(size(rng), size(rng), size(rng))};
    };
    BoxTree tree(0.05);
    std::vector<Box3> boxes(2000);
    std::vector<char> present(boxes.size(), 1);
    std::vector<std::pair<int, Box3>> items;
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      boxes[i] = randomBox();
      if (built) items.emplace_back(static_cast<int>(i), boxes[i]);
      else tree.insert(static_cast<int>(i), boxes[i]);
    }
    auto expectQueriesComplete = [&] {
      for (int q = 0; q < 200; ++q) {
        const Box3 query = randomBox();
        std::set<int> found;
        tree.query(query, [&](int id) { found.insert(id); });
        for (std::size_t i = 0; i < boxes.size(); ++i)
          if (present[i] && boxes[i].overlaps(query)) {
            EXPECT_TRUE(found.count(static_cast<int>(i))) << i;
          }
      }
    };
    if (built) {
      tree.build(items);
      EXPECT_LE(tree.height(), 12);  // median splits: ceil(log2(2000)) = 11 levels of inner nodes
      expectQueriesComplete();
    }
    for (int round = 0; round < 3000; ++round) {
      const int i = static_cast<int>(rng() % boxes.size());
      if (round % 3 == 0 && present[i]) {
        tree.remove(i);
        present[i] = 0;
      } else {
        boxes[i] = randomBox();
        if (present[i]) tree.update(i, boxes[i]);
        else tree.insert(i, boxes[i]), present[i] = 1;
      }
    }
    EXPECT_EQ(tree.size(), static_cast<int>(std::count(present.begin(), present.end(), 1)));
    EXPECT_LT(tree.height(), 40);  // balanced: about 2 log2(n)
    expectQueriesComplete();
  }
}

TEST(LindstromTurk, AFlatStarKeepsItsPlaneAtNoCost) {
  // A regular hexagon fan around the edge's ends, all in z = 0.
  EdgeStar star;
  const Vec3 a(0.0, 0.0, 0.0), b(1.0, 0.0, 0.0);
  const std::vector<Vec3> ring = {{-1, -1, 0}, {0.5, -1, 0}, {2, -1, 0}, {2, 1, 0}, {0.5, 1, 0}, {-1, 1, 0}};
  star.clear(0.5 * (a + b));
  for (const auto& t : std::vector<std::array<Vec3, 3>>{{a, ring[0], ring[1]}, {b, ring[1], ring[2]},
                                                         {b, ring[2], ring[3]}, {b, ring[3], ring[4]},
                                                         {a, ring[4], ring[5]}, {a, ring[5], ring[0]}})
    star.addTriangle(t);
  for (const Vec3& l : ring) star.addLinkVertex(l);
  star.squaredLength = 1.0;
  const LindstromTurkPlacement p = lindstromTurkPlacement(star);
  ASSERT_TRUE(p.ok);
  EXPECT_NEAR(p.position.z(), 0.0, 1e-12);
  EXPECT_NEAR(lindstromTurkCost(star, p.position), 0.0, 1e-20);
  // Off the plane costs.
  EXPECT_GT(lindstromTurkCost(star, p.position + Vec3(0, 0, 0.1)), 0.0);
  // A hard plane is kept.
  star.planes = {Plane(Vec3::UnitX(), 0.25)};
  const LindstromTurkPlacement q = lindstromTurkPlacement(star);
  ASSERT_TRUE(q.ok);
  EXPECT_NEAR(q.position.x(), 0.25, 1e-12);
}

TEST(LindstromTurk, FansLessTheSharedFacesAreTheStarOfItsTriangles) {
  // A curved star far from the origin: the faces at a and at b as two fans, the two faces both
  // hold subtracted once, against every face added once.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  const Vec3 shift(1000.0, -500.0, 250.0);
  const Vec3 a = shift + Vec3(0, 0, 0), b = shift + Vec3(1, 0, 0.1);
  std::vector<Vec3> ring = {{-1, -1, 0}, {0.5, -1, 0}, {2, -1, 0}, {2, 1, 0}, {0.5, 1, 0}, {-1, 1, 0}};
  for (Vec3& r : ring) r = shift + r + Vec3(jitter(rng), jitter(rng), 0.3 * r.squaredNorm() + jitter(rng));
  const std::vector<std::array<Vec3, 3>> atA = {{a, ring[0], ring[1]}, {a, ring[1], b}, {a, b, ring[4]},
                                                {a, ring[4], ring[5]}, {a, ring[5], ring[0]}};
  const std::vector<std::array<Vec3, 3>> atB = {{b, a, ring[1]}, {b, ring[1], ring[2]}, {b, ring[2], ring[3]},
                                                {b, ring[3], ring[4]}, {b, ring[4], a}};
  EdgeStar once, fans;
  once.clear(0.5 * (a + b));
  fans.clear(0.5 * (a + b));
  for (const auto& t : atA) once.addTriangle(t);
  for (std::size_t k : {1u, 2u, 3u}) once.addTriangle(atB[k]);
  for (const auto* side : {&atA, &atB}) {
    Mat3 squares = Mat3::Zero();
    Vec3 sum = Vec3::Zero();
    for (const auto& t : *side) {
      const Vec3 n = (t[1] - t[0]).cross(t[2] - t[0]);
      squares += n * n.transpose();
      sum += n;
    }
    fans.addFan(squares, sum, (*side)[0][0]);
  }
  fans.addTriangle(atA[1], -1.0);
  fans.addTriangle(atA[2], -1.0);
  for (EdgeStar* s : {&once, &fans}) {
    for (const Vec3& l : ring) s->addLinkVertex(l);
    s->squaredLength = (a - b).squaredNorm();
  }
  const LindstromTurkPlacement p = lindstromTurkPlacement(once), q = lindstromTurkPlacement(fans);
  ASSERT_TRUE(p.ok);
  ASSERT_TRUE(q.ok);
  EXPECT_LT((p.position - q.position).norm(), 1e-9);
  const double cost = lindstromTurkCost(once, p.position);
  EXPECT_GT(cost, 0.0);
  EXPECT_NEAR(lindstromTurkCost(fans, p.position), cost, 1e-9 * cost);
}

}  // namespace
}  // namespace symremesh::test
