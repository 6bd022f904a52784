// The planes file: the contract between detect and remesh, and part of the user interface
// (docs/planes-file.md). {"planes": [{"normal": [nx, ny, nz], "offset": d, "score": s,
// "strength": g, "support": f, "residual": r, ...}], ...}: unit normal, the plane {x : n·x = d}
// in the input mesh's coordinates, sorted by strength (detect's ranking measure); extra fields
// are allowed and ignored on reading.
#pragma once

#include "symremesh/core/plane.h"

#include <nlohmann/json.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace symremesh {

// Reads a planes file; malformed JSON, a missing field or a zero normal is an InputError naming
// the file and the plane. Per-face support is not stored in the file.
std::vector<SymmetryPlane> readPlanesFile(const std::string& path);

// Parses the text of a planes file held in memory (the implementation behind readPlanesFile; the
// fuzz target calls it directly); `name` names it in messages.
std::vector<SymmetryPlane> parsePlanesText(std::string_view text, const std::string& name);

// Parses a planes document (the `path` only names it in messages).
std::vector<SymmetryPlane> parsePlanes(const nlohmann::json& doc, const std::string& path);

// The JSON array of planes (normal, offset, score, strength, support, residual).
nlohmann::json planesToJson(const std::vector<SymmetryPlane>& planes);

// Parses "nx,ny,nz,d" as given to --plane; throws UsageError.
SymmetryPlane parsePlaneArgument(const std::string& text);

}  // namespace symremesh
