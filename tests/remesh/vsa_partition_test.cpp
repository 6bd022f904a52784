// The symmetric VSA partition: plain VSA invariants (every face labelled, connected patches,
// energy never rising over Lloyd iterations), honoured proxy counts, mirror-image patches on
// exactly symmetric inputs (also under a rigid motion and with a plane that crosses faces), no
// pairing where a plane is no symmetry, identical results for any thread count.
#include "symremesh/remesh/vsa_partition.h"

#include "partition_checks.h"
#include "shapes.h"
#include "symremesh/core/errors.h"
#include "symremesh/core/parallel.h"
#include "symremesh/remesh/mirror_map.h"
#include "symremesh/remesh/vsa_metric.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace symremesh {
namespace {

constexpr double kPi = 3.14159265358979323846;

SymmetryPlane userPlane(const Plane& plane) {
  SymmetryPlane s;
  s.plane = plane;
  return s;
}

PartitionOptions withProxies(int k) {
  PartitionOptions o;
  o.proxies = k;
  return o;
}

// Every face labelled with a valid proxy and transform, every patch connected, proxy normals
// unit, the energy the sum of the proxies' errors and of the face errors.
void expectValidPartition(const Partition& p, double alpha) {
  const int numProxies = static_cast<int>(p.proxies.size());
  ASSERT_EQ(p.faceProxy.size(), p.split.mesh.number_of_faces());
  for (std::size_t f = 0; f < p.faceProxy.size(); ++f) {
    ASSERT_GE(p.faceProxy[f], 0);
    ASSERT_LT(p.faceProxy[f], numProxies);
    ASSERT_GE(p.faceTransform[f], 0);
    ASSERT_LT(p.faceTransform[f], p.numTransforms());
  }
  for (const auto& [patch, components] : test::patchComponents(p))
    EXPECT_EQ(components, 1) << "patch (" << patch.first << ", " << patch.second << ")";
  std::vector<int> faces(numProxies, 0);
  for (int proxy : p.faceProxy) ++faces[proxy];
  for (int k = 0; k < numProxies; ++k) {
    EXPECT_GT(faces[k], 0) << "proxy " << k << " is empty";
    EXPECT_NEAR(p.proxies[k].normal.norm(), 1.0, 1e-9);
  }
  const FaceGeometry g = computeFaceGeometry(p.split.mesh);
  const VsaMetric metric(g, p.planes, alpha);
  double sum = 0.0, proxies = 0.0;
  for (std::size_t f = 0; f < p.faceProxy.size(); ++f)
    sum += metric.error(static_cast<int>(f), p.faceTransform[f], p.proxies[p.faceProxy[f]]);
  for (const Proxy& proxy : p.proxies) proxies += proxy.error;
  EXPECT_NEAR(p.energy, sum, 1e-9 * sum);
  EXPECT_NEAR(p.energy, proxies, 1e-9 * sum);
}

TEST(VsaPartition, PlainVsaLabelsEveryFaceWithConnectedRegions) {
  const SurfaceMesh mesh = toSurfaceMesh(test::symmetricBlob(3));
  const PartitionResult r = partitionSurface(mesh, {}, withProxies(24));
  EXPECT_EQ(r.partition.proxies.size(), 24u);
  EXPECT_TRUE(r.warnings.empty());
  for (int t : r.partition.faceTransform) EXPECT_EQ(t, 0);
  expectValidPartition(r.partition, 0.002);
  ASSERT_GE(r.energyPerIteration.size(), 2u);
  EXPECT_LE(r.partition.energy, r.energyPerIteration.front());
}

TEST(VsaPartition, EnergyNeverIncreasesAcrossLloydIterations) {
  const SurfaceMesh blob = toSurfaceMesh(test::withNormalNoise(test::symmetricBlob(3), 0.003, 2));
  for (const bool symmetric : {false, true}) {
    for (const double alpha : {0.0, 0.002, 0.4}) {
      PartitionOptions o = withProxies(20);
      o.alpha = alpha;
      std::vector<SymmetryPlane> planes;
      if (symmetric) planes.push_back(userPlane(Plane(Vec3::UnitX(), 0.0)));
      VsaPartitioner vsa(blob, planes, o);
      vsa.initialize();
      double previous = vsa.energy();
      for (int i = 0; i < 12; ++i) {
        const double e = vsa.iterate();
        EXPECT_LE(e, previous) << "iteration " << i << " alpha " << alpha;
        EXPECT_EQ(e, vsa.energy());
        previous = e;
      }
      expectValidPartition(vsa.partition(), alpha);
    }
  }
}

TEST(VsaPartition, TeleportationKeepsAValidPartition) {
  const SurfaceMesh mesh = toSurfaceMesh(test::withNormalNoise(test::symmetricBlob(3), 0.003, 4));
  VsaPartitioner vsa(mesh, {userPlane(Plane(Vec3::UnitX(), 0.0))}, withProxies(16));
  vsa.initialize();
  int teleported = 0;
  for (int i = 0; i < 10; ++i) {
    vsa.iterate();
    if (vsa.teleport()) {
      ++teleported;
      vsa.iterate();
      EXPECT_EQ(vsa.numProxies(), 16);
      expectValidPartition(vsa.partition(), 0.002);
    }
  }
  vsa.restoreBest();
  expectValidPartition(vsa.partition(), 0.002);
  SUCCEED() << teleported << " teleports";
}

// Teleportation is a function of the state: where the iterations come back to a state they
// teleported from, partitionSurface stops instead of going round the cycle again, with the same
// result as running every iteration (here 17 and 19 of 30 iterations).
TEST(VsaPartition, StopsWhereTeleportationGoesRoundACycle) {
  const SurfaceMesh mesh = toSurfaceMesh(test::torus(24, 12));
  const std::vector<SymmetryPlane> planes{userPlane(Plane(Vec3::UnitX(), 0.0))};
  for (std::uint64_t seed : {2u, 3u}) {
    SCOPED_TRACE(testing::Message() << "seed " << seed);
    PartitionOptions o = withProxies(16);
    o.seed = seed;
    // The torus's quads are split along one diagonal throughout, so its two sides are mirror
    // images triangulated apart: mirroring would change the mesh whose cycles these seeds hit.
    o.mirror.tolerance = 0.0;
    const PartitionResult r = partitionSurface(mesh, planes, o);
    VsaPartitioner vsa(mesh, planes, o);
    vsa.initialize();
    int iterations = 0;
    for (int i = 0; i < o.iterations; ++i) {
      vsa.iterate();
      ++iterations;
      if (vsa.converged() && !(i + 1 < o.iterations && vsa.teleport())) break;
    }
    vsa.restoreBest();
    EXPECT_LT(r.iterations, iterations);
    EXPECT_EQ(r.partition.energy, vsa.energy());
    EXPECT_EQ(r.partition.faceProxy, vsa.partition().faceProxy);
    EXPECT_EQ(r.partition.faceTransform, vsa.partition().faceTransform);
  }
}

TEST(VsaPartition, MoreProxiesThanFacesAreClampedWithAWarning) {
  const SurfaceMesh mesh = toSurfaceMesh(test::icosphere(0));
  const PartitionResult r = partitionSurface(mesh, {}, withProxies(50));
  EXPECT_EQ(r.partition.proxies.size(), 20u);
  ASSERT_EQ(r.warnings.size(), 1u);
  expectValidPartition(r.partition, 0.002);
}

TEST(VsaPartition, SymmetricProxiesAsManyAsTheFacesAllowWithAWarning) {
  // A symmetric proxy holds a face on each side of the plane, so the sphere with its plane
  // supports about half as many proxies as it has faces: seeding stops there with a warning.
  const SurfaceMesh mesh = toSurfaceMesh(test::icosphere(1));
  const std::vector<SymmetryPlane> plane{userPlane(Plane(Vec3::UnitX(), 0.0))};
  const int faces = static_cast<int>(mesh.number_of_faces());
  const PartitionResult r = partitionSurface(mesh, plane, withProxies(faces));
  const std::size_t split = r.partition.split.mesh.number_of_faces();
  EXPECT_LT(r.partition.proxies.size(), split);
  EXPECT_GE(r.partition.proxies.size(), split / 3);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings.back().find("could be seeded"), std::string::npos) << r.warnings.back();
  expectValidPartition(r.partition, 0.002);
}

