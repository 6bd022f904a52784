// Batch runs: `symremesh run` over several inputs or folders with output name templates
// ("out/{name}.ply", {name} = the input's file name without extension). Files run concurrently;
// a failing file is reported and skipped, the others finish; a summary lists every file.
#pragma once

#include "symremesh/pipeline/run.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace symremesh {

struct BatchOptions {
  std::vector<std::string> inputs;  // files and/or folders (a folder contributes its mesh files, sorted)
  RunOptions run;                   // per-file options; its path fields are templates with {name}
  std::string summaryPath;          // summary JSON ("" = <folder of the first output>/summary.json)
  int concurrentFiles = 2;          // files processed at the same time (>= 1)
};

struct BatchItem {
  std::string input;
  std::string output;
  int exitCode = 0;                 // 0 on success, else the ExitCode of the failure
  std::string error;                // the one-line message of a failure
  double seconds = 0.0;
  nlohmann::json summary;           // faces in/out, proxies, rmsd, symmetry error, validity
};

struct BatchResult {
  std::vector<BatchItem> items;     // in input order
  int failed = 0;
  std::string summaryPath;
};

// The mesh files named by `inputs` (folders expanded, non-recursive, .obj/.ply/.off/.stl).
// Throws InputError for a missing path or a folder without meshes.
std::vector<std::string> expandInputs(const std::vector<std::string>& inputs);

// Replaces every {name} in `pattern` by the stem of `input`.
std::string expandTemplate(const std::string& pattern, const std::string& input);

// A file's entry in the summary, from its report: faces in and out, proxies, planes, RMSD,
// symmetry error and validity (the Python batch on Dask writes the same entries).
nlohmann::json batchItemSummary(const nlohmann::json& report);

// Checks the templates and every output path before any work (UsageError / OutputError), then runs.
BatchResult runBatch(const BatchOptions& options, const LogCallback& log = {});

}  // namespace symremesh
