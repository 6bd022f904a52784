// The Python module's calls: keyword options (by the CLI's names) into RunOptions, then the same
// runPipeline the CLI runs, so that a result's report is the CLI's --report.
#include "calls.h"

#include "symremesh/core/errors.h"
#include "symremesh/core/parallel.h"
#include "symremesh/pipeline/atomic_file.h"
#include "symremesh/pipeline/batch.h"
#include "symremesh/pipeline/planes_file.h"
#include "symremesh/pipeline/report.h"
#include "symremesh/pipeline/run.h"

#include <limits>
#include <set>
#include <type_traits>

namespace symremesh::python {
namespace {

// Takes the options one by one from a JSON object; what is left at the end was not an option of
// the call. A value of None (null) leaves the default.
template <typename T>
bool inRange(std::int64_t value) {
  if constexpr (std::is_signed_v<T>) {
    return value >= static_cast<std::int64_t>(std::numeric_limits<T>::min()) &&
           value <= static_cast<std::int64_t>(std::numeric_limits<T>::max());
  } else {
    return value >= 0 && static_cast<std::uint64_t>(value) <=
                             static_cast<std::uint64_t>(std::numeric_limits<T>::max());
  }
}

class OptionReader {
 public:
  explicit OptionReader(const nlohmann::json& options) : options_(options) {
    if (!options_.is_object()) throw UsageError("options must be keyword arguments");
  }

  bool has(const char* name) const {
    const auto it = options_.find(name);
    return it != options_.end() && !it->is_null();
  }

  template <typename T>
  bool read(const char* name, T& field) {
    used_.insert(name);
    const auto it = options_.find(name);
    if (it == options_.end() || it->is_null()) return false;
    const nlohmann::json& v = *it;
    if constexpr (std::is_same_v<T, bool>) {
      if (!v.is_boolean()) throw UsageError(std::string(name) + " must be True or False");
      field = v.get<bool>();
    } else if constexpr (std::is_same_v<T, std::string>) {
      if (!v.is_string()) throw UsageError(std::string(name) + " must be a string (a path)");
      field = v.get<std::string>();
    } else if constexpr (std::is_floating_point_v<T>) {
      if (!v.is_number()) throw UsageError(std::string(name) + " must be a number");
      field = v.get<T>();
    } else {
      static_assert(std::is_integral_v<T>);
      if (!v.is_number_integer()) throw UsageError(std::string(name) + " must be an integer");
      const bool fits =
          v.is_number_unsigned()
              ? v.get<std::uint64_t>() <= static_cast<std::uint64_t>(std::numeric_limits<T>::max())
              : inRange<T>(v.get<std::int64_t>());
      if (!fits) throw UsageError(std::string(name) + " is out of range: " + v.dump());
      field = v.is_number_unsigned() ? static_cast<T>(v.get<std::uint64_t>())
                                     : static_cast<T>(v.get<std::int64_t>());
    }
    return true;
  }

  const nlohmann::json* raw(const char* name) {
    used_.insert(name);
    const auto it = options_.find(name);
    return it == options_.end() || it->is_null() ? nullptr : &*it;
  }

  // Every option given must have been read.
  void finish() const {
    for (const auto& item : options_.items())
      if (!used_.count(item.key())) throw UsageError("unknown option '" + item.key() + "'");
  }

