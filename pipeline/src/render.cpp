// Headless software rasteriser for the pictures of render.h: proxy maps (per-face colours, the
// paper's Figures 1 and 9), symmetry-deviation maps (per-vertex values through a heat map, Figure
// 8), grey meshes with their triangulation drawn (Figure 1 (d)/(e)) and translucent planes.
//
// Per panel: (1) project the vertices with the camera shared by all panels (framed on the union of
// their bounding boxes, so before/after panels line up), (2) rasterise the triangles into a depth
// buffer that keeps the front face per pixel (edge functions evaluated at pixel centres over each
// triangle's pixel bounding box), (3) shade every covered pixel once (flat Lambert plus ambient;
// heat values interpolated perspective-correctly; wireframe from the screen distance to the
// face's edges), (4) blend the plane overlays, depth-tested against the surface.
// Depth is a key that is affine in screen space and larger when closer: 1/z in perspective, -z in
// orthographic projection. Everything runs serially in a fixed order, so the same input gives
// the same bytes on every run and machine (with -ffp-contract=off).
#include "symremesh/pipeline/render.h"

#include "symremesh/core/errors.h"

#include <algorithm>
#include <cmath>
#include <limits>

#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wunused-function"
#include <stb_image_write.h>
#pragma GCC diagnostic pop

namespace symremesh {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegree = kPi / 180.0;
constexpr int kMaxPanelSide = 16384;
constexpr double kMinScreenArea = 1e-12;  // twice the pixel area below which a face is skipped

void require(bool condition, const char* message) {
  if (!condition) throw UsageError(message);
}

bool isFinite(const Vec3& p) {
  return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z());
}

// Bounding box of the finite positions; false when there are none.
bool finiteBox(const IndexedMesh& mesh, BoundingBox& box) {
  bool any = false;
  for (const Vec3& p : mesh.positions) {
    if (!isFinite(p)) continue;
    if (!any) {
      box.min = box.max = p;
      any = true;
    } else {
      box.min = box.min.cwiseMin(p);
      box.max = box.max.cwiseMax(p);
    }
  }
  return any;
}

// 2D cross product of (b - a) and (p - a): twice the signed area of the triangle (a, b, p).
double edgeFunction(const Vec3& a, const Vec3& b, double px, double py) {
  return (b.x() - a.x()) * (py - a.y()) - (b.y() - a.y()) * (px - a.x());
}

// The orbit camera: screen coordinates in pixels (x right, y down, pixel centres at i + 0.5) and
// the depth key (larger = closer).
class Camera {
 public:
  // Orbits the centre of `box`; `padding` (fraction of its diagonal) is room for plane overlays.
  // The zoom is set by frame().
  Camera(const RenderView& view, const BoundingBox& box, double padding) {
    // Phase 1: orientation from azimuth and elevation (right stays horizontal, also at +-90).
    const double az = view.azimuth * kDegree;
    const double el = view.elevation * kDegree;
    toEye_ = Vec3(std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az));
    right_ = Vec3(std::cos(az), 0.0, -std::sin(az));
    up_ = toEye_.cross(right_);
    orthographic_ = view.projection == Projection::kOrthographic;
    halfWidth_ = 0.5 * view.width;
    halfHeight_ = 0.5 * view.height;

