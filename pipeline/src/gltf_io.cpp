// glTF 2.0 through tinygltf (Khronos glTF 2.0 specification, §3.6 geometry, §3.7 buffers and
// accessors, §5.17 nodes). tinygltf parses the JSON and gathers the buffers; everything read from
// them is checked here first, because tinygltf trusts accessors: an accessor's count x stride must
// lie within its buffer view and the view within its buffer, and the merged result must stay within
// 32 bytes per input byte (nodes may instance one mesh many times). External files are read only
// from the file's own folder, through our filesystem callbacks (tinygltf's own would read
// anywhere).
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#define TINYGLTF_NO_FS
#include <fstream>  // tinygltf uses it even without its filesystem callbacks

#include <tiny_gltf.h>

#include "gltf_io.h"

#include "symremesh/core/errors.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

namespace fs = std::filesystem;

namespace symremesh {
namespace {

// The result may hold this many bytes per byte of input (docs/fuzzing.md).
constexpr std::uint64_t kMaxResultBytesPerInputByte = 32;

// The first line of a tinygltf message, printable ASCII only and at most 160 characters.
std::string firstLine(const std::string& text) {
  std::string out = text.substr(0, std::min(text.find('\n'), std::size_t{160}));
  for (char& c : out)
    if (c < 32 || c > 126) c = '?';
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out.empty() ? "not a valid glTF file" : out;
}

// ---------------------------------------------------------------------------------------------
// Filesystem callbacks: relative paths inside `folder` only.
struct Folder {
  fs::path root;  // canonical; empty = no external files
};

bool insideFolder(const std::string& path, const Folder& folder) {
  if (folder.root.empty()) return false;
  std::error_code ec;
  const fs::path canon = fs::weakly_canonical(path, ec);
  if (ec) return false;
  const auto [end, _] =
      std::mismatch(folder.root.begin(), folder.root.end(), canon.begin(), canon.end());
  return end == folder.root.end() && fs::is_regular_file(canon, ec);
}

bool fileExists(const std::string& path, void* user) {
  return insideFolder(path, *static_cast<Folder*>(user));
}

std::string expandPath(const std::string& path, void*) {
  return path;
}

bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                   void* user) {
  if (!insideFolder(path, *static_cast<Folder*>(user))) {
    if (err) *err = "outside the file's folder";
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (err) *err = "cannot open";
    return false;
  }
  out->assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return !in.bad();
}

bool refuseWrite(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err = "writing files is not allowed";
  return false;
}

// Images are not needed: accept them undecoded.
bool skipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int,
               const unsigned char*, int, void*) {
  return true;
}

// ---------------------------------------------------------------------------------------------
// A primitive that cannot be read but does not make the file broken (skipped with a warning).
struct Unsupported {
  std::string reason;
};

// An accessor's bytes, checked: element i starts at data + i * stride.
struct AccessorView {
  const unsigned char* data = nullptr;
  std::size_t count = 0;
  std::size_t stride = 0;
  int componentType = 0;
  int components = 0;
  bool normalized = false;
};

