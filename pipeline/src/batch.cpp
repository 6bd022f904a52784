#include "symremesh/pipeline/batch.h"

#include "symremesh/core/errors.h"
#include "symremesh/core/parallel.h"
#include "symremesh/pipeline/atomic_file.h"
#include "symremesh/pipeline/mesh_io.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <set>

namespace fs = std::filesystem;

namespace symremesh {
namespace {

bool isMeshFile(const fs::path& p) {
  try {
    meshFormatFromPath(p.string());
    return true;
  } catch (const UsageError&) {
    return false;
  }
}

}  // namespace

nlohmann::json batchItemSummary(const nlohmann::json& report) {
  nlohmann::json s;
  if (report.contains("repair")) s["input_faces"] = report["repair"]["output_faces"];
  if (report.contains("output")) s["output_faces"] = report["output"]["faces"];
  if (report.contains("remesh")) {
    s["proxies"] = report["remesh"]["proxies"];
    s["symmetric_proxies"] = report["remesh"]["symmetric_proxies"];
  }
  if (report.contains("planes")) s["planes"] = report["planes"].size();
  if (report.contains("evaluate")) {
    const auto& e = report["evaluate"];
    s["rmsd"] = e["rmsd"];
    s["symmetry_error"] = e["symmetry_error"];
    s["manifold"] = e["result"]["manifold"];
    s["closed"] = e["result"]["closed"];
    s["self_intersecting"] = e["result"]["self_intersecting"];
    s["input_self_intersecting"] = e["original"]["self_intersecting"];
    // Valid: a 2-manifold, oriented, with no self-intersection the input does not have.
    const auto flag = [](const nlohmann::json& v) { return v.is_boolean() && v.get<bool>(); };
    s["valid"] = flag(e["result"]["manifold"]) && flag(e["result"]["oriented"]) &&
                 (!flag(e["result"]["self_intersecting"]) || flag(e["original"]["self_intersecting"]));
  }
  return s;
}

std::vector<std::string> expandInputs(const std::vector<std::string>& inputs) {
  std::vector<std::string> files;
  for (const std::string& in : inputs) {
    std::error_code ec;
    if (fs::is_directory(in, ec)) {
      std::vector<std::string> found;
      for (const auto& e : fs::directory_iterator(in, ec))
        if (e.is_regular_file() && isMeshFile(e.path())) found.push_back(e.path().string());
      if (found.empty()) throw InputError(in + ": folder contains no mesh files (.obj, .ply, .off, .stl, .gltf, .glb)");
      std::sort(found.begin(), found.end());
      files.insert(files.end(), found.begin(), found.end());
    } else if (fs::exists(in, ec)) {
      files.push_back(in);
    } else {
      throw InputError(in + ": no such file or folder");
    }
  }
  return files;
}

std::string expandTemplate(const std::string& pattern, const std::string& input) {
  const std::string name = fs::path(input).stem().string();
  std::string out = pattern;
  for (std::size_t pos = out.find("{name}"); pos != std::string::npos; pos = out.find("{name}", pos + name.size()))
    out.replace(pos, 6, name);
  return out;
}

BatchResult runBatch(const BatchOptions& options, const LogCallback& log) {
  if (options.concurrentFiles < 1) throw UsageError("concurrent files must be at least 1");
  const std::vector<std::string> files = expandInputs(options.inputs);
  const RunOptions& base = options.run;
  // Templates: with several files every output name needs {name}.
  for (const std::string* t : {&base.output, &base.planesOut, &base.reportPath, &base.proxyMap}) {
    if (!t->empty() && files.size() > 1 && t->find("{name}") == std::string::npos) {
      throw UsageError(*t + ": with several inputs an output name needs {name}");
    }
  }
  BatchResult result;
  result.items.resize(files.size());
  std::vector<RunOptions> runs(files.size(), base);
  std::set<std::string> outputs;
  for (std::size_t i = 0; i < files.size(); ++i) {
    RunOptions& r = runs[i];
    r.input = files[i];
    r.output = expandTemplate(base.output, files[i]);
    if (!base.planesOut.empty()) r.planesOut = expandTemplate(base.planesOut, files[i]);
    if (!base.proxyMap.empty()) r.proxyMap = expandTemplate(base.proxyMap, files[i]);
    r.reportPath = base.reportPath.empty()
                       ? (fs::path(r.output).parent_path() / (fs::path(files[i]).stem().string() + ".report.json")).string()
                       : expandTemplate(base.reportPath, files[i]);
    for (const std::string* p : {&r.output, &r.planesOut, &r.proxyMap, &r.reportPath}) {
      if (p->empty()) continue;
      if (!outputs.insert(fs::weakly_canonical(*p).string()).second) {
        throw UsageError(*p + ": two inputs map to the same output (inputs with the same name?)");
      }
      checkOutputPath(*p, base.overwrite);
    }
    result.items[i].input = files[i];
    result.items[i].output = r.output;
  }
  result.summaryPath = options.summaryPath.empty()
                           ? (fs::path(runs.front().output).parent_path() / "summary.json").string()
                           : options.summaryPath;
  checkOutputPath(result.summaryPath, base.overwrite);

  // Run, a few files at a time; each file's failure stays with that file.
  std::mutex logMutex;
  auto say = [&](const std::string& line) {
    std::lock_guard<std::mutex> lock(logMutex);
    if (log) log(line);
  };
  const std::size_t n = files.size();
  const std::size_t lanes = std::min<std::size_t>(n, static_cast<std::size_t>(options.concurrentFiles));
  parallelForChunks(lanes, 1, [&](std::size_t lb, std::size_t le) {
    for (std::size_t lane = lb; lane < le; ++lane) {
      for (std::size_t i = lane; i < n; i += lanes) {
        BatchItem& item = result.items[i];
        const auto t0 = std::chrono::steady_clock::now();
        try {
          const RunResult r = runPipeline(runs[i], {}, [&](const std::string& line) {
            if (line.rfind("warning", 0) == 0) say(fs::path(files[i]).filename().string() + ": " + line);
          });
          item.summary = batchItemSummary(r.report);
        } catch (const Error& e) {
          item.exitCode = static_cast<int>(e.exitCode());
          item.error = e.what();
        } catch (const std::exception& e) {
          item.exitCode = static_cast<int>(ExitCode::kProcessingFailed);
          item.error = std::string("internal error: ") + e.what();
        }
        item.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        say(item.exitCode == 0 ? "done " + files[i] + " -> " + item.output
                               : "failed: " + item.error);
      }
    }
  });

  // Summary.
  nlohmann::json summary;
  summary["files"] = nlohmann::json::array();
  for (const BatchItem& item : result.items) {
    result.failed += item.exitCode != 0;
    nlohmann::json j = {{"input", item.input}, {"output", item.output}, {"exit_code", item.exitCode},
                        {"seconds", item.seconds}};
    if (item.exitCode != 0) j["error"] = item.error;
    else j["result"] = item.summary;
    summary["files"].push_back(j);
  }
  summary["succeeded"] = static_cast<int>(n) - result.failed;
  summary["failed"] = result.failed;
  writeTextFileAtomically(result.summaryPath, summary.dump(2) + "\n");
  return result;
}

}  // namespace symremesh