    // Phase 2: eye distance such that the bounding sphere of the box grown for the planes (by
    // `padding` times the diagonal on each side, so the radius by at most 2 sqrt(3) padding
    // radii) lies in front of the eye, seen under the field of view.
    center_ = box.center();
    radius_ = 0.5 * box.diagonal();
    if (!(radius_ > 0.0)) radius_ = 1.0;  // a single point
    const double reach = radius_ * (1.0 + 2.0 * std::sqrt(3.0) * padding);
    distance_ = orthographic_ ? 2.0 * reach : reach / std::sin(0.5 * view.fieldOfView * kDegree);
  }

  // Zooms so that every point of `points` (all meshes' vertices and plane polygons) projects into
  // the panel minus the margin; the picture stays centred on the bbox centre.
  void frame(const std::vector<const std::vector<Vec3>*>& points, const RenderView& view,
             double margin) {
    double maxX = 0.0;
    double maxY = 0.0;
    for (const std::vector<Vec3>* set : points) {
      for (const Vec3& p : *set) {
        if (!isFinite(p)) continue;
        const Vec3 c = toCamera(p);
        const double scale = orthographic_ ? 1.0 : 1.0 / c.z();
        maxX = std::max(maxX, std::abs(c.x()) * scale);
        maxY = std::max(maxY, std::abs(c.y()) * scale);
      }
    }
    const double tiny = 1e-9 * radius_ / (orthographic_ ? 1.0 : distance_);
    focal_ = std::min((0.5 - margin) * view.width / std::max(maxX, tiny),
                      (0.5 - margin) * view.height / std::max(maxY, tiny));
  }

  // (x along right, y along up, depth in front of the eye).
  Vec3 toCamera(const Vec3& p) const {
    const Vec3 q = p - center_;
    return Vec3(q.dot(right_), q.dot(up_), distance_ - q.dot(toEye_));
  }

  // (screen x, screen y, depth key).
  Vec3 project(const Vec3& p) const {
    const Vec3 c = toCamera(p);
    if (orthographic_)
      return Vec3(halfWidth_ + focal_ * c.x(), halfHeight_ - focal_ * c.y(), -c.z());
    const double inverseDepth = 1.0 / c.z();
    return Vec3(halfWidth_ + focal_ * c.x() * inverseDepth,
                halfHeight_ - focal_ * c.y() * inverseDepth, inverseDepth);
  }

  bool orthographic() const { return orthographic_; }
  const Vec3& toEye() const { return toEye_; }
  const Vec3& right() const { return right_; }
  const Vec3& up() const { return up_; }

 private:
  Vec3 center_ = Vec3::Zero();
  Vec3 toEye_ = Vec3::UnitZ();  // unit vector from the centre towards the eye
  Vec3 right_ = Vec3::UnitX();
  Vec3 up_ = Vec3::UnitY();
  double distance_ = 1.0;
  double radius_ = 1.0;
  double focal_ = 1.0;  // pixels per unit (orthographic) or per unit of x/z (perspective)
  double halfWidth_ = 0.5;
  double halfHeight_ = 0.5;
  bool orthographic_ = false;
};

// The polygon where `plane` cuts `box` (Sutherland-Hodgman: a large quad on the plane clipped
// against the six faces of the box); fewer than three points when the plane misses the box.
std::vector<Vec3> planeInBox(const Plane& plane, const BoundingBox& box) {
  const Vec3& n = plane.normal();
  const Vec3 origin = box.center() - plane.signedDistance(box.center()) * n;
  const Vec3 u = n.unitOrthogonal();
  const Vec3 v = n.cross(u);
  const double s = std::max(box.diagonal(), 1e-12);
  std::vector<Vec3> polygon = {origin + s * (u + v), origin + s * (-u + v), origin + s * (-u - v),
                               origin + s * (u - v)};
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      // Keep the points with sign * (p[axis] - bound) <= 0.
      const double bound = side == 0 ? box.max[axis] : box.min[axis];
      const double sign = side == 0 ? 1.0 : -1.0;
      std::vector<Vec3> kept;
      for (std::size_t i = 0; i < polygon.size(); ++i) {
        const Vec3& a = polygon[i];
        const Vec3& b = polygon[(i + 1) % polygon.size()];
        const double da = sign * (a[axis] - bound);
        const double db = sign * (b[axis] - bound);
        if (da <= 0.0) kept.push_back(a);
        if ((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0))
          kept.push_back(a + (da / (da - db)) * (b - a));
      }
      polygon.swap(kept);
    }
  }
  return polygon;
}

// Quantile `q` of the values, or their maximum when that is not positive, or 1 when all are 0.
double valueTop(const RenderPanel& panel, double q) {
  if (panel.valueMax > 0.0f) return panel.valueMax;
  std::vector<float> sorted = panel.vertexValues;
  if (sorted.empty()) return 1.0;
  const std::size_t k =
      std::min(sorted.size() - 1, static_cast<std::size_t>(std::ceil(q * sorted.size())) - 1);
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(k), sorted.end());
  double top = sorted[k];
  if (!(top > 0.0)) top = *std::max_element(sorted.begin(), sorted.end());
  return top > 0.0 ? top : 1.0;
}

