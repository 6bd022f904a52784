// Mesh readers: OBJ, PLY (ASCII / binary little and big endian; `face` lists and Stanford
// `tristrips`), OFF, STL (ASCII / binary). Hand-written so that every failure is a one-line
// message naming the file and the problem, and so that large files parse quickly (from_chars).
// Files come from strangers: a count in a header is only a claim, checked against the bytes that
// follow before anything is reserved for it (a 250-byte PLY may declare four billion vertices),
// and every value read from the data is range-checked before it is converted to an integer.
#include "gltf_io.h"
#include "symremesh/core/errors.h"
#include "symremesh/pipeline/mesh_io.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string_view>

namespace fs = std::filesystem;

namespace symremesh {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// A colour channel as a byte, rounded; out-of-range values saturate.
std::uint8_t colorByte(double v) {
  if (std::isnan(v)) return 0;
  return static_cast<std::uint8_t>(std::clamp(v, 0.0, 255.0) + 0.5);
}

// Vertex indices are ints everywhere downstream.
constexpr std::uint64_t kMaxVertices = INT_MAX;

// The error for a header count the rest of the file cannot hold; `what` is the plural noun.
[[noreturn]] void failDeclaredCount(const std::string& name, std::uint64_t declared,
                                    const std::string& what, std::uint64_t most) {
  throw InputError(name + ": header declares " + std::to_string(declared) + " " + what +
                   " but the file holds at most " + std::to_string(most));
}

// Checks `declared` records of at least `recordBytes` bytes each against `available` bytes, then
// takes them from `available`.
void takeDeclared(const std::string& name, std::uint64_t declared, std::uint64_t recordBytes,
                  const std::string& what, std::uint64_t& available) {
  if (recordBytes == 0) return;
  const std::uint64_t most = available / recordBytes;
  if (declared > most) failDeclaredCount(name, declared, what, most);
  available -= declared * recordBytes;
}

// Text of the file quoted in a message: at most `max` characters, anything but printable ASCII
// as '?', so that a file cannot put control sequences on the user's terminal.
std::string shown(std::string_view text, std::size_t max = 20) {
  std::string out(text.substr(0, max));
  for (char& c : out)
    if (c < 32 || c > 126) c = '?';
  return out;
}

// A number for a message: integers as such, anything else (1e300, NaN) as printf's %g does.
std::string numberText(double v) {
  if (std::abs(v) < 1e15 && v == std::floor(v)) return std::to_string(static_cast<long long>(v));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// ---------------------------------------------------------------------------------------------
// A cursor over the file's text with number parsing; errors carry the line number.
class TextCursor {
 public:
  TextCursor(std::string_view text, const std::string& name) : text_(text), name_(name) {}

  bool atEnd() const { return pos_ >= text_.size(); }
  std::size_t remaining() const { return text_.size() - std::min(pos_, text_.size()); }

  // Skips spaces and tabs (not newlines).
  void skipBlanks() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t' || text_[pos_] == '\r'))
      ++pos_;
  }
  // Skips any whitespace including newlines, and '#' comments when `comments`.
  void skipSpace(bool comments) {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == '\n') {
        ++line_;
        ++pos_;
      } else if (c == ' ' || c == '\t' || c == '\r') {
        ++pos_;
      } else if (comments && c == '#') {
        skipLine();
      } else {
        break;
      }
    }
  }
  void skipLine() {
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    if (pos_ < text_.size()) {
      ++pos_;
      ++line_;
    }
  }
  bool atLineEnd() {
    skipBlanks();
    return pos_ >= text_.size() || text_[pos_] == '\n' || text_[pos_] == '#';
  }
  std::string_view token() {
    skipBlanks();
    const std::size_t b = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    return text_.substr(b, pos_ - b);
  }
  double number() {
    skipBlanks();
    double v = 0.0;
    const char* b = text_.data() + pos_;
    const char* e = text_.data() + text_.size();
    auto [ptr, ec] = std::from_chars(b, e, v);
    if (ec == std::errc::result_out_of_range) {
      v = std::strtod(std::string(b, std::min<std::size_t>(e - b, 64)).c_str(), nullptr);
    } else if (ec != std::errc()) {
      // from_chars does not accept "nan"/"inf" spelled with a sign or case variants: try strtod.
      const std::string_view tok = peekToken();
      const std::string low = lower(std::string(tok));
      if (low.find("nan") != std::string::npos || low.find("inf") != std::string::npos) {
        throw InputError(name_ + ": line " + std::to_string(line_) +
                         ": coordinate is NaN or infinite");
      }
      fail("expected a number, found '" + shown(tok) + "'");
    }
    pos_ = static_cast<std::size_t>(ptr - text_.data());
    return v;
  }
  long long integer() {
    skipBlanks();
    long long v = 0;
    const char* b = text_.data() + pos_;
    const char* e = text_.data() + text_.size();
    if (b < e && *b == '+') ++b;
    auto [ptr, ec] = std::from_chars(b, e, v);
    if (ec != std::errc()) fail("expected an integer, found '" + shown(peekToken()) + "'");
    pos_ = static_cast<std::size_t>(ptr - text_.data());
    return v;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(name_ + ": line " + std::to_string(line_) + ": " + what);
  }
  std::size_t position() const { return pos_; }

 private:
  std::string_view peekToken() const {
    std::size_t e = pos_;
    while (e < text_.size() && !std::isspace(static_cast<unsigned char>(text_[e]))) ++e;
    return text_.substr(pos_, e - pos_);
  }

  std::string_view text_;
  const std::string& name_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
};

