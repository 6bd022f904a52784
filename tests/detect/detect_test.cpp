#include "symremesh/detect/detect.h"

#include "symremesh/core/errors.h"
#include "symremesh/core/parallel.h"
#include "symremesh/pipeline/mesh_io.h"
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
    if (i > 0) {
      EXPECT_GE(r.planes[i - 1].score, p.score);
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

TEST(Detect, RealMeshTopPlaneMovesWithARigidMotion) {
  SYMREMESH_REQUIRE_SHARED_MESH(path, "bunny-small.off");
  const IndexedMesh mesh = readMeshFile(path);
  const test::RigidMotion motion = test::randomRigidMotion(17, 0.3, 1.7);
  const DetectOptions o = fastOptions();
  const DetectResult r = detectSymmetries(mesh, o);
  const DetectResult moved = detectSymmetries(test::transformed(mesh, motion), o);
  ASSERT_FALSE(r.planes.empty());
  ASSERT_FALSE(moved.planes.empty());
  const Plane image = motion.apply(r.planes[0].plane);
  double best = 1e9;
  for (std::size_t i = 0; i < moved.planes.size() && i < 2; ++i) {
    best = std::min(best, moved.planes[i].plane.angleTo(image));
  }
  EXPECT_LT(best, 0.5 * kDegree);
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