void checkPanel(const RenderPanel& panel) {
  require(panel.mesh != nullptr, "render: a panel has no mesh");
  const IndexedMesh& mesh = *panel.mesh;
  require(panel.faceColors.empty() || panel.faceColors.size() == mesh.numFaces(),
          "render: faceColors must hold one colour per face");
  require(panel.vertexColors.empty() || panel.vertexColors.size() == mesh.numVertices(),
          "render: vertexColors must hold one colour per vertex");
  require(panel.vertexValues.empty() || panel.vertexValues.size() == mesh.numVertices(),
          "render: vertexValues must hold one value per vertex");
  require(std::isfinite(panel.valueMax) && panel.valueMax >= 0.0f,
          "render: valueMax must be finite and >= 0");
  for (float value : panel.vertexValues) {
    require(std::isfinite(value), "render: vertexValues must be finite");
  }
  for (int v : panel.markedVertices) {
    if (v < 0 || v >= static_cast<long long>(mesh.numVertices())) throw InputError("render: marked vertex out of range");
  }
  const auto numVertices = static_cast<long long>(mesh.numVertices());
  for (const auto& t : mesh.triangles) {
    for (int i : t) {
      if (i < 0 || i >= numVertices) throw InputError("render: triangle index out of range");
    }
  }
}

// Renders one panel into a float RGB buffer of view.width x view.height pixels.
class PanelRasterizer {
 public:
  PanelRasterizer(const RenderPanel& panel, const Camera& camera, const RenderOptions& options)
      : panel_(panel),
        mesh_(*panel.mesh),
        camera_(camera),
        options_(options),
        width_(options.view.width),
        height_(options.view.height),
        depth_(static_cast<std::size_t>(width_) * height_,
               -std::numeric_limits<double>::infinity()),
        face_(depth_.size(), -1),
        color_(3 * depth_.size()) {
    const Rgb& bg = options.view.background;
    for (std::size_t i = 0; i < depth_.size(); ++i) {
      for (int c = 0; c < 3; ++c) color_[3 * i + c] = bg[c];
    }
  }

  // `planePolygons`: the panel's planes clipped to its grown bounding box (planeInBox).
  const std::vector<float>& run(const std::vector<std::vector<Vec3>>& planePolygons) {
    projectVertices();
    rasterizeDepth();
    shadeSurface();
    markVertices();
    for (const std::vector<Vec3>& polygon : planePolygons) overlayPlane(polygon);
    return color_;
  }

 private:
  // Phase 1: screen position and depth key of every vertex (NaN for non-finite ones).
  void projectVertices() {
    screen_.resize(mesh_.numVertices());
    for (std::size_t v = 0; v < mesh_.numVertices(); ++v) {
      const Vec3& p = mesh_.positions[v];
      screen_[v] = isFinite(p) ? camera_.project(p) : Vec3::Constant(std::nan(""));
    }
  }

  // Screen-space barycentric coordinates of the pixel centre (px, py) in face f; false outside.
  bool barycentric(std::size_t f, double px, double py, double l[3]) const {
    const auto& t = mesh_.triangles[f];
    const Vec3& a = screen_[t[0]];
    const Vec3& b = screen_[t[1]];
    const Vec3& c = screen_[t[2]];
    const double area = edgeFunction(a, b, c.x(), c.y());
    if (!(std::abs(area) > kMinScreenArea)) return false;  // degenerate, edge-on or not finite
    l[0] = edgeFunction(b, c, px, py) / area;
    l[1] = edgeFunction(c, a, px, py) / area;
    l[2] = edgeFunction(a, b, px, py) / area;
    return l[0] >= 0.0 && l[1] >= 0.0 && l[2] >= 0.0;
  }