// Fans polygon `poly` (vertex indices) into triangles.
void addPolygon(const std::vector<int>& poly, IndexedMesh& mesh) {
  for (std::size_t i = 1; i + 1 < poly.size(); ++i) mesh.triangles.push_back({poly[0], poly[i], poly[i + 1]});
}

// Text: no NUL byte and at most 1 % control characters in the first 64 KiB.
bool isTextContent(std::string_view data) {
  const std::size_t probe = std::min<std::size_t>(data.size(), 1 << 16);
  std::size_t bad = 0;
  for (std::size_t i = 0; i < probe; ++i) {
    const unsigned char c = static_cast<unsigned char>(data[i]);
    if (c == 0) return false;
    if (c < 9 || (c > 13 && c < 32)) ++bad;
  }
  return bad * 100 <= probe;
}

void requireTextContent(std::string_view data, const std::string& name, const char* format) {
  if (!isTextContent(data)) {
    throw InputError(name + ": not a text " + format + " file (binary data)");
  }
}

// ---------------------------------------------------------------------------------------------
// OBJ: `v x y z [r g b]` (colours from 0 to 1, kept when every vertex has them) and `vn` normals
// referenced by `f v//vn` or `f v/vt/vn` (averaged per vertex, kept when every corner has one).
IndexedMesh readObj(std::string_view data, const std::string& name, MeshAttributes& attributes) {
  requireTextContent(data, name, "OBJ");
  IndexedMesh mesh;
  TextCursor in(data, name);
  std::vector<int> poly;
  std::size_t unknownLines = 0;
  bool colorsBroken = false;         // a vertex without a colour
  std::vector<Vec3f> normals;        // the vn lines
  std::vector<Vec3f> normalSums;     // per vertex, of its corners' normals
  bool normalsBroken = false;        // a corner without a normal
  while (true) {
    in.skipSpace(true);
    if (in.atEnd()) break;
    const std::string_view key = in.token();
    if (key == "v") {
      const double x = in.number(), y = in.number(), z = in.number();
      if (mesh.positions.size() >= kMaxVertices) in.fail("more than 2^31 - 1 vertices");
      // Up to four more numbers: `w`, or `r g b`.
      double extra[4];
      int extras = 0;
      while (extras < 4 && !in.atLineEnd()) {
        const std::string_view tok = in.token();
        auto [ptr, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), extra[extras]);
        if (ec != std::errc() || ptr != tok.data() + tok.size()) break;
        ++extras;
      }
      const bool colored = extras >= 3;
      if (colored && !colorsBroken && attributes.vertexColors.size() == mesh.positions.size()) {
        attributes.vertexColors.push_back({colorByte(255.0 * extra[0]), colorByte(255.0 * extra[1]),
                                           colorByte(255.0 * extra[2])});
      } else {
        colorsBroken = true;
      }
      mesh.positions.emplace_back(x, y, z);
    } else if (key == "vn") {
      const double x = in.number(), y = in.number(), z = in.number();
      normals.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
    } else if (key == "f") {
      poly.clear();
      while (!in.atLineEnd()) {
        const std::string_view tok = in.token();
        long long idx = 0;
        auto [ptr, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), idx);
        if (ec != std::errc() || (ptr != tok.data() + tok.size() && *ptr != '/')) {
          in.fail("bad face index '" + shown(tok) + "'");
        }
        const long long n = static_cast<long long>(mesh.positions.size());
        const long long resolved = idx < 0 ? n + idx : idx - 1;
        if (idx == 0 || resolved < 0 || resolved >= n) {
          in.fail("face index " + std::to_string(idx) + " out of range (" + std::to_string(n) +
                  " vertices so far)");
        }
        poly.push_back(static_cast<int>(resolved));
        // The normal index after the second slash, if any.
        const std::size_t second = tok.find('/', tok.find('/') + 1);
        long long ni = 0;
        const bool hasNormal =
            tok.find('/') != std::string_view::npos && second != std::string_view::npos &&
            std::from_chars(tok.data() + second + 1, tok.data() + tok.size(), ni).ec == std::errc();
        const long long nn = static_cast<long long>(normals.size());
        const long long nresolved = ni < 0 ? nn + ni : ni - 1;
        if (!hasNormal || nresolved < 0 || nresolved >= nn) {
          normalsBroken = true;
        } else if (!normalsBroken) {
          if (normalSums.size() < mesh.positions.size()) normalSums.resize(mesh.positions.size(), Vec3f::Zero());
          normalSums[resolved] += normals[nresolved];
        }
      }
      if (poly.size() < 3) in.fail("face with fewer than 3 vertices");
      addPolygon(poly, mesh);
    } else if (key == "vt" || key == "vp" || key == "g" || key == "o" || key == "s" ||
               key == "usemtl" || key == "mtllib" || key == "l" || key == "p" || key == "cstype" ||
               key == "deg" || key == "curv" || key == "surf" || key == "parm" || key == "end" ||
               key == "mg" || key == "bevel" || key == "c_interp" || key == "d_interp" ||
               key == "lod" || key == "shadow_obj" || key == "trace_obj" || key == "usemap" ||
               key == "maplib") {
      // Attributes we do not need.
    } else {
      ++unknownLines;
      if (unknownLines > 1000 && mesh.positions.empty()) {
        throw InputError(name + ": not an OBJ file (no vertex lines)");
      }
    }
    in.skipLine();
  }
  if (colorsBroken) attributes.vertexColors.clear();
  if (!normalsBroken && !normalSums.empty()) {
    normalSums.resize(mesh.positions.size(), Vec3f::Zero());
    for (Vec3f& n : normalSums) n = n.allFinite() && n.norm() > 0.0f ? n.normalized() : Vec3f::Zero();
    attributes.vertexNormals = std::move(normalSums);
  }
  return mesh;
}

