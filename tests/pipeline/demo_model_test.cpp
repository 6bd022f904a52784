// The demo mask: size in range, repairable into one open manifold component with holes,
// approximately but not exactly symmetric about x = 0.
#include "symremesh/pipeline/demo_model.h"
#include "symremesh/pipeline/evaluate.h"
#include "symremesh/pipeline/repair.h"

#include <gtest/gtest.h>

using namespace symremesh;

TEST(DemoModel, IsAScanLikeNearSymmetricMask) {
  const IndexedMesh m = makeDemoMask();
  EXPECT_GE(m.numFaces(), 30000u);
  EXPECT_LE(m.numFaces(), 80000u);
  const RepairResult r = repairMesh(m);
  EXPECT_EQ(r.report.components, 1);
  EXPECT_EQ(r.report.degenerateFaces, 0);
  const MeshStats s = meshStats(toIndexedMesh(r.mesh), false);
  EXPECT_TRUE(s.oriented);
  EXPECT_FALSE(s.closed);
  const double sym = symmetryError(m, Plane(Vec3::UnitX(), 0.0), 20000, 3);
  const double off = symmetryError(m, Plane(Vec3(1, 0, 0.2), 0.0), 20000, 3);
  EXPECT_GT(sym, 1e-5);   // noise, holes and the gash: not exact
  EXPECT_LT(sym, 5e-3);   // but close
  EXPECT_GT(off, 3 * sym);
}

TEST(DemoModel, DeterministicForASeed) {
  DemoModelOptions o;
  o.faces = 4000;
  const IndexedMesh a = makeDemoMask(o), b = makeDemoMask(o);
  ASSERT_EQ(a.numVertices(), b.numVertices());
  for (std::size_t v = 0; v < a.numVertices(); ++v) EXPECT_EQ(a.positions[v], b.positions[v]);
}