  // Phase 2: z-buffer of the front face per pixel (ties keep the earlier face).
  void rasterizeDepth() {
    for (std::size_t f = 0; f < mesh_.numFaces(); ++f) {
      const auto& t = mesh_.triangles[f];
      const Vec3& a = screen_[t[0]];
      const Vec3& b = screen_[t[1]];
      const Vec3& c = screen_[t[2]];
      const double minX = std::min({a.x(), b.x(), c.x()});
      const double maxX = std::max({a.x(), b.x(), c.x()});
      const double minY = std::min({a.y(), b.y(), c.y()});
      const double maxY = std::max({a.y(), b.y(), c.y()});
      if (!(minX < width_ && maxX > 0.0 && minY < height_ && maxY > 0.0)) continue;  // also NaN
      const int x0 = std::max(0, static_cast<int>(std::ceil(minX - 0.5)));
      const int x1 = std::min(width_ - 1, static_cast<int>(std::floor(maxX - 0.5)));
      const int y0 = std::max(0, static_cast<int>(std::ceil(minY - 0.5)));
      const int y1 = std::min(height_ - 1, static_cast<int>(std::floor(maxY - 0.5)));
      double l[3];
      for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
          if (!barycentric(f, x + 0.5, y + 0.5, l)) continue;
          const double key = l[0] * a.z() + l[1] * b.z() + l[2] * c.z();
          const std::size_t pixel = static_cast<std::size_t>(y) * width_ + x;
          if (key > depth_[pixel]) {
            depth_[pixel] = key;
            face_[pixel] = static_cast<int>(f);
          }
        }
      }
    }
  }

  // Phase 3: flat shading of the front faces, heat values, wireframe.
  void shadeSurface() {
    Vec3 light = camera_.toEye();
    if (options_.lighting == Lighting::kKeyLight) {
      light = (camera_.toEye() + 0.6 * camera_.up() - 0.5 * camera_.right()).normalized();
    }
    const bool byFace = !panel_.faceColors.empty();
    const bool byVertexColor = !byFace && !panel_.vertexColors.empty();
    const bool byValue = !byFace && !byVertexColor && !panel_.vertexValues.empty();
    const double top = byValue ? valueTop(panel_, options_.valuePercentile) : 1.0;
    const double halfWire = 0.5 * options_.wireWidth;
    for (int y = 0; y < height_; ++y) {
      for (int x = 0; x < width_; ++x) {
        const std::size_t pixel = static_cast<std::size_t>(y) * width_ + x;
        const int f = face_[pixel];
        if (f < 0) continue;
        const auto& t = mesh_.triangles[f];
        double l[3] = {0.0, 0.0, 0.0};
        barycentric(f, x + 0.5, y + 0.5, l);

        // Base colour of the pixel by the panel's colour mode.
        Rgb base = options_.grey;
        if (byFace) {
          base = panel_.faceColors[f];
        } else if (byVertexColor || byValue) {
          double w[3] = {l[0], l[1], l[2]};
          if (!camera_.orthographic()) {  // perspective-correct: weights l_i / z_i, normalised
            double sum = 0.0;
            for (int i = 0; i < 3; ++i) sum += (w[i] = l[i] * screen_[t[i]].z());
            for (double& wi : w) wi /= sum;
          }
          if (byVertexColor) {
            for (int c = 0; c < 3; ++c) {
              double value = 0.0;
              for (int i = 0; i < 3; ++i) value += w[i] * panel_.vertexColors[t[i]][c];
              base[c] = static_cast<std::uint8_t>(std::clamp(value, 0.0, 255.0) + 0.5);
            }
          } else {
            double value = 0.0;
            for (int i = 0; i < 3; ++i) value += w[i] * panel_.vertexValues[t[i]];
            base = heatColor(value / top);
          }
        }

        // Flat Lambert shading, two-sided (repaired meshes may still have open, flipped parts).
        const Vec3& p0 = mesh_.positions[t[0]];
        const Vec3 normal = (mesh_.positions[t[1]] - p0).cross(mesh_.positions[t[2]] - p0);
        const double length = normal.norm();
        const double lambert = length > 0.0 ? std::abs(normal.dot(light)) / length : 0.0;
        const double brightness = options_.ambient + (1.0 - options_.ambient) * lambert;
        double rgb[3];
        for (int c = 0; c < 3; ++c) rgb[c] = brightness * base[c];

        // Wireframe: screen distance to the nearest edge, l_i * |2 area| / |opposite edge|.
        if (panel_.wireframe) {
          const Vec3& a = screen_[t[0]];
          const Vec3& b = screen_[t[1]];
          const Vec3& c = screen_[t[2]];
          const double area = std::abs(edgeFunction(a, b, c.x(), c.y()));
          const double edges[3] = {(c - b).head<2>().norm(), (a - c).head<2>().norm(),
                                   (b - a).head<2>().norm()};
          double distance = std::numeric_limits<double>::infinity();
          for (int i = 0; i < 3; ++i) distance = std::min(distance, l[i] * area / edges[i]);
          const double coverage = std::clamp(halfWire + 0.5 - distance, 0.0, 1.0);
          for (int k = 0; k < 3; ++k) rgb[k] += coverage * (options_.wireColor[k] - rgb[k]);
        }
        for (int c = 0; c < 3; ++c) color_[3 * pixel + c] = static_cast<float>(rgb[c]);
      }
    }
  }

  // Phase 3b: a square dot on each marked vertex that no face hides (a depth slack of 1 % of the
  // panel's depth range keeps the vertex's own faces from hiding it).
  void markVertices() {
    if (panel_.markedVertices.empty()) return;
    double nearest = -std::numeric_limits<double>::infinity(), farthest = std::numeric_limits<double>::infinity();
    for (const Vec3& s : screen_) {
      if (!std::isfinite(s.z())) continue;
      nearest = std::max(nearest, s.z());
      farthest = std::min(farthest, s.z());
    }
    const double slack = 0.01 * (nearest - farthest);
    const double half = 0.5 * options_.markerSize;
    for (int v : panel_.markedVertices) {
      const Vec3& s = screen_[v];
      if (!std::isfinite(s.x()) || !std::isfinite(s.y())) continue;
      const int cx = static_cast<int>(std::floor(s.x())), cy = static_cast<int>(std::floor(s.y()));
      if (cx < 0 || cy < 0 || cx >= width_ || cy >= height_) continue;
      if (s.z() + slack < depth_[static_cast<std::size_t>(cy) * width_ + cx]) continue;  // hidden
      for (int y = std::max(0, static_cast<int>(std::ceil(s.y() - half)));
           y <= std::min(height_ - 1, static_cast<int>(std::floor(s.y() + half))); ++y)
        for (int x = std::max(0, static_cast<int>(std::ceil(s.x() - half)));
             x <= std::min(width_ - 1, static_cast<int>(std::floor(s.x() + half))); ++x)
          blend(static_cast<std::size_t>(y) * width_ + x, 1.0, options_.markerColor);
    }
  }

  void blend(std::size_t pixel, double alpha, const Rgb& target) {
    for (int c = 0; c < 3; ++c) {
      float& channel = color_[3 * pixel + c];
      channel = static_cast<float>(channel + alpha * (target[c] - channel));
    }
  }

  // Phase 4: a translucent convex polygon with an opaque outline, hidden where the surface is in
  // front of it.
  void overlayPlane(const std::vector<Vec3>& polygon) {
    if (polygon.size() < 3) return;
    std::vector<Vec3> s;
    for (const Vec3& p : polygon) s.push_back(camera_.project(p));
    const std::size_t n = s.size();
    double minX = s[0].x(), maxX = s[0].x(), minY = s[0].y(), maxY = s[0].y();
    for (const Vec3& p : s) {
      minX = std::min(minX, p.x());
      maxX = std::max(maxX, p.x());
      minY = std::min(minY, p.y());
      maxY = std::max(maxY, p.y());
    }
    const double halfWire = 0.5 * options_.wireWidth;
    const double grow = halfWire + 1.0;
    const int x0 = std::max(0, static_cast<int>(std::floor(minX - grow)));
    const int x1 = std::min(width_ - 1, static_cast<int>(std::ceil(maxX + grow)));
    const int y0 = std::max(0, static_cast<int>(std::floor(minY - grow)));
    const int y1 = std::min(height_ - 1, static_cast<int>(std::ceil(maxY + grow)));

    // The depth key is affine over the plane's screen image: fit it on the largest fan triangle.
    double signedArea = 0.0;
    std::size_t best = 1;
    double bestArea = 0.0;
    for (std::size_t k = 1; k + 1 < n; ++k) {
      const double area = edgeFunction(s[0], s[k], s[k + 1].x(), s[k + 1].y());
      signedArea += area;
      if (std::abs(area) > bestArea) {
        bestArea = std::abs(area);
        best = k;
      }
    }
    const bool fill = bestArea > kMinScreenArea && options_.planeOpacity > 0.0;
    const Vec3& a = s[0];
    const Vec3& b = s[best];
    const Vec3& c = s[best + 1];
    const double fitArea = edgeFunction(a, b, c.x(), c.y());
    const double orientation = signedArea >= 0.0 ? 1.0 : -1.0;

    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const double px = x + 0.5;
        const double py = y + 0.5;
        const std::size_t pixel = static_cast<std::size_t>(y) * width_ + x;
        // Fill: inside every edge of the convex polygon and in front of the surface.
        if (fill) {
          bool inside = true;
          for (std::size_t k = 0; k < n && inside; ++k) {
            inside = orientation * edgeFunction(s[k], s[(k + 1) % n], px, py) >= 0.0;
          }
          if (inside) {
            const double key =
                (edgeFunction(b, c, px, py) * a.z() + edgeFunction(c, a, px, py) * b.z() +
                 edgeFunction(a, b, px, py) * c.z()) /
                fitArea;
            if (key > depth_[pixel]) blend(pixel, options_.planeOpacity, options_.planeColor);
          }
        }
        // Outline: antialiased segments, depth interpolated along each segment.
        for (std::size_t k = 0; k < n; ++k) {
          const Vec3& p = s[k];
          const Vec3& q = s[(k + 1) % n];
          const Eigen::Vector2d d = (q - p).head<2>();
          const double length2 = d.squaredNorm();
          const double along =
              length2 > 0.0
                  ? std::clamp(((px - p.x()) * d.x() + (py - p.y()) * d.y()) / length2, 0.0, 1.0)
                  : 0.0;
          const double distance =
              std::hypot(px - (p.x() + along * d.x()), py - (p.y() + along * d.y()));
          const double coverage = std::clamp(halfWire + 0.5 - distance, 0.0, 1.0);
          const double key = p.z() + along * (q.z() - p.z());
          if (coverage > 0.0 && key > depth_[pixel]) blend(pixel, coverage, options_.planeColor);
        }
      }
    }
  }

  const RenderPanel& panel_;
  const IndexedMesh& mesh_;
  const Camera& camera_;
  const RenderOptions& options_;
  const int width_;
  const int height_;
  std::vector<Vec3> screen_;   // per vertex: screen x, y and depth key
  std::vector<double> depth_;  // per pixel: depth key of the front face (-inf = background)
  std::vector<int> face_;      // per pixel: front face (-1 = background)
  std::vector<float> color_;   // per pixel: RGB in [0, 255]
};