TEST(VsaPartition, EveryComponentGetsAProxy) {
  test::RigidMotion shift;
  shift.translation = Vec3(5.0, 0.0, 0.0);
  const IndexedMesh two = test::combined(test::icosphere(2), test::transformed(test::icosphere(2), shift));
  const PartitionResult one = partitionSurface(toSurfaceMesh(two), {}, withProxies(1));
  EXPECT_EQ(one.partition.proxies.size(), 2u);
  EXPECT_EQ(one.warnings.size(), 1u);
  expectValidPartition(one.partition, 0.002);
  const PartitionResult many = partitionSurface(toSurfaceMesh(two), {}, withProxies(12));
  EXPECT_EQ(many.partition.proxies.size(), 12u);
  EXPECT_TRUE(many.warnings.empty());
  expectValidPartition(many.partition, 0.002);
}

TEST(VsaPartition, SymmetricBlobGetsMirrorImagePatches) {
  const SurfaceMesh mesh = toSurfaceMesh(test::symmetricBlob(4));
  const PartitionResult r = partitionSurface(mesh, {userPlane(Plane(Vec3::UnitX(), 0.0))}, withProxies(30));
  expectValidPartition(r.partition, 0.002);
  const MirrorConsistency c = mirrorConsistency(r.partition);
  EXPECT_GE(c.mirroredProxyArea, 0.95) << c.mirroredFaceArea;
  EXPECT_GT(c.proxiesWithSeveralPatches, 10);
}