AccessorView viewAccessor(const tinygltf::Model& model, int index, const std::string& name,
                          const std::string& what) {
  if (index < 0 || index >= static_cast<int>(model.accessors.size())) {
    throw InputError(name + ": " + what + " accessor " + std::to_string(index) + " does not exist");
  }
  const tinygltf::Accessor& a = model.accessors[index];
  if (a.sparse.isSparse)
    throw Unsupported{what + " accessor " + std::to_string(index) + " is sparse"};
  if (a.bufferView < 0)
    throw Unsupported{what + " accessor " + std::to_string(index) + " has no buffer view"};
  if (a.bufferView >= static_cast<int>(model.bufferViews.size())) {
    throw InputError(name + ": accessor " + std::to_string(index) + " names buffer view " +
                     std::to_string(a.bufferView) + ", which does not exist");
  }
  const tinygltf::BufferView& v = model.bufferViews[a.bufferView];
  if (v.buffer < 0 || v.buffer >= static_cast<int>(model.buffers.size())) {
    throw InputError(name + ": buffer view " + std::to_string(a.bufferView) + " names buffer " +
                     std::to_string(v.buffer) + ", which does not exist");
  }
  const std::vector<unsigned char>& buffer = model.buffers[v.buffer].data;
  // The view within its buffer (written so that nothing overflows).
  if (v.byteOffset > buffer.size() || v.byteLength > buffer.size() - v.byteOffset) {
    throw InputError(name + ": buffer view " + std::to_string(a.bufferView) + " (" +
                     std::to_string(v.byteLength) + " bytes at " + std::to_string(v.byteOffset) +
                     ") runs past its buffer of " + std::to_string(buffer.size()) + " bytes");
  }
  const int componentSize =
      tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(a.componentType));
  const int components = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type));
  if (componentSize <= 0 || components <= 0) {
    throw InputError(name + ": accessor " + std::to_string(index) +
                     " has an unknown component type or type");
  }
  const std::size_t elementSize = static_cast<std::size_t>(componentSize) * components;
  const std::size_t stride = v.byteStride == 0 ? elementSize : v.byteStride;
  if (stride < elementSize) {
    throw InputError(name + ": buffer view " + std::to_string(a.bufferView) + " has a stride of " +
                     std::to_string(stride) + " bytes, less than accessor " +
                     std::to_string(index) + "'s elements of " + std::to_string(elementSize));
  }
  // count x stride within the view: the last element ends at offset + (count - 1) x stride + size.
  const std::size_t room = v.byteLength >= a.byteOffset ? v.byteLength - a.byteOffset : 0;
  const std::size_t most = room >= elementSize ? (room - elementSize) / stride + 1 : 0;
  if (a.count > most) {
    throw InputError(name + ": accessor " + std::to_string(index) + " declares " +
                     std::to_string(a.count) + " elements but its buffer view holds at most " +
                     std::to_string(most));
  }
  if (a.count > INT_MAX)
    throw InputError(name + ": accessor " + std::to_string(index) +
                     " has more than 2^31 - 1 elements");
  // No element, no address (the offset may lie past the view then).
  return {a.count == 0 ? nullptr : buffer.data() + v.byteOffset + a.byteOffset,
          a.count,
          stride,
          a.componentType,
          components,
          a.normalized};
}

// Component k of element i as a double; normalized integers map to [0, 1] (or [-1, 1]).
double component(const AccessorView& view, std::size_t i, int k) {
  const unsigned char* p = view.data + i * view.stride;
  switch (view.componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
      float f;
      std::memcpy(&f, p + 4 * k, 4);
      return f;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
      const double b = p[k];
      return view.normalized ? b / 255.0 : b;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t s;
      std::memcpy(&s, p + 2 * k, 2);
      return view.normalized ? s / 65535.0 : s;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      std::uint32_t u;
      std::memcpy(&u, p + 4 * k, 4);
      return u;
    }
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      std::int8_t b;
      std::memcpy(&b, p + k, 1);
      return view.normalized ? std::max(b / 127.0, -1.0) : b;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      std::int16_t s;
      std::memcpy(&s, p + 2 * k, 2);
      return view.normalized ? std::max(s / 32767.0, -1.0) : s;
    }
    default:
      return 0.0;
  }
}

// ---------------------------------------------------------------------------------------------
// A node's local transform (the matrix, else translation x rotation x scale).
Eigen::Matrix4d localTransform(const tinygltf::Node& node, int index, const std::string& name) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  if (node.matrix.size() == 16) {
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m(r, c) = node.matrix[4 * c + r];  // column-major
  } else {
    Eigen::Affine3d t = Eigen::Affine3d::Identity();
    if (node.translation.size() == 3)
      t.translate(Vec3(node.translation[0], node.translation[1], node.translation[2]));
    if (node.rotation.size() == 4) {
      Eigen::Quaterniond q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
      if (!(q.norm() > 0.0))
        throw InputError(name + ": node " + std::to_string(index) + " has a zero rotation");
      t.rotate(q.normalized());
    }
    if (node.scale.size() == 3) t.scale(Vec3(node.scale[0], node.scale[1], node.scale[2]));
    m = t.matrix();
  }
  if (!m.allFinite())
    throw InputError(name + ": node " + std::to_string(index) +
                     " has a transform that is not finite");
  return m;
}

