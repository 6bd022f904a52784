// glTF 2.0 reading and writing through tinygltf (private to the pipeline: mesh_read.cpp and
// mesh_write.cpp call these; mesh_io.h documents what they promise).
#pragma once

#include "symremesh/pipeline/mesh_io.h"

#include <ostream>
#include <string>
#include <string_view>

namespace symremesh {

// A .gltf (JSON) or .glb (binary, told by its magic) held in `data`, every triangle primitive of
// the default scene merged into one mesh; the vertex colours and normals when every primitive has
// them (colours: missing ones white) and the warnings go to `attributes`. Throws InputError.
IndexedMesh readGltf(std::string_view data, const std::string& name, MeshAttributes& attributes);

// One mesh, one node, one scene; POSITION, NORMAL and COLOR_0 (floats) when `attributes` has them
// for every vertex, uint32 indices. `binary`: GLB, else JSON with the buffer as a data: URI.
void writeGltf(std::ostream& out, const IndexedMesh& mesh, const MeshAttributes& attributes,
               bool binary, const std::string& name);

}  // namespace symremesh
