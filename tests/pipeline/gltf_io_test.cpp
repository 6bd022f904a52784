// glTF 2.0 reading and writing (gltf_io.cpp through mesh_io.h): round trips of positions,
// indices, colours and normals; node transforms; primitive modes and skipped primitives; broken
// files; external buffers; and files exchanged with another tool (assimp), skipped without it.
#include "base64.h"
#include "reader_checks.h"
#include "shapes.h"
#include "test_paths.h"

#include "symremesh/core/errors.h"
#include "symremesh/pipeline/mesh_io.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>

namespace fs = std::filesystem;
using namespace symremesh;
using nlohmann::json;

namespace {

using test::base64;

// A hand-built glTF document: one buffer, a view and an accessor per array.
struct Doc {
  json j = {{"asset", {{"version", "2.0"}}},
            {"accessors", json::array()},
            {"bufferViews", json::array()}};
  std::string bin;

  int floats(const std::vector<float>& values, const char* type) {
    const std::size_t offset = bin.size();
    bin.append(reinterpret_cast<const char*>(values.data()), 4 * values.size());
    return accessor(offset, 5126, type, values.size() / (std::string(type) == "VEC4" ? 4 : 3));
  }
  int indices(const std::vector<std::uint16_t>& values) {
    const std::size_t offset = bin.size();
    bin.append(reinterpret_cast<const char*>(values.data()), 2 * values.size());
    while (bin.size() % 4) bin += '\0';
    return accessor(offset, 5123, "SCALAR", values.size());
  }
  int accessor(std::size_t offset, int componentType, const char* type, std::size_t count) {
    j["bufferViews"].push_back(
        {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bin.size() - offset}});
    j["accessors"].push_back({{"bufferView", j["bufferViews"].size() - 1},
                              {"componentType", componentType},
                              {"count", count},
                              {"type", type}});
    return static_cast<int>(j["accessors"].size() - 1);
  }
  // The document with its buffer as a data: URI.
  std::string text() const {
    json d = j;
    d["buffers"] = {{{"byteLength", bin.size()},
                     {"uri", "data:application/octet-stream;base64," + base64(bin)}}};
    return d.dump();
  }
};

// A unit right triangle's mesh (positions, one primitive of `mode`), as accessors of `doc`.
json trianglePrimitive(Doc& doc, int mode = 4) {
  const int pos = doc.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
  const int idx = doc.indices({0, 1, 2});
  return {{"attributes", {{"POSITION", pos}}}, {"indices", idx}, {"mode", mode}};
}

std::string inputErrorOf(const std::string& data, const std::string& name = "mem.gltf") {
  try {
    readMesh(data, MeshFormat::kGltf, name);
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(name + ": ", 0), 0u) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    return msg;
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

// stdout of a shell command, and whether it exited 0.
std::pair<bool, std::string> run(const std::string& command) {
  std::string out;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return {false, out};
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
  return {pclose(pipe) == 0, out};
}

bool haveAssimp() {
  return run("command -v assimp").first;
}

class GltfIo : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::makeTempDir("gltf"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (fs::path(dir_) / name).string(); }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name), std::ios::binary) << text;
  }
  std::string dir_;
};

// The blob with a colour and a normal per vertex, both functions of the position.
MeshAttributes blobAttributes(const IndexedMesh& mesh) {
  MeshAttributes a;
  for (const Vec3& p : mesh.positions) {
    a.vertexColors.push_back({static_cast<std::uint8_t>(100 + 100 * std::tanh(p.x())),
                              static_cast<std::uint8_t>(100 + 100 * std::tanh(p.y())), 42});
    a.vertexNormals.push_back(p.normalized().cast<float>());
  }
  return a;
}

}  // namespace

