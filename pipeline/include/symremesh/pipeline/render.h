// A small headless software rasteriser for pictures of meshes: proxy maps (per-face colours, as in
// the paper's Figures 1 and 9), symmetry-deviation maps (per-vertex values through a heat colour
// map, the paper's Figure 8), flat-shaded grey meshes with an optional wireframe (Figure 1 (d)/(e))
// and translucent symmetry planes. Several meshes can share one image as a grid of panels seen
// from the same camera, framed on the union of their bounding boxes, so before/after pictures line
// up. Deterministic (same input, same bytes), no GPU, no global state; the library never prints.
#pragma once

#include "symremesh/core/plane.h"
#include "symremesh/core/types.h"

#include <array>
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

namespace symremesh {

using Rgb = std::array<std::uint8_t, 3>;

enum class Projection { kPerspective, kOrthographic };

// Where the camera looks from. The camera orbits the bounding-box centre of all panels' meshes;
// +y is up. Azimuth 0, elevation 0 looks from +z towards -z ("front"); azimuth 90 looks from +x.
struct RenderView {
  double azimuth = 30.0;    // degrees about the +y axis through the bbox centre
  double elevation = 20.0;  // degrees above the xz plane, in [-90, 90]
  Projection projection = Projection::kPerspective;
  double fieldOfView = 30.0;  // degrees, perspective only, in (0, 120): sets the perspective
                              // strength; the picture is always zoomed to fit the bounding box
  int width = 800;            // pixels per panel, in [1, 16384]
  int height = 800;           // pixels per panel, in [1, 16384]
  Rgb background = {255, 255, 255};

  // "front" (azimuth 0, elevation 0), "side" (90, 0), "top" (0, 90) or "iso" (45, 35.26); the
  // remaining fields keep their defaults. Throws UsageError for any other name.
  static RenderView named(const std::string& name);
  void validate() const;  // throws UsageError
};

enum class Lighting {
  kHeadlight,  // a directional light along the viewing direction
  kKeyLight,   // a directional light from the upper left of the camera (more relief)
};

struct RenderOptions {
  RenderView view;
  int columns = 0;  // panels per row, >= 0 (0, or more than there are panels: all in one row)
  Lighting lighting = Lighting::kHeadlight;
  double ambient = 0.2;           // ambient share of the brightness in [0, 1]; Lambert the rest
  double margin = 0.04;           // empty border on each side, fraction of the panel, [0, 0.45]
  Rgb grey = {200, 200, 200};     // surface colour when a panel gives no colours or values
  double valuePercentile = 0.95;  // heat map top when a panel's valueMax is 0: this quantile
                                  // of its vertex values, in (0, 1]
  Rgb wireColor = {20, 20, 20};
  double wireWidth = 1.0;  // wireframe line width in pixels, in (0, 16]
  Rgb markerColor = {230, 0, 200};
  double markerSize = 5.0;  // side of a marked vertex's dot in pixels, in (0, 64]
  Rgb planeColor = {40, 110, 230};
  double planeOpacity = 0.3;   // fill opacity of plane overlays in [0, 1] (outline opaque)
  double planePadding = 0.05;  // planes are clipped to the mesh's bbox grown by this
                               // fraction of its diagonal on each side, in [0, 1]
  void validate() const;       // throws UsageError (also validates `view`)
};

// One mesh of a picture. The colour mode follows from what is given: faceColors (one per face)
// wins, else vertexColors (one per vertex, interpolated over each face), else vertexValues (one
// per vertex, interpolated over each face and mapped by heatColor), else the plain grey of the
// options. Every colour is then scaled by the flat shading.
struct RenderPanel {
  const IndexedMesh* mesh = nullptr;  // not owned; must outlive the render call
  std::vector<Rgb> faceColors;
  std::vector<Rgb> vertexColors;    // e.g. a scan's colours
  std::vector<float> vertexValues;  // >= 0, e.g. symmetry deviation; finite
  float valueMax = 0.0f;            // value drawn red (0 = the valuePercentile quantile)
  bool wireframe = false;           // draw the triangle edges of the visible faces
  std::vector<Plane> planes;        // translucent quads, clipped to this mesh's grown bbox
  std::vector<int> markedVertices;  // drawn as dots where visible (e.g. vertices without a mirror partner)
};

// An 8-bit RGB image, rows top to bottom, 3 bytes per pixel.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;

  Rgb pixel(int x, int y) const {
    const std::size_t i = 3 * (static_cast<std::size_t>(y) * width + x);
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

// The heat colour map of the symmetry-deviation pictures: t = 0 blue (perfectly symmetric), then
// cyan, green, yellow, to red at t = 1; t outside [0, 1] saturates.
Rgb heatColor(double t);

// Renders the panels into a grid of cells of view.width x view.height pixels, `columns` per row
// (see RenderOptions), filled row by row; unused cells of the last row are background. All
// panels share one camera: it orbits the centre of the union of the meshes' bounding boxes and
// zooms to fit all their vertices and plane overlays, so equal geometry lands on equal pixels.
// Throws UsageError for invalid options, no panels, a null mesh, or colour/value arrays whose size
// does not match the mesh, and InputError for triangle indices out of range.
Image renderPanels(const std::vector<RenderPanel>& panels, const RenderOptions& options = {});

// Writes `image` as PNG to `out`; throws OutputError when the stream fails.
void writePng(const Image& image, std::ostream& out);

}  // namespace symremesh
