// Reading and writing meshes: OBJ, PLY (ASCII and binary, faces as `face` lists or Stanford
// `tristrips`), OFF, STL (ASCII and binary), glTF 2.0 (.gltf and .glb, through tinygltf). Readers
// return a triangulated polygon soup (polygons fanned into triangles) that repairMesh turns into a
// clean Surface_mesh, with the per-vertex colours and normals the file has. Writers are atomic.
#pragma once

#include "symremesh/core/types.h"

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace symremesh {

// kGltf covers .gltf (JSON) and .glb (binary): the reader tells them apart by the GLB magic.
enum class MeshFormat { kObj, kPly, kOff, kStl, kGltf };

// The lengths symremesh computes with: areas squared (a length to the fourth power) summed over
// millions of faces neither overflow nor underflow. Readers refuse coordinates beyond
// kMaxCoordinate; the repair refuses a mesh whose bounding-box diagonal is below kMinExtent
// (scales from 1e-75 to 1e75 work; 1e100 overflows in remesh, 1e-100 underflows in repair).
inline constexpr double kMaxCoordinate = 1e60;
inline constexpr double kMinExtent = 1e-60;

// Format from the file extension (case-insensitive); throws UsageError for anything else.
MeshFormat meshFormatFromPath(const std::string& path);

// Reads a mesh file. Throws InputError with a one-line message naming the file and the problem:
// missing, a directory, empty, unknown or corrupt content, truncated binary data, a header that
// declares more elements than the file can hold, NaN or infinite coordinates, face indices out of
// range, no faces (a point cloud). Reads the file into memory and parses it with readMesh.
IndexedMesh readMeshFile(const std::string& path);

// Optional per-face and per-vertex data. Readers fill the vertex colours and normals a file has
// (PLY red/green/blue and nx/ny/nz, OBJ `v x y z r g b` and `vn`, glTF COLOR_0 and NORMAL); PLY
// writes all of it, OBJ and glTF the vertex colours and normals, OFF none.
struct MeshAttributes {
  std::string faceIdName;                             // e.g. "proxy"; empty = none
  std::vector<int> faceIds;                           // one per face
  std::vector<std::array<std::uint8_t, 3>> faceColors;  // one per face, or empty
  std::string vertexValueName;                        // e.g. "deviation"; empty = none
  std::vector<float> vertexValues;                    // one per vertex
  std::vector<std::array<std::uint8_t, 3>> vertexColors;  // one per vertex, or empty (sRGB bytes)
  std::vector<Vec3f> vertexNormals;                       // one per vertex (unit), or empty
  std::vector<std::string> warnings;  // what a reader skipped (e.g. glTF point primitives), one
                                      // line each without the file name, for the caller to show
};

// As readMeshFile(path), and fills from a PLY file the per-face integer property
// `attributes.faceIdName` (when set and present, e.g. "proxy" of a proxy map) and per-face
// red/green/blue colours (when present), and from any format the per-vertex colours and normals
// (when every vertex has them) and the reader's warnings; the other fields are cleared. Polygons
// fanned into several triangles repeat their attributes.
IndexedMesh readMeshFile(const std::string& path, MeshAttributes& attributes);

// Parses the bytes of a whole mesh file held in memory (the one implementation behind
// readMeshFile; the fuzz targets call it directly). `name` names the input in messages. Every count
// a header declares is checked against what the remaining bytes can hold before anything is
// allocated for it (exactly for binary records of fixed size; at one byte per character and
// separator for text), so memory stays within a small multiple of data.size(): the result holds at
// most 32 bytes per input byte. Throws InputError as readMeshFile does.
// glTF: every triangle primitive (triangles, strips, fans) of every mesh of the default scene (else
// the first scene, else every mesh once), node transforms applied, merged into one mesh; other
// primitives are skipped with a warning. Buffers are taken from the GLB chunk, from data: URIs,
// or from files named by relative URIs in the folder of `name` (only when `name` is an existing
// file; never outside that folder, never over the network). Every accessor's count x stride is
// checked within its buffer view and the view within its buffer before anything is read.
IndexedMesh readMesh(std::string_view data, MeshFormat format, const std::string& name);
IndexedMesh readMesh(std::string_view data, MeshFormat format, const std::string& name,
                     MeshAttributes& attributes);

// Writes `mesh` in the format given by the extension (.obj, .ply binary, .off, .gltf with its
// buffer embedded, .glb; glTF positions and normals as 32-bit floats) atomically: to a temporary
// file in the same folder, then renamed over `path`. Throws OutputError (nothing is
// created or changed) when the folder is missing or not writable; UsageError for .stl or an
// unknown extension.
void writeMeshFile(const std::string& path, const IndexedMesh& mesh,
                   const MeshAttributes& attributes = {});

}  // namespace symremesh
