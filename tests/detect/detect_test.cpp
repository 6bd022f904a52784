#include "symremesh/detect/detect.h"

#include "symremesh/core/errors.h"
#include "symremesh/core/parallel.h"
#include "symremesh/core/surface_mesh.h"
#include "symremesh/pipeline/mesh_io.h"
#include "symremesh/pipeline/repair.h"
#include "shapes.h"
#include "symmetry_shapes.h"
#include "test_paths.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>

namespace symremesh {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

// Small grids keep the unit tests fast; the benchmarks measure the default 128^3.
DetectOptions fastOptions() {
  DetectOptions o;
  o.gridSize = 64;
  o.coarseGridSize = 32;
  o.coarseDirections = 600;
  o.coarseLineStride = 1;
  o.surfaceSamples = 20000;
  return o;
}

bool sanitized() { return std::getenv("SYMREMESH_SANITIZE") != nullptr; }

// Exactly mirror-symmetric about x = 0 (vertex for vertex: the icosphere is, and r(u) is even in
// u_x) except for a bump on the x > 0 side, and symmetric about y = 0 up to `asymmetry` u_y
// (1 + u_z) in r(u) (the bump is even in u_y); the other bumps sit at the four images of two
// centres under x -> -x, y -> -y. No other symmetry (the u_z terms break z = 0, the scales and
// bumps the diagonals).
IndexedMesh exactAndNearShape(double asymmetry, int levels) {
  IndexedMesh m = test::icosphere(levels);
  const Vec3 centres[] = {Vec3(0.5, 0.4, 0.77).normalized(), Vec3(0.3, 0.8, -0.5).normalized()};
  for (Vec3& p : m.positions) {
    const Vec3 u = p.normalized();
    double r = 1.0 + 0.25 * u.z() + 0.2 * u.z() * u.z() * u.z();
    for (int c = 0; c < 2; ++c) {
      for (const double sx : {1.0, -1.0}) {
        for (const double sy : {1.0, -1.0}) {
          const Vec3 centre(sx * centres[c].x(), sy * centres[c].y(), centres[c].z());
          r += (c == 0 ? 0.3 : 0.25) * std::exp(-(u - centre).squaredNorm() / (c == 0 ? 0.2 : 0.3));
        }
      }
    }
    r += asymmetry * u.y() * (1.0 + u.z());
    r += 0.2 * std::exp(-(u - Vec3(0.8, 0.0, 0.6)).squaredNorm() / 0.03);
    p = Vec3(0.8 * u.x(), 1.0 * u.y(), 1.25 * u.z()) * r;
  }
  return m;
}

// What the CLI gives detect for a file: the repaired mesh, faces along a Morton curve of its pose.
IndexedMesh repaired(const IndexedMesh& soup) { return toIndexedMesh(repairMesh(soup).mesh); }

// Angle and offset (fraction of the moved mesh's diagonal) between a plane and the moved image of
// another.
std::pair<double, double> moveError(const Plane& moved, const Plane& original, const test::RigidMotion& motion,
                                    double originalDiagonal) {
  const Plane image = motion.apply(original);
  return {moved.angleTo(image), moved.offsetDistanceTo(image) / (motion.scale * originalDiagonal)};
}

TEST(Detect, ExactMirrorSymmetryUnderRigidMotionAndScale) {
  for (std::uint64_t seed : {1u, 2u}) {
    const test::RigidMotion motion = test::randomRigidMotion(seed, 3.0, 0.2 + seed);
    const IndexedMesh mesh =
        test::transformed(test::mirrorTessellated(test::MirrorSymmetricShape(seed), 4), motion);
    const Plane truth = motion.apply(test::MirrorSymmetricShape::symmetryPlane());
    const DetectResult r = detectSymmetries(mesh, fastOptions());
    ASSERT_FALSE(r.planes.empty());
    const double diag = boundingBox(mesh.positions).diagonal();
    EXPECT_LT(r.planes[0].plane.angleTo(truth), 0.1 * kDegree) << seed;
    EXPECT_LT(r.planes[0].plane.offsetDistanceTo(truth), 1e-3 * diag) << seed;
    EXPECT_GT(r.planes[0].support, 0.95);
    EXPECT_LE(r.planes[0].score, 1.0 + 1e-6);
    EXPECT_GT(r.planes[0].score, 0.9);
  }
}

TEST(Detect, NoisyAndDifferentlyTessellatedHalves) {
  const test::MirrorSymmetricShape shape(11);
  const Plane truth = test::MirrorSymmetricShape::symmetryPlane();
  for (const IndexedMesh& mesh : {test::withNormalNoise(test::mirrorTessellated(shape, 4), 0.002, 5),
                                  test::jitteredHalfTessellated(shape, 4, 0.35, 6)}) {
    const DetectResult r = detectSymmetries(mesh, fastOptions());
    ASSERT_FALSE(r.planes.empty());
    const double diag = boundingBox(mesh.positions).diagonal();
    EXPECT_LT(r.planes[0].plane.angleTo(truth), 0.5 * kDegree);
    EXPECT_LT(r.planes[0].plane.offsetDistanceTo(truth), 5e-3 * diag);
  }
}

TEST(Detect, ResultContract) {
  const IndexedMesh mesh = test::mirrorTessellated(test::MirrorSymmetricShape(3), 3);
  DetectOptions o = fastOptions();
  o.maxPlanes = 3;
  o.keepTransform = true;
  std::vector<std::string> reported;
  const DetectResult r = detectSymmetries(mesh, o, [&reported](std::string_view stage, double f) {
    EXPECT_GE(f, 0.0);
    EXPECT_LE(f, 1.0);
    if (reported.empty() || reported.back() != stage) reported.emplace_back(stage);
  });
  EXPECT_EQ(reported, (std::vector<std::string>{"voxelise", "transform", "maxima", "refine", "support"}));
  ASSERT_FALSE(r.planes.empty());
  EXPECT_LE(r.planes.size(), 3u);
  for (std::size_t i = 0; i < r.planes.size(); ++i) {
    const SymmetryPlane& p = r.planes[i];
    EXPECT_NEAR(p.plane.normal().norm(), 1.0, 1e-12);
    EXPECT_GE(p.support, 0.0);
    EXPECT_LE(p.support, 1.0);
    EXPECT_GE(p.residual, 0.0);
    ASSERT_EQ(p.faceSupport.size(), mesh.numFaces());
    for (float v : p.faceSupport) ASSERT_TRUE(v >= 0.0f && v <= 1.0f);
    EXPECT_GE(p.strength, 0.0);
    EXPECT_LE(p.strength, 1.0);
    if (i > 0) {
      EXPECT_GE(r.planes[i - 1].strength, p.strength);  // ranked by strength
    }
    for (std::size_t j = 0; j < i; ++j) {
      EXPECT_FALSE(r.planes[j].plane.angleTo(p.plane) < 1e-3 &&
                   r.planes[j].plane.offsetDistanceTo(p.plane) < 1e-3);
    }
  }
  std::vector<std::string> stages;
  for (const StageTiming& t : r.timings) stages.push_back(t.stage);
  EXPECT_EQ(stages, (std::vector<std::string>{"voxelise", "transform", "maxima", "refine", "support"}));
  const TransformDump& d = r.transform;
  EXPECT_EQ(d.gridSize, o.coarseGridSize);
  EXPECT_EQ(d.directions.size(), static_cast<std::size_t>(o.coarseDirections));
  EXPECT_EQ(d.offsets.size(), static_cast<std::size_t>(2 * o.coarseGridSize - 1));
  EXPECT_EQ(d.values.size(), d.directions.size() * d.offsets.size());

  std::ostringstream out;
  writeTransform(d, out);
  const std::string bytes = out.str();
  EXPECT_EQ(bytes.size(), 4 + 4 * 4 + 3 * 8 + d.directions.size() * 24 + d.offsets.size() * 8 +
                              d.values.size() * 4);
  EXPECT_EQ(bytes.substr(0, 4), "SRTF");
  float first = 0.0f;
  std::memcpy(&first, bytes.data() + bytes.size() - 4 * d.values.size(), 4);
  EXPECT_EQ(first, d.values.front());
}

TEST(Detect, SamePlanesForAnyThreadCount) {
  const IndexedMesh mesh = test::withNormalNoise(
      test::mirrorTessellated(test::MirrorSymmetricShape(21), 3), 0.003, 2);
  DetectResult serial;
  {
    const ThreadLimit one(1);
    serial = detectSymmetries(mesh, fastOptions());
  }
  const DetectResult parallel = detectSymmetries(mesh, fastOptions());
  ASSERT_EQ(serial.planes.size(), parallel.planes.size());
  for (std::size_t i = 0; i < serial.planes.size(); ++i) {
    EXPECT_EQ(serial.planes[i].plane.normal(), parallel.planes[i].plane.normal());
    EXPECT_EQ(serial.planes[i].plane.offset(), parallel.planes[i].plane.offset());
    EXPECT_EQ(serial.planes[i].score, parallel.planes[i].score);
    EXPECT_EQ(serial.planes[i].faceSupport, parallel.planes[i].faceSupport);
  }
}

TEST(Detect, TwoDifferentlySymmetricPartsBothFound) {
  const test::MirrorSymmetricShape a(31), b(32);
  test::RigidMotion place;
  place.rotation = Eigen::AngleAxisd(1.1, Vec3(0.2, 0.7, 0.4).normalized()).toRotationMatrix();
  place.translation = Vec3(3.2, 0.0, 0.0);
  const IndexedMesh mesh = test::combined(test::mirrorTessellated(a, 4),
                                          test::transformed(test::mirrorTessellated(b, 4), place));
  const Plane pa = test::MirrorSymmetricShape::symmetryPlane();
  const Plane pb = place.apply(pa);
  DetectOptions o = fastOptions();
  o.gridSize = 128;
  o.coarseGridSize = 64;
  o.coarseLineStride = 2;
  const DetectResult r = detectSymmetries(mesh, o);
  const double diag = boundingBox(mesh.positions).diagonal();
  auto found = [&](const Plane& truth) {
    for (std::size_t i = 0; i < r.planes.size() && i < 4; ++i) {
      if (r.planes[i].plane.angleTo(truth) < 0.5 * kDegree &&
          r.planes[i].plane.offsetDistanceTo(truth) < 5e-3 * diag) {
        return true;
      }
    }
    return false;
  };
  EXPECT_TRUE(found(pa));
  EXPECT_TRUE(found(pb));
}

TEST(Detect, RejectsBadInputAndOptions) {
  EXPECT_THROW(detectSymmetries(IndexedMesh{}, fastOptions()), InputError);
  IndexedMesh flat;
  flat.positions = {Vec3::Zero(), Vec3::UnitX(), Vec3(2.0, 0.0, 0.0)};
  flat.triangles = {{0, 1, 2}};
  EXPECT_THROW(detectSymmetries(flat, fastOptions()), InputError);
  IndexedMesh bad = test::icosphere(1);
  bad.triangles.push_back({0, 1, 1000});
  EXPECT_THROW(detectSymmetries(bad, fastOptions()), InputError);
  DetectOptions o;
  o.gridSize = 8;
  EXPECT_THROW(o.validate(), UsageError);
  o = {};
  o.maxPlanes = 0;
  EXPECT_THROW(o.validate(), UsageError);
  o = {};
  o.coarseGridSize = 256;
  EXPECT_THROW(o.validate(), UsageError);
}

// Order: a shape exactly symmetric about one plane but for a bump (support 0.95) and symmetric
// about another up to 1.5e-4 of the diagonal everywhere (support 1, a higher score): ranked by
// score or selected by support the approximate plane would come first; ranked by strength
// the exact one does, in any pose and face order, and it is the one kept when only one is asked for.
TEST(Detect, ExactPlaneOutranksAStrongApproximateOne) {
  const IndexedMesh shape = exactAndNearShape(2.4e-3, 5);
  const Plane exact(Vec3::UnitX(), 0.0), near(Vec3::UnitY(), 0.0);
  for (std::uint64_t seed : {0u, 1u}) {
    const test::RigidMotion motion = seed == 0 ? test::RigidMotion{} : test::randomRigidMotion(seed, 1.0, 1.5);
    const IndexedMesh mesh = test::reordered(test::transformed(shape, motion), 3 + seed);
    const double diag = boundingBox(mesh.positions).diagonal();
    const DetectResult r = detectSymmetries(mesh, DetectOptions{});
    ASSERT_GE(r.planes.size(), 2u);
    const SymmetryPlane& top = r.planes[0];
    EXPECT_LT(top.plane.angleTo(motion.apply(exact)), 1e-5) << seed;  // exact at the exact bound
    EXPECT_LT(top.plane.offsetDistanceTo(motion.apply(exact)), 1e-6 * diag) << seed;
    EXPECT_GT(top.support, 0.9);
    // The approximate plane is found too: better scored, at least as supported, off by 5e-5 ...
    // 5e-4 of the diagonal.
    const SymmetryPlane& second = r.planes[1];
    EXPECT_LT(second.plane.angleTo(motion.apply(near)), 0.1 * kDegree) << seed;
    EXPECT_GT(second.score, top.score);
    EXPECT_GE(second.support, top.support);
    EXPECT_GT(second.residual, 5e-5);
    EXPECT_LT(second.residual, 5e-4);
    EXPECT_LT(second.strength, top.strength);
    DetectOptions one;
    one.maxPlanes = 1;
    const DetectResult single = detectSymmetries(mesh, one);
    ASSERT_EQ(single.planes.size(), 1u);
    EXPECT_LT(single.planes[0].plane.angleTo(motion.apply(exact)), 1e-5) << seed;
  }
}

// Pose: the top plane of an approximately symmetric shape (0.2 % normal noise) follows
// a rigid motion with scaling, its faces listed in another order, within 0.1° and 0.1 % of the
// diagonal, at grids 96, 128 and 160 (another motion at each).
TEST(Detect, TopPlaneMovesWithTheMeshAtEveryGrid) {
  const IndexedMesh mesh =
      test::withNormalNoise(test::mirrorTessellated(test::MirrorSymmetricShape(41), 4), 0.002, 8);
  const double diag = boundingBox(mesh.positions).diagonal();
  for (int grid : {96, 128, 160}) {
    DetectOptions o;
    o.gridSize = grid;
    const DetectResult r = detectSymmetries(mesh, o);
    ASSERT_FALSE(r.planes.empty());
    for (std::uint64_t seed : {static_cast<std::uint64_t>(grid)}) {  // one motion per grid
      const test::RigidMotion motion = test::randomRigidMotion(seed, 2.0, 1.5);
      const DetectResult moved = detectSymmetries(test::reordered(test::transformed(mesh, motion), seed), o);
      ASSERT_FALSE(moved.planes.empty());
      const auto [angle, offset] = moveError(moved.planes[0].plane, r.planes[0].plane, motion, diag);
      EXPECT_LT(angle, 0.1 * kDegree) << grid << " " << seed;
      EXPECT_LT(offset, 1e-3) << grid << " " << seed;
    }
  }
}

// The same on shared meshes, through the repair as the CLI does it: fandisk (partial planes across
// flat faces, the flattest basins of the sweep) and homer. The full sweep (ten meshes, five
// motions, three grids) is detect_benchmark --sections motions (docs/detect.md).
TEST(Detect, RealMeshesTopPlaneMovesWithTheMesh) {
  for (const char* name : {"fandisk.obj", "homer.obj"}) {
    SYMREMESH_REQUIRE_SHARED_MESH(path, name);
    const IndexedMesh soup = readMeshFile(path);
    const IndexedMesh mesh = repaired(soup);
    const double diag = boundingBox(mesh.positions).diagonal();
    const DetectResult r = detectSymmetries(mesh, DetectOptions{});
    ASSERT_FALSE(r.planes.empty());
    const test::RigidMotion motion = test::randomRigidMotion(17, 0.5, 1.5);
    const DetectResult moved = detectSymmetries(repaired(test::transformed(soup, motion)), DetectOptions{});
    ASSERT_FALSE(moved.planes.empty());
    const auto [angle, offset] = moveError(moved.planes[0].plane, r.planes[0].plane, motion, diag);
    EXPECT_LT(angle, 0.1 * kDegree) << name;
    EXPECT_LT(offset, 1e-3) << name;
  }
}

// The paper's Figure 3 / 10: the bunny's four partial planes (ears, body, head, legs), the
// body's left-right plane first; the others distinct, each mapping a tenth to a half of the
// surface onto itself.
TEST(Detect, BunnyHasFourPartialPlanes) {
  SYMREMESH_REQUIRE_SHARED_MESH(path, "stanford-bunny.obj");
  const IndexedMesh mesh = repaired(readMeshFile(path));
  const DetectResult r = detectSymmetries(mesh, DetectOptions{});
  ASSERT_EQ(r.planes.size(), 4u);
  EXPECT_LT(r.planes[0].plane.angleTo(Plane(Vec3::UnitZ(), 0.0)), 2.0 * kDegree);  // the body
  EXPECT_GT(r.planes[0].support, 0.4);
  for (std::size_t i = 1; i < r.planes.size(); ++i) {
    EXPECT_GT(r.planes[i].support, 0.1);
    EXPECT_LT(r.planes[i].support, r.planes[0].support);
    for (std::size_t j = 0; j < i; ++j) EXPECT_GT(r.planes[i].plane.angleTo(r.planes[j].plane), 10.0 * kDegree);
  }
}

TEST(Detect, ShapeNetSoupsGivePlanes) {
  const std::string dir = test::sharedMeshesDir() + "/shapenet";
  if (test::sharedMeshesDir().empty() || !std::filesystem::exists(dir)) GTEST_SKIP() << "no shapenet";
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  const std::size_t count = sanitized() ? 1 : 3;
  for (std::size_t i = 0; i < files.size() && i < count; ++i) {
    const IndexedMesh mesh = readMeshFile(files[i]);
    const DetectResult r = detectSymmetries(mesh, fastOptions());
    EXPECT_FALSE(r.planes.empty()) << files[i];
  }
}

}  // namespace
}  // namespace symremesh
