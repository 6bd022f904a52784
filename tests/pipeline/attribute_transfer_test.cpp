// Vertex colours and normals from the input to the output: a known function of position comes out
// within 1 % of itself (transfer alone and through the whole pipeline), normals stay normals,
// mirror partners' normals are exact reflections, attributes follow the repair's weld.
#include "shapes.h"
#include "test_paths.h"

#include "symremesh/pipeline/attribute_transfer.h"
#include "symremesh/pipeline/mesh_io.h"
#include "symremesh/pipeline/repair.h"
#include "symremesh/pipeline/run.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>

namespace fs = std::filesystem;
using namespace symremesh;

namespace {

// A colour that is a smooth known function of position: each channel linear in one coordinate of
// the bounding box, from 10 % to 90 % of the range.
struct KnownColour {
  BoundingBox box;
  Vec3 operator()(const Vec3& p) const {
    Vec3 c;
    for (int k = 0; k < 3; ++k)
      c[k] = 255.0 * (0.1 + 0.8 * (p[k] - box.min[k]) / (box.max[k] - box.min[k]));
    return c;
  }
};

MeshAttributes coloured(const IndexedMesh& mesh, const KnownColour& f) {
  MeshAttributes a;
  for (const Vec3& p : mesh.positions) {
    const Vec3 c = f(p);
    a.vertexColors.push_back({static_cast<std::uint8_t>(c[0] + 0.5),
                              static_cast<std::uint8_t>(c[1] + 0.5),
                              static_cast<std::uint8_t>(c[2] + 0.5)});
  }
  return a;
}

// The largest and the mean channel error at the vertices, as a fraction of 255.
std::pair<double, double> colourError(const IndexedMesh& mesh, const MeshAttributes& a,
                                      const KnownColour& f) {
  double worst = 0.0, sum = 0.0;
  for (std::size_t v = 0; v < mesh.numVertices(); ++v) {
    const Vec3 want = f(mesh.positions[v]);
    for (int k = 0; k < 3; ++k) {
      const double e = std::abs(a.vertexColors[v][k] - want[k]) / 255.0;
      worst = std::max(worst, e);
      sum += e;
    }
  }
  return {worst, sum / (3.0 * mesh.numVertices())};
}

}  // namespace

TEST(AttributeTransfer, KnownColourFunctionWithinOnePercent) {
  const IndexedMesh fine = test::symmetricBlob(4);
  const IndexedMesh coarse = test::symmetricBlob(2);
  const KnownColour f{boundingBox(fine.positions)};
  const AttributeTransferResult r = transferAttributes(fine, coloured(fine, f), coarse, {});
  ASSERT_EQ(r.attributes.vertexColors.size(), coarse.numVertices());
  EXPECT_TRUE(r.attributes.vertexNormals.empty());
  const auto [worst, mean] = colourError(coarse, r.attributes, f);
  std::cout << "transfer alone: colour error max " << 100 * worst << " %, mean " << 100 * mean
            << " %\n";
  EXPECT_LE(worst, 0.01);
}

TEST(AttributeTransfer, NormalsAreInterpolatedUnitNormals) {
  const IndexedMesh fine = test::icosphere(4);
  const IndexedMesh coarse = test::icosphere(2);
  MeshAttributes a;
  for (const Vec3& p : fine.positions) a.vertexNormals.push_back(p.normalized().cast<float>());
  const AttributeTransferResult r = transferAttributes(fine, a, coarse, {});
  ASSERT_EQ(r.attributes.vertexNormals.size(), coarse.numVertices());
  for (std::size_t v = 0; v < coarse.numVertices(); ++v) {
    EXPECT_NEAR(r.attributes.vertexNormals[v].norm(), 1.0f, 1e-5f);
    EXPECT_GT(r.attributes.vertexNormals[v].cast<double>().dot(coarse.positions[v].normalized()),
              0.999);
  }
}

TEST(AttributeTransfer, MirrorPartnersGetReflectedNormals) {
  // The output is exactly symmetric about x = 0; the input's normals are tilted asymmetrically.
  const IndexedMesh input = test::icosphere(3);
  const IndexedMesh output = test::symmetricBlob(2);
  MeshAttributes a;
  for (const Vec3& p : input.positions)
    a.vertexNormals.push_back((p.normalized() + Vec3(0.2, 0.1, 0.0)).normalized().cast<float>());
  const Plane plane(Vec3(1, 0, 0), 0.0);
  const AttributeTransferResult r = transferAttributes(input, a, output, {plane});
  EXPECT_EQ(r.mirroredNormals, static_cast<long>(output.numVertices()));
  int pairs = 0;
  for (std::size_t v = 0; v < output.numVertices(); ++v) {
    const Vec3 image = plane.reflectPoint(output.positions[v]);
    for (std::size_t u = 0; u < output.numVertices(); ++u) {
      if ((output.positions[u] - image).norm() > 1e-12) continue;
      const Vec3 reflected = plane.reflectVector(r.attributes.vertexNormals[v].cast<double>());
      EXPECT_LE((reflected - r.attributes.vertexNormals[u].cast<double>()).norm(), 1e-6)
          << v << " " << u;
      ++pairs;
    }
  }
  EXPECT_EQ(pairs, static_cast<int>(output.numVertices()));
  // Without the plane they are not mirrored.
  EXPECT_EQ(transferAttributes(input, a, output, {}).mirroredNormals, 0);
}

