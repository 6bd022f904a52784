// symremesh: the command line. It only parses options, fills the Options structs, calls the
// libraries and maps errors to exit codes (0 ok, 1 processing failed, 2 usage, 3 invalid input,
// 4 output not writable; docs/user-guide.md).
#include "progress_printer.h"

#include "symremesh/core/errors.h"
#include "symremesh/core/parallel.h"
#include "symremesh/pipeline/atomic_file.h"
#include "symremesh/pipeline/batch.h"
#include "symremesh/pipeline/demo_model.h"
#include "symremesh/pipeline/evaluate.h"
#include "symremesh/pipeline/mesh_io.h"
#include "symremesh/pipeline/pictures.h"
#include "symremesh/pipeline/planes_file.h"
#include "symremesh/pipeline/report.h"
#include "symremesh/pipeline/run.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

namespace {

using namespace symremesh;

constexpr const char* kVersion = "symremesh 0.1.0";

// The group of the options most runs leave alone: hidden from --help ("" hides in CLI11), shown
// by --help-all.
std::string advanced;

// Options shared by the subcommands, bound to CLI11.
struct CommonArgs {
  int threads = 0;
  bool quiet = false;
  bool force = false;
};

struct PlaneArgs {
  std::string planesFile;
  std::vector<std::string> planeStrings;
  bool noSymmetry = false;
};

void addPlaneOptions(CLI::App* cmd, PlaneArgs& p, bool allowNoSymmetry) {
  cmd->add_option("--planes", p.planesFile, "planes file (JSON, see docs/planes-file.md)");
  cmd->add_option("--plane", p.planeStrings, "a symmetry plane nx,ny,nz,d (n.x = d); repeatable");
  if (allowNoSymmetry) cmd->add_flag("--no-symmetry", p.noSymmetry, "plain VSA: use no symmetry plane");
}

void addRemeshOptions(CLI::App* cmd, RunOptions& o) {
  PartitionOptions& p = o.remeshOptions.partition;
  CLI::Option* proxies = cmd->add_option("--proxies,-k", p.proxies, "number of proxies (planar regions)")
      ->check(CLI::Range(1, 1000000))->capture_default_str();
  CLI::Option* faces = cmd->add_option("--faces", o.targetFaces, "face budget: the output has this many faces (within 2 %) where the topology allows")
      ->check(CLI::Range(4, 100000000));
  CLI::Option* error = cmd->add_option("--error", o.targetError,
                                       "target RMSD as a fraction of the bbox diagonal (0.01 = 1 %): a first budget of 1,000 faces and one correction")
      ->check(CLI::Range(1e-7, 0.5));
  faces->excludes(proxies)->excludes(error);
  error->excludes(proxies);
  faces->each([&o](const std::string&) { o.target = TargetKind::kFaces; });
  error->each([&o](const std::string&) { o.target = TargetKind::kError; });
  std::string& proxyMap = o.proxyMap;
  cmd->add_option("--iterations", p.iterations,
                  "maximum Lloyd iterations (with --faces or --error only when given, or with --render or --proxy-map: the collapses do not follow the patches)")
      ->check(CLI::Range(0, 100000))->capture_default_str()->group(advanced)
      ->each([&o](const std::string&) { o.lloydWithBudget = true; });
  cmd->add_option("--alpha", p.alpha, "position weight of the combined metric (0 = pure L2,1)")
      ->check(CLI::Range(0.0, 1.0))->capture_default_str()->group(advanced);
  cmd->add_option("--seed", p.seed, "seed of the deterministic seeding")->capture_default_str()->group(advanced);
  cmd->add_option("--support-distance", p.supportDistance,
                  "a face may pair with its mirror image when the image lies within this x the "
                  "bbox diagonal of the surface (given: for every plane, detected ones too)")
      ->check(CLI::Range(1e-6, 1.0))->capture_default_str()
      ->each([&p](const std::string&) { p.supportFromPlanes = false; })->group(advanced);
  cmd->add_option(
         "--mirror-tolerance", p.mirror.tolerance,
         "where components are their own (or each other's) mirror image in a plane within this x "
         "the bbox diagonal but triangulated differently, one side's reflection replaces the "
         "other before the partition (0 = never)")
      ->check(CLI::Range(0.0, 0.0999))
      ->capture_default_str()->group(advanced);
  SymmetryOptions& sym = o.remeshOptions.symmetry;
  cmd->add_option_function<std::string>(
         "--symmetry",
         [&sym](const std::string& value) {
           if (value == "auto") {
             sym.mode = SymmetryOptions::Mode::kAuto;
           } else if (value == "off") {
             sym.mode = SymmetryOptions::Mode::kOff;
           } else {
             std::size_t used = 0;
             double amount = -1.0;
             try {
               amount = std::stod(value, &used);
             } catch (const std::exception&) {
               used = 0;
             }
             if (used != value.size() || !(amount >= 0.0 && amount <= 1.0))
               throw CLI::ValidationError("--symmetry", "must be auto, off or a number in [0, 1], not '" + value + "'");
             sym.mode = SymmetryOptions::Mode::kAmount;
             sym.amount = amount;
           }
         },
         "auto (default): symmetric where the first plane supports most of the surface; off: plain; "
         "S in [0, 1]: how far the output moves towards the mirror-symmetric surface (1: exact mirror pairs)");
  MeshingOptions& m = o.remeshOptions.meshing;
  cmd->add_option("--chord-error", m.chordError,
                  "without a budget, secondary points: split a chord while the boundary is farther from it than this x the bbox diagonal")
      ->check(CLI::Range(1e-6, 1.0))->capture_default_str()->group(advanced);
  cmd->add_option("--fit-iterations", m.fit.iterations,
                  "least-squares steps (at most: it stops when one gains less than 1 %) moving the output vertices towards the input, mirror images kept (0 = off)")
      ->check(CLI::Range(0, 100))->capture_default_str()->group(advanced);
  cmd->add_option("--proxy-map", proxyMap, "write the (split) input with a proxy id and colour per face (PLY)")->group(advanced);
  cmd->add_flag_callback("--no-attributes", [&o] { o.attributes = false; },
                         "drop the input's vertex colours and normals (by default carried to the output)");
}

void addDetectOptions(CLI::App* cmd, DetectOptions& d) {
  cmd->add_option("--grid", d.gridSize, "grid size N of the N^3 symmetry transform")
      ->check(CLI::Range(32, 512))->capture_default_str()->group(advanced);
  cmd->add_option("--max-planes", d.maxPlanes, "maximum number of principal planes")
      ->check(CLI::Range(1, 64))->capture_default_str()->group(advanced);
}

std::vector<SymmetryPlane> collectPlanes(const PlaneArgs& p) {
  std::vector<SymmetryPlane> planes;
  if (!p.planesFile.empty()) planes = readPlanesFile(p.planesFile);
  for (const std::string& s : p.planeStrings) planes.push_back(parsePlaneArgument(s));
  return planes;
}

// What a run made, in one line: faces in and out, RMSD, symmetry error and paired vertices for
// the first plane, seconds.
std::string summaryLine(const nlohmann::json& report) {
  const auto number = [](const nlohmann::json& j, const char* key) {
    return j.contains(key) && j[key].is_number() ? j[key].get<double>() : -1.0;
  };
  const auto first = [](const nlohmann::json& j, const char* key) {
    return j.contains(key) && j[key].is_array() && !j[key].empty() && j[key][0].is_number() ? j[key][0].get<double>()
                                                                                             : -1.0;
  };
  char line[320];
  int n = std::snprintf(line, sizeof line, "%s: %ld -> %ld faces", report["output"]["path"].get<std::string>().c_str(),
                        report["repair"]["output_faces"].get<long>(), report["output"]["faces"].get<long>());
  const nlohmann::json& e = report.contains("evaluate") ? report["evaluate"] : nlohmann::json::object();
  if (number(e, "rmsd") >= 0.0) n += std::snprintf(line + n, sizeof line - n, ", RMSD %.3g", number(e, "rmsd"));
  if (first(e, "symmetry_error") >= 0.0)
    n += std::snprintf(line + n, sizeof line - n, ", symmetry error %.3g (input %.3g), %.1f %% vertices paired",
                       first(e, "symmetry_error"), first(e, "symmetry_error_original"), 100.0 * first(e, "paired_fraction"));
  std::snprintf(line + n, sizeof line - n, ", %.2f s", number(report["timings"], "total"));
  return line;
}

int runWithPrinter(RunOptions& o, const CommonArgs& common, bool printReport) {
  cli::ProgressPrinter printer(common.quiet);
  ThreadLimit limit(common.threads);
  const RunResult r = runPipeline(o, printer.callback(), [&](const std::string& line) {
    if (!common.quiet || line.rfind("warning", 0) == 0) printer.message(line);
  });
  printer.finish();
  if (!common.quiet && o.remesh) printer.message(summaryLine(r.report));
  if (printReport) std::cout << r.report.dump(2) << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // --help-all is --help with the advanced options shown.
  std::vector<std::string> args(argv, argv + argc);
  for (std::string& a : args) {
    if (a != "--help-all") continue;
    a = "--help";
    advanced = "Advanced options";
  }
  std::vector<char*> argvs;
  for (std::string& a : args) argvs.push_back(a.data());
  CLI::App app{"symremesh: symmetry-aware mesh simplification (symmetric Variational Shape Approximation)"};
  app.footer(advanced.empty() ? "--help-all shows the advanced options too." : "");
  app.set_version_flag("--version", kVersion);
  app.require_subcommand(1);
  app.fallthrough();  // --threads and --quiet may follow the subcommand
  CommonArgs common;
  app.add_option("--threads", common.threads, "worker threads (0 = all cores)")->check(CLI::Range(0, 1024));
  app.add_flag("--quiet,-q", common.quiet, "no progress or information lines on stderr");

  // --- detect ---
  RunOptions det;
  det.remesh = false;
  det.evaluate = false;
  CLI::App* detect = app.add_subcommand("detect", "detect the principal symmetry planes and write them as JSON");
  detect->add_option("input", det.input, "input mesh (OBJ, PLY, OFF, STL, glTF)")->required();
  detect->add_option("-o,--output", det.planesOut, "planes file to write (JSON)")->required();
  addDetectOptions(detect, det.detect);
  detect->add_option("--dump-transform", det.transformDump, "write the symmetry transform (binary, docs/detect.md)")->group(advanced);
  detect->add_option("--report", det.reportPath, "write a JSON report");
  detect->add_flag("--force,-f", common.force, "overwrite existing output files");

  // --- remesh ---
  RunOptions rem;
  rem.planeSource = PlaneSource::kNone;
  rem.evaluate = false;  // the simplification alone; run (and --evaluate) measure the result
  PlaneArgs remPlanes;
  CLI::App* remesh = app.add_subcommand("remesh", "simplify with the given planes (plain VSA without planes)");
  remesh->add_option("input", rem.input, "input mesh (OBJ, PLY, OFF, STL, glTF)")->required();
  remesh->add_option("-o,--output", rem.output, "output mesh (.ply, .obj, .off, .gltf, .glb)")->required();
  addRemeshOptions(remesh, rem);
  addPlaneOptions(remesh, remPlanes, false);
  remesh->add_option("--report", rem.reportPath, "write the JSON report");
  remesh->add_flag("--evaluate", rem.evaluate,
                   "also measure the result against the input (RMSD, Hausdorff, symmetry; in the report and the summary line)");
  remesh->add_flag("--force,-f", common.force, "overwrite existing output files");

  // --- run ---
  RunOptions run;
  PlaneArgs runPlanes;
  std::vector<std::string> runInputs;
  std::string summaryPath;
  int concurrentFiles = 2;
  CLI::App* runCmd = app.add_subcommand("run", "repair, detect symmetry and remesh in one command");
  runCmd->add_option("inputs", runInputs,
                     "input mesh (OBJ, PLY, OFF, STL, glTF); several files or folders run as a batch")->required();
  runCmd->add_option("-o,--output", run.output,
                     "output mesh (.ply, .obj, .off, .gltf, .glb); in a batch a template such as out/{name}.ply")->required();
  runCmd->add_option("--render", run.renderFolder,
                     "write before/after pictures (input, plain vs symmetric proxies and results, symmetry deviation) into this folder");
  runCmd->add_option("--summary", summaryPath, "batch: summary JSON (default: summary.json beside the outputs)")->group(advanced);
  runCmd->add_option("--jobs", concurrentFiles, "batch: files processed at the same time")
      ->check(CLI::Range(1, 64))->capture_default_str();
  addRemeshOptions(runCmd, run);
  addDetectOptions(runCmd, run.detect);
  addPlaneOptions(runCmd, runPlanes, true);
  runCmd->add_option("--planes-out", run.planesOut, "write the planes used (JSON)")->group(advanced);
  runCmd->add_option("--report", run.reportPath, "write the JSON report");
  runCmd->add_flag("--force,-f", common.force, "overwrite existing output files");

  // --- evaluate ---
  std::string evalOriginal, evalResult, evalOut;
  PlaneArgs evalPlanes;
  EvaluateOptions evalOptions;
  CLI::App* evalCmd = app.add_subcommand("evaluate", "compare a result with its original (JSON on stdout)");
  evalCmd->add_option("original", evalOriginal, "original mesh")->required();
  evalCmd->add_option("result", evalResult, "simplified mesh")->required();
  addPlaneOptions(evalCmd, evalPlanes, false);
  evalCmd->add_option("--samples", evalOptions.samples, "area-uniform samples per surface")
      ->check(CLI::Range(100, 100000000))->capture_default_str();
  evalCmd->add_option("--seed", evalOptions.seed, "sampling seed")->capture_default_str()->group(advanced);
  evalCmd->add_option("--pair-tolerance", evalOptions.pairTolerance,
                      "a vertex is paired when a vertex lies within this x the original's bbox diagonal of its reflection")
      ->check(CLI::Range(0.0, 0.1))->capture_default_str();
  evalCmd->add_option("--support-distance", evalOptions.supportDistance,
                      "the supported region: vertices whose reflection lies within this x the diagonal of the original")
      ->check(CLI::Range(1e-6, 1.0))->capture_default_str()->group(advanced);
  evalCmd->add_option("-o,--output", evalOut, "also write the JSON to this file");
  std::string heatmapPath;
  evalCmd->add_option("--heatmap", heatmapPath,
                      "write the result as PLY with per-vertex symmetry deviation (first plane) and colours");
  evalCmd->add_flag("--force,-f", common.force, "overwrite an existing output file");

  // --- render ---
  RenderFilesOptions rend;
  PlaneArgs rendPlanes;
  std::string rendView = "iso", rendColor = "none";
  double rendAzimuth = 1e9, rendElevation = 1e9;
  CLI::App* rendCmd = app.add_subcommand("render", "render meshes side by side into a PNG (headless)");
  rendCmd->add_option("meshes", rend.meshes, "meshes, one panel each")->required();
  rendCmd->add_option("-o,--output", rend.output, "PNG file")->required();
  rendCmd->add_option("--view", rendView, "front, side, top or iso")
      ->check(CLI::IsMember({"front", "side", "top", "iso"}))->capture_default_str();
  rendCmd->add_option("--azimuth", rendAzimuth, "camera azimuth in degrees (overrides --view)")->check(CLI::Range(-360.0, 360.0));
  rendCmd->add_option("--elevation", rendElevation, "camera elevation in degrees")->check(CLI::Range(-90.0, 90.0));
  rendCmd->add_option("--color", rendColor, "proxies (from a proxy map), symmetry (deviation heat map) or none (the vertex colours a mesh has, else grey)")
      ->check(CLI::IsMember({"proxies", "symmetry", "none"}))->capture_default_str();
  rendCmd->add_option("--width", rend.render.view.width, "panel width in pixels")->check(CLI::Range(16, 8192))->capture_default_str();
  rendCmd->add_option("--height", rend.render.view.height, "panel height in pixels")->check(CLI::Range(16, 8192))->capture_default_str();
  rendCmd->add_option("--columns", rend.render.columns, "panels per row (0 = one row)")->check(CLI::Range(0, 64));
  rendCmd->add_flag("--wireframe", rend.wireframe, "draw the triangle edges");
  rendCmd->add_flag("--show-planes", rend.showPlanes, "draw the symmetry planes");
  addPlaneOptions(rendCmd, rendPlanes, false);
  rendCmd->add_flag("--force,-f", common.force, "overwrite an existing image");

  // --- generate ---
  std::string genModel, genOut;
  DemoModelOptions genOptions;
  bool noHoles = false, noGash = false;
  CLI::App* gen = app.add_subcommand("generate", "write the embedded procedural demo model");
  gen->add_option("model", genModel, "model name: mask")->required()->check(CLI::IsMember({"mask"}));
  gen->add_option("-o,--output", genOut, "output mesh (.ply, .obj, .off, .gltf, .glb)")->required();
  gen->add_option("--faces", genOptions.faces, "approximate face count")->check(CLI::Range(1000, 2000000))->capture_default_str();
  gen->add_option("--noise", genOptions.noise, "normal noise, fraction of the diagonal")->check(CLI::Range(0.0, 0.05))->capture_default_str();
  gen->add_option("--seed", genOptions.seed, "random seed")->capture_default_str()->group(advanced);
  gen->add_flag("--no-holes", noHoles, "do not cut holes");
  gen->add_flag("--no-gash", noGash, "no asymmetric chin gash");
  gen->add_flag("--force,-f", common.force, "overwrite an existing output file");

  try {
    app.parse(static_cast<int>(argvs.size()), argvs.data());
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::string msg = e.what();
    std::cerr << "symremesh: " << msg << " (see --help)\n";
    return static_cast<int>(ExitCode::kUsage);
  }

  for (RunOptions* r : {&det, &rem, &run}) resolveDependentOptions(*r);

  try {
    if (detect->parsed()) {
      det.overwrite = common.force;
      return runWithPrinter(det, common, false);
    }
    if (remesh->parsed()) {
      rem.overwrite = common.force;
      rem.givenPlanes = collectPlanes(remPlanes);
      rem.planeSource = rem.givenPlanes.empty() ? PlaneSource::kNone : PlaneSource::kGiven;
      return runWithPrinter(rem, common, false);
    }
    if (runCmd->parsed()) {
      run.overwrite = common.force;
      if (runPlanes.noSymmetry && (!runPlanes.planesFile.empty() || !runPlanes.planeStrings.empty())) {
        throw UsageError("--no-symmetry contradicts --planes/--plane");
      }
      run.givenPlanes = collectPlanes(runPlanes);
      run.planeSource = runPlanes.noSymmetry ? PlaneSource::kNone
                        : run.givenPlanes.empty() ? PlaneSource::kDetect : PlaneSource::kGiven;
      const bool batch = runInputs.size() > 1 || std::filesystem::is_directory(runInputs.front());
      if (!batch) {
        run.input = runInputs.front();
        return runWithPrinter(run, common, false);
      }
      BatchOptions b;
      b.inputs = runInputs;
      b.run = run;
      b.summaryPath = summaryPath;
      b.concurrentFiles = concurrentFiles;
      ThreadLimit limit(common.threads);
      const BatchResult r = runBatch(b, [&](const std::string& line) {
        if (!common.quiet || line.rfind("failed", 0) == 0 || line.find("warning") != std::string::npos) std::cerr << line << "\n";
      });
      if (!common.quiet) {
        std::cerr << (r.items.size() - r.failed) << " of " << r.items.size() << " files done, "
                  << r.failed << " failed; summary: " << r.summaryPath << "\n";
      }
      return r.failed == 0 ? 0 : static_cast<int>(ExitCode::kProcessingFailed);
    }
    if (evalCmd->parsed()) {
      ThreadLimit limit(common.threads);
      if (!evalOut.empty()) checkOutputPath(evalOut, common.force);
      if (!heatmapPath.empty()) {
        checkOutputPath(heatmapPath, common.force);
        if (meshFormatFromPath(heatmapPath) != MeshFormat::kPly) throw UsageError(heatmapPath + ": the heat map is written as PLY");
      }
      const std::vector<SymmetryPlane> planes = collectPlanes(evalPlanes);
      if (!heatmapPath.empty() && planes.empty()) throw UsageError("--heatmap needs a plane (--plane or --planes)");
      std::vector<Plane> plain;
      for (const auto& p : planes) plain.push_back(p.plane);
      const IndexedMesh a = readMeshFile(evalOriginal);
      const IndexedMesh b = readMeshFile(evalResult);
      const nlohmann::json j = toJson(evaluate(a, b, plain, evalOptions));
      if (!evalOut.empty()) writeTextFileAtomically(evalOut, j.dump(2) + "\n");
      if (!heatmapPath.empty()) {
        MeshAttributes heat;
        heat.vertexValueName = "deviation";
        heat.vertexValues = symmetryDeviation(b, plain.front(), boundingBox(a.positions).diagonal());
        std::vector<float> sorted = heat.vertexValues;
        const std::size_t k = static_cast<std::size_t>(0.95 * (sorted.size() - 1));
        std::nth_element(sorted.begin(), sorted.begin() + k, sorted.end());
        const double top = std::max(1e-7, static_cast<double>(sorted[k]));
        for (float v : heat.vertexValues) heat.vertexColors.push_back(heatColor(v / top));
        writeMeshFile(heatmapPath, b, heat);
      }
      std::cout << j.dump(2) << "\n";
      return 0;
    }
    if (rendCmd->parsed()) {
      if (rendAzimuth == 1e9 && rendElevation == 1e9) {
        const RenderView named = RenderView::named(rendView);
        rend.render.view.azimuth = named.azimuth;
        rend.render.view.elevation = named.elevation;
      } else {
        if (rendAzimuth != 1e9) rend.render.view.azimuth = rendAzimuth;
        if (rendElevation != 1e9) rend.render.view.elevation = rendElevation;
      }
      rend.color = rendColor == "proxies" ? ColorMode::kProxies
                   : rendColor == "symmetry" ? ColorMode::kSymmetry : ColorMode::kNone;
      for (const auto& p : collectPlanes(rendPlanes)) rend.planes.push_back(p.plane);
      rend.overwrite = common.force;
      renderMeshFiles(rend);
      return 0;
    }
    if (gen->parsed()) {
      checkOutputPath(genOut, common.force);
      meshFormatFromPath(genOut);
      genOptions.holes = !noHoles;
      genOptions.gash = !noGash;
      const IndexedMesh mask = makeDemoMask(genOptions);
      MeshAttributes paint;
      paint.vertexColors = demoMaskColors(mask);
      writeMeshFile(genOut, mask, paint);
      return 0;
    }
  } catch (const Error& e) {
    std::cerr << "symremesh: " << e.what() << "\n";
    return static_cast<int>(e.exitCode());
  } catch (const std::bad_alloc&) {
    std::cerr << "symremesh: out of memory\n";
    return static_cast<int>(ExitCode::kProcessingFailed);
  } catch (const std::exception& e) {
    std::cerr << "symremesh: internal error: " << e.what() << "\n";
    return static_cast<int>(ExitCode::kProcessingFailed);
  }
  return static_cast<int>(ExitCode::kUsage);
}