TEST_F(GltfIo, RoundTripKeepsPositionsIndicesColoursAndNormals) {
  const IndexedMesh mesh = test::symmetricBlob(2);
  const MeshAttributes a = blobAttributes(mesh);
  for (const char* name : {"blob.gltf", "blob.glb", "BLOB.GLB"}) {
    writeMeshFile(path(name), mesh, a);
    MeshAttributes b;
    const IndexedMesh back = readMeshFile(path(name), b);
    ASSERT_EQ(back.numVertices(), mesh.numVertices()) << name;
    EXPECT_EQ(back.triangles, mesh.triangles) << name;
    for (std::size_t v = 0; v < mesh.numVertices(); ++v) {
      // Positions are written as 32-bit floats.
      EXPECT_LE((back.positions[v] - mesh.positions[v]).norm(),
                1e-6 * mesh.positions[v].norm() + 1e-12);
      EXPECT_LE((b.vertexNormals[v] - a.vertexNormals[v]).norm(), 1e-6f);
    }
    EXPECT_EQ(b.vertexColors, a.vertexColors) << name;
    EXPECT_TRUE(b.warnings.empty());
  }
  // Binary and JSON: GLB starts with its magic, .gltf holds its buffer as a data: URI.
  std::ifstream glb(path("blob.glb"), std::ios::binary);
  std::string magic(4, ' ');
  glb.read(magic.data(), 4);
  EXPECT_EQ(magic, "glTF");
  std::ifstream text(path("blob.gltf"));
  const json doc = json::parse(text);
  EXPECT_EQ(doc["asset"]["version"], "2.0");
  EXPECT_EQ(doc["buffers"][0]["uri"].get<std::string>().rfind("data:", 0), 0u);
}

// Normals of subnormal float components (a file's near-zero placeholders) still have a length
// in double: they are read as unit normals, in glTF and PLY alike.
TEST_F(GltfIo, NormalsOfSubnormalComponentsAreReadAsUnitNormals) {
  const IndexedMesh mesh = test::icosphere(1);
  MeshAttributes tiny;
  for (const Vec3& p : mesh.positions) tiny.vertexNormals.push_back((1e-40 * p.normalized()).cast<float>());
  ASSERT_GT(tiny.vertexNormals[0].cwiseAbs().maxCoeff(), 0.0f);  // its float norm() is 0
  for (const char* name : {"tiny.glb", "tiny.ply"}) {
    writeMeshFile(path(name), mesh, tiny);
    MeshAttributes b;
    readMeshFile(path(name), b);
    ASSERT_EQ(b.vertexNormals.size(), mesh.numVertices()) << name;
    for (std::size_t v = 0; v < mesh.numVertices(); ++v)
      EXPECT_LE((b.vertexNormals[v].cast<double>() - mesh.positions[v].normalized()).norm(), 1e-3) << name;
  }
}

TEST_F(GltfIo, WithoutAttributesWritesPositionsAndIndicesOnly) {
  const IndexedMesh mesh = test::icosphere(1);
  writeMeshFile(path("plain.gltf"), mesh);
  std::ifstream in(path("plain.gltf"));
  const json doc = json::parse(in);
  EXPECT_EQ(doc["meshes"][0]["primitives"][0]["attributes"].size(), 1u);
  MeshAttributes b;
  readMeshFile(path("plain.gltf"), b);
  EXPECT_TRUE(b.vertexColors.empty());
  EXPECT_TRUE(b.vertexNormals.empty());
}

