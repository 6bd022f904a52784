// The pipeline of `symremesh run`, `remesh` and `detect`: read → repair → planes (detected, given
// or none) → remesh → attributes → write (atomically) → evaluate → report. The CLI fills RunOptions and prints;
// this function does the work and reports through callbacks.
#pragma once

#include "symremesh/core/plane.h"
#include "symremesh/core/progress.h"
#include "symremesh/detect/detect.h"
#include "symremesh/pipeline/evaluate.h"
#include "symremesh/pipeline/repair.h"
#include "symremesh/remesh/remesh.h"

#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <vector>

namespace symremesh {

enum class PlaneSource {
  kDetect,  // detect the principal planes (the default of `run`)
  kGiven,   // RunOptions::givenPlanes (from --planes FILE and/or --plane)
  kNone,    // plain VSA (--no-symmetry; the default of `remesh` without planes)
};

// What the user asked for: a proxy count, a face count or an approximation error.
enum class TargetKind {
  kProxies,  // --proxies K (RemeshOptions::partition.proxies)
  kFaces,    // --faces F: the collapses stop at F faces
  kError,    // --error E: the fewest faces found whose RMSD is <= E (fraction of the diagonal): a
             // first budget and at most one correction, on one partition
};

struct RunOptions {
  std::string input;            // mesh file
  std::string output;           // simplified mesh; empty in detect-only mode
  std::string planesOut;        // planes file to write ("" = none)
  std::string reportPath;       // run report JSON ("" = none)
  std::string proxyMap;         // proxy map PLY ("" = none)
  std::string transformDump;    // symmetry transform dump ("" = none; detect only)
  std::string renderFolder;     // before/after pictures ("" = none); costs one extra plain-VSA
                                // remesh at twice the proxy count (the paper's comparison)
  bool overwrite = false;       // replace existing output files (--force)
  bool remesh = true;           // false: detect only
  bool evaluate = true;         // evaluate the result against the input (in the report)
  bool attributes = true;       // carry the input's vertex colours and normals to the output
                                // (attribute_transfer.h); false: drop them (--no-attributes)
  PlaneSource planeSource = PlaneSource::kDetect;
  TargetKind target = TargetKind::kProxies;
  int targetFaces = 0;          // for kFaces (>= 4)
  // With a face budget or an error target the collapses do not follow the patches: the Lloyd
  // iterations change nothing in the output (bit for bit) and are skipped, unless the partition
  // is shown (proxyMap, renderFolder) or this is set (`--iterations` given).
  bool lloydWithBudget = false;
  double targetError = 0.0;     // for kError, in (0, 1)
  std::vector<SymmetryPlane> givenPlanes;
  RepairOptions repair;
  DetectOptions detect;
  RemeshOptions remeshOptions;
  EvaluateOptions evaluation;
};

struct RunResult {
  nlohmann::json report;              // what --report writes (also returned for printing)
  std::vector<SymmetryPlane> planes;  // the planes used (or detected)
  IndexedMesh output;                 // the simplified mesh (empty in detect-only mode)
  std::vector<int> faceProxy;         // per face of `output`: its proxy
};

// One-line messages for the user (repair summary, warnings, the reader's among them), never ends
// with a newline.
using LogCallback = std::function<void(const std::string& line)>;

// Checks every output path first (OutputError before any work), then runs. Throws the typed
// errors of core/errors.h; a run that throws has written nothing.
RunResult runPipeline(const RunOptions& options, const ProgressCallback& progress = {},
                      const LogCallback& log = {});

// As runPipeline on a mesh held in memory instead of the file options.input (the Python module's
// entry): options.input only names the mesh in the report; options.output may be empty, and then
// the result is only returned (RunResult::output). The report lacks the "read" timing.
RunResult runPipelineOnMesh(const IndexedMesh& soup, const RunOptions& options,
                            const ProgressCallback& progress = {}, const LogCallback& log = {});

// The options that follow from others, as every front end sets them: the coarse level of the
// detection search never exceeds the requested grid; the evaluation's supported region is the
// region the partition may pair (--support-distance).
void resolveDependentOptions(RunOptions& options);

}  // namespace symremesh