// ---------------------------------------------------------------------------------------------
// PLY
enum class PlyType { kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64 };

PlyType parsePlyType(const std::string& t, const std::string& name) {
  if (t == "char" || t == "int8") return PlyType::kInt8;
  if (t == "uchar" || t == "uint8") return PlyType::kUint8;
  if (t == "short" || t == "int16") return PlyType::kInt16;
  if (t == "ushort" || t == "uint16") return PlyType::kUint16;
  if (t == "int" || t == "int32") return PlyType::kInt32;
  if (t == "uint" || t == "uint32") return PlyType::kUint32;
  if (t == "float" || t == "float32") return PlyType::kFloat32;
  if (t == "double" || t == "float64") return PlyType::kFloat64;
  throw InputError(name + ": unknown PLY property type '" + shown(t) + "'");
}

std::size_t plySize(PlyType t) {
  switch (t) {
    case PlyType::kInt8: case PlyType::kUint8: return 1;
    case PlyType::kInt16: case PlyType::kUint16: return 2;
    case PlyType::kInt32: case PlyType::kUint32: case PlyType::kFloat32: return 4;
    case PlyType::kFloat64: return 8;
  }
  return 0;
}

struct PlyProperty {
  std::string name;
  bool isList = false;
  PlyType countType = PlyType::kUint8;
  PlyType type = PlyType::kFloat32;
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

// The plural noun of an element in messages.
std::string plyNoun(const std::string& element) {
  if (element == "vertex") return "vertices";
  if (element == "face") return "faces";
  if (element == "tristrips") return "triangle strips";
  return "'" + shown(element) + "' elements";
}

// The property holding the vertex indices of a face or tristrips element, or -1.
int plyIndexList(const PlyElement& e) {
  int found = -1;
  for (int i = 0; i < static_cast<int>(e.properties.size()); ++i) {
    const PlyProperty& p = e.properties[i];
    if (p.isList && (p.name == "vertex_indices" || p.name == "vertex_index")) found = i;
  }
  return found;
}

// The fewest bytes a record of `e` can take. Binary: the size of each scalar and list count and,
// for a face's index list, of three indices. Text: a character and a separator per number.
std::uint64_t plyRecordMinBytes(const PlyElement& e, bool ascii) {
  const int faceList = e.name == "face" ? plyIndexList(e) : -1;
  std::uint64_t bytes = 0;
  for (int i = 0; i < static_cast<int>(e.properties.size()); ++i) {
    const PlyProperty& p = e.properties[i];
    const std::uint64_t items = i == faceList ? 3 : 0;
    if (ascii) {
      bytes += 2 * (1 + items);
    } else {
      bytes += p.isList ? plySize(p.countType) + items * plySize(p.type) : plySize(p.type);
    }
  }
  return bytes;
}

// Reads binary scalars of any PLY type with the file's byte order.
class BinaryCursor {
 public:
  BinaryCursor(std::string_view data, std::size_t pos, bool bigEndian, const std::string& name)
      : data_(data), pos_(pos), swap_(bigEndian), name_(name) {}