TEST_F(GltfIo, NodeTransformsAreAppliedAndMirroringKeepsTheWinding) {
  Doc doc;
  const json prim = trianglePrimitive(doc);
  doc.j["meshes"] = {{{"primitives", {prim}}}};
  // Node 0: a translation matrix (column-major) with node 1 below it: rotation of 90 degrees
  // about z, scale (2, 1, 1) — T0 * R * S. Node 2, a root: the mesh mirrored in x.
  doc.j["nodes"] = {
      {{"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 10, 20, 30, 1}}, {"children", {1}}},
      {{"mesh", 0}, {"rotation", {0, 0, std::sqrt(0.5), std::sqrt(0.5)}}, {"scale", {2, 1, 1}}},
      {{"mesh", 0}, {"scale", {-1, 1, 1}}}};
  doc.j["scenes"] = {{{"nodes", {0, 2}}}};
  doc.j["scene"] = 0;
  const IndexedMesh m = readMesh(doc.text(), MeshFormat::kGltf, "t.gltf");
  ASSERT_EQ(m.numVertices(), 6u);
  ASSERT_EQ(m.numFaces(), 2u);
  // (1, 0, 0) scaled to (2, 0, 0), rotated to (0, 2, 0), translated.
  EXPECT_LE((m.positions[0] - Vec3(10, 20, 30)).norm(), 1e-12);
  EXPECT_LE((m.positions[1] - Vec3(10, 22, 30)).norm(), 1e-12);
  EXPECT_LE((m.positions[2] - Vec3(9, 20, 30)).norm(), 1e-12);
  EXPECT_LE((m.positions[4] - Vec3(-1, 0, 0)).norm(), 1e-12);
  // The mirrored copy is flipped so that its normal is the mirror image of the original's (+z).
  auto normal = [&](int f) {
    const auto& t = m.triangles[f];
    return (m.positions[t[1]] - m.positions[t[0]])
        .cross(m.positions[t[2]] - m.positions[t[0]])
        .normalized();
  };
  EXPECT_GT(normal(0).z(), 0.99);
  EXPECT_GT(normal(1).z(), 0.99);
}

TEST_F(GltfIo, ReadsEveryTrianglePrimitiveOfTheDefaultSceneAndWarnsAboutTheRest) {
  Doc doc;
  json tri = trianglePrimitive(doc);
  json strip = tri, fan = tri, points = tri, lines = tri;
  strip["mode"] = 5;
  fan["mode"] = 6;
  points["mode"] = 0;
  lines["mode"] = 1;
  json noPosition = {{"attributes", json::object()}, {"mode", 4}};
  doc.j["meshes"] = {{{"primitives", {tri, strip, fan, points, lines, noPosition}}},
                     {{"primitives", {tri}}}};
  doc.j["nodes"] = {{{"mesh", 0}}, {{"mesh", 1}, {"translation", {5, 0, 0}}}};
  // Scene 0 has the second mesh only; the default scene 1 the first.
  doc.j["scenes"] = {{{"nodes", {1}}}, {{"nodes", {0}}}};
  doc.j["scene"] = 1;
  MeshAttributes a;
  const IndexedMesh m = readMesh(doc.text(), MeshFormat::kGltf, "t.gltf", a);
  EXPECT_EQ(m.numFaces(), 3u);  // the triangle, the strip's and the fan's
  EXPECT_EQ(m.numVertices(), 9u);
  ASSERT_EQ(a.warnings.size(), 3u);
  EXPECT_NE(a.warnings[0].find("points"), std::string::npos) << a.warnings[0];
  EXPECT_NE(a.warnings[1].find("lines"), std::string::npos) << a.warnings[1];
  EXPECT_NE(a.warnings[2].find("POSITION"), std::string::npos) << a.warnings[2];
  for (const Vec3& p : m.positions) EXPECT_LT(p.x(), 2.0);  // not the translated second mesh
  EXPECT_EQ(fuzz::checkMeshReader(doc.text(), MeshFormat::kGltf), "");

  // Only unsupported primitives: an error that says why.
  doc.j["meshes"] = {{{"primitives", {points}}}};
  doc.j["scenes"] = {{{"nodes", {0}}}};
  doc.j["scene"] = 0;
  EXPECT_NE(inputErrorOf(doc.text()).find("no triangle primitive"), std::string::npos);
}

TEST_F(GltfIo, PerPrimitiveColoursMergeWithWhiteWhereMissing) {
  Doc doc;
  json plain = trianglePrimitive(doc);
  json colored = plain;
  colored["attributes"]["COLOR_0"] = doc.floats({1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1}, "VEC4");
  doc.j["meshes"] = {{{"primitives", {plain, colored}}}};
  doc.j["nodes"] = {{{"mesh", 0}}};
  doc.j["scenes"] = {{{"nodes", {0}}}};
  MeshAttributes a;
  readMesh(doc.text(), MeshFormat::kGltf, "t.gltf", a);
  ASSERT_EQ(a.vertexColors.size(), 6u);
  EXPECT_EQ(a.vertexColors[0], (std::array<std::uint8_t, 3>{255, 255, 255}));
  EXPECT_EQ(a.vertexColors[3], (std::array<std::uint8_t, 3>{255, 0, 0}));
  EXPECT_EQ(a.vertexColors[5], (std::array<std::uint8_t, 3>{0, 0, 255}));
}

TEST_F(GltfIo, BrokenFilesAreOneLineInputErrors) {
  const IndexedMesh mesh = test::icosphere(1);
  writeMeshFile(path("ok.glb"), mesh);
  std::ifstream in(path("ok.glb"), std::ios::binary);
  const std::string glb((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(inputErrorOf(glb.substr(0, glb.size() / 2), "cut.glb").find("GLB"), std::string::npos);
  EXPECT_NE(inputErrorOf("{\"asset\": {\"version\": \"2.0\"", "cut.gltf").find("glTF"),
            std::string::npos);
  inputErrorOf("not json at all\n\x01\x02");
  inputErrorOf("{}");  // no asset version

  Doc doc;
  const json prim = trianglePrimitive(doc);
  doc.j["meshes"] = {{{"primitives", {prim}}}};
  doc.j["nodes"] = {{{"mesh", 0}}};
  doc.j["scenes"] = {{{"nodes", {0}}}};
  EXPECT_EQ(readMesh(doc.text(), MeshFormat::kGltf, "t.gltf").numFaces(), 1u);
  auto broken = [&](const std::function<void(json&)>& change) {
    Doc d = doc;
    change(d.j);
    return inputErrorOf(d.text());
  };
  // count x stride beyond the view; the view beyond the buffer; a stride below the element.
  EXPECT_NE(
      broken([](json& j) { j["accessors"][0]["count"] = 4000000000u; }).find("holds at most 3"),
      std::string::npos);
  EXPECT_NE(broken([](json& j) { j["accessors"][0]["byteOffset"] = 4; }).find("holds at most 2"),
            std::string::npos);
  EXPECT_NE(broken([](json& j) {
              j["bufferViews"][0]["byteLength"] = 1000;
            }).find("runs past its buffer"),
            std::string::npos);
  EXPECT_NE(broken([](json& j) {
              j["bufferViews"][0]["byteOffset"] = 1u << 31;
            }).find("runs past its buffer"),
            std::string::npos);
  broken([](json& j) { j["bufferViews"][0]["byteStride"] = 8; });
  // Indices out of range, of a signed or float type; references to nothing; a node cycle.
  {
    Doc d = doc;
    d.bin[36] = 9;  // the first index
    EXPECT_NE(inputErrorOf(d.text()).find("out of range"), std::string::npos);
  }
  broken([](json& j) { j["accessors"][1]["componentType"] = 5126; });
  broken([](json& j) { j["meshes"][0]["primitives"][0]["indices"] = 7; });
  broken([](json& j) { j["accessors"][0]["bufferView"] = 9; });
  broken([](json& j) { j["nodes"][0]["mesh"] = 3; });
  broken([](json& j) { j["scene"] = 2; });
  EXPECT_NE(broken([](json& j) { j["nodes"][0]["children"] = {0}; }).find("reached twice"),
            std::string::npos);
  broken([](json& j) { j["scenes"][0]["nodes"] = {5}; });
  // An external buffer without a folder to resolve it in (a buffer in memory).
  {
    json d = doc.j;
    d["buffers"] = {{{"byteLength", doc.bin.size()}, {"uri", "mesh.bin"}}};
    inputErrorOf(d.dump());
  }
}

TEST_F(GltfIo, ExternalBuffersComeFromTheFilesFolderOnly) {
  Doc doc;
  const json prim = trianglePrimitive(doc);
  doc.j["meshes"] = {{{"primitives", {prim}}}};
  doc.j["nodes"] = {{{"mesh", 0}}};
  doc.j["scenes"] = {{{"nodes", {0}}}};
  fs::create_directories(path("sub/inner"));
  write("sub/mesh.bin", doc.bin);
  write("outside.bin", doc.bin);
  auto withUri = [&](const std::string& uri) {
    json d = doc.j;
    d["buffers"] = {{{"byteLength", doc.bin.size()}, {"uri", uri}}};
    return d.dump();
  };
  write("sub/a.gltf", withUri("mesh.bin"));
  EXPECT_EQ(readMeshFile(path("sub/a.gltf")).numFaces(), 1u);
  write("sub/inner/b.gltf", withUri("../mesh.bin"));
  write("sub/c.gltf", withUri("../outside.bin"));
  write("sub/d.gltf", withUri(path("outside.bin")));
  write("sub/e.gltf", withUri("http://example.invalid/mesh.bin"));
  write("sub/f.gltf", withUri("missing.bin"));
  for (const char* name :
       {"sub/inner/b.gltf", "sub/c.gltf", "sub/d.gltf", "sub/e.gltf", "sub/f.gltf"}) {
    try {
      readMeshFile(path(name));
      ADD_FAILURE() << name << " was read";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(path(name) + ": ", 0), 0u) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
  }
}

TEST_F(GltfIo, InstancesAreBoundedByTheFileSize) {
  // 3,000 nodes instancing a 1,000-triangle mesh: 36 MB of triangles from a file of 200 KB.
  Doc doc;
  std::vector<float> pos;
  std::vector<std::uint16_t> idx;
  for (int i = 0; i < 1000; ++i) {
    for (float v : {float(i), 0.0f, 0.0f, float(i), 1.0f, 0.0f, float(i), 0.0f, 1.0f})
      pos.push_back(v);
    for (int k = 0; k < 3; ++k) idx.push_back(static_cast<std::uint16_t>(3 * i + k));
  }
  const int p = doc.floats(pos, "VEC3");
  const int x = doc.indices(idx);
  doc.j["meshes"] = {{{"primitives", {{{"attributes", {{"POSITION", p}}}, {"indices", x}}}}}};
  json nodes = json::array(), roots = json::array();
  for (int n = 0; n < 3000; ++n) {
    nodes.push_back({{"mesh", 0}, {"translation", {0, 0, n}}});
    roots.push_back(n);
  }
  doc.j["nodes"] = nodes;
  doc.j["scenes"] = {{{"nodes", roots}}};
  EXPECT_NE(inputErrorOf(doc.text()).find("bytes per byte"), std::string::npos);
  EXPECT_EQ(fuzz::checkMeshReader(doc.text(), MeshFormat::kGltf), "");
}

// Files written by another tool: assimp's glTF exporter, read back; our GLB read by assimp.
TEST_F(GltfIo, ReadsAssimpsGlbAndAssimpReadsOurs) {
  if (!haveAssimp()) GTEST_SKIP() << "assimp (Debian assimp-utils) not installed";
  const IndexedMesh mesh = test::icosphere(2);
  writeMeshFile(path("sphere.obj"), mesh);
  const auto [exported, log] =
      run("assimp export " + path("sphere.obj") + " " + path("assimp.glb"));
  ASSERT_TRUE(exported) << log;
  const IndexedMesh back = readMeshFile(path("assimp.glb"));
  EXPECT_EQ(back.numFaces(), mesh.numFaces());
  const BoundingBox a = boundingBox(mesh.positions), b = boundingBox(back.positions);
  EXPECT_LE((a.min - b.min).norm(), 1e-6);
  EXPECT_LE((a.max - b.max).norm(), 1e-6);

  MeshAttributes attributes = blobAttributes(mesh);
  writeMeshFile(path("ours.glb"), mesh, attributes);
  const auto [read, info] = run("assimp info " + path("ours.glb") + " -r");
  ASSERT_TRUE(read) << info;
  std::smatch vertices, faces;
  ASSERT_TRUE(std::regex_search(info, vertices, std::regex("Vertices:\\s+(\\d+)"))) << info;
  ASSERT_TRUE(std::regex_search(info, faces, std::regex("Faces:\\s+(\\d+)"))) << info;
  EXPECT_EQ(std::stoul(vertices[1]), mesh.numVertices());
  EXPECT_EQ(std::stoul(faces[1]), mesh.numFaces());
  EXPECT_NE(info.find("triangles"), std::string::npos) << info;
}
