// The Python module's calls into the pipeline, free of pybind11 and of CGAL (module.cpp includes
// only this): options come as a JSON object keyed by the CLI's option names ("max_planes" for
// --max-planes) and fill the same Options structs the CLI fills; their validate() judges them.
#pragma once

#include "symremesh/core/plane.h"
#include "symremesh/core/progress.h"
#include "symremesh/core/types.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace symremesh::python {

// Where the planes of a run come from (the Python `planes=` argument).
enum class PlaneChoice {
  kNone,    // planes=None: plain VSA
  kDetect,  // planes="detect"
  kGiven,   // a list of planes (or a planes file, read here)
};

struct RunCall {
  PlaneChoice planeChoice = PlaneChoice::kNone;
  nlohmann::json givenPlanes = nlohmann::json::array();  // kGiven: planes-file dicts
  std::string planesFile;  // kGiven: a planes file to read instead ("" = none)
  nlohmann::json options = nlohmann::json::object();  // keyword options by CLI name
  bool remesh = true;                                 // false: detect only
  std::string input;   // run(): the mesh file; remesh(): names the mesh in the report
  std::string output;  // run(): the mesh file to write ("" for in-memory calls)
};

struct RunOutput {
  nlohmann::json report;         // the same document as --report
  nlohmann::json planes;         // the planes used (or detected), planes-file dicts
  IndexedMesh mesh;              // the simplified mesh (empty for detect)
  std::vector<int> proxyOfFace;  // per face of `mesh`
};

// Runs the pipeline on `mesh` (or, when null, on the file call.input). Throws the typed errors of
// core/errors.h; UsageError for an unknown option, a value of the wrong type or out of range.
RunOutput runCall(const IndexedMesh* mesh, const RunCall& call, const ProgressCallback& progress);

// The CLI's `evaluate` on two meshes: the same JSON document. Options: samples, seed,
// pair_tolerance, support_distance, threads.
nlohmann::json evaluateCall(const IndexedMesh& original, const IndexedMesh& result,
                            const nlohmann::json& planes, const nlohmann::json& options);

// Checks that a plane list is a valid planes-file "planes" array; returns it canonical (all
// fields).
nlohmann::json checkPlanes(const nlohmann::json& planes);

// The CLI's batch mode pieces that the Python batch (symremesh.batch) shares, so that both name
// and check files alike: the mesh files of files and folders (folders sorted, non-recursive), a
// {name} template for one input, a file's summary entry from its report, the output-path check
// (OutputError for a missing folder, or an existing file without overwrite).
std::vector<std::string> expandInputsCall(const std::vector<std::string>& inputs);
std::string expandTemplateCall(const std::string& pattern, const std::string& input);
nlohmann::json batchItemSummaryCall(const nlohmann::json& report);
void checkOutputPathCall(const std::string& path, bool overwrite);

}  // namespace symremesh::python