  std::size_t remaining() const { return data_.size() - pos_; }
  double read(PlyType t) {
    const std::size_t n = plySize(t);
    if (n > remaining()) throw InputError(name_ + ": truncated binary PLY data");
    unsigned char b[8];
    std::memcpy(b, data_.data() + pos_, n);
    pos_ += n;
    if (swap_) std::reverse(b, b + n);
    switch (t) {
      case PlyType::kInt8: { std::int8_t v; std::memcpy(&v, b, 1); return v; }
      case PlyType::kUint8: return b[0];
      case PlyType::kInt16: { std::int16_t v; std::memcpy(&v, b, 2); return v; }
      case PlyType::kUint16: { std::uint16_t v; std::memcpy(&v, b, 2); return v; }
      case PlyType::kInt32: { std::int32_t v; std::memcpy(&v, b, 4); return v; }
      case PlyType::kUint32: { std::uint32_t v; std::memcpy(&v, b, 4); return v; }
      case PlyType::kFloat32: { float v; std::memcpy(&v, b, 4); return v; }
      case PlyType::kFloat64: { double v; std::memcpy(&v, b, 8); return v; }
    }
    return 0.0;
  }
  void skip(std::uint64_t bytes) {
    if (bytes > remaining()) throw InputError(name_ + ": truncated binary PLY data");
    pos_ += bytes;
  }

 private:
  std::string_view data_;
  std::size_t pos_;
  bool swap_;
  const std::string& name_;
};

std::vector<PlyElement> parsePlyHeader(std::string_view header, const std::string& name,
                                       std::string& format) {
  std::istringstream in{std::string(header)};
  std::string line;
  std::vector<PlyElement> elements;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if (key == "format") {
      ls >> format;
    } else if (key == "element") {
      PlyElement e;
      long long count = -1;
      ls >> e.name >> count;
      if (!ls || count < 0) {
        throw InputError(name + ": bad PLY element line '" + shown(line, 60) + "'");
      }
      e.count = static_cast<std::uint64_t>(count);
      elements.push_back(e);
    } else if (key == "property") {
      if (elements.empty()) throw InputError(name + ": PLY property before any element");
      PlyProperty p;
      std::string t;
      ls >> t;
      if (t == "list") {
        std::string ct, it;
        ls >> ct >> it >> p.name;
        p.isList = true;
        p.countType = parsePlyType(ct, name);
        p.type = parsePlyType(it, name);
      } else {
        p.type = parsePlyType(t, name);
        ls >> p.name;
      }
      if (!ls) throw InputError(name + ": bad PLY property line '" + shown(line, 60) + "'");
      elements.back().properties.push_back(p);
    }
  }
  return elements;
}

