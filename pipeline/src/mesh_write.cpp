// Mesh writers: OBJ (text, with vertex colours and normals), PLY (binary little endian, with
// optional face / vertex attributes), OFF (text), glTF (gltf_io.cpp). Always through
// writeFileAtomically.
#include "gltf_io.h"
#include "symremesh/core/errors.h"
#include "symremesh/pipeline/atomic_file.h"
#include "symremesh/pipeline/mesh_io.h"

#include <cctype>
#include <charconv>
#include <filesystem>
#include <cstring>
#include <ostream>

namespace symremesh {
namespace {

// Shortest round-trip text for a double.
void putNumber(std::ostream& out, double v) {
  char buf[32];
  auto [ptr, ec] = std::to_chars(buf, buf + sizeof(buf), v);
  out.write(buf, ptr - buf);
}

void putNumber(std::ostream& out, float v) {
  char buf[32];
  auto [ptr, ec] = std::to_chars(buf, buf + sizeof(buf), v);
  out.write(buf, ptr - buf);
}

// "x y z\n" with shortest round-trip numbers.
void putPoint(std::ostream& out, const Vec3& p) {
  putNumber(out, p.x());
  out << ' ';
  putNumber(out, p.y());
  out << ' ';
  putNumber(out, p.z());
  out << '\n';
}

// Colours as `v x y z r g b` (0 to 1), normals as one `vn` per vertex and `f a//a b//b c//c`.
void writeObj(std::ostream& out, const IndexedMesh& mesh, const MeshAttributes& a) {
  const bool colors = a.vertexColors.size() == mesh.numVertices() && mesh.numVertices() > 0;
  const bool normals = a.vertexNormals.size() == mesh.numVertices() && mesh.numVertices() > 0;
  out << "# written by symremesh\n";
  for (std::size_t v = 0; v < mesh.numVertices(); ++v) {
    out << "v ";
    if (!colors) {
      putPoint(out, mesh.positions[v]);
      continue;
    }
    const Vec3& p = mesh.positions[v];
    for (double x : {p.x(), p.y(), p.z()}) {
      putNumber(out, x);
      out << ' ';
    }
    for (int k = 0; k < 3; ++k) {
      putNumber(out, static_cast<float>(a.vertexColors[v][k] / 255.0f));
      out << (k < 2 ? ' ' : '\n');
    }
  }
  if (normals) {
    for (const Vec3f& n : a.vertexNormals) {
      out << "vn ";
      putPoint(out, n.cast<double>());
    }
  }
  for (const auto& t : mesh.triangles) {
    out << 'f';
    for (int k = 0; k < 3; ++k) {
      out << ' ' << t[k] + 1;
      if (normals) out << "//" << t[k] + 1;
    }
    out << '\n';
  }
}

void writeOff(std::ostream& out, const IndexedMesh& mesh) {
  out << "OFF\n" << mesh.numVertices() << ' ' << mesh.numFaces() << " 0\n";
  for (const Vec3& p : mesh.positions) {
    putPoint(out, p);
  }
  for (const auto& t : mesh.triangles) out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
}

template <class T>
void putBinary(std::ostream& out, T v) {
  out.write(reinterpret_cast<const char*>(&v), sizeof(T));
}

void writePly(std::ostream& out, const IndexedMesh& mesh, const MeshAttributes& a) {
  const bool vValue = !a.vertexValueName.empty() && a.vertexValues.size() == mesh.numVertices();
  const bool vColor = a.vertexColors.size() == mesh.numVertices() && mesh.numVertices() > 0;
  const bool vNormal = a.vertexNormals.size() == mesh.numVertices() && mesh.numVertices() > 0;
  const bool fId = !a.faceIdName.empty() && a.faceIds.size() == mesh.numFaces();
  const bool fColor = a.faceColors.size() == mesh.numFaces() && mesh.numFaces() > 0;
  out << "ply\nformat binary_little_endian 1.0\ncomment written by symremesh\n";
  out << "element vertex " << mesh.numVertices() << "\n";
  out << "property double x\nproperty double y\nproperty double z\n";
  if (vNormal) out << "property float nx\nproperty float ny\nproperty float nz\n";
  if (vValue) out << "property float " << a.vertexValueName << "\n";
  if (vColor) out << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  out << "element face " << mesh.numFaces() << "\n";
  out << "property list uchar int vertex_indices\n";
  if (fId) out << "property int " << a.faceIdName << "\n";
  if (fColor) out << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  out << "end_header\n";
  for (std::size_t v = 0; v < mesh.numVertices(); ++v) {
    const Vec3& p = mesh.positions[v];
    putBinary(out, p.x());
    putBinary(out, p.y());
    putBinary(out, p.z());
    if (vNormal) out.write(reinterpret_cast<const char*>(a.vertexNormals[v].data()), 12);
    if (vValue) putBinary(out, a.vertexValues[v]);
    if (vColor) out.write(reinterpret_cast<const char*>(a.vertexColors[v].data()), 3);
  }
  for (std::size_t f = 0; f < mesh.numFaces(); ++f) {
    putBinary<std::uint8_t>(out, 3);
    for (int k = 0; k < 3; ++k) putBinary<std::int32_t>(out, mesh.triangles[f][k]);
    if (fId) putBinary<std::int32_t>(out, a.faceIds[f]);
    if (fColor) out.write(reinterpret_cast<const char*>(a.faceColors[f].data()), 3);
  }
}

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace

void writeMeshFile(const std::string& path, const IndexedMesh& mesh, const MeshAttributes& attributes) {
  const MeshFormat format = meshFormatFromPath(path);
  if (format == MeshFormat::kStl) {
    throw UsageError(path + ": STL output is not supported (it cannot share vertices); use .ply, .obj, .off, .gltf or .glb");
  }
  writeFileAtomically(path, [&](std::ostream& out) {
    switch (format) {
      case MeshFormat::kObj: writeObj(out, mesh, attributes); break;
      case MeshFormat::kPly: writePly(out, mesh, attributes); break;
      case MeshFormat::kOff: writeOff(out, mesh); break;
      case MeshFormat::kStl: break;
      case MeshFormat::kGltf:
        writeGltf(out, mesh, attributes, lowerExtension(path) == ".glb", path);
        break;
    }
  });
}

}  // namespace symremesh
