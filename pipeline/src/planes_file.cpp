#include "symremesh/pipeline/planes_file.h"

#include "symremesh/core/errors.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

namespace symremesh {

std::vector<SymmetryPlane> parsePlanes(const nlohmann::json& doc, const std::string& path) {
  if (!doc.is_object() || !doc.contains("planes") || !doc["planes"].is_array()) {
    throw InputError(path + ": planes file needs an object with a \"planes\" array");
  }
  std::vector<SymmetryPlane> planes;
  int index = 0;
  for (const auto& p : doc["planes"]) {
    const std::string where = path + ": plane " + std::to_string(index++);
    if (!p.is_object()) throw InputError(where + " is not an object");
    if (!p.contains("normal") || !p["normal"].is_array() || p["normal"].size() != 3) {
      throw InputError(where + ": \"normal\" must be an array of 3 numbers");
    }
    if (!p.contains("offset") || !p["offset"].is_number()) {
      throw InputError(where + ": \"offset\" must be a number");
    }
    Vec3 n;
    for (int k = 0; k < 3; ++k) {
      if (!p["normal"][k].is_number()) throw InputError(where + ": \"normal\" must be numbers");
      n[k] = p["normal"][k].get<double>();
    }
    // The length too must be finite (components of 1e300 are finite, their norm is not), and so
    // must the offset once divided by it.
    const double length = n.norm();
    if (!n.allFinite() || !std::isfinite(length) || length < 1e-12) {
      throw InputError(where + ": normal is zero or not finite");
    }
    const double offset = p["offset"].get<double>();
    if (!std::isfinite(offset / length)) throw InputError(where + ": offset is not finite");
    SymmetryPlane sp;
    sp.plane = Plane(n, offset);
    auto number = [&](const char* key, double fallback) {
      if (!p.contains(key)) return fallback;
      if (!p[key].is_number()) throw InputError(where + ": \"" + key + "\" must be a number");
      return p[key].get<double>();
    };
    sp.score = number("score", 1.0);
    sp.support = number("support", 1.0);
    sp.residual = number("residual", 0.0);
    sp.strength = number("strength", 1.0);
    planes.push_back(std::move(sp));
  }
  return planes;
}

std::vector<SymmetryPlane> parsePlanesText(std::string_view text, const std::string& name) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::exception& e) {
    // "[json.exception.parse_error.101] parse error at line 1, column 1: ...; last read: '...'"
    // without the library's tag and the echo of the input (which may be binary).
    std::string msg = e.what();
    if (const auto tag = msg.find("] "); msg.front() == '[' && tag != std::string::npos)
      msg.erase(0, tag + 2);
    if (const auto echo = msg.find("; last read"); echo != std::string::npos) msg.erase(echo);
    if (msg.size() > 160) msg = msg.substr(0, 157) + "...";
    throw InputError(name + ": malformed JSON: " + msg);
  }
  return parsePlanes(doc, name);
}

std::vector<SymmetryPlane> readPlanesFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path + ": no such file");
  if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open for reading");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(path + ": read error");
  return parsePlanesText(text, path);
}

nlohmann::json planesToJson(const std::vector<SymmetryPlane>& planes) {
  nlohmann::json arr = nlohmann::json::array();
  for (const SymmetryPlane& p : planes) {
    const Vec3& n = p.plane.normal();
    arr.push_back({{"normal", {n.x(), n.y(), n.z()}},
                   {"offset", p.plane.offset()},
                   {"score", p.score},
                   {"strength", p.strength},
                   {"support", p.support},
                   {"residual", p.residual}});
  }
  return arr;
}

SymmetryPlane parsePlaneArgument(const std::string& text) {
  std::istringstream in(text);
  double v[4];
  char comma = ',';
  for (int k = 0; k < 4; ++k) {
    if (k > 0) in >> comma;
    in >> v[k];
    if (!in || comma != ',') throw UsageError("--plane '" + text + "': expected nx,ny,nz,d");
  }
  in >> std::ws;
  if (!in.eof()) throw UsageError("--plane '" + text + "': expected nx,ny,nz,d");
  const Vec3 n(v[0], v[1], v[2]);
  if (!n.allFinite() || n.norm() < 1e-12 || !std::isfinite(v[3])) {
    throw UsageError("--plane '" + text + "': the normal must be finite and non-zero");
  }
  SymmetryPlane sp;
  sp.plane = Plane(n, v[3]);
  return sp;
}

}  // namespace symremesh