IndexedMesh readPly(std::string_view data, const std::string& name, MeshAttributes* attributes) {
  // 1. Header.
  if (data.substr(0, 3) != "ply") throw InputError(name + ": not a PLY file (missing 'ply' magic)");
  const std::size_t headerEnd = data.find("end_header");
  if (headerEnd == std::string_view::npos) throw InputError(name + ": PLY header has no end_header");
  std::size_t bodyStart = data.find('\n', headerEnd);
  if (bodyStart == std::string_view::npos) bodyStart = data.size(); else ++bodyStart;
  std::string format;
  const std::vector<PlyElement> elements = parsePlyHeader(data.substr(0, headerEnd), name, format);
  const bool ascii = format == "ascii";
  const bool big = format == "binary_big_endian";
  if (!ascii && !big && format != "binary_little_endian") {
    throw InputError(name + ": unknown PLY format '" + shown(format) + "'");
  }

  // 2. Every element count against the bytes after the header, before anything is reserved (the
  //    last number of a text body needs no separator, hence the one byte more).
  std::uint64_t available = data.size() - bodyStart + (ascii ? 1 : 0);
  std::uint64_t declaredVertices = 0;
  for (const PlyElement& e : elements) {
    takeDeclared(name, e.count, plyRecordMinBytes(e, ascii), plyNoun(e.name), available);
    if (e.name == "vertex") declaredVertices += e.count;
  }
  if (declaredVertices > kMaxVertices) {
    throw InputError(name + ": header declares " + std::to_string(declaredVertices) +
                     " vertices, more than the 2^31 - 1 supported");
  }

  // 3. Body.
  IndexedMesh mesh;
  bool haveVertices = false;
  TextCursor text(ascii ? data.substr(bodyStart) : std::string_view(), name);
  BinaryCursor bin(data, bodyStart, big, name);
  auto readValue = [&](PlyType t) {
    if (!ascii) return bin.read(t);
    text.skipSpace(false);
    if (text.atEnd()) throw InputError(name + ": truncated ASCII PLY data");
    return text.number();
  };
  // A list's length, checked against the bytes left for its entries.
  auto readListLength = [&](const PlyProperty& prop) {
    const double value = readValue(prop.countType);
    const double room = ascii ? static_cast<double>((text.remaining() + 1) / 2)
                              : static_cast<double>(bin.remaining() / plySize(prop.type));
    if (!(value >= 0.0) || value != std::floor(value)) {
      throw InputError(name + ": bad PLY list length " + numberText(value));
    }
    if (value > room) {
      throw InputError(name + ": truncated " + (ascii ? "ASCII" : "binary") +
                       " PLY data (a list of " + numberText(value) + " entries)");
    }
    return static_cast<std::size_t>(value);
  };
  std::vector<int> poly;
  for (const PlyElement& e : elements) {
    if (e.properties.empty()) continue;  // records of no bytes
    const bool isVertex = e.name == "vertex";
    const bool isFace = e.name == "face";
    const bool isStrip = e.name == "tristrips";
    const int ilist = isFace || isStrip ? plyIndexList(e) : -1;
    int ix = -1, iy = -1, iz = -1, iid = -1, ired = -1, igreen = -1, iblue = -1;
    std::array<int, 3> vcolor{-1, -1, -1}, vnormal{-1, -1, -1};
    for (int i = 0; i < static_cast<int>(e.properties.size()); ++i) {
      const auto& p = e.properties[i];
      if (isVertex && !p.isList && p.name == "x") ix = i;
      if (isVertex && !p.isList && p.name == "y") iy = i;
      if (isVertex && !p.isList && p.name == "z") iz = i;
      if (isVertex && !p.isList) {
        for (int k = 0; k < 3; ++k) {
          if (p.name == std::array<const char*, 3>{"red", "green", "blue"}[k]) vcolor[k] = i;
          if (p.name == std::array<const char*, 3>{"nx", "ny", "nz"}[k]) vnormal[k] = i;
        }
      }
      if (isFace && attributes && !p.isList) {
        if (!attributes->faceIdName.empty() && p.name == attributes->faceIdName) iid = i;
        if (p.name == "red") ired = i;
        if (p.name == "green") igreen = i;
        if (p.name == "blue") iblue = i;
      }
    }
    if (isVertex && (ix < 0 || iy < 0 || iz < 0)) throw InputError(name + ": PLY vertex element lacks x, y or z");
    if ((isFace || isStrip) && ilist < 0) throw InputError(name + ": PLY " + e.name + " element lacks vertex_indices");
    if (isVertex) {
      mesh.positions.reserve(mesh.positions.size() + e.count);
      haveVertices = true;
    }
    const bool faceColors = ired >= 0 && igreen >= 0 && iblue >= 0;
    const bool vertexColors = isVertex && attributes && vcolor[0] >= 0 && vcolor[1] >= 0 && vcolor[2] >= 0;
    const bool vertexNormals = isVertex && attributes && vnormal[0] >= 0 && vnormal[1] >= 0 && vnormal[2] >= 0;
    const bool readFaceScalars = iid >= 0 || faceColors;
    for (std::uint64_t r = 0; r < e.count; ++r) {
      Vec3 p = Vec3::Zero();
      std::array<std::uint8_t, 3> vertexColor{0, 0, 0};
      Vec3f vertexNormal = Vec3f::Zero();
      const std::size_t firstTriangle = mesh.triangles.size();
      double faceId = 0.0;
      std::array<std::uint8_t, 3> color{0, 0, 0};
      for (int i = 0; i < static_cast<int>(e.properties.size()); ++i) {
        const PlyProperty& prop = e.properties[i];
        if (!prop.isList) {
          if (!ascii && !isVertex && !readFaceScalars) {
            bin.skip(plySize(prop.type));
            continue;
          }
          const double v = readValue(prop.type);
          if (isFace) {
            if (i == iid) faceId = v;
            if (i == ired) color[0] = colorByte(v);
            if (i == igreen) color[1] = colorByte(v);
            if (i == iblue) color[2] = colorByte(v);
            continue;
          }
          if (i == ix) p.x() = v;
          else if (i == iy) p.y() = v;
          else if (i == iz) p.z() = v;
          for (int k = 0; k < 3; ++k) {
            // Integer channels are bytes; float channels run from 0 to 1.
            const bool unit = prop.type == PlyType::kFloat32 || prop.type == PlyType::kFloat64;
            if (i == vcolor[k]) vertexColor[k] = colorByte(unit ? 255.0 * v : v);
            if (i == vnormal[k]) vertexNormal[k] = std::isfinite(v) ? static_cast<float>(v) : 0.0f;
          }
          continue;
        }
        const std::size_t count = readListLength(prop);
        if (i != ilist) {
          if (ascii) {
            for (std::size_t k = 0; k < count; ++k) readValue(prop.type);
          } else {
            bin.skip(count * plySize(prop.type));
          }
          continue;
        }
        poly.clear();
        poly.reserve(count);
        for (std::size_t k = 0; k < count; ++k) {
          const double idx = readValue(prop.type);
          if (isStrip && idx == -1) {
            poly.push_back(-1);
            continue;
          }
          if (!haveVertices || !(idx >= 0) || idx >= static_cast<double>(mesh.positions.size()) ||
              idx != std::floor(idx)) {
            throw InputError(name + ": face index " + numberText(idx) + " out of range (" +
                             std::to_string(mesh.positions.size()) + " vertices)");
          }
          poly.push_back(static_cast<int>(idx));
        }
        if (isFace) {
          if (poly.size() < 3) throw InputError(name + ": PLY face with fewer than 3 vertices");
          addPolygon(poly, mesh);
        } else {
          // Triangle strips with -1 restarts; odd triangles are flipped to keep the orientation.
          std::size_t start = 0;
          for (std::size_t k = 0; k <= poly.size(); ++k) {
            if (k == poly.size() || poly[k] == -1) {
              for (std::size_t j = start; j + 2 < k; ++j) {
                const int a = poly[j], b = poly[j + 1], c = poly[j + 2];
                if (((j - start) & 1) == 0) mesh.triangles.push_back({a, b, c});
                else mesh.triangles.push_back({b, a, c});
              }
              start = k + 1;
            }
          }
        }
      }
      if (isVertex) {
        mesh.positions.push_back(p);
        if (vertexColors) attributes->vertexColors.push_back(vertexColor);
        if (vertexNormals) attributes->vertexNormals.push_back(vertexNormal);
      }
      if (isFace && attributes) {
        if (iid >= 0 && !(faceId >= INT_MIN && faceId <= INT_MAX && faceId == std::floor(faceId))) {
          throw InputError(name + ": face " + std::to_string(r) + ": " + attributes->faceIdName +
                           " " + numberText(faceId) + " is not an integer");
        }
        for (std::size_t t = firstTriangle; t < mesh.triangles.size(); ++t) {
          if (iid >= 0) attributes->faceIds.push_back(static_cast<int>(faceId));
          if (faceColors) attributes->faceColors.push_back(color);
        }
      }
    }
  }
  return mesh;
}