TEST(VsaPartition, SymmetricBlobUnderARigidMotion) {
  const test::RigidMotion motion = test::randomRigidMotion(21, 3.0, 1.7);
  const SurfaceMesh mesh = toSurfaceMesh(test::transformed(test::symmetricBlob(4), motion));
  const PartitionResult r = partitionSurface(
      mesh, {userPlane(motion.apply(Plane(Vec3::UnitX(), 0.0)))}, withProxies(30));
  expectValidPartition(r.partition, 0.002);
  const MirrorConsistency c = mirrorConsistency(r.partition);
  EXPECT_GE(c.mirroredProxyArea, 0.95) << c.mirroredFaceArea;
}

// Mirror pairs of tetrahedra: a proxy seeded in one is a symmetric proxy whose twin seed takes
// the mirror face, and when that face is the seed of the proxy of the mirror component, that
// proxy is left without faces, hence without a seed: it restarts in the worst region.
TEST(VsaPartition, NoProxyStaysEmptyWhereTwinSeedsTakeSeedFaces) {
  IndexedMesh tets;
  const std::array<Vec3, 4> corners{Vec3(1, 1, 1), Vec3(1, -1, -1), Vec3(-1, 1, -1),
                                    Vec3(-1, -1, 1)};
  const std::array<std::array<int, 3>, 4> sides{{{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}}};
  for (int k = 0; k < 6; ++k) {
    const Vec3 center(2.0 + 0.6 * k, std::sin(1.7 * k), std::cos(2.3 * k));
    const double size = 0.2 + 0.05 * k;
    for (const double side : {1.0, -1.0}) {  // the tetrahedron and its mirror image in x = 0
      const int base = static_cast<int>(tets.positions.size());
      for (const Vec3& c : corners) {
        const Vec3 p = center + size * c;
        tets.positions.emplace_back(side * p.x(), p.y(), p.z());
      }
      for (const auto& t : sides)
        tets.triangles.push_back(side > 0
                                     ? std::array<int, 3>{base + t[0], base + t[1], base + t[2]}
                                     : std::array<int, 3>{base + t[0], base + t[2], base + t[1]});
    }
  }
  const SurfaceMesh mesh = toSurfaceMesh(tets);
  for (const int proxies : {12, 16}) {
    for (std::uint64_t seed = 0; seed < 8; ++seed) {
      SCOPED_TRACE(testing::Message() << proxies << " proxies, seed " << seed);
      PartitionOptions o = withProxies(proxies);
      o.seed = seed;
      const PartitionResult r = partitionSurface(mesh, {userPlane(Plane(Vec3::UnitX(), 0.0))}, o);
      EXPECT_EQ(r.partition.proxies.size(), static_cast<std::size_t>(proxies));
      expectValidPartition(r.partition, 0.002);  // every proxy owns a face
    }
  }
}