struct Instance {
  int mesh;
  Eigen::Matrix4d transform;
};

// The meshes of the scene's node trees with their world transforms. Every node is visited once:
// a node reached twice (a cycle, or two parents) breaks the tree the specification requires.
std::vector<Instance> sceneInstances(const tinygltf::Model& model, const std::string& name) {
  std::vector<Instance> out;
  std::vector<int> roots;
  const int scene = model.defaultScene >= 0 ? model.defaultScene : model.scenes.empty() ? -1 : 0;
  if (scene >= static_cast<int>(model.scenes.size())) {
    throw InputError(name + ": the default scene " + std::to_string(scene) + " does not exist");
  }
  if (scene < 0) {
    // No scene: every mesh once, untransformed.
    for (std::size_t m = 0; m < model.meshes.size(); ++m)
      out.push_back({static_cast<int>(m), Eigen::Matrix4d::Identity()});
    return out;
  }
  std::vector<char> visited(model.nodes.size(), 0);
  std::vector<std::pair<int, Eigen::Matrix4d>> stack;
  for (auto it = model.scenes[scene].nodes.rbegin(); it != model.scenes[scene].nodes.rend(); ++it)
    stack.emplace_back(*it, Eigen::Matrix4d::Identity());
  while (!stack.empty()) {
    const auto [n, parent] = stack.back();
    stack.pop_back();
    if (n < 0 || n >= static_cast<int>(model.nodes.size())) {
      throw InputError(name + ": node " + std::to_string(n) + " does not exist");
    }
    if (visited[n])
      throw InputError(name + ": node " + std::to_string(n) +
                       " is reached twice (the nodes are not a tree)");
    visited[n] = 1;
    const tinygltf::Node& node = model.nodes[n];
    const Eigen::Matrix4d world = parent * localTransform(node, n, name);
    if (node.mesh >= 0) {
      if (node.mesh >= static_cast<int>(model.meshes.size())) {
        throw InputError(name + ": node " + std::to_string(n) + " names mesh " +
                         std::to_string(node.mesh) + ", which does not exist");
      }
      out.push_back({node.mesh, world});
    }
    for (auto it = node.children.rbegin(); it != node.children.rend(); ++it)
      stack.emplace_back(*it, world);
  }
  return out;
}

// The triangles of a primitive's index list (or of 0 ... count - 1 without one) in its mode.
std::vector<std::array<int, 3>> primitiveTriangles(const std::vector<std::uint32_t>& idx,
                                                   int mode) {
  std::vector<std::array<int, 3>> out;
  auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    out.push_back({static_cast<int>(a), static_cast<int>(b), static_cast<int>(c)});
  };
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    out.reserve(idx.size() / 3);
    for (std::size_t i = 0; i + 2 < idx.size(); i += 3) add(idx[i], idx[i + 1], idx[i + 2]);
  } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
    // Odd triangles flipped to keep the orientation (§3.7.2.1).
    for (std::size_t i = 0; i + 2 < idx.size(); ++i)
      (i & 1) ? add(idx[i + 1], idx[i], idx[i + 2]) : add(idx[i], idx[i + 1], idx[i + 2]);
  } else {
    for (std::size_t i = 1; i + 1 < idx.size(); ++i) add(idx[0], idx[i], idx[i + 1]);
  }
  return out;
}

// How many triangles `indices` count entries make in `mode`.
std::size_t triangleCount(std::size_t indices, int mode) {
  if (mode == TINYGLTF_MODE_TRIANGLES) return indices / 3;
  return indices >= 3 ? indices - 2 : 0;
}

std::string modeName(int mode) {
  switch (mode) {
    case TINYGLTF_MODE_POINTS:
      return "points";
    case TINYGLTF_MODE_LINE:
      return "lines";
    case TINYGLTF_MODE_LINE_LOOP:
      return "a line loop";
    case TINYGLTF_MODE_LINE_STRIP:
      return "a line strip";
    default:
      return "mode " + std::to_string(mode);
  }
}

