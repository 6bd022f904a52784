#include "symremesh/pipeline/pictures.h"

#include "symremesh/core/errors.h"
#include "symremesh/pipeline/atomic_file.h"
#include "symremesh/pipeline/evaluate.h"
#include "symremesh/pipeline/mesh_io.h"
#include "symremesh/pipeline/report.h"

#include <algorithm>
#include <filesystem>

namespace symremesh {
namespace {

void writeImage(const std::string& path, const Image& image) {
  writeFileAtomically(path, [&](std::ostream& out) { writePng(image, out); });
}

}  // namespace

std::vector<Rgb> proxyColors(const std::vector<int>& faceProxy) {
  std::vector<Rgb> colors;
  colors.reserve(faceProxy.size());
  for (int p : faceProxy) colors.push_back(p < 0 ? Rgb{90, 90, 90} : idColor(p));
  return colors;
}

void setSymmetryValues(std::vector<RenderPanel>& panels, const Plane& plane) {
  std::vector<float> all;
  for (RenderPanel& p : panels) {
    p.vertexValues = symmetryDeviation(*p.mesh, plane);
    // The vertices without an exact partner, where they are the exception (an output that pairs).
    std::vector<int> unpaired = unpairedVertices(*p.mesh, plane);
    if (2 * unpaired.size() <= p.mesh->numVertices()) p.markedVertices = std::move(unpaired);
    all.insert(all.end(), p.vertexValues.begin(), p.vertexValues.end());
  }
  if (all.empty()) return;
  const std::size_t k = static_cast<std::size_t>(0.95 * (all.size() - 1));
  std::nth_element(all.begin(), all.begin() + k, all.end());
  const float top = std::max(all[k], 1e-7f);
  for (RenderPanel& p : panels) p.valueMax = top;
}

void renderMeshFiles(const RenderFilesOptions& o) {
  o.render.validate();
  if (o.meshes.empty()) throw UsageError("render needs at least one mesh");
  if (std::filesystem::path(o.output).extension() != ".png") throw UsageError(o.output + ": the image is written as PNG (use .png)");
  if (o.color == ColorMode::kSymmetry && o.planes.empty()) {
    throw UsageError("--color symmetry needs a plane (--plane or --planes)");
  }
  checkOutputPath(o.output, o.overwrite);
  std::vector<IndexedMesh> meshes(o.meshes.size());
  std::vector<RenderPanel> panels(o.meshes.size());
  for (std::size_t i = 0; i < o.meshes.size(); ++i) {
    MeshAttributes a;
    a.faceIdName = "proxy";
    meshes[i] = readMeshFile(o.meshes[i], a);
    RenderPanel& p = panels[i];
    p.mesh = &meshes[i];
    p.wireframe = o.wireframe;
    if (o.showPlanes) p.planes = o.planes;
    if (o.color == ColorMode::kNone) p.vertexColors = a.vertexColors;
    if (o.color == ColorMode::kProxies) {
      if (!a.faceColors.empty()) p.faceColors = a.faceColors;
      else if (!a.faceIds.empty()) p.faceColors = proxyColors(a.faceIds);
      else throw InputError(o.meshes[i] + ": no per-face proxy ids or colours (write one with --proxy-map)");
    }
  }
  if (o.color == ColorMode::kSymmetry) setSymmetryValues(panels, o.planes.front());
  writeImage(o.output, renderPanels(panels, o.render));
}

std::vector<std::string> writeRunPictures(const std::string& folder, const IndexedMesh& input,
                                          const std::vector<Plane>& planes, const RemeshResult& symmetric,
                                          const RemeshResult& plain, bool overwrite,
                                          const RenderOptions& options) {
  namespace fs = std::filesystem;
  std::vector<std::string> paths;
  for (const char* name : {"input.png", "proxies.png", "result.png", "symmetry.png"}) {
    paths.push_back((fs::path(folder) / name).string());
    checkOutputPath(paths.back(), overwrite);
  }
  const IndexedMesh symSplit = toIndexedMesh(symmetric.partition.partition.split.mesh);
  const IndexedMesh plainSplit = toIndexedMesh(plain.partition.partition.split.mesh);
  const IndexedMesh symOut = toIndexedMesh(symmetric.mesh);
  const IndexedMesh plainOut = toIndexedMesh(plain.mesh);

  RenderPanel in;
  in.mesh = &input;
  in.planes = planes;
  writeImage(paths[0], renderPanels({in}, options));

  RenderPanel a, b;
  a.mesh = &plainSplit;
  a.faceColors = proxyColors(plain.partition.partition.faceProxy);
  b.mesh = &symSplit;
  b.faceColors = proxyColors(symmetric.partition.partition.faceProxy);
  writeImage(paths[1], renderPanels({a, b}, options));

  RenderPanel c, d;
  c.mesh = &plainOut;
  c.wireframe = true;
  d.mesh = &symOut;
  d.wireframe = true;
  writeImage(paths[2], renderPanels({c, d}, options));

  if (!planes.empty()) {
    std::vector<RenderPanel> heat(2);
    heat[0].mesh = &plainOut;
    heat[1].mesh = &symOut;
    setSymmetryValues(heat, planes.front());
    writeImage(paths[3], renderPanels(heat, options));
  } else {
    paths.pop_back();
  }
  return paths;
}

}  // namespace symremesh