// Over an exact mirror image the partition is one too: every face is mirrored, for every seed, also
// under a rigid motion. (A case where the flood without twins split it: the suzanne test in
// meshing_test.cpp.)
TEST(VsaPartition, ExactMirrorInputGivesAnExactMirrorPartitionForEverySeed) {
  const test::RigidMotion motion = test::randomRigidMotion(8, 3.0, 1.7);
  const SurfaceMesh mesh = toSurfaceMesh(test::transformed(test::symmetricBlob(4), motion));
  const Plane plane = motion.apply(Plane(Vec3::UnitX(), 0.0));
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    SCOPED_TRACE(testing::Message() << "seed " << seed);
    PartitionOptions o = withProxies(40);
    o.seed = seed;
    const PartitionResult r = partitionSurface(mesh, {userPlane(plane)}, o);
    expectValidPartition(r.partition, 0.002);
    const MirrorConsistency c = mirrorConsistency(r.partition);
    EXPECT_EQ(c.mirroredFaceArea, 1.0);
    EXPECT_EQ(c.mirroredProxies, c.proxiesWithSeveralPatches);
  }
}

TEST(VsaPartition, TorusWithAPlaneThroughFaces) {
  // The plane x = 0 turned by half a ring step runs through faces, which must be split.
  const SurfaceMesh mesh = toSurfaceMesh(test::torus(48, 24));
  const double delta = kPi / 48;
  const Plane plane(Vec3(std::cos(delta), std::sin(delta), 0.0), 0.0);
  const PartitionResult r = partitionSurface(mesh, {userPlane(plane)}, withProxies(30));
  EXPECT_GT(r.partition.split.mesh.number_of_faces(), mesh.number_of_faces());
  expectValidPartition(r.partition, 0.002);
  // The torus' quads are split along one diagonal, which the reflection maps to the other one:
  // the tessellation itself is not mirror-symmetric, so patches are mirror images only up to
  // the triangles along their borders (a 5 % tolerance per proxy).
  const MirrorConsistency c = mirrorConsistency(r.partition, 0.05);
  EXPECT_GE(c.mirroredProxyArea, 0.95) << c.mirroredFaceArea;
  EXPECT_GE(c.mirroredFaceArea, 0.95);
}

TEST(VsaPartition, NoPairingWhereThePlaneIsNoSymmetry) {
  const SurfaceMesh mesh = toSurfaceMesh(test::symmetricBlob(3));
  const PartitionResult r = partitionSurface(mesh, {userPlane(Plane(Vec3::UnitZ(), 0.1))}, withProxies(24));
  expectValidPartition(r.partition, 0.002);
  EXPECT_LT(mirrorConsistency(r.partition).mirroredFaceArea, 0.3);
}

