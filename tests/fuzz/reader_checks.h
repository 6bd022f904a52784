// What every reader promises for any input, checked by the fuzz targets on every input they run
// and by pipeline_tests on every regression input (tests/fuzz/regressions/): a mesh whose indices
// are in range and whose coordinates are finite, or an InputError of one line naming the input;
// and a result of at most kMaxBytesPerInputByte bytes per input byte (docs/fuzzing.md).
// Header-only and free of GoogleTest so that the libFuzzer targets can use it.
#pragma once

#include "symremesh/core/errors.h"
#include "symremesh/pipeline/mesh_io.h"
#include "symremesh/pipeline/planes_file.h"

#include <cmath>
#include <string>
#include <string_view>

namespace symremesh::fuzz {

inline constexpr std::size_t kMaxBytesPerInputByte = 32;

// The name the checks give every input.
inline const std::string kInputName = "fuzz-input";

// "" when `message` is a proper error message for the input named kInputName.
inline std::string checkErrorMessage(const std::string& message) {
  if (message.rfind(kInputName + ": ", 0) != 0)
    return "error message does not start with the input's name: " + message;
  if (message.find('\n') != std::string::npos)
    return "error message of more than one line: " + message;
  for (char c : message)
    if (c >= 0 && c < 32) return "error message with a control character: " + message;
  if (message.size() > 400)
    return "error message longer than 400 characters: " + message.substr(0, 400);
  return "";
}

// Bytes held by what a reader returned (the sizes, not the capacities).
inline std::size_t meshBytes(const IndexedMesh& mesh, const MeshAttributes& attributes) {
  return mesh.positions.size() * sizeof(Vec3) + mesh.triangles.size() * sizeof(mesh.triangles[0]) +
         attributes.faceIds.size() * sizeof(int) + attributes.faceColors.size() * 3 +
         attributes.vertexColors.size() * 3 + attributes.vertexNormals.size() * sizeof(Vec3f);
}

// Reads `data` as `format` (glTF: JSON or binary by the magic; PLY twice: without and with face attributes, which take another code
// path, and the two meshes must agree). Returns "" when every promise holds, else what broke.
inline std::string checkMeshReader(std::string_view data, MeshFormat format) {
  IndexedMesh mesh;
  MeshAttributes attributes;
  attributes.faceIdName = "proxy";
  try {
    mesh = readMesh(data, format, kInputName, attributes);
  } catch (const InputError& e) {
    return checkErrorMessage(e.what());
  }
  if (mesh.triangles.empty()) return "a mesh without faces was accepted";
  for (const auto& t : mesh.triangles)
    for (int v : t)
      if (v < 0 || static_cast<std::size_t>(v) >= mesh.positions.size())
        return "face index out of range";
  for (const Vec3& p : mesh.positions)
    if (!p.allFinite()) return "a coordinate is not finite";
  if (!attributes.faceIds.empty() && attributes.faceIds.size() != mesh.numFaces())
    return "face ids do not match the faces";
  if (!attributes.faceColors.empty() && attributes.faceColors.size() != mesh.numFaces())
    return "face colours do not match the faces";
  if (!attributes.vertexColors.empty() && attributes.vertexColors.size() != mesh.numVertices())
    return "vertex colours do not match the vertices";
  if (!attributes.vertexNormals.empty() && attributes.vertexNormals.size() != mesh.numVertices())
    return "vertex normals do not match the vertices";
  for (const Vec3f& n : attributes.vertexNormals)
    if (!(std::abs(n.norm() - 1.0f) < 1e-3f)) return "a vertex normal is not of unit length";
  for (const std::string& w : attributes.warnings) {
    if (w.find('\n') != std::string::npos || w.size() > 400) return "a warning of more than one short line: " + w;
    for (char c : w)
      if (c >= 0 && c < 32) return "a warning with a control character: " + w;
  }
  if (meshBytes(mesh, attributes) > kMaxBytesPerInputByte * data.size()) {
    return "the mesh takes " + std::to_string(meshBytes(mesh, attributes)) + " bytes for " +
           std::to_string(data.size()) + " bytes of input";
  }
  if (format == MeshFormat::kPly) {
    const IndexedMesh plain = readMesh(data, format, kInputName);  // must not throw now
    if (plain.positions != mesh.positions || plain.triangles != mesh.triangles) {
      return "the PLY reader returns another mesh when it also reads face attributes";
    }
  }
  return "";
}

// The same for the planes file: unit normals and finite offsets, or an InputError.
inline std::string checkPlanesReader(std::string_view data) {
  try {
    for (const SymmetryPlane& p : parsePlanesText(data, kInputName)) {
      if (!p.plane.normal().allFinite() || std::abs(p.plane.normal().norm() - 1.0) > 1e-9)
        return "normal not of unit length";
      if (!std::isfinite(p.plane.offset())) return "offset not finite";
    }
  } catch (const InputError& e) {
    return checkErrorMessage(e.what());
  }
  return "";
}

}  // namespace symremesh::fuzz