void writeToStream(void* context, void* data, int size) {
  static_cast<std::ostream*>(context)->write(static_cast<const char*>(data), size);
}

}  // namespace

RenderView RenderView::named(const std::string& name) {
  RenderView view;
  if (name == "front") {
    view.azimuth = 0.0;
    view.elevation = 0.0;
  } else if (name == "side") {
    view.azimuth = 90.0;
    view.elevation = 0.0;
  } else if (name == "top") {
    view.azimuth = 0.0;
    view.elevation = 90.0;
  } else if (name == "iso") {
    view.azimuth = 45.0;
    view.elevation = std::atan(1.0 / std::sqrt(2.0)) / kDegree;  // 35.26: the cube diagonal
  } else {
    throw UsageError("render: unknown view '" + name + "' (use front, side, top or iso)");
  }
  return view;
}

void RenderView::validate() const {
  require(std::isfinite(azimuth), "render: azimuth must be finite");
  require(elevation >= -90.0 && elevation <= 90.0,
          "render: elevation must be in [-90, 90] degrees");
  require(projection == Projection::kOrthographic || (fieldOfView > 0.0 && fieldOfView < 120.0),
          "render: field of view must be in (0, 120) degrees");
  require(width >= 1 && width <= kMaxPanelSide && height >= 1 && height <= kMaxPanelSide,
          "render: image width and height must be in [1, 16384] pixels");
}