TEST(VsaPartition, GivenFaceSupportDecidesWhereMirrorsPair) {
  const SurfaceMesh mesh = toSurfaceMesh(test::symmetricBlob(3));
  SymmetryPlane none = userPlane(Plane(Vec3::UnitX(), 0.0));
  none.faceSupport.assign(mesh.number_of_faces(), 0.0f);
  const PartitionResult r = partitionSurface(mesh, {none}, withProxies(24));
  expectValidPartition(r.partition, 0.002);
  for (int t : r.partition.faceTransform) EXPECT_EQ(t, 0);
  EXPECT_EQ(mirrorConsistency(r.partition).mirroredFaceArea, 0.0);

  SymmetryPlane wrongSize = none;
  wrongSize.faceSupport.resize(7);
  const PartitionResult w = partitionSurface(mesh, {wrongSize}, withProxies(24));
  EXPECT_EQ(w.warnings.size(), 1u);
  EXPECT_GT(mirrorConsistency(w.partition).mirroredFaceArea, 0.9);

  // Without supportFromPlanes the support is measured on the mesh (supportDistance), the
  // plane's own ignored: the blob is symmetric about x = 0, so it pairs.
  PartitionOptions own = withProxies(24);
  own.supportFromPlanes = false;
  const PartitionResult o = partitionSurface(mesh, {none}, own);
  expectValidPartition(o.partition, 0.002);
  EXPECT_TRUE(o.warnings.empty());
  EXPECT_GT(mirrorConsistency(o.partition).mirroredFaceArea, 0.9);
}

// A sampled support can put a face and its mirror image on either side of minSupport; the two
// share the mean, so a pair is supported on both sides or on neither.
TEST(VsaPartition, MirrorFacesShareTheGivenSupport) {
  const SurfaceMesh mesh = toSurfaceMesh(test::symmetricBlob(3));
  SymmetryPlane plane = userPlane(Plane(Vec3::UnitX(), 0.0));
  for (auto f : mesh.faces()) {
    Vec3 centroid = Vec3::Zero();
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) centroid += toVec3(mesh.point(v));
    // Mean 0.525 >= minSupport; faces across the plane (their own mirror images) 0.6.
    plane.faceSupport.push_back(centroid.x() > -1e-9 ? 0.6f : 0.45f);
  }
  const PartitionResult r = partitionSurface(mesh, {plane}, withProxies(24));
  expectValidPartition(r.partition, 0.002);
  const Partition& p = r.partition;
  for (std::size_t f = 0; f < p.faceSymmetry.size(); ++f) {
    EXPECT_EQ(p.faceSymmetry[f], 0) << "face " << f;
  }
  EXPECT_GT(mirrorConsistency(p).mirroredFaceArea, 0.9);
}

TEST(VsaPartition, SupportDistanceDecidesHowFarMirrorImagesMayLie) {
  // The blob moved off its plane by 1 % of its diagonal (2 % between a face and its mirror image
  // along x): the default support (0.01 of the diagonal; support >= 0.5 needs 0.005) refuses the
  // faces that do not face sideways, 0.04 accepts them all.
  IndexedMesh blob = test::symmetricBlob(3);
  const double diagonal = boundingBox(blob.positions).diagonal();
  for (Vec3& p : blob.positions) p.x() += 0.01 * diagonal;
  const SurfaceMesh mesh = toSurfaceMesh(blob);
  PartitionOptions near = withProxies(24), far = withProxies(24);
  far.supportDistance = 0.04;
  const PartitionResult a = partitionSurface(mesh, {userPlane(Plane(Vec3::UnitX(), 0.0))}, near);
  const PartitionResult b = partitionSurface(mesh, {userPlane(Plane(Vec3::UnitX(), 0.0))}, far);
  auto supported = [](const Partition& p) {
    const auto supportedFaces =
        std::count_if(p.faceSymmetry.begin(), p.faceSymmetry.end(), [](int k) { return k >= 0; });
    return supportedFaces / static_cast<double>(p.faceSymmetry.size());
  };
  EXPECT_LT(supported(a.partition), 0.5);
  EXPECT_GT(supported(b.partition), 0.9);
  EXPECT_GT(mirrorConsistency(b.partition, 0.05).mirroredFaceArea,
            mirrorConsistency(a.partition, 0.05).mirroredFaceArea);
}