// One primitive read into the merged mesh.
struct MergedMesh {
  IndexedMesh mesh;
  std::vector<std::array<std::uint8_t, 3>> colors;  // per vertex; white where a primitive had none
  std::vector<Vec3f> normals;
  bool anyColors = false;
  bool allNormals = true;
  std::uint64_t bytes = 0;  // what the result holds
};

std::uint8_t colorByte(double v) {
  if (!(v > 0.0)) return 0;
  return static_cast<std::uint8_t>(std::min(v, 1.0) * 255.0 + 0.5);
}

void addPrimitive(const tinygltf::Model& model, const tinygltf::Primitive& prim,
                  const Instance& instance, const std::string& name, std::uint64_t maxBytes,
                  MergedMesh& merged) {
  // 1. Mode and the accessors, all checked before anything is allocated.
  if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
      prim.mode != TINYGLTF_MODE_TRIANGLE_FAN) {
    throw Unsupported{modeName(prim.mode) + ", not triangles"};
  }
  const auto position = prim.attributes.find("POSITION");
  if (position == prim.attributes.end()) throw Unsupported{"no POSITION attribute"};
  const AccessorView pos = viewAccessor(model, position->second, name, "POSITION");
  if (pos.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT || pos.components != 3) {
    throw Unsupported{"POSITION is not 3 floats (quantized positions are not supported)"};
  }
  AccessorView nrm, col;
  bool hasNormals = false, hasColors = false;
  if (const auto it = prim.attributes.find("NORMAL"); it != prim.attributes.end()) {
    nrm = viewAccessor(model, it->second, name, "NORMAL");
    hasNormals = nrm.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT && nrm.components == 3 &&
                 nrm.count == pos.count;
  }
  if (const auto it = prim.attributes.find("COLOR_0"); it != prim.attributes.end()) {
    col = viewAccessor(model, it->second, name, "COLOR_0");
    const bool type = col.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ||
                      ((col.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                        col.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) &&
                       col.normalized);
    hasColors = type && (col.components == 3 || col.components == 4) && col.count == pos.count;
  }
  AccessorView ind;
  const bool indexed = prim.indices >= 0;
  if (indexed) {
    ind = viewAccessor(model, prim.indices, name, "index");
    if (ind.components != 1 || (ind.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
                                ind.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
                                ind.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)) {
      throw InputError(name + ": accessor " + std::to_string(prim.indices) +
                       " holds indices that are not unsigned integer scalars");
    }
  }
  const std::size_t indexCount = indexed ? ind.count : pos.count;
  const std::size_t triangles = triangleCount(indexCount, prim.mode);

  // 2. The bound on the result: instances repeat a mesh without repeating its bytes.
  const std::uint64_t bytes =
      pos.count * (sizeof(Vec3) + sizeof(Vec3f) + 3) + (indexCount + 3 * triangles) * sizeof(int);
  if (merged.bytes + bytes > maxBytes) {
    throw InputError(name + ": the scene's meshes and their instances need more than " +
                     std::to_string(kMaxResultBytesPerInputByte) + " bytes per byte of the file");
  }
  merged.bytes += bytes;
  if (merged.mesh.positions.size() + pos.count > INT_MAX)
    throw InputError(name + ": more than 2^31 - 1 vertices");

  // 3. Indices.
  std::vector<std::uint32_t> idx(indexCount);
  for (std::size_t i = 0; i < indexCount; ++i) {
    idx[i] =
        indexed ? static_cast<std::uint32_t>(component(ind, i, 0)) : static_cast<std::uint32_t>(i);
    if (idx[i] >= pos.count) {
      throw InputError(name + ": index " + std::to_string(idx[i]) + " of accessor " +
                       std::to_string(prim.indices) + " out of range (" +
                       std::to_string(pos.count) + " vertices)");
    }
  }

  // 4. Vertices in world space; normals by the inverse transpose; a mirroring transform flips
  //    the triangles so that they keep facing outwards.
  const Eigen::Matrix3d linear = instance.transform.topLeftCorner<3, 3>();
  const Eigen::Vector3d shift = instance.transform.topRightCorner<3, 1>();
  const Eigen::Matrix3d normalMatrix = linear.inverse().transpose();
  const bool mirrored = linear.determinant() < 0.0;
  const int base = static_cast<int>(merged.mesh.positions.size());
  if (hasColors && !merged.anyColors) {
    merged.colors.assign(merged.mesh.positions.size(), {255, 255, 255});
    merged.anyColors = true;
  }
  merged.allNormals = merged.allNormals && hasNormals && normalMatrix.allFinite();
  for (std::size_t i = 0; i < pos.count; ++i) {
    const Vec3 p(component(pos, i, 0), component(pos, i, 1), component(pos, i, 2));
    merged.mesh.positions.push_back(linear * p + shift);
    if (merged.allNormals) {
      const Vec3 n =
          normalMatrix * Vec3(component(nrm, i, 0), component(nrm, i, 1), component(nrm, i, 2));
      merged.normals.push_back(n.cast<float>());
    }
    if (merged.anyColors) {
      merged.colors.push_back(hasColors
                                  ? std::array<std::uint8_t, 3>{colorByte(component(col, i, 0)),
                                                                colorByte(component(col, i, 1)),
                                                                colorByte(component(col, i, 2))}
                                  : std::array<std::uint8_t, 3>{255, 255, 255});
    }
  }
  if (!merged.allNormals) merged.normals.clear();
  for (std::array<int, 3> t : primitiveTriangles(idx, prim.mode)) {
    if (mirrored) std::swap(t[1], t[2]);
    merged.mesh.triangles.push_back({base + t[0], base + t[1], base + t[2]});
  }
}

}  // namespace