TEST(AttributeTransfer, AttributesFollowTheWeld) {
  // Every triangle of an icosphere with its own three vertices (a soup, as STL or glTF give);
  // copies of one corner carry different colours, and the weld averages them.
  const IndexedMesh sphere = test::icosphere(1);
  IndexedMesh soup;
  MeshAttributes a;
  for (const auto& t : sphere.triangles) {
    std::array<int, 3> s{};
    for (int k = 0; k < 3; ++k) {
      s[k] = static_cast<int>(soup.positions.size());
      soup.positions.push_back(sphere.positions[t[k]]);
      a.vertexColors.push_back({static_cast<std::uint8_t>(k == 0 ? 90 : 120), 7, 200});
      a.vertexNormals.push_back(sphere.positions[t[k]].normalized().cast<float>());
    }
    soup.triangles.push_back(s);
  }
  const RepairResult repaired = repairMesh(soup);
  const MeshAttributes b = repairedAttributes(a, repaired);
  const IndexedMesh mesh = toIndexedMesh(repaired.mesh);
  ASSERT_EQ(b.vertexColors.size(), mesh.numVertices());
  ASSERT_EQ(mesh.numVertices(), sphere.numVertices());
  // Each vertex: the mean red of the soup's copies at its position.
  for (std::size_t v = 0; v < mesh.numVertices(); ++v) {
    double red = 0.0;
    int copies = 0;
    for (std::size_t i = 0; i < soup.numVertices(); ++i) {
      if (soup.positions[i] != mesh.positions[v]) continue;
      red += a.vertexColors[i][0];
      ++copies;
    }
    ASSERT_GE(copies, 5);
    EXPECT_NEAR(b.vertexColors[v][0], red / copies, 0.5 + 1e-9);
    EXPECT_EQ(b.vertexColors[v][1], 7);
    EXPECT_GT(b.vertexNormals[v].cast<double>().dot(mesh.positions[v].normalized()), 0.9999);
  }
}

// The error at an output vertex is mostly its distance from the input surface along the colour's
// gradient (the colour is a function of 3-D position, the transfer reads it on the surface): at a
// budget of 1,000 faces it stays within 1 % (at 400 faces it does not).
TEST(AttributeTransfer, ThroughThePipelineAColourFunctionComesOutWithinOnePercent) {
  const std::string dir = test::makeTempDir("attributes");
  const IndexedMesh input = test::symmetricBlob(4);  // 5,120 faces, to 1,000
  const KnownColour f{boundingBox(input.positions)};
  MeshAttributes a = coloured(input, f);
  for (const Vec3& p : input.positions) a.vertexNormals.push_back(p.normalized().cast<float>());
  for (const char* ext : {".ply", ".glb", ".obj"}) {
    RunOptions o;
    o.input = (fs::path(dir) / (std::string("in") + ext)).string();
    o.output = (fs::path(dir) / (std::string("out") + ext)).string();
    writeMeshFile(o.input, input, a);
    o.target = TargetKind::kFaces;
    o.targetFaces = 1000;
    o.evaluate = false;
    o.detect.gridSize = 64;
    o.detect.coarseGridSize = 32;
    const RunResult run = runPipeline(o);
    MeshAttributes b;
    const IndexedMesh output = readMeshFile(o.output, b);
    ASSERT_EQ(b.vertexColors.size(), output.numVertices()) << ext;
    ASSERT_EQ(b.vertexNormals.size(), output.numVertices()) << ext;
    const auto [worst, mean] = colourError(output, b, f);
    std::cout << ext << ": " << output.numFaces() << " faces, colour error max " << 100 * worst
              << " %, mean " << 100 * mean << " %, mirrored normals "
              << run.report["attributes"]["mirrored_normals"] << "\n";
    EXPECT_LE(worst, 0.01) << ext;
    EXPECT_TRUE(run.report["attributes"]["colors"].get<bool>());

    // --no-attributes: none written.
    o.attributes = false;
    o.overwrite = true;
    runPipeline(o);
    MeshAttributes c;
    readMeshFile(o.output, c);
    EXPECT_TRUE(c.vertexColors.empty()) << ext;
    EXPECT_TRUE(c.vertexNormals.empty()) << ext;
  }
  fs::remove_all(dir);
}
