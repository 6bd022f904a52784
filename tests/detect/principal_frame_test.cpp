#include "symremesh/detect/principal_frame.h"

#include "shapes.h"
#include "symmetry_shapes.h"

#include <gtest/gtest.h>

namespace symremesh {
namespace {

// A shape with distinct principal moments and no symmetry (the noise breaks the mirror one).
IndexedMesh asymmetricShape() {
  return test::withNormalNoise(test::mirrorTessellated(test::MirrorSymmetricShape(12), 3), 0.003, 4);
}

TEST(PrincipalFrame, IsARotationAboutTheAreaCentroid) {
  const IndexedMesh mesh = asymmetricShape();
  const PrincipalFrame frame = principalFrame(mesh);
  EXPECT_NEAR((frame.rotation * frame.rotation.transpose() - Mat3::Identity()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(frame.rotation.determinant(), 1.0, 1e-12);
  // In its own frame the mesh's frame is the identity at the origin (axes and signs included).
  const IndexedMesh framed = inFrame(mesh, frame);
  const PrincipalFrame again = principalFrame(framed);
  EXPECT_LT(again.origin.norm(), 1e-9);
  EXPECT_LT((again.rotation - Mat3::Identity()).norm(), 1e-6);
}

// The frame moves with the mesh: a rigidly moved and scaled copy is the same (scaled) mesh in its
// own frame, and planes come back to input coordinates exactly.
TEST(PrincipalFrame, MovesWithTheMesh) {
  const IndexedMesh mesh = asymmetricShape();
  const test::RigidMotion motion = test::randomRigidMotion(8, 2.0, 1.5);
  const IndexedMesh moved = test::transformed(mesh, motion);
  const PrincipalFrame a = principalFrame(mesh), b = principalFrame(moved);
  for (std::size_t v = 0; v < mesh.numVertices(); ++v) {
    ASSERT_LT((b.toFrame(moved.positions[v]) - motion.scale * a.toFrame(mesh.positions[v])).norm(), 1e-9);
  }
  const Plane inFrameCoordinates(Vec3(0.3, -0.2, 0.9), 0.1);
  const Plane p = a.planeToInput(inFrameCoordinates);
  for (std::size_t v = 0; v < mesh.numVertices(); v += 7) {
    EXPECT_NEAR(p.signedDistance(mesh.positions[v]),
                inFrameCoordinates.signedDistance(a.toFrame(mesh.positions[v])), 1e-12);
  }
}

}  // namespace
}  // namespace symremesh
