// Read/write round trips for every format, and every kind of bad input.
#include "reader_checks.h"
#include "shapes.h"
#include "test_paths.h"

#include "symremesh/core/errors.h"
#include "symremesh/pipeline/mesh_io.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace fs = std::filesystem;
using namespace symremesh;

namespace {

void writeText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The message of the InputError that parsing `data` in memory throws ("" and a failure if none).
std::string inputErrorOf(const std::string& data, MeshFormat format) {
  try {
    readMesh(data, format, "mem");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

template <typename T>
void appendBytes(std::string& out, T value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof(T));
}

void expectSameMesh(const IndexedMesh& a, const IndexedMesh& b, double tol) {
  ASSERT_EQ(a.numVertices(), b.numVertices());
  ASSERT_EQ(a.numFaces(), b.numFaces());
  for (std::size_t v = 0; v < a.numVertices(); ++v) EXPECT_LE((a.positions[v] - b.positions[v]).norm(), tol);
  for (std::size_t f = 0; f < a.numFaces(); ++f) EXPECT_EQ(a.triangles[f], b.triangles[f]);
}

std::string expectInputError(const std::string& path) {
  try {
    readMeshFile(path);
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;  // names the file
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;  // one line
    return msg;
  }
  ADD_FAILURE() << "no InputError for " << path;
  return "";
}

class MeshIo : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::makeTempDir("io"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (fs::path(dir_) / name).string(); }
  std::string dir_;
};

}  // namespace

TEST_F(MeshIo, RoundTripEveryWritableFormat) {
  const IndexedMesh mesh = test::symmetricBlob(2);
  for (const char* ext : {".obj", ".ply", ".off"}) {
    const std::string p = path(std::string("blob") + ext);
    writeMeshFile(p, mesh);
    expectSameMesh(mesh, readMeshFile(p), 0.0);  // shortest round-trip text and doubles: exact
  }
}

TEST_F(MeshIo, ReadsAsciiPlyWithExtraPropertiesAndPolygons) {
  writeText(path("a.ply"),
            "ply\nformat ascii 1.0\ncomment x\nelement vertex 5\nproperty float x\nproperty float y\n"
            "property float z\nproperty uchar red\nelement face 2\nproperty list uchar int vertex_indices\n"
            "property int flags\nend_header\n0 0 0 1\n1 0 0 2\n1 1 0 3\n0 1 0 4\n0.5 0.5 1 5\n"
            "4 0 1 2 3 7\n3 0 1 4 8\n");
  const IndexedMesh m = readMeshFile(path("a.ply"));
  EXPECT_EQ(m.numVertices(), 5u);
  EXPECT_EQ(m.numFaces(), 3u);  // the quad fanned into two triangles
  EXPECT_EQ(m.triangles[2], (std::array<int, 3>{0, 1, 4}));
}

TEST_F(MeshIo, ReadsBigEndianPlyTristrips) {
  // Stanford-style: big-endian floats and a tristrips element with -1 restarts.
  std::string data =
      "ply\nformat binary_big_endian 1.0\nelement vertex 5\nproperty float x\nproperty float y\n"
      "property float z\nelement tristrips 1\nproperty list int int vertex_indices\nend_header\n";
  auto putBe = [&data](const void* p, int n) {
    const char* c = static_cast<const char*>(p);
    for (int k = n - 1; k >= 0; --k) data.push_back(c[k]);
  };
  const float xyz[5][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 0}};
  for (const auto& v : xyz)
    for (float c : v) putBe(&c, 4);
  const std::int32_t strip[] = {6, 0, 1, 2, 3, -1, 3};  // count then 0 1 2 3 | 3 (a lone index)
  for (std::int32_t s : strip) putBe(&s, 4);
  writeText(path("s.ply"), data);
  const IndexedMesh m = readMeshFile(path("s.ply"));
  ASSERT_EQ(m.numFaces(), 2u);
  EXPECT_EQ(m.triangles[0], (std::array<int, 3>{0, 1, 2}));
  EXPECT_EQ(m.triangles[1], (std::array<int, 3>{2, 1, 3}));  // odd strip triangle flipped
  EXPECT_FLOAT_EQ(static_cast<float>(m.positions[4].x()), 2.0f);
}