TEST(VsaPartition, SeveralPlanesEachFaceUsesItsStrongest) {
  // The icosphere is exactly symmetric about x = 0 and y = 0. Give plane 0 the upper half and
  // plane 1 the lower half (per-face support, as detect would): each face may only use the
  // identity or its own plane's reflection, and both halves pair up (paper §4.2).
  const IndexedMesh sphere = test::icosphere(3);
  const SurfaceMesh mesh = toSurfaceMesh(sphere);
  SymmetryPlane x = userPlane(Plane(Vec3::UnitX(), 0.0)), y = userPlane(Plane(Vec3::UnitY(), 0.0));
  for (std::size_t f = 0; f < sphere.numFaces(); ++f) {
    const auto& t = sphere.triangles[f];
    const double z = sphere.positions[t[0]].z() + sphere.positions[t[1]].z() + sphere.positions[t[2]].z();
    x.faceSupport.push_back(z > 0.0 ? 1.0f : 0.0f);
    y.faceSupport.push_back(z > 0.0 ? 0.0f : 1.0f);
  }
  const PartitionResult r = partitionSurface(mesh, {x, y}, withProxies(30));
  const Partition& p = r.partition;
  expectValidPartition(p, 0.002);
  int wrongTransform = 0;
  for (std::size_t f = 0; f < p.faceProxy.size(); ++f) {
    const int t = p.faceTransform[f];
    EXPECT_GE(p.faceSymmetry[f], 0);
    if (t != 0 && t != p.faceSymmetry[f] + 1) ++wrongTransform;
  }
  EXPECT_EQ(wrongTransform, 0);
  EXPECT_GE(mirrorConsistency(p).mirroredFaceArea, 0.9);
}

TEST(VsaPartition, IdenticalForAnyThreadCount) {
  const SurfaceMesh mesh = toSurfaceMesh(test::withNormalNoise(test::symmetricBlob(4), 0.002, 9));
  const std::vector<SymmetryPlane> planes{userPlane(Plane(Vec3::UnitX(), 0.0))};
  PartitionResult serial;
  {
    ThreadLimit one(1);
    serial = partitionSurface(mesh, planes, withProxies(40));
  }
  const PartitionResult parallel = partitionSurface(mesh, planes, withProxies(40));
  EXPECT_EQ(serial.partition.faceProxy, parallel.partition.faceProxy);
  EXPECT_EQ(serial.partition.faceTransform, parallel.partition.faceTransform);
  EXPECT_EQ(serial.energyPerIteration, parallel.energyPerIteration);
}

TEST(VsaPartition, SeedsChangeTheResultButNotItsValidity) {
  const SurfaceMesh mesh = toSurfaceMesh(test::withNormalNoise(test::symmetricBlob(3), 0.003, 4));
  PartitionOptions a = withProxies(20), b = a;
  b.seed = 12345;
  const PartitionResult ra = partitionSurface(mesh, {}, a), ra2 = partitionSurface(mesh, {}, a);
  const PartitionResult rb = partitionSurface(mesh, {}, b);
  EXPECT_EQ(ra.partition.faceProxy, ra2.partition.faceProxy);
  EXPECT_NE(ra.partition.faceProxy, rb.partition.faceProxy);
  expectValidPartition(rb.partition, 0.002);
}

TEST(VsaPartition, RejectsBadOptions) {
  const SurfaceMesh mesh = toSurfaceMesh(test::icosphere(1));
  PartitionOptions o;
  o.proxies = 0;
  EXPECT_THROW(partitionSurface(mesh, {}, o), UsageError);
  o = {};
  o.alpha = 1.5;
  EXPECT_THROW(o.validate(), UsageError);
  o = {};
  o.supportDistance = -1.0;
  EXPECT_THROW(o.validate(), UsageError);
  VsaPartitioner vsa(mesh, {}, PartitionOptions{});
  EXPECT_THROW(vsa.iterate(), UsageError);
}

}  // namespace
}  // namespace symremesh
