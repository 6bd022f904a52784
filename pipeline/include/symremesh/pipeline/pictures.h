// Pictures made by the tool itself: `symremesh render` (meshes from files, coloured by proxy,
// by symmetry deviation or plain) and the before/after set of `symremesh run --render DIR`.
#pragma once

#include "symremesh/core/plane.h"
#include "symremesh/pipeline/render.h"
#include "symremesh/remesh/remesh.h"

#include <string>
#include <vector>

namespace symremesh {

enum class ColorMode {
  kNone,      // the file's vertex colours when it has them, else flat grey
  kProxies,   // per-face colours of a proxy map (its colours, or a colour per "proxy" id)
  kSymmetry,  // per-vertex distance to the reflected surface (the first plane), blue = symmetric
};

struct RenderFilesOptions {
  std::vector<std::string> meshes;  // one panel per file, side by side
  std::string output;               // PNG file
  ColorMode color = ColorMode::kNone;
  std::vector<Plane> planes;        // for kSymmetry (the first) and the plane overlay
  bool showPlanes = false;          // draw the planes as translucent quads
  bool wireframe = false;           // draw triangle edges
  bool overwrite = false;
  RenderOptions render;
};

// Reads the meshes, renders them into one image and writes it atomically. Throws InputError,
// UsageError (e.g. kSymmetry without a plane), OutputError.
void renderMeshFiles(const RenderFilesOptions& options);

// The panels' per-vertex symmetry deviation with one shared colour scale (the 95th percentile
// over all panels), so several results can be compared side by side; on a panel where at least
// half the vertices have an exact mirror partner, the others are marked.
void setSymmetryValues(std::vector<RenderPanel>& panels, const Plane& plane);

// Proxy colours per face of a partition's split mesh: mirrored patches share their proxy's colour.
std::vector<Rgb> proxyColors(const std::vector<int>& faceProxy);

// The before/after pictures of a run, written into `folder` (which must exist): input.png (the
// input with its planes), proxies.png (plain VSA vs symmetric proxies), result.png (plain vs
// symmetric triangulations, wireframe) and symmetry.png (their symmetry deviation, shared scale).
// `plain` is a plain-VSA remesh of the same input (the caller chooses its proxy count).
std::vector<std::string> writeRunPictures(const std::string& folder, const IndexedMesh& input,
                                          const std::vector<Plane>& planes, const RemeshResult& symmetric,
                                          const RemeshResult& plain, bool overwrite,
                                          const RenderOptions& options = {});

}  // namespace symremesh