// ---------------------------------------------------------------------------------------------
IndexedMesh readOff(std::string_view data, const std::string& name) {
  requireTextContent(data, name, "OFF");
  TextCursor in(data, name);
  in.skipSpace(true);
  const std::string_view magic = in.token();
  if (magic.size() < 3 || magic.substr(magic.size() - 3) != "OFF") {
    throw InputError(name + ": not an OFF file (missing OFF header)");
  }
  if (magic != "OFF" && magic != "COFF" && magic != "NOFF" && magic != "CNOFF") {
    throw InputError(name + ": unsupported OFF variant '" + shown(magic) + "'");
  }
  const bool normals = magic.find('N') != std::string_view::npos;
  const bool colors = magic.front() == 'C';
  in.skipSpace(true);
  const long long nv = in.integer();
  in.skipSpace(true);
  const long long nf = in.integer();
  in.skipSpace(true);
  in.integer();  // edge count, unused
  if (nv < 0 || nf < 0) in.fail("negative element counts");
  // A vertex takes at least "0 0 0" and a separator, a face "3 0 1 2" and a separator (the last
  // number of the file needs none, hence the one byte more).
  std::uint64_t available = in.remaining() + 1;
  takeDeclared(name, static_cast<std::uint64_t>(nv), 6, "vertices", available);
  takeDeclared(name, static_cast<std::uint64_t>(nf), 8, "faces", available);
  if (static_cast<std::uint64_t>(nv) > kMaxVertices) in.fail("more than 2^31 - 1 vertices");
  IndexedMesh mesh;
  mesh.positions.reserve(static_cast<std::size_t>(nv));
  for (long long i = 0; i < nv; ++i) {
    in.skipSpace(true);
    if (in.atEnd()) throw InputError(name + ": truncated OFF file (vertex " + std::to_string(i) + ")");
    const double x = in.number(), y = in.number(), z = in.number();
    mesh.positions.emplace_back(x, y, z);
    if (normals || colors) in.skipLine();
  }
  std::vector<int> poly;
  for (long long f = 0; f < nf; ++f) {
    in.skipSpace(true);
    if (in.atEnd()) throw InputError(name + ": truncated OFF file (face " + std::to_string(f) + ")");
    const long long n = in.integer();
    if (n < 3) in.fail("face with fewer than 3 vertices");
    if (static_cast<std::uint64_t>(n) > in.remaining() / 2 + 1) {
      in.fail("face of " + std::to_string(n) + " vertices runs past the end of the file");
    }
    poly.clear();
    poly.reserve(static_cast<std::size_t>(n));
    for (long long k = 0; k < n; ++k) {
      const long long idx = in.integer();
      if (idx < 0 || idx >= nv) in.fail("face index " + std::to_string(idx) + " out of range");
      poly.push_back(static_cast<int>(idx));
    }
    addPolygon(poly, mesh);
    in.skipLine();  // optional colour
  }
  return mesh;
}