TEST_F(MeshIo, ReadsObjVariants) {
  writeText(path("q.obj"),
            "# comment\nmtllib x.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\n"
            "usemtl m\nf 1/1/1 2/1/1 3/1/1 4/1/1\nf -4 -3 -1\n");
  const IndexedMesh m = readMeshFile(path("q.obj"));
  EXPECT_EQ(m.numVertices(), 4u);
  ASSERT_EQ(m.numFaces(), 3u);
  EXPECT_EQ(m.triangles[2], (std::array<int, 3>{0, 1, 3}));
}

TEST_F(MeshIo, ReadsAsciiAndBinaryStl) {
  writeText(path("a.stl"),
            "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
            "endloop\nendfacet\nendsolid t\n");
  EXPECT_EQ(readMeshFile(path("a.stl")).numFaces(), 1u);
  std::string bin(80, ' ');
  const std::uint32_t n = 2;
  bin.append(reinterpret_cast<const char*>(&n), 4);
  for (int t = 0; t < 2; ++t) {
    const float rec[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, float(t)};
    bin.append(reinterpret_cast<const char*>(rec), 48);
    bin.append(2, '\0');
  }
  writeText(path("b.stl"), bin);
  const IndexedMesh m = readMeshFile(path("b.stl"));
  EXPECT_EQ(m.numFaces(), 2u);
  EXPECT_EQ(m.numVertices(), 6u);  // a soup: repair welds it
}

TEST_F(MeshIo, ReadsOffWithComments) {
  writeText(path("c.off"), "OFF\n# c\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n3 0 2 3 255 0 0\n");
  EXPECT_EQ(readMeshFile(path("c.off")).numFaces(), 3u);
}