IndexedMesh readGltf(std::string_view data, const std::string& name, MeshAttributes& attributes) {
  // 1. Parse. External files only from the folder of an existing file `name`.
  if (data.size() > UINT_MAX)
    throw InputError(name + ": glTF files of 4 GiB or more are not supported");
  Folder folder;
  std::error_code ec;
  if (fs::is_regular_file(name, ec))
    folder.root = fs::weakly_canonical(fs::absolute(name, ec).parent_path(), ec);
  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks({&fileExists, &expandPath, &readWholeFile, &refuseWrite, &folder});
  loader.SetImageLoader(&skipImage, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  const bool binary = data.size() >= 4 && data.substr(0, 4) == "glTF";
  const std::string baseDir = folder.root.string();
  const bool ok =
      binary ? loader.LoadBinaryFromMemory(&model, &err, &warn,
                                           reinterpret_cast<const unsigned char*>(data.data()),
                                           static_cast<unsigned int>(data.size()), baseDir)
             : loader.LoadASCIIFromString(&model, &err, &warn, data.data(),
                                          static_cast<unsigned int>(data.size()), baseDir);
  if (!ok)
    throw InputError(name + ": " + (binary ? "broken GLB file: " : "broken glTF file: ") +
                     firstLine(err));

  // 2. The budget: 32 bytes per byte of the file and of the external buffers it names.
  std::uint64_t inputBytes = data.size();
  for (const tinygltf::Buffer& b : model.buffers)
    if (!b.uri.empty() && !tinygltf::IsDataURI(b.uri)) inputBytes += b.data.size();
  const std::uint64_t maxBytes = kMaxResultBytesPerInputByte * inputBytes;

  // 3. Every primitive of every mesh instance.
  MergedMesh merged;
  std::size_t primitives = 0;
  for (const Instance& instance : sceneInstances(model, name)) {
    const tinygltf::Mesh& mesh = model.meshes[instance.mesh];
    for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
      try {
        addPrimitive(model, mesh.primitives[p], instance, name, maxBytes, merged);
        ++primitives;
      } catch (const Unsupported& u) {
        if (attributes.warnings.size() < 20) {
          attributes.warnings.push_back("glTF mesh " + std::to_string(instance.mesh) +
                                        " primitive " + std::to_string(p) +
                                        " skipped: " + u.reason);
        }
      }
    }
  }
  if (primitives == 0 && merged.mesh.triangles.empty()) {
    throw InputError(
        name + ": no triangle primitive in the scene" +
        (attributes.warnings.empty() ? std::string() : " (" + attributes.warnings.front() + ")"));
  }
  if (merged.anyColors) attributes.vertexColors = std::move(merged.colors);
  if (merged.allNormals) attributes.vertexNormals = std::move(merged.normals);
  return std::move(merged.mesh);
}