// ---------------------------------------------------------------------------------------------
IndexedMesh readStl(std::string_view data, const std::string& name) {
  IndexedMesh mesh;
  // Binary STL: 80-byte header, uint32 count, 50 bytes per triangle. A file whose size matches its
  // count is binary even when its header starts with "solid", as some exporters write it.
  const bool text = data.substr(0, 5) == "solid" && isTextContent(data);
  if (data.size() >= 84) {
    std::uint32_t n = 0;
    std::memcpy(&n, data.data() + 80, 4);
    const std::uint64_t expected = 84 + 50ull * n;
    if (data.size() == expected) {
      if (3ull * n > kMaxVertices) throw InputError(name + ": more than 2^31 - 1 vertices");
      mesh.positions.reserve(3ull * n);
      for (std::uint32_t t = 0; t < n; ++t) {
        const char* rec = data.data() + 84 + 50ull * t + 12;
        for (int k = 0; k < 3; ++k) {
          float xyz[3];
          std::memcpy(xyz, rec + 12 * k, 12);
          mesh.positions.emplace_back(xyz[0], xyz[1], xyz[2]);
        }
        const int b = static_cast<int>(3 * t);
        mesh.triangles.push_back({b, b + 1, b + 2});
      }
      return mesh;
    }
    if (!text) {
      if (data.size() < expected) failDeclaredCount(name, n, "triangles", (data.size() - 84) / 50);
      throw InputError(name + ": header declares " + std::to_string(n) +
                       " triangles but the file has " + std::to_string(data.size() - expected) +
                       " bytes more (a corrupt binary STL file)");
    }
  }
  if (!text) {
    if (data.substr(0, 5) == "solid") {
      throw InputError(name + ": not a text STL file (binary data)");
    }
    throw InputError(name + ": not an STL file");
  }
  TextCursor in(data, name);
  std::vector<int> poly;
  while (true) {
    in.skipSpace(false);
    if (in.atEnd()) break;
    const std::string_view key = in.token();
    if (key == "vertex") {
      const double x = in.number(), y = in.number(), z = in.number();
      if (mesh.positions.size() >= kMaxVertices) in.fail("more than 2^31 - 1 vertices");
      poly.push_back(static_cast<int>(mesh.positions.size()));
      mesh.positions.emplace_back(x, y, z);
    } else if (key == "endloop") {
      if (poly.size() < 3) in.fail("facet with fewer than 3 vertices");
      addPolygon(poly, mesh);
      poly.clear();
    }
    in.skipLine();
  }
  return mesh;
}