void RenderOptions::validate() const {
  view.validate();
  require(columns >= 0, "render: columns must be >= 0");
  require(ambient >= 0.0 && ambient <= 1.0, "render: ambient must be in [0, 1]");
  require(margin >= 0.0 && margin <= 0.45, "render: margin must be in [0, 0.45]");
  require(valuePercentile > 0.0 && valuePercentile <= 1.0,
          "render: value percentile must be in (0, 1]");
  require(wireWidth > 0.0 && wireWidth <= 16.0, "render: wire width must be in (0, 16] pixels");
  require(planeOpacity >= 0.0 && planeOpacity <= 1.0, "render: plane opacity must be in [0, 1]");
  require(planePadding >= 0.0 && planePadding <= 1.0, "render: plane padding must be in [0, 1]");
  require(markerSize > 0.0 && markerSize <= 64.0, "render: marker size must be in (0, 64] pixels");
}

Rgb heatColor(double t) {
  // Piecewise linear through blue, cyan, green, yellow, red at t = 0, 1/4, 1/2, 3/4, 1.
  static const double kStops[5][3] = {
      {0, 0, 255}, {0, 255, 255}, {0, 255, 0}, {255, 255, 0}, {255, 0, 0}};
  const double x = std::isfinite(t) ? std::clamp(t, 0.0, 1.0) * 4.0 : 0.0;
  const int i = std::min(3, static_cast<int>(x));
  const double u = x - i;
  Rgb color;
  for (int c = 0; c < 3; ++c) {
    color[c] = static_cast<std::uint8_t>(
        std::lround(kStops[i][c] + u * (kStops[i + 1][c] - kStops[i][c])));
  }
  return color;
}