void writeGltf(std::ostream& out, const IndexedMesh& mesh, const MeshAttributes& attributes,
               bool binary, const std::string& name) {
  const std::size_t n = mesh.numVertices();
  const bool normals = attributes.vertexNormals.size() == n && n > 0;
  const bool colors = attributes.vertexColors.size() == n && n > 0;
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "symremesh";
  tinygltf::Buffer buffer;
  auto append = [&buffer](const void* bytes, std::size_t size) {
    const auto* b = static_cast<const unsigned char*>(bytes);
    buffer.data.insert(buffer.data.end(), b, b + size);
  };
  // One buffer view and one accessor per attribute, each 4-byte aligned.
  auto addView = [&](std::size_t offset, int target) {
    tinygltf::BufferView v;
    v.buffer = 0;
    v.byteOffset = offset;
    v.byteLength = buffer.data.size() - offset;
    v.target = target;
    model.bufferViews.push_back(v);
    return static_cast<int>(model.bufferViews.size() - 1);
  };
  auto addAccessor = [&](int view, int componentType, int type, std::size_t count) {
    tinygltf::Accessor a;
    a.bufferView = view;
    a.byteOffset = 0;
    a.componentType = componentType;
    a.type = type;
    a.count = count;
    model.accessors.push_back(a);
    return static_cast<int>(model.accessors.size() - 1);
  };
  tinygltf::Primitive prim;
  prim.mode = TINYGLTF_MODE_TRIANGLES;
  // Positions, with the bounds the specification requires.
  std::size_t offset = buffer.data.size();
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(0.0f), hi = lo;
  for (std::size_t v = 0; v < n; ++v) {
    const Eigen::Vector3f p = mesh.positions[v].cast<float>();
    lo = v == 0 ? p : Eigen::Vector3f(lo.cwiseMin(p));
    hi = v == 0 ? p : Eigen::Vector3f(hi.cwiseMax(p));
    append(p.data(), 12);
  }
  prim.attributes["POSITION"] = addAccessor(addView(offset, TINYGLTF_TARGET_ARRAY_BUFFER),
                                            TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, n);
  model.accessors.back().minValues = {lo.x(), lo.y(), lo.z()};
  model.accessors.back().maxValues = {hi.x(), hi.y(), hi.z()};
  if (normals) {
    offset = buffer.data.size();
    for (const Vec3f& v : attributes.vertexNormals) append(v.data(), 12);
    prim.attributes["NORMAL"] = addAccessor(addView(offset, TINYGLTF_TARGET_ARRAY_BUFFER),
                                            TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, n);
  }
  if (colors) {
    // Floats: unsigned-byte VEC3 elements would break the 4-byte alignment of vertex attributes.
    offset = buffer.data.size();
    for (const auto& c : attributes.vertexColors) {
      const float rgb[3] = {c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f};
      append(rgb, 12);
    }
    prim.attributes["COLOR_0"] = addAccessor(addView(offset, TINYGLTF_TARGET_ARRAY_BUFFER),
                                             TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, n);
  }
  offset = buffer.data.size();
  for (const auto& t : mesh.triangles) {
    const std::uint32_t tri[3] = {static_cast<std::uint32_t>(t[0]),
                                  static_cast<std::uint32_t>(t[1]),
                                  static_cast<std::uint32_t>(t[2])};
    append(tri, 12);
  }
  prim.indices =
      addAccessor(addView(offset, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
                  TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, 3 * mesh.numFaces());
  model.buffers.push_back(std::move(buffer));
  tinygltf::Mesh m;
  m.primitives.push_back(prim);
  model.meshes.push_back(m);
  tinygltf::Node node;
  node.mesh = 0;
  model.nodes.push_back(node);
  tinygltf::Scene scene;
  scene.nodes.push_back(0);
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, out, false, binary)) {
    throw OutputError(name + ": cannot write the glTF file");
  }
}

}  // namespace symremesh