// The whole file; a file that is not regular (a pipe) is read to its end.
std::string readWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open for reading");
  std::string data;
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > 0) {
    data.resize(static_cast<std::size_t>(size));
    in.read(data.data(), static_cast<std::streamsize>(size));
    data.resize(static_cast<std::size_t>(in.gcount()));
  }
  if (!in.bad()) data.append(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(path + ": read error");
  return data;
}

}  // namespace

MeshFormat meshFormatFromPath(const std::string& path) {
  const std::string ext = lower(fs::path(path).extension().string());
  if (ext == ".obj") return MeshFormat::kObj;
  if (ext == ".ply") return MeshFormat::kPly;
  if (ext == ".off") return MeshFormat::kOff;
  if (ext == ".stl") return MeshFormat::kStl;
  if (ext == ".gltf" || ext == ".glb") return MeshFormat::kGltf;
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw UsageError(path + ": is a directory, not a mesh file");
  if (ext.empty())
    throw UsageError(path +
                     ": no extension to tell the mesh format (use .obj, .ply, .off, .stl, .gltf or .glb)");
  throw UsageError(path + ": unknown mesh format '" + ext + "' (use .obj, .ply, .off, .stl, .gltf or .glb)");
}

IndexedMesh readMesh(std::string_view data, MeshFormat format, const std::string& name) {
  MeshAttributes ignored;
  return readMesh(data, format, name, ignored);
}

IndexedMesh readMesh(std::string_view data, MeshFormat format, const std::string& name,
                     MeshAttributes& attributes) {
  const std::string wantedId = attributes.faceIdName;
  attributes = MeshAttributes{};
  attributes.faceIdName = wantedId;
  if (data.empty()) throw InputError(name + ": empty file");

  IndexedMesh mesh;
  switch (format) {
    case MeshFormat::kObj: mesh = readObj(data, name, attributes); break;
    case MeshFormat::kPly: mesh = readPly(data, name, &attributes); break;
    case MeshFormat::kOff: mesh = readOff(data, name); break;
    case MeshFormat::kStl: mesh = readStl(data, name); break;
    case MeshFormat::kGltf: mesh = readGltf(data, name, attributes); break;
  }

  // Validation common to every format.
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const Vec3& p = mesh.positions[v];
    if (!p.allFinite()) {
      throw InputError(name + ": vertex " + std::to_string(v) +
                       " has a NaN or infinite coordinate");
    }
    if (p.cwiseAbs().maxCoeff() > kMaxCoordinate) {
      throw InputError(name + ": vertex " + std::to_string(v) + " has a coordinate of " +
                       numberText(p.cwiseAbs().maxCoeff()) + ", beyond the " +
                       numberText(kMaxCoordinate) +
                       " symremesh computes with (scale the mesh down)");
    }
  }
  if (attributes.faceIds.size() != mesh.numFaces()) attributes.faceIds.clear();
  if (attributes.faceColors.size() != mesh.numFaces()) attributes.faceColors.clear();
  if (attributes.vertexColors.size() != mesh.numVertices()) attributes.vertexColors.clear();
  if (attributes.vertexNormals.size() != mesh.numVertices()) attributes.vertexNormals.clear();
  // Unit normals or none: a zero or non-finite one (a file's placeholder) drops them all.
  // In double: a float normal of subnormal components has no usable float length.
  for (Vec3f& n : attributes.vertexNormals) {
    const Vec3 d = n.cast<double>();
    const double length = d.norm();
    if (!(std::isfinite(length) && length > 0.0)) {
      attributes.vertexNormals.clear();
      attributes.warnings.push_back("normals of zero length or not finite: normals ignored");
      break;
    }
    n = (d / length).cast<float>();
  }
  if (mesh.triangles.empty()) {
    if (mesh.positions.empty()) throw InputError(name + ": no vertices and no faces");
    throw InputError(name + ": no faces (" + std::to_string(mesh.positions.size()) +
                     " vertices: a point cloud, not a mesh)");
  }
  return mesh;
}

IndexedMesh readMeshFile(const std::string& path) {
  MeshAttributes ignored;
  return readMeshFile(path, ignored);
}

IndexedMesh readMeshFile(const std::string& path, MeshAttributes& attributes) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path + ": no such file");
  if (fs::is_directory(path, ec)) throw InputError(path + ": is a directory, not a mesh file");
  MeshFormat format;
  try {
    format = meshFormatFromPath(path);
  } catch (const UsageError& e) {
    throw InputError(e.what());
  }
  return readMesh(readWholeFile(path), format, path, attributes);
}

}  // namespace symremesh