Image renderPanels(const std::vector<RenderPanel>& panels, const RenderOptions& options) {
  // Phase 1: check the request.
  options.validate();
  require(!panels.empty(), "render: no panels to render");
  for (const RenderPanel& panel : panels) checkPanel(panel);
  const int count = static_cast<int>(panels.size());
  const int columns = options.columns == 0 ? count : std::min(options.columns, count);
  const int rows = (count + columns - 1) / columns;
  const int panelWidth = options.view.width;
  const int panelHeight = options.view.height;
  require(static_cast<double>(columns) * panelWidth * rows * panelHeight * 3.0 <
              static_cast<double>(std::numeric_limits<int>::max()),
          "render: the image would be too large");

  // Phase 2: one camera for all panels: it orbits the centre of the union of their bounding boxes
  // and zooms to fit all their vertices and plane polygons.
  BoundingBox all;
  bool anyPoint = false;
  for (const RenderPanel& panel : panels) {
    BoundingBox box;
    if (!finiteBox(*panel.mesh, box)) continue;
    all.min = anyPoint ? all.min.cwiseMin(box.min) : box.min;
    all.max = anyPoint ? all.max.cwiseMax(box.max) : box.max;
    anyPoint = true;
  }
  if (!anyPoint) all = BoundingBox{Vec3::Constant(-1.0), Vec3::Constant(1.0)};  // nothing to frame
  Camera camera(options.view, all, options.planePadding);
  std::vector<std::vector<std::vector<Vec3>>> planePolygons(panels.size());  // per panel, plane
  for (std::size_t i = 0; i < panels.size(); ++i) {
    BoundingBox box;
    if (!finiteBox(*panels[i].mesh, box)) continue;
    const Vec3 pad = Vec3::Constant(options.planePadding * box.diagonal());
    box.min -= pad;
    box.max += pad;
    for (const Plane& plane : panels[i].planes) planePolygons[i].push_back(planeInBox(plane, box));
  }
  std::vector<const std::vector<Vec3>*> framed;
  for (std::size_t i = 0; i < panels.size(); ++i) {
    framed.push_back(&panels[i].mesh->positions);
    for (const std::vector<Vec3>& polygon : planePolygons[i]) framed.push_back(&polygon);
  }
  camera.frame(framed, options.view, options.margin);

  // Phase 3: render each panel into its cell, row by row.
  Image image;
  image.width = columns * panelWidth;
  image.height = rows * panelHeight;
  image.rgb.assign(3 * static_cast<std::size_t>(image.width) * image.height, 0);
  for (std::size_t i = 0; i < image.rgb.size(); i += 3) {
    for (int c = 0; c < 3; ++c) image.rgb[i + c] = options.view.background[c];
  }
  for (int index = 0; index < count; ++index) {
    PanelRasterizer rasterizer(panels[index], camera, options);
    const std::vector<float>& color = rasterizer.run(planePolygons[index]);
    const int left = (index % columns) * panelWidth;
    const int topRow = (index / columns) * panelHeight;
    for (int y = 0; y < panelHeight; ++y) {
      for (int x = 0; x < panelWidth; ++x) {
        const std::size_t from = 3 * (static_cast<std::size_t>(y) * panelWidth + x);
        const std::size_t to = 3 * (static_cast<std::size_t>(topRow + y) * image.width + left + x);
        for (int c = 0; c < 3; ++c) {
          image.rgb[to + c] =
              static_cast<std::uint8_t>(std::clamp(color[from + c], 0.0f, 255.0f) + 0.5f);
        }
      }
    }
  }
  return image;
}

void writePng(const Image& image, std::ostream& out) {
  require(image.width > 0 && image.height > 0 &&
              image.rgb.size() == 3 * static_cast<std::size_t>(image.width) * image.height,
          "render: the image to write is empty or its pixel buffer has the wrong size");
  const int ok = stbi_write_png_to_func(writeToStream, &out, image.width, image.height, 3,
                                        image.rgb.data(), 3 * image.width);
  if (ok == 0 || !out) throw OutputError("render: cannot write the PNG image");
}

}  // namespace symremesh
