// fuzz_seeds OUTPUT_FOLDER [SHARED_MESHES_FOLDER]: the seed corpus of the fuzz targets, one
// sub-folder per target (obj, ply, off, stl, gltf, planes). Small procedural meshes (with quads and
// polygons, a high-valence fan, a non-manifold edge) and crops of three shared meshes when the
// folder is given and holds them (bunny-small.off, suzanne.obj, teapot.obj: their first faces,
// read and written by symremesh's own reader and writer), each in every variant the readers know:
// OBJ with v/vt/vn and negative indices; PLY ASCII, binary little and big endian, several
// property types, extra properties, face attributes, Stanford tristrips; OFF, COFF, NOFF; STL
// ASCII and binary; glTF JSON and GLB with node transforms, index types and primitive modes.
// Generated into the build folder, never committed.
#include "base64.h"

#include "symremesh/pipeline/mesh_io.h"
#include "symremesh/pipeline/planes_file.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using symremesh::IndexedMesh;
using symremesh::MeshAttributes;
using symremesh::Vec3;
using symremesh::test::base64;

namespace {

// A polygon mesh: the readers fan polygons, so seeds should have some.
struct PolyMesh {
  std::string name;
  std::vector<Vec3> positions;
  std::vector<std::vector<int>> faces;
};

PolyMesh fromTriangles(const std::string& name, const IndexedMesh& m) {
  PolyMesh p{name, m.positions, {}};
  for (const auto& t : m.triangles) p.faces.push_back({t[0], t[1], t[2]});
  return p;
}

IndexedMesh fanned(const PolyMesh& p) {
  IndexedMesh m;
  m.positions = p.positions;
  for (const auto& f : p.faces)
    for (std::size_t k = 1; k + 1 < f.size(); ++k) m.triangles.push_back({f[0], f[k], f[k + 1]});
  return m;
}

// ---------------------------------------------------------------------------------------------
// Procedural shapes.
PolyMesh cube() {
  PolyMesh m{"cube", {}, {}};
  for (int i = 0; i < 8; ++i) m.positions.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  m.faces = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  return m;
}

PolyMesh tetrahedron() {
  return {"tetrahedron",
          {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}},
          {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}};
}

PolyMesh torus(int ring, int tube) {
  PolyMesh m{"torus", {}, {}};
  const double pi = std::acos(-1.0);
  for (int i = 0; i < ring; ++i)
    for (int j = 0; j < tube; ++j) {
      const double u = 2 * pi * i / ring, v = 2 * pi * j / tube;
      m.positions.emplace_back((1 + 0.3 * std::cos(v)) * std::cos(u),
                               (1 + 0.3 * std::cos(v)) * std::sin(u), 0.3 * std::sin(v));
    }
  for (int i = 0; i < ring; ++i)
    for (int j = 0; j < tube; ++j) {
      const int a = i * tube + j, b = ((i + 1) % ring) * tube + j;
      const int c = ((i + 1) % ring) * tube + (j + 1) % tube, d = i * tube + (j + 1) % tube;
      m.faces.push_back({a, b, c, d});
    }
  return m;
}

// A disc around one vertex of valence n (a polygon soup's worst case for one-ring walks).
PolyMesh fan(int n) {
  PolyMesh m{"fan", {{0, 0, 0}}, {}};
  const double pi = std::acos(-1.0);
  for (int i = 0; i < n; ++i)
    m.positions.emplace_back(std::cos(2 * pi * i / n), std::sin(2 * pi * i / n), 0.1 * (i % 2));
  for (int i = 0; i < n; ++i) m.faces.push_back({0, 1 + i, 1 + (i + 1) % n});
  return m;
}