TEST_F(MeshIo, BadInputsGiveOneLineErrorsNamingTheFile) {
  expectInputError(path("missing.obj"));
  fs::create_directories(path("folder.obj"));
  expectInputError(path("folder.obj"));
  writeText(path("empty.ply"), "");
  EXPECT_NE(expectInputError(path("empty.ply")).find("empty"), std::string::npos);
  std::string garbage;
  for (int i = 0; i < 5000; ++i) garbage.push_back(static_cast<char>((i * 7919) % 256));
  for (const char* ext : {".obj", ".ply", ".off", ".stl"}) {
    writeText(path(std::string("garbage") + ext), garbage);
    expectInputError(path(std::string("garbage") + ext));
  }
  // Truncated binary PLY.
  const IndexedMesh blob = test::icosphere(1);
  writeMeshFile(path("full.ply"), blob);
  std::ifstream in(path("full.ply"), std::ios::binary);
  std::string full((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  writeText(path("trunc.ply"), full.substr(0, full.size() - 37));
  // Short of whole records: the header's count is checked against the bytes first.
  EXPECT_NE(expectInputError(path("trunc.ply")).find("header declares 80 faces but the file holds at most 77"),
            std::string::npos);
  writeText(path("trunc-list.ply"),
            "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
            "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
            "0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2\n");
  EXPECT_NE(expectInputError(path("trunc-list.ply")).find("truncated"), std::string::npos);
  // NaN / infinite coordinates.
  writeText(path("nan.obj"), "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_NE(expectInputError(path("nan.obj")).find("NaN"), std::string::npos);
  writeText(path("inf.off"), "OFF\n3 1 0\n0 0 0\n1e999 0 0\n0 1 0\n3 0 1 2\n");
  expectInputError(path("inf.off"));
  // Face index out of range.
  writeText(path("range.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n");
  EXPECT_NE(expectInputError(path("range.obj")).find("out of range"), std::string::npos);
  writeText(path("range.off"), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n");
  expectInputError(path("range.off"));
  // A point cloud.
  writeText(path("cloud.ply"),
            "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
            "property float z\nend_header\n0 0 0\n1 1 1\n");
  EXPECT_NE(expectInputError(path("cloud.ply")).find("point cloud"), std::string::npos);
  // Unknown extension.
  writeText(path("mesh.xyz"), "0 0 0\n");
  expectInputError(path("mesh.xyz"));
}

TEST_F(MeshIo, WritesPlyAttributes) {
  const IndexedMesh mesh = test::icosphere(1);
  MeshAttributes a;
  a.faceIdName = "proxy";
  for (std::size_t f = 0; f < mesh.numFaces(); ++f) {
    a.faceIds.push_back(static_cast<int>(f % 5));
    a.faceColors.push_back({10, 20, 30});
  }
  a.vertexValueName = "deviation";
  a.vertexValues.assign(mesh.numVertices(), 0.5f);
  writeMeshFile(path("attr.ply"), mesh, a);
  expectSameMesh(mesh, readMeshFile(path("attr.ply")), 0.0);  // extra properties skipped
  MeshAttributes back;
  back.faceIdName = "proxy";
  expectSameMesh(mesh, readMeshFile(path("attr.ply"), back), 0.0);
  EXPECT_EQ(back.faceIds, a.faceIds);
  EXPECT_EQ(back.faceColors, a.faceColors);
}

TEST_F(MeshIo, ReadsSharedMeshes) {
  SYMREMESH_REQUIRE_SHARED_MESH(bunny, "stanford-bunny.obj");
  EXPECT_EQ(readMeshFile(bunny).numFaces(), 69451u);
  SYMREMESH_REQUIRE_SHARED_MESH(igea, "igea.ply");
  EXPECT_EQ(readMeshFile(igea).numFaces(), 268686u);
  SYMREMESH_REQUIRE_SHARED_MESH(small, "bunny-small.off");
  EXPECT_EQ(readMeshFile(small).numFaces(), 6966u);
}

TEST_F(MeshIo, ReadsFromMemoryAsFromAFile) {
  const IndexedMesh mesh = test::torus(12, 6);
  for (const char* ext : {".obj", ".ply", ".off"}) {
    const std::string p = path(std::string("t") + ext);
    writeMeshFile(p, mesh);
    expectSameMesh(readMeshFile(p), readMesh(readBytes(p), meshFormatFromPath(p), p), 0.0);
  }
  EXPECT_NE(inputErrorOf("", MeshFormat::kObj).find("mem: empty file"), std::string::npos);
}

// A 250-byte PLY declaring four billion vertices and faces, a 30-byte OFF declaring three billion
// vertices: refused before anything is allocated, not by running out of memory.
TEST_F(MeshIo, HeaderCountsAreCheckedAgainstTheFileBeforeAnyAllocation) {
  std::string ply =
      "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty float x\n"
      "property float y\nproperty float z\nelement face 4000000000\n"
      "property list uchar int vertex_indices\nend_header\n";
  const std::size_t header = ply.size();
  ply.resize(250, '\0');
  writeText(path("huge.ply"), ply);
  EXPECT_EQ(expectInputError(path("huge.ply")),
            path("huge.ply") + ": header declares 4000000000 vertices but the file holds at most " +
                std::to_string((250 - header) / 12));
  writeText(path("huge.off"), "OFF\n3000000000 1 0\n0 0 0\n1 0\n");
  EXPECT_EQ(
      expectInputError(path("huge.off")),
      path("huge.off") + ": header declares 3000000000 vertices but the file holds at most 2");

  // Binary PLY: exactly what the bytes hold. 5 vertices of 12 bytes and one triangle (13 bytes)
  // need 73 bytes; 72 hold the vertices and no face.
  const std::string head =
      "ply\nformat binary_little_endian 1.0\nelement vertex 5\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  std::string body;
  for (int k = 0; k < 15; ++k) appendBytes(body, static_cast<float>(k % 4));
  appendBytes(body, std::uint8_t{3});
  for (std::int32_t v : {0, 1, 2}) appendBytes(body, v);
  EXPECT_EQ(readMesh(head + body, MeshFormat::kPly, "mem").numFaces(), 1u);
  EXPECT_EQ(inputErrorOf(head + body.substr(0, 72), MeshFormat::kPly),
            "mem: header declares 1 faces but the file holds at most 0");
  EXPECT_EQ(inputErrorOf(head + body.substr(0, 59), MeshFormat::kPly),
            "mem: header declares 5 vertices but the file holds at most 4");
  // A list length beyond the bytes left, and one that is not a count at all.
  std::string longList = head + body.substr(0, 60);
  appendBytes(longList, std::uint8_t{200});
  longList.append(12, '\0');
  EXPECT_NE(inputErrorOf(longList, MeshFormat::kPly).find("a list of 200 entries"),
            std::string::npos);
  const std::string floatCount =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list float int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\nnan 0 1 2\n";
  EXPECT_NE(inputErrorOf(floatCount, MeshFormat::kPly).find("bad PLY list length nan"),
            std::string::npos);
  // ASCII PLY: at least a character and a separator per number.
  EXPECT_EQ(
      inputErrorOf("ply\nformat ascii 1.0\nelement vertex 100\nproperty float x\nproperty float y\n"
                   "property float z\nend_header\n0 0 0\n1 0 0\n",
                   MeshFormat::kPly),
      "mem: header declares 100 vertices but the file holds at most 2");
  // An element of no properties declared four billion times costs nothing.
  EXPECT_EQ(
      readMesh("ply\nformat ascii 1.0\nelement nothing 4000000000\nelement vertex 3\n"
               "property float x\nproperty float y\nproperty float z\nelement face 1\n"
               "property list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
               MeshFormat::kPly, "mem")
          .numFaces(),
      1u);

  // OFF: the faces after the vertices, and a polygon longer than the rest of the file.
  EXPECT_EQ(inputErrorOf("OFF\n3 1000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", MeshFormat::kOff),
            "mem: header declares 1000 faces but the file holds at most 1");
  EXPECT_NE(inputErrorOf("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4000000000 0 1 2\n", MeshFormat::kOff)
                .find("runs past the end of the file"),
            std::string::npos);

  // Binary STL: 50 bytes per triangle after the 84-byte header, exactly.
  std::string stl(80, ' ');
  appendBytes(stl, std::uint32_t{1000000000});
  stl.append(3 * 50 + 7, '\0');
  EXPECT_EQ(inputErrorOf(stl, MeshFormat::kStl),
            "mem: header declares 1000000000 triangles but the file holds at most 3");
  // ... also when the 80-byte header starts with "solid", as some exporters write it.
  stl.replace(0, 5, "solid");
  EXPECT_EQ(inputErrorOf(stl, MeshFormat::kStl),
            "mem: header declares 1000000000 triangles but the file holds at most 3");
}

// Values that do not fit the integer they become are errors, not undefined behaviour.
TEST_F(MeshIo, OutOfRangeValuesAreInputErrors) {
  const std::string head =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float "
      "z\n"
      "element face 1\nproperty list uchar int vertex_indices\nproperty float proxy\n"
      "property float red\nproperty float green\nproperty float blue\nend_header\n0 0 0\n1 0 0\n0 "
      "1 0\n";
  EXPECT_EQ(inputErrorOf(head + "3 0 1 1e300 0 0 0 0\n", MeshFormat::kPly),
            "mem: face index 1e+300 out of range (3 vertices)");
  MeshAttributes attributes;
  attributes.faceIdName = "proxy";
  EXPECT_THROW(readMesh(head + "3 0 1 2 1e300 0 0 0\n", MeshFormat::kPly, "mem", attributes),
               InputError);
  // Colours saturate.
  const IndexedMesh m =
      readMesh(head + "3 0 1 2 7 -5 1e300 nan\n", MeshFormat::kPly, "mem", attributes);
  ASSERT_EQ(attributes.faceColors.size(), 1u);
  EXPECT_EQ(attributes.faceColors[0], (std::array<std::uint8_t, 3>{0, 255, 0}));
  EXPECT_EQ(attributes.faceIds, std::vector<int>{7});
  EXPECT_EQ(m.numFaces(), 1u);
}

// Every input a fuzz target ever broke a promise on (tests/fuzz/regressions/FORMAT/,
// docs/fuzzing.md) keeps it: a valid mesh or a one-line InputError, within 1 s.
TEST_F(MeshIo, FuzzRegressionInputsKeepTheReadersPromises) {
  const std::pair<const char*, MeshFormat> formats[] = {{"obj", MeshFormat::kObj},
                                                        {"ply", MeshFormat::kPly},
                                                        {"off", MeshFormat::kOff},
                                                        {"stl", MeshFormat::kStl},
                                                        {"gltf", MeshFormat::kGltf}};
  std::size_t inputs = 0;
  for (const auto& [folder, format] : formats) {
    const fs::path dir = fs::path(SYMREMESH_FUZZ_REGRESSIONS) / folder;
    if (!fs::is_directory(dir)) continue;
    for (const auto& entry : fs::directory_iterator(dir)) {
      const std::string data = readBytes(entry.path().string());
      const auto start = std::chrono::steady_clock::now();
      EXPECT_EQ(fuzz::checkMeshReader(data, format), "") << entry.path();
      EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
                1.0)
          << entry.path();
      ++inputs;
    }
  }
  EXPECT_GT(inputs, 0u);
}

// Finite coordinates too large to compute areas with (1e300) are refused by every
// reader, so that evaluate and render refuse them too.
TEST_F(MeshIo, CoordinatesBeyondTheLimitAreInputErrors) {
  EXPECT_EQ(inputErrorOf("v 0 0 0\nv 1e300 0 0\nv 0 1 0\nf 1 2 3\n", MeshFormat::kObj),
            "mem: vertex 1 has a coordinate of 1e+300, beyond the 1e+60 symremesh computes with "
            "(scale the mesh down)");
  EXPECT_EQ(
      readMesh("v 0 0 0\nv -9e59 0 0\nv 0 1 0\nf 1 2 3\n", MeshFormat::kObj, "mem").numFaces(), 1u);
}

// Text of the file quoted in a message is printable: a file cannot put control sequences on the
// user's terminal.
TEST_F(MeshIo, QuotedFileTextIsPrintable) {
  const std::string comment = "# " + std::string(200, 'c') + "\n";  // under 1 % control characters
  EXPECT_EQ(inputErrorOf(comment + "v 0 0 \x1b[2Jx\nf 1 2 3\n", MeshFormat::kObj),
            "mem: line 2: expected a number, found '?[2Jx'");
  EXPECT_EQ(inputErrorOf("ply\nformat \x1b]0;owned\x07 1.0\nend_header\n", MeshFormat::kPly),
            "mem: unknown PLY format '?]0;owned?'");
}

// Vertex colours and normals: PLY and OBJ round trips, the read variants (PLY float colours and
// alpha, OBJ `v x y z r g b` and `f v//vn`), and partial attributes dropped.
TEST_F(MeshIo, VertexColoursAndNormalsRoundTripThroughPlyAndObj) {
  const IndexedMesh mesh = test::symmetricBlob(1);
  MeshAttributes a;
  for (const Vec3& p : mesh.positions) {
    a.vertexColors.push_back({static_cast<std::uint8_t>(128 + 100 * p.x()), 20, 230});
    a.vertexNormals.push_back(p.normalized().cast<float>());
  }
  for (const char* name : {"c.ply", "c.obj"}) {
    writeMeshFile(path(name), mesh, a);
    MeshAttributes b;
    expectSameMesh(mesh, readMeshFile(path(name), b), 0.0);
    EXPECT_EQ(b.vertexColors, a.vertexColors) << name;
    ASSERT_EQ(b.vertexNormals.size(), a.vertexNormals.size()) << name;
    for (std::size_t v = 0; v < a.vertexNormals.size(); ++v)
      EXPECT_LE((b.vertexNormals[v] - a.vertexNormals[v]).norm(), 1e-6f) << name;
  }
  // OFF keeps no attributes.
  writeMeshFile(path("c.off"), mesh, a);
  MeshAttributes none;
  readMeshFile(path("c.off"), none);
  EXPECT_TRUE(none.vertexColors.empty());

  writeText(path("f.ply"),
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
            "property float red\nproperty float green\nproperty float blue\nproperty float alpha\n"
            "property float nx\nproperty float ny\nproperty float nz\n"
            "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
            "0 0 0 1 0 0.5 1 0 0 2\n1 0 0 0 1 0 1 0 0 1\n0 1 0 0 0 1 0.5 0 0 1\n3 0 1 2\n");
  MeshAttributes f;
  readMeshFile(path("f.ply"), f);
  ASSERT_EQ(f.vertexColors.size(), 3u);
  EXPECT_EQ(f.vertexColors[0], (std::array<std::uint8_t, 3>{255, 0, 128}));
  EXPECT_EQ(f.vertexNormals[0], Vec3f(0, 0, 1));  // normalized

  writeText(path("v.obj"), "v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 1\nvn 0 0 1\nf 1//1 2//1 3//1\n");
  MeshAttributes o;
  readMeshFile(path("v.obj"), o);
  ASSERT_EQ(o.vertexColors.size(), 3u);
  EXPECT_EQ(o.vertexColors[1], (std::array<std::uint8_t, 3>{0, 255, 0}));
  ASSERT_EQ(o.vertexNormals.size(), 3u);
  EXPECT_EQ(o.vertexNormals[2], Vec3f(0, 0, 1));
  // A vertex without a colour, a corner without a normal: neither is kept.
  writeText(path("p.obj"), "v 0 0 0 1 0 0\nv 1 0 0\nv 0 1 0 0 0 1\nvn 0 0 1\nf 1//1 2 3//1\n");
  MeshAttributes p;
  readMeshFile(path("p.obj"), p);
  EXPECT_TRUE(p.vertexColors.empty());
  EXPECT_TRUE(p.vertexNormals.empty());
  EXPECT_EQ(fuzz::checkMeshReader(readBytes(path("v.obj")), MeshFormat::kObj), "");
  EXPECT_EQ(fuzz::checkMeshReader(readBytes(path("f.ply")), MeshFormat::kPly), "");
}