 private:
  const nlohmann::json& options_;
  std::set<std::string> used_;
};

int readThreads(OptionReader& r) {
  int threads = 0;
  r.read("threads", threads);
  if (threads < 0 || threads > 1024)
    throw UsageError("threads must be in [0, 1024] (0 = all cores)");
  return threads;
}

void readDetectOptions(OptionReader& r, DetectOptions& d) {
  r.read("grid", d.gridSize);
  r.read("max_planes", d.maxPlanes);
}

// --symmetry: "auto", "off" or an amount in [0, 1] (SymmetryOptions::validate checks the range).
void readSymmetry(OptionReader& r, SymmetryOptions& sym) {
  const nlohmann::json* v = r.raw("symmetry");
  if (!v) return;
  if (v->is_string() && v->get<std::string>() == "auto") {
    sym.mode = SymmetryOptions::Mode::kAuto;
  } else if (v->is_string() && v->get<std::string>() == "off") {
    sym.mode = SymmetryOptions::Mode::kOff;
  } else if (v->is_number()) {
    sym.mode = SymmetryOptions::Mode::kAmount;
    sym.amount = v->get<double>();
  } else {
    throw UsageError("symmetry must be 'auto', 'off' or a number in [0, 1], not " + v->dump());
  }
}

// The options of `symremesh run` / `remesh` (pipeline/cli/main.cpp, addRemeshOptions).
void readRemeshOptions(OptionReader& r, RunOptions& o) {
  PartitionOptions& p = o.remeshOptions.partition;
  const int targets = r.has("proxies") + r.has("faces") + r.has("error");
  if (targets > 1) throw UsageError("proxies, faces and error exclude each other");
  r.read("proxies", p.proxies);
  if (r.read("faces", o.targetFaces)) o.target = TargetKind::kFaces;
  if (r.read("error", o.targetError)) o.target = TargetKind::kError;
  if (r.read("iterations", p.iterations)) o.lloydWithBudget = true;
  r.read("alpha", p.alpha);
  r.read("seed", p.seed);
  if (r.read("support_distance", p.supportDistance)) p.supportFromPlanes = false;
  r.read("mirror_tolerance", p.mirror.tolerance);
  readSymmetry(r, o.remeshOptions.symmetry);
  r.read("chord_error", o.remeshOptions.meshing.chordError);
  r.read("fit_iterations", o.remeshOptions.meshing.fit.iterations);
  r.read("proxy_map", o.proxyMap);
  r.read("render", o.renderFolder);
  r.read("attributes", o.attributes);
  readDetectOptions(r, o.detect);
}

std::vector<SymmetryPlane> parseGivenPlanes(const nlohmann::json& planes) {
  if (!planes.is_array()) throw UsageError("planes must be a list of planes");
  try {
    return parsePlanes(nlohmann::json{{"planes", planes}}, "planes");
  } catch (const InputError& e) {
    throw UsageError(e.what());
  }
}

}  // namespace

RunOutput runCall(const IndexedMesh* mesh, const RunCall& call, const ProgressCallback& progress) {
  RunOptions o;
  o.input = call.input;
  o.output = call.output;
  o.remesh = call.remesh;
  o.evaluate = call.remesh;
  OptionReader r(call.options);
  const int threads = readThreads(r);
  if (call.remesh) {
    readRemeshOptions(r, o);
  } else {
    readDetectOptions(r, o.detect);
  }
  r.read("planes_out", o.planesOut);
  r.read("report", o.reportPath);
  r.read("force", o.overwrite);
  r.finish();
  switch (call.planeChoice) {
    case PlaneChoice::kNone:
      o.planeSource = PlaneSource::kNone;
      break;
    case PlaneChoice::kDetect:
      o.planeSource = PlaneSource::kDetect;
      break;
    case PlaneChoice::kGiven:
      o.planeSource = PlaneSource::kGiven;
      o.givenPlanes = call.planesFile.empty() ? parseGivenPlanes(call.givenPlanes)
                                              : readPlanesFile(call.planesFile);
      break;
  }
  resolveDependentOptions(o);
  o.detect.validate();  // grid and max_planes are checked even where nothing is detected, as the
                        // CLI does

  ThreadLimit limit(threads);
  RunResult result = mesh ? runPipelineOnMesh(*mesh, o, progress) : runPipeline(o, progress);
  RunOutput out;
  out.report = std::move(result.report);
  out.planes = planesToJson(result.planes);
  out.mesh = std::move(result.output);
  out.proxyOfFace = std::move(result.faceProxy);
  return out;
}

nlohmann::json evaluateCall(const IndexedMesh& original, const IndexedMesh& result,
                            const nlohmann::json& planes, const nlohmann::json& options) {
  EvaluateOptions e;
  OptionReader r(options);
  const int threads = readThreads(r);
  r.read("samples", e.samples);
  r.read("seed", e.seed);
  r.read("pair_tolerance", e.pairTolerance);
  r.read("support_distance", e.supportDistance);
  r.finish();
  e.validate();
  std::vector<Plane> plain;
  for (const SymmetryPlane& p : parseGivenPlanes(planes)) plain.push_back(p.plane);
  ThreadLimit limit(threads);
  return toJson(evaluate(original, result, plain, e));
}

nlohmann::json checkPlanes(const nlohmann::json& planes) {
  return planesToJson(parseGivenPlanes(planes));
}

std::vector<std::string> expandInputsCall(const std::vector<std::string>& inputs) {
  return expandInputs(inputs);
}

std::string expandTemplateCall(const std::string& pattern, const std::string& input) {
  return expandTemplate(pattern, input);
}

nlohmann::json batchItemSummaryCall(const nlohmann::json& report) {
  return batchItemSummary(report);
}

void checkOutputPathCall(const std::string& path, bool overwrite) {
  checkOutputPath(path, overwrite);
}

}  // namespace symremesh::python