// A hexagon and a pentagon as single polygons, and three triangles on one edge (non-manifold).
PolyMesh polygonsAndFin() {
  PolyMesh m{"polygons", {}, {}};
  const double pi = std::acos(-1.0);
  for (int i = 0; i < 6; ++i)
    m.positions.emplace_back(std::cos(pi * i / 3), std::sin(pi * i / 3), 0);
  for (int i = 0; i < 5; ++i)
    m.positions.emplace_back(3 + std::cos(0.4 * pi * i), std::sin(0.4 * pi * i), 0);
  m.faces = {{0, 1, 2, 3, 4, 5}, {6, 7, 8, 9, 10}};
  const int base = static_cast<int>(m.positions.size());
  m.positions.insert(m.positions.end(),
                     {{0, 0, 2}, {1, 0, 2}, {0.5, 1, 2}, {0.5, -1, 2}, {0.5, 0, 3}});
  m.faces.push_back({base, base + 1, base + 2});
  m.faces.push_back({base + 1, base, base + 3});
  m.faces.push_back({base, base + 1, base + 4});
  return m;
}

// The first `faces` faces of a mesh and the vertices they use, renumbered.
IndexedMesh crop(const IndexedMesh& mesh, std::size_t faces) {
  IndexedMesh out;
  std::vector<int> index(mesh.positions.size(), -1);
  for (std::size_t f = 0; f < std::min(faces, mesh.triangles.size()); ++f) {
    std::array<int, 3> t{};
    for (int k = 0; k < 3; ++k) {
      int& i = index[mesh.triangles[f][k]];
      if (i < 0) {
        i = static_cast<int>(out.positions.size());
        out.positions.push_back(mesh.positions[mesh.triangles[f][k]]);
      }
      t[k] = i;
    }
    out.triangles.push_back(t);
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Writers for the variants symremesh's writer does not produce.
void put(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

template <typename T>
void append(std::string& out, T value, bool bigEndian) {
  char b[sizeof(T)];
  std::memcpy(b, &value, sizeof(T));
  if (bigEndian) std::reverse(b, b + sizeof(T));
  out.append(b, sizeof(T));
}

std::string objVariant(const PolyMesh& m) {
  std::ostringstream s;
  s << "# " << m.name << "\nmtllib m.mtl\no " << m.name << "\n";
  for (const Vec3& p : m.positions) s << "v " << p.x() << " " << p.y() << " " << p.z() << "\n";
  for (std::size_t i = 0; i < m.positions.size(); ++i) s << "vt 0.5 0.5\nvn 0 0 1\n";
  s << "g half\nusemtl red\ns 1\n";
  const long n = static_cast<long>(m.positions.size());
  for (std::size_t f = 0; f < m.faces.size(); ++f) {
    s << "f";
    for (int v : m.faces[f]) {
      if (f % 3 == 0)
        s << " " << v + 1 << "/" << v + 1 << "/" << v + 1;
      else if (f % 3 == 1)
        s << " " << v - n << "//" << v - n;  // negative, relative to the end
      else
        s << " " << v + 1;
    }
    s << "\n";
  }
  return s.str();
}

std::string plyAscii(const PolyMesh& m) {
  std::ostringstream s;
  s << "ply\nformat ascii 1.0\ncomment " << m.name << "\nelement vertex " << m.positions.size()
    << "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\n"
       "property uchar green\nproperty uchar blue\nelement face "
    << m.faces.size()
    << "\nproperty list uchar int vertex_indices\nproperty int proxy\n"
       "property list uchar float texcoord\nend_header\n";
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    const Vec3& p = m.positions[i];
    s << p.x() << " " << p.y() << " " << p.z() << " " << i % 256 << " 128 7\n";
  }
  for (std::size_t f = 0; f < m.faces.size(); ++f) {
    s << m.faces[f].size();
    for (int v : m.faces[f]) s << " " << v;
    s << " " << f % 5 << " 2 0.25 0.75\n";
  }
  return s.str();
}

// Binary PLY with float or short coordinates, uchar/ushort/int/uint indices.
std::string plyBinary(const PolyMesh& m, bool big, int variant) {
  const char* indexType[] = {"int", "uint", "ushort", "uint8"};
  const bool shortCoords = variant == 2;
  std::ostringstream h;
  h << "ply\nformat " << (big ? "binary_big_endian" : "binary_little_endian") << " 1.0\n"
    << "obj_info " << m.name << "\nelement vertex " << m.positions.size() << "\n"
    << (shortCoords ? "property short x\nproperty short y\nproperty short z\n"
                    : "property float x\nproperty float y\nproperty float z\nproperty float nx\n")
    << "element face " << m.faces.size() << "\nproperty list uchar " << indexType[variant % 4]
    << " vertex_indices\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
    << "element edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n";
  std::string out = h.str();
  for (const Vec3& p : m.positions) {
    if (shortCoords) {
      for (int k = 0; k < 3; ++k)
        append(out, static_cast<std::int16_t>(std::lround(100 * p[k])), big);
    } else {
      for (int k = 0; k < 3; ++k) append(out, static_cast<float>(p[k]), big);
      append(out, 0.0f, big);
    }
  }
  for (std::size_t f = 0; f < m.faces.size(); ++f) {
    append(out, static_cast<std::uint8_t>(m.faces[f].size()), big);
    for (int v : m.faces[f]) {
      switch (variant % 4) {
        case 0:
          append(out, static_cast<std::int32_t>(v), big);
          break;
        case 1:
          append(out, static_cast<std::uint32_t>(v), big);
          break;
        case 2:
          append(out, static_cast<std::uint16_t>(v), big);
          break;
        default:
          append(out, static_cast<std::uint8_t>(v), big);
          break;
      }
    }
    for (int k = 0; k < 3; ++k) append(out, static_cast<std::uint8_t>(40 * f + k), big);
  }
  append(out, std::int32_t{0}, big);
  append(out, std::int32_t{1}, big);
  return out;
}

// Stanford-style triangle strips (every face a strip, -1 between them), binary or ASCII.
std::string plyStrips(const IndexedMesh& m, bool big, bool ascii) {
  std::vector<int> strip;
  for (std::size_t f = 0; f < m.triangles.size(); ++f) {
    if (f > 0) strip.push_back(-1);
    for (int v : m.triangles[f]) strip.push_back(v);
  }
  std::ostringstream h;
  h << "ply\nformat "
    << (ascii ? "ascii"
        : big ? "binary_big_endian"
              : "binary_little_endian")
    << " 1.0\nelement vertex " << m.positions.size()
    << "\nproperty float x\nproperty float y\nproperty float z\nelement tristrips 1\n"
       "property list int int vertex_indices\nend_header\n";
  std::string out = h.str();
  if (ascii) {
    std::ostringstream s;
    for (const Vec3& p : m.positions) s << p.x() << " " << p.y() << " " << p.z() << "\n";
    s << strip.size();
    for (int v : strip) s << " " << v;
    s << "\n";
    return out + s.str();
  }
  for (const Vec3& p : m.positions)
    for (int k = 0; k < 3; ++k) append(out, static_cast<float>(p[k]), big);
  append(out, static_cast<std::int32_t>(strip.size()), big);
  for (int v : strip) append(out, static_cast<std::int32_t>(v), big);
  return out;
}

std::string offVariant(const PolyMesh& m, const std::string& magic) {
  std::ostringstream s;
  s << magic << "\n# " << m.name << "\n" << m.positions.size() << " " << m.faces.size() << " 0\n";
  for (const Vec3& p : m.positions) {
    s << p.x() << " " << p.y() << " " << p.z();
    if (magic.find('N') != std::string::npos) s << " 0 0 1";
    if (magic[0] == 'C') s << " 255 0 0 255";
    s << "\n";
  }
  for (const auto& f : m.faces) {
    s << f.size();
    for (int v : f) s << " " << v;
    if (magic[0] == 'C') s << " 0 255 0";
    s << "\n";
  }
  return s.str();
}

std::string stlAscii(const IndexedMesh& m) {
  std::ostringstream s;
  s << "solid seed\n";
  for (const auto& t : m.triangles) {
    s << "  facet normal 0 0 1\n    outer loop\n";
    for (int v : t)
      s << "      vertex " << m.positions[v].x() << " " << m.positions[v].y() << " "
        << m.positions[v].z() << "\n";
    s << "    endloop\n  endfacet\n";
  }
  s << "endsolid seed\n";
  return s.str();
}

std::string stlBinary(const IndexedMesh& m, bool solidHeader) {
  std::string out =
      solidHeader ? "solid exported by a tool that writes binary STL" : "binary STL seed";
  out.resize(80, ' ');
  append(out, static_cast<std::uint32_t>(m.triangles.size()), false);
  for (std::size_t f = 0; f < m.triangles.size(); ++f) {
    for (int k = 0; k < 3; ++k) append(out, k == 2 ? 1.0f : 0.0f, false);
    for (int v : m.triangles[f])
      for (int k = 0; k < 3; ++k) append(out, static_cast<float>(m.positions[v][k]), false);
    append(out, static_cast<std::uint16_t>(f), false);
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// glTF: hand-built documents with what symremesh's writer does not write (node trees with
// transforms, byte and short indices, strips, fans, no indices, points, VEC4 byte colours),
// as JSON with a data: URI and as GLB.
std::string glb(const std::string& json, const std::string& bin) {
  std::string j = json, b = bin;
  while (j.size() % 4) j += ' ';
  while (b.size() % 4) b += '\0';
  std::string out = "glTF";
  auto u32 = [&out](std::uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
  u32(2);
  u32(static_cast<std::uint32_t>(12 + 8 + j.size() + (b.empty() ? 0 : 8 + b.size())));
  u32(static_cast<std::uint32_t>(j.size()));
  u32(0x4E4F534A);
  out += j;
  if (!b.empty()) {
    u32(static_cast<std::uint32_t>(b.size()));
    u32(0x004E4942);
    out += b;
  }
  return out;
}

// variant 0: ushort indices, TRS node under a matrix node, VEC4 ubyte colours; 1: ubyte indices
// (meshes under 256 vertices), a strip and a fan of the first vertices, a points primitive;
// 2: no indices (a triangle soup), two nodes instancing the mesh.
void gltfVariant(const fs::path& out, const std::string& n, const IndexedMesh& m, int variant) {
  if (variant == 1 && m.numVertices() > 255) return;
  std::string bin;
  auto f32 = [&bin](float v) { bin.append(reinterpret_cast<const char*>(&v), 4); };
  auto pad = [&bin] { while (bin.size() % 4) bin += '\0'; };
  nlohmann::json views = nlohmann::json::array(), accessors = nlohmann::json::array();
  auto view = [&](std::size_t offset) {
    views.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bin.size() - offset}});
    return views.size() - 1;
  };
  IndexedMesh soup;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) soup.positions.push_back(m.positions[t[k]]);
  const IndexedMesh& src = variant == 2 ? soup : m;
  std::size_t offset = bin.size();
  for (const Vec3& p : src.positions)
    for (int k = 0; k < 3; ++k) f32(static_cast<float>(p[k]));
  accessors.push_back({{"bufferView", view(offset)}, {"componentType", 5126}, {"count", src.numVertices()},
                       {"type", "VEC3"}, {"min", {-1e3, -1e3, -1e3}}, {"max", {1e3, 1e3, 1e3}}});
  nlohmann::json attributes = {{"POSITION", 0}};
  nlohmann::json primitives = nlohmann::json::array();
  if (variant == 0) {
    offset = bin.size();
    for (std::size_t v = 0; v < src.numVertices(); ++v)
      for (int k = 0; k < 4; ++k) bin += static_cast<char>((v * 37 + k * 80) & 255);
    accessors.push_back({{"bufferView", view(offset)}, {"componentType", 5121}, {"normalized", true},
                         {"count", src.numVertices()}, {"type", "VEC4"}});
    attributes["COLOR_0"] = 1;
  }
  if (variant != 2) {
    offset = bin.size();
    for (const auto& t : m.triangles)
      for (int k = 0; k < 3; ++k) {
        if (variant == 0) {
          const std::uint16_t i = static_cast<std::uint16_t>(t[k]);
          bin.append(reinterpret_cast<const char*>(&i), 2);
        } else {
          bin += static_cast<char>(t[k]);
        }
      }
    const std::size_t indexView = view(offset);
    pad();
    accessors.push_back({{"bufferView", indexView}, {"componentType", variant == 0 ? 5123 : 5121},
                         {"count", 3 * m.numFaces()}, {"type", "SCALAR"}});
    primitives.push_back({{"attributes", attributes}, {"indices", accessors.size() - 1}});
  } else {
    primitives.push_back({{"attributes", attributes}, {"mode", 4}});
  }
  if (variant == 1) {
    primitives.push_back({{"attributes", attributes}, {"indices", accessors.size() - 1}, {"mode", 5}});
    primitives.push_back({{"attributes", attributes}, {"indices", accessors.size() - 1}, {"mode", 6}});
    primitives.push_back({{"attributes", attributes}, {"mode", 0}});
  }
  nlohmann::json nodes = nlohmann::json::array();
  if (variant == 0) {
    nodes.push_back({{"matrix", {1, 0, 0, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0.5, 0, 0, 1}}, {"children", {1}}});
    nodes.push_back({{"mesh", 0}, {"translation", {1, 2, 3}}, {"rotation", {0, 0.7071068, 0, 0.7071068}},
                     {"scale", {2, 2, -2}}});
  } else if (variant == 1) {
    nodes.push_back({{"mesh", 0}});
  } else {
    nodes.push_back({{"mesh", 0}, {"translation", {-3, 0, 0}}});
    nodes.push_back({{"mesh", 0}, {"scale", {-1, 1, 1}}});
  }
  nlohmann::json roots = nlohmann::json::array();
  roots.push_back(0);
  if (variant == 2) roots.push_back(1);
  const nlohmann::json doc = {
      {"asset", {{"version", "2.0"}}},
      {"scene", 0},
      {"scenes", {{{"nodes", roots}}}},
      {"nodes", nodes},
      {"meshes", {{{"primitives", primitives}}}},
      {"accessors", accessors},
      {"bufferViews", views},
      {"buffers", {{{"byteLength", bin.size()}}}}};
  nlohmann::json embedded = doc;
  embedded["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64(bin);
  const std::string stem = n + "-v" + std::to_string(variant);
  put(out / "gltf" / (stem + ".gltf"), embedded.dump());
  put(out / "gltf" / (stem + ".glb"), glb(doc.dump(), bin));
}

// Every variant of one mesh, into the per-target folders.
void writeSeeds(const fs::path& out, const PolyMesh& poly) {
  const IndexedMesh tri = fanned(poly);
  const std::string& n = poly.name;
  // symremesh's own writer: OBJ, binary PLY (also with every attribute it writes), OFF.
  symremesh::writeMeshFile((out / "obj" / (n + ".obj")).string(), tri);
  symremesh::writeMeshFile((out / "ply" / (n + ".ply")).string(), tri);
  symremesh::writeMeshFile((out / "off" / (n + ".off")).string(), tri);
  MeshAttributes a;
  a.faceIdName = "proxy";
  a.vertexValueName = "deviation";
  for (std::size_t f = 0; f < tri.numFaces(); ++f) {
    a.faceIds.push_back(static_cast<int>(f % 7));
    a.faceColors.push_back({static_cast<std::uint8_t>(f), 100, 200});
  }
  for (std::size_t v = 0; v < tri.numVertices(); ++v) {
    a.vertexValues.push_back(0.01f * static_cast<float>(v));
    a.vertexColors.push_back({0, static_cast<std::uint8_t>(v), 0});
  }
  symremesh::writeMeshFile((out / "ply" / (n + "-attributes.ply")).string(), tri, a);
  // The other variants.
  put(out / "obj" / (n + "-variants.obj"), objVariant(poly));
  put(out / "ply" / (n + "-ascii.ply"), plyAscii(poly));
  for (int variant = 0; variant < 4; ++variant) {
    put(out / "ply" / (n + "-le" + std::to_string(variant) + ".ply"),
        plyBinary(poly, false, variant));
    put(out / "ply" / (n + "-be" + std::to_string(variant) + ".ply"),
        plyBinary(poly, true, variant));
  }
  put(out / "ply" / (n + "-strips-be.ply"), plyStrips(tri, true, false));
  put(out / "ply" / (n + "-strips-le.ply"), plyStrips(tri, false, false));
  put(out / "ply" / (n + "-strips-ascii.ply"), plyStrips(tri, false, true));
  for (const char* magic : {"OFF", "COFF", "NOFF", "CNOFF"})
    put(out / "off" / (n + "-" + magic + ".off"), offVariant(poly, magic));
  put(out / "stl" / (n + "-ascii.stl"), stlAscii(tri));
  put(out / "stl" / (n + "-binary.stl"), stlBinary(tri, false));
  put(out / "stl" / (n + "-solid-binary.stl"), stlBinary(tri, true));
  // glTF: symremesh's writer (plain, with normals and colours; JSON and GLB), the hand-built ones.
  MeshAttributes va;
  for (std::size_t v = 0; v < tri.numVertices(); ++v) {
    va.vertexColors.push_back({static_cast<std::uint8_t>(v), 100, 200});
    va.vertexNormals.push_back(symremesh::Vec3f(0.0f, 0.6f, 0.8f));
  }
  for (const char* ext : {".gltf", ".glb"}) {
    symremesh::writeMeshFile((out / "gltf" / (n + ext)).string(), tri);
    symremesh::writeMeshFile((out / "gltf" / (n + "-attributes" + ext)).string(), tri, va);
  }
  for (int variant = 0; variant < 3; ++variant) gltfVariant(out, n, tri, variant);
}

void writePlaneSeeds(const fs::path& out) {
  symremesh::SymmetryPlane a, b;
  a.plane = symremesh::Plane(Vec3(1, 0, 0), 0.25);
  a.score = 0.93;
  a.support = 0.8;
  a.residual = 1e-4;
  b.plane = symremesh::Plane(Vec3(0, 0.6, 0.8), -1.5);
  nlohmann::json detectLike = {{"planes", symremesh::planesToJson({a, b})},
                               {"input", "mask.ply"},
                               {"faces", 50000},
                               {"grid", 128},
                               {"timings", {{{"stage", "transform"}, {"seconds", 0.5}}}},
                               {"generator", "symremesh"}};
  put(out / "planes" / "detect.json", detectLike.dump(2));
  put(out / "planes" / "minimal.json", R"({"planes": [{"normal": [0, 1, 0], "offset": 0}]})");
  put(out / "planes" / "empty.json", R"({"planes": []})");
  put(out / "planes" / "extra.json",
      R"({"version": 1, "planes": [{"normal": [1e-3, -2, 3.5e2], "offset": -7, "score": 1, "note": "x", "tags": [null, true, {"k": []}]}]})");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: fuzz_seeds OUTPUT_FOLDER [SHARED_MESHES_FOLDER]\n";
    return 2;
  }
  const fs::path out = argv[1];
  for (const char* t : {"obj", "ply", "off", "stl", "gltf", "planes"}) fs::create_directories(out / t);
  try {
    std::vector<PolyMesh> meshes = {tetrahedron(), cube(), torus(8, 4), fan(40), polygonsAndFin()};
    if (argc > 2) {
      for (const char* name : {"bunny-small.off", "suzanne.obj", "teapot.obj"}) {
        const fs::path p = fs::path(argv[2]) / name;
        if (!fs::exists(p)) continue;
        const IndexedMesh full = symremesh::readMeshFile(p.string());
        const std::string stem = p.stem().string();
        meshes.push_back(fromTriangles(stem + "-60", crop(full, 60)));
        meshes.push_back(fromTriangles(stem + "-300", crop(full, 300)));
      }
    }
    for (const PolyMesh& m : meshes) writeSeeds(out, m);
    writePlaneSeeds(out);
  } catch (const std::exception& e) {
    std::cerr << "fuzz_seeds: " << e.what() << "\n";
    return 1;
  }
  std::size_t files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(out)) files += entry.is_regular_file();
  std::cout << "fuzz_seeds: " << files << " seeds in " << out.string() << "\n";
  return 0;
}
