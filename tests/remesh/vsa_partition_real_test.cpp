// The symmetric partition on meshes that are symmetric only in part: a procedural blob with a
// bump on one side (the paper's Fig. 5 chin gash), and the shared face.obj scan (close to exactly
// symmetric about x = 0), compared with plain VSA and with a plane that is no symmetry.
#include "symremesh/remesh/vsa_partition.h"

#include "shapes.h"
#include "symremesh/pipeline/demo_model.h"
#include "symremesh/pipeline/mesh_io.h"
#include "symremesh/pipeline/repair.h"
#include "symremesh/remesh/mirror_map.h"
#include "test_paths.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <iostream>

namespace symremesh {
namespace {

bool sanitized() { return std::getenv("SYMREMESH_SANITIZE") != nullptr; }

SymmetryPlane userPlane(const Plane& plane) {
  SymmetryPlane s;
  s.plane = plane;
  return s;
}

// Area-weighted fraction of mirrored faces among the faces whose centroid satisfies `inside`.
template <class Inside>
double mirroredFraction(const Partition& p, Inside inside) {
  double area = 0.0, mirrored = 0.0;
  for (auto f : p.split.mesh.faces()) {
    Vec3 c[3];
    int k = 0;
    for (auto v : CGAL::vertices_around_face(p.split.mesh.halfedge(f), p.split.mesh))
      c[k++] = toVec3(p.split.mesh.point(v));
    const Vec3 centroid = (c[0] + c[1] + c[2]) / 3.0;
    if (!inside(centroid)) continue;
    const double a = 0.5 * (c[1] - c[0]).cross(c[2] - c[0]).norm();
    area += a;
    const int i = static_cast<int>(f.idx());
    const int t = p.faceTransform[i];
    const int plane = t > 0 ? t - 1 : p.faceSymmetry[i];
    if (plane < 0) continue;
    const int g = p.mirrorFace[plane][i];
    if (p.faceProxy[g] == p.faceProxy[i] && p.faceTransform[g] == (t == 0 ? plane + 1 : 0)) mirrored += a;
  }
  return area > 0.0 ? mirrored / area : 0.0;
}

TEST(VsaPartitionPartial, PairsWhereSymmetricAndNotWhereNot) {
  // An exactly symmetric blob with a bump on the x > 0 side only.
  IndexedMesh blob = test::symmetricBlob(4);
  const Vec3 bumpCentre = Vec3(0.6, 0.6, 0.5).normalized();
  for (Vec3& p : blob.positions) {
    const double r = (p.normalized() - bumpCentre).norm();
    p *= 1.0 + 0.25 * std::exp(-r * r / (2.0 * 0.15 * 0.15));
  }
  const SurfaceMesh mesh = toSurfaceMesh(blob);
  PartitionOptions o;
  o.proxies = 40;
  const PartitionResult r = partitionSurface(mesh, {userPlane(Plane(Vec3::UnitX(), 0.0))}, o);
  const Partition& p = r.partition;
  // Near the bump (either side: its mirror image has no partner) nothing pairs; far from it,
  // almost everything does.
  const Vec3 mirrorCentre(-bumpCentre.x(), bumpCentre.y(), bumpCentre.z());
  auto nearBump = [&](const Vec3& c) {
    return (c.normalized() - bumpCentre).norm() < 0.25 || (c.normalized() - mirrorCentre).norm() < 0.25;
  };
  auto farFromBump = [&](const Vec3& c) {
    return (c.normalized() - bumpCentre).norm() > 0.8 && (c.normalized() - mirrorCentre).norm() > 0.8;
  };
  EXPECT_LT(mirroredFraction(p, nearBump), 0.1);
  EXPECT_GT(mirroredFraction(p, farFromBump), 0.9);
}

// The paper's Figure 5 on the demo model: the mask's chin gash (x > 0 only) stays unpaired
// while the rest of the face pairs. At 150 proxies (the gash is ~0.03 wide: at 50 it is below the
// proxies' size and is absorbed by a symmetric proxy) measured 0 % paired within 0.035 of the
// gash or of its mirror image, 91 % elsewhere.
TEST(VsaPartitionReal, DemoMaskGashStaysUnpaired) {
  if (sanitized()) GTEST_SKIP() << "slow under the sanitizers";
  const SurfaceMesh mesh = repairMesh(makeDemoMask(DemoModelOptions{})).mesh;
  PartitionOptions o;
  o.proxies = 150;
  const PartitionResult r = partitionSurface(mesh, {userPlane(Plane(Vec3::UnitX(), 0.0))}, o);
  // The gash centre on the surface (demo_model.cpp: lambda 0.2, beta -0.72) and its mirror image.
  const Vec3 gash(0.089, -0.662, 0.584), image(-0.089, -0.662, 0.584);
  auto near = [&](const Vec3& c) { return (c - gash).norm() < 0.035 || (c - image).norm() < 0.035; };
  auto far = [&](const Vec3& c) { return (c - gash).norm() > 0.2 && (c - image).norm() > 0.2; };
  EXPECT_LT(mirroredFraction(r.partition, near), 0.2);
  EXPECT_GT(mirroredFraction(r.partition, far), 0.8);
}

TEST(VsaPartitionReal, FaceScanPairsAboutItsMirrorPlane) {
  SYMREMESH_REQUIRE_SHARED_MESH(path, "face.obj");
  const SurfaceMesh mesh = repairMesh(readMeshFile(path)).mesh;
  PartitionOptions o;
  o.proxies = 50;
  o.iterations = sanitized() ? 3 : 10;
  const PartitionResult symmetric = partitionSurface(mesh, {userPlane(Plane(Vec3::UnitX(), 0.0))}, o);
  const MirrorConsistency c = mirrorConsistency(symmetric.partition);
  EXPECT_GT(c.mirroredFaceArea, 0.75);
  RecordProperty("mirrored_face_area", std::to_string(c.mirroredFaceArea));
  EXPECT_GT(c.proxiesWithSeveralPatches, 25);
  // A plane that is no symmetry of the face (a horizontal one through its middle) pairs little.
  const PartitionResult wrong = partitionSurface(mesh, {userPlane(Plane(Vec3::UnitY(), 0.0))}, o);
  const double wrongArea = mirrorConsistency(wrong.partition).mirroredFaceArea;
  EXPECT_LT(wrongArea, 0.25);
  std::cout << "face.obj: mirrored area " << c.mirroredFaceArea << " (x = 0), " << wrongArea
            << " (y = 0); energy " << symmetric.partition.energy << "\n";
  // The paper's upper bound (§5): the symmetric partition costs at most about what plain VSA with
  // as many proxies costs (Lloyd's algorithm being greedy, with some slack).
  const double plainK = partitionSurface(mesh, {}, o).partition.energy;
  EXPECT_LT(symmetric.partition.energy, 1.25 * plainK);
  std::cout << "face.obj: plain VSA energy " << plainK << "\n";
}

}  // namespace
}  // namespace symremesh
