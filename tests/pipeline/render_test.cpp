// The software rasteriser: background and coverage, the three colour modes, wireframe and plane
// overlays, shared framing of panels, determinism, PNG round trip, option validation.
#include "shapes.h"

#include "symremesh/core/errors.h"
#include "symremesh/pipeline/evaluate.h"
#include "symremesh/pipeline/render.h"

#include <gtest/gtest.h>

#include <sstream>

#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wunused-function"
#include <stb_image.h>
#pragma GCC diagnostic pop

using namespace symremesh;

namespace {

const Rgb kBackground = {10, 20, 30};

RenderOptions smallOptions(const std::string& view = "front") {
  RenderOptions options;
  options.view = RenderView::named(view);
  options.view.width = 160;
  options.view.height = 120;
  options.view.background = kBackground;
  return options;
}

RenderPanel panelOf(const IndexedMesh& mesh) {
  RenderPanel panel;
  panel.mesh = &mesh;
  return panel;
}

bool isBackground(const Rgb& c) {
  return c == kBackground;
}

// Pixels of the sub-rectangle [x0, x1) x [y0, y1) that are not background.
int coveredPixels(const Image& image, int x0, int x1, int y0, int y1) {
  int count = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) count += isBackground(image.pixel(x, y)) ? 0 : 1;
  }
  return count;
}

int coveredPixels(const Image& image) {
  return coveredPixels(image, 0, image.width, 0, image.height);
}

}  // namespace

TEST(Render, BackgroundAtCornersAndSphereAtCentre) {
  const IndexedMesh sphere = test::icosphere(3);
  const Image image = renderPanels({panelOf(sphere)}, smallOptions("iso"));
  ASSERT_EQ(image.width, 160);
  ASSERT_EQ(image.height, 120);
  ASSERT_EQ(image.rgb.size(), 3u * 160 * 120);
  EXPECT_EQ(image.pixel(0, 0), kBackground);
  EXPECT_EQ(image.pixel(159, 0), kBackground);
  EXPECT_EQ(image.pixel(0, 119), kBackground);
  EXPECT_EQ(image.pixel(159, 119), kBackground);
  EXPECT_FALSE(isBackground(image.pixel(80, 60)));
  // The framing fits the bounding box: the sphere neither vanishes nor overflows the panel.
  const int covered = coveredPixels(image);
  EXPECT_GT(covered, 160 * 120 / 5);
  EXPECT_LT(covered, 160 * 120 * 9 / 10);
}

TEST(Render, EveryNamedViewShowsTheMeshCentred) {
  const IndexedMesh blob = test::symmetricBlob(3);
  for (const std::string view : {"front", "side", "top", "iso"}) {
    RenderOptions options = smallOptions(view);
    for (Projection projection : {Projection::kPerspective, Projection::kOrthographic}) {
      options.view.projection = projection;
      const Image image = renderPanels({panelOf(blob)}, options);
      EXPECT_FALSE(isBackground(image.pixel(80, 60))) << view;
      EXPECT_TRUE(isBackground(image.pixel(0, 0))) << view;
    }
  }
}

TEST(Render, FaceColoursComeThroughScaledByShading) {
  const IndexedMesh sphere = test::icosphere(3);
  RenderPanel panel = panelOf(sphere);
  panel.faceColors.assign(sphere.numFaces(), Rgb{255, 0, 0});
  const RenderOptions options = smallOptions();
  const Image image = renderPanels({panel}, options);
  int red = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const Rgb c = image.pixel(x, y);
      if (isBackground(c)) continue;
      EXPECT_EQ(c[1], 0);
      EXPECT_EQ(c[2], 0);
      EXPECT_GE(c[0], static_cast<int>(options.ambient * 255) - 1);
      ++red;
    }
  }
  EXPECT_GT(red, 1000);
  // The headlight makes the face turned to the viewer (the centre) brighter than the rim.
  const Rgb centre = image.pixel(80, 60);
  int rimX = 0;
  while (isBackground(image.pixel(rimX, 60))) ++rimX;
  EXPECT_GT(centre[0], image.pixel(rimX, 60)[0]);
}

TEST(Render, HeatMapRunsFromBlueToRed) {
  EXPECT_EQ(heatColor(0.0), (Rgb{0, 0, 255}));
  EXPECT_EQ(heatColor(0.5), (Rgb{0, 255, 0}));
  EXPECT_EQ(heatColor(1.0), (Rgb{255, 0, 0}));
  EXPECT_EQ(heatColor(7.0), heatColor(1.0));
  EXPECT_EQ(heatColor(-1.0), heatColor(0.0));

  const IndexedMesh sphere = test::icosphere(3);
  RenderPanel panel = panelOf(sphere);
  panel.valueMax = 1.0f;
  panel.vertexValues.assign(sphere.numVertices(), 0.0f);
  const Rgb zero = renderPanels({panel}, smallOptions()).pixel(80, 60);
  EXPECT_GT(zero[2], 100);
  EXPECT_EQ(zero[0], 0);
  EXPECT_EQ(zero[1], 0);
  panel.vertexValues.assign(sphere.numVertices(), 1.0f);
  const Rgb top = renderPanels({panel}, smallOptions()).pixel(80, 60);
  EXPECT_GT(top[0], 100);
  EXPECT_EQ(top[1], 0);
  EXPECT_EQ(top[2], 0);
}

TEST(Render, HeatValuesFollowTheSurface) {
  // Values growing with x, max from the default percentile: in the front view +x is to the
  // right, so the left of the sphere is blue and the right red.
  const IndexedMesh sphere = test::icosphere(3);
  RenderPanel panel = panelOf(sphere);
  for (const Vec3& p : sphere.positions)
    panel.vertexValues.push_back(static_cast<float>(p.x() + 1.0));
  const Image image = renderPanels({panel}, smallOptions());
  int left = 0;
  while (isBackground(image.pixel(left, 60))) ++left;
  int right = image.width - 1;
  while (isBackground(image.pixel(right, 60))) --right;
  const Rgb l = image.pixel(left + 2, 60);
  const Rgb r = image.pixel(right - 2, 60);
  EXPECT_GT(l[2], l[0]);
  EXPECT_GT(r[0], r[2]);
}

TEST(Render, WireframeDrawsTheTriangulation) {
  const IndexedMesh coarse = test::icosphere(1);
  RenderOptions options = smallOptions("iso");
  options.wireColor = {0, 0, 0};
  options.ambient = 1.0;  // unshaded grey: only the wires can be dark
  RenderPanel panel = panelOf(coarse);
  const auto darkPixels = [&](const Image& image) {
    int dark = 0;
    for (int y = 0; y < image.height; ++y) {
      for (int x = 0; x < image.width; ++x) {
        const Rgb c = image.pixel(x, y);
        dark += !isBackground(c) && c[0] < 100 ? 1 : 0;
      }
    }
    return dark;
  };
  EXPECT_EQ(darkPixels(renderPanels({panel}, options)), 0);
  panel.wireframe = true;
  const Image wired = renderPanels({panel}, options);
  EXPECT_GT(darkPixels(wired), 200);
  EXPECT_EQ(coveredPixels(wired), coveredPixels(renderPanels({panelOf(coarse)}, options)));
}

TEST(Render, PlaneOverlayShowsOnlyWhereThePlaneIs) {
  const IndexedMesh sphere = test::icosphere(3);
  RenderOptions options = smallOptions("iso");
  const Image plain = renderPanels({panelOf(sphere)}, options);
  // A plane that misses the (padded) box changes nothing.
  RenderPanel panel = panelOf(sphere);
  panel.planes = {Plane(Vec3::UnitX(), 5.0)};
  EXPECT_EQ(renderPanels({panel}, options).rgb, plain.rgb);
  // The plane x = 0 sticks out of the sphere: some background pixels take its colour, and so do
  // some front surface pixels (the plane is in front of the far half of the sphere's image).
  panel.planes = {Plane(Vec3::UnitX(), 0.0)};
  const Image withPlane = renderPanels({panel}, options);
  int tintedBackground = 0;
  for (int y = 0; y < plain.height; ++y) {
    for (int x = 0; x < plain.width; ++x) {
      if (!isBackground(plain.pixel(x, y))) continue;
      const Rgb c = withPlane.pixel(x, y);
      tintedBackground += c[2] > kBackground[2] + 20 ? 1 : 0;
    }
  }
  EXPECT_GT(tintedBackground, 20);
  EXPECT_NE(withPlane.rgb, plain.rgb);
  EXPECT_TRUE(isBackground(withPlane.pixel(0, 0)));
}

TEST(Render, RendersAreDeterministic) {
  const IndexedMesh blob = test::symmetricBlob(3);
  RenderPanel panel = panelOf(blob);
  for (const Vec3& p : blob.positions) panel.vertexValues.push_back(static_cast<float>(p.norm()));
  panel.wireframe = true;
  panel.planes = {Plane(Vec3::UnitX(), 0.0)};
  const Image a = renderPanels({panel}, smallOptions("iso"));
  const Image b = renderPanels({panel}, smallOptions("iso"));
  EXPECT_EQ(a.rgb, b.rgb);
  std::ostringstream pngA;
  std::ostringstream pngB;
  writePng(a, pngA);
  writePng(b, pngB);
  EXPECT_EQ(pngA.str(), pngB.str());
}

TEST(Render, PngDecodesToTheSamePixels) {
  const IndexedMesh sphere = test::icosphere(2);
  RenderPanel panel = panelOf(sphere);
  panel.wireframe = true;
  const Image image = renderPanels({panel}, smallOptions("iso"));
  std::ostringstream out;
  writePng(image, out);
  const std::string png = out.str();
  int width = 0;
  int height = 0;
  int channels = 0;
  unsigned char* decoded =
      stbi_load_from_memory(reinterpret_cast<const unsigned char*>(png.data()),
                            static_cast<int>(png.size()), &width, &height, &channels, 3);
  ASSERT_NE(decoded, nullptr);
  EXPECT_EQ(width, image.width);
  EXPECT_EQ(height, image.height);
  EXPECT_EQ(channels, 3);
  const std::vector<std::uint8_t> pixels(decoded, decoded + 3 * width * height);
  stbi_image_free(decoded);
  EXPECT_EQ(pixels, image.rgb);
}

TEST(Render, PanelsShareOneCamera) {
  const IndexedMesh sphere = test::icosphere(3);
  const RenderOptions options = smallOptions("iso");
  // Two identical panels: twice as wide, both halves equal to the single render.
  const Image single = renderPanels({panelOf(sphere)}, options);
  const Image pair = renderPanels({panelOf(sphere), panelOf(sphere)}, options);
  ASSERT_EQ(pair.width, 2 * single.width);
  ASSERT_EQ(pair.height, single.height);
  for (int half = 0; half < 2; ++half) {
    EXPECT_EQ(coveredPixels(pair, half * single.width, (half + 1) * single.width, 0, pair.height),
              coveredPixels(single));
    EXPECT_FALSE(isBackground(pair.pixel(half * single.width + 80, 60)));
  }
  // A grid of two columns for three panels: the unused cell stays background.
  RenderOptions grid = options;
  grid.columns = 2;
  const Image three = renderPanels({panelOf(sphere), panelOf(sphere), panelOf(sphere)}, grid);
  ASSERT_EQ(three.width, 2 * single.width);
  ASSERT_EQ(three.height, 2 * single.height);
  EXPECT_EQ(coveredPixels(three, single.width, three.width, single.height, three.height), 0);
  EXPECT_GT(coveredPixels(three, 0, single.width, single.height, three.height), 0);
  // Next to a twice larger mesh the sphere is framed with it, so it looks about 4x smaller.
  IndexedMesh big = sphere;
  for (Vec3& p : big.positions) p *= 2.0;
  const Image beforeAfter = renderPanels({panelOf(sphere), panelOf(big)}, options);
  const int small = coveredPixels(beforeAfter, 0, single.width, 0, single.height);
  const int large = coveredPixels(beforeAfter, single.width, beforeAfter.width, 0, single.height);
  EXPECT_EQ(large, coveredPixels(single));
  EXPECT_NEAR(static_cast<double>(large) / small, 4.0, 0.5);
}

TEST(Render, MirrorSymmetricMeshGivesAMirrorSymmetricFrontView) {
  // symmetricBlob is exactly symmetric about x = 0, which the front view maps to the vertical
  // centre line of the panel: coverage is mirror-symmetric up to pixel ties on the silhouette.
  const IndexedMesh blob = test::symmetricBlob(3);
  const Image image = renderPanels({panelOf(blob)}, smallOptions("front"));
  int asymmetric = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width / 2; ++x) {
      asymmetric +=
          isBackground(image.pixel(x, y)) != isBackground(image.pixel(image.width - 1 - x, y));
    }
  }
  EXPECT_LE(asymmetric, 4);
  EXPECT_GT(coveredPixels(image), 1000);
}

TEST(Render, BadRequestsThrow) {
  const IndexedMesh sphere = test::icosphere(1);
  RenderOptions options = smallOptions();
  options.view.width = 0;
  EXPECT_THROW(options.validate(), UsageError);
  EXPECT_THROW(renderPanels({panelOf(sphere)}, options), UsageError);
  options = smallOptions();
  options.view.elevation = 91.0;
  EXPECT_THROW(renderPanels({panelOf(sphere)}, options), UsageError);
  options = smallOptions();
  options.view.fieldOfView = 0.0;
  EXPECT_THROW(renderPanels({panelOf(sphere)}, options), UsageError);
  options = smallOptions();
  options.ambient = 1.5;
  EXPECT_THROW(renderPanels({panelOf(sphere)}, options), UsageError);
  EXPECT_THROW(RenderView::named("diagonal"), UsageError);
  EXPECT_THROW(renderPanels({}, smallOptions()), UsageError);
  EXPECT_THROW(renderPanels({RenderPanel{}}, smallOptions()), UsageError);

  RenderPanel panel = panelOf(sphere);
  panel.faceColors.assign(3, Rgb{1, 2, 3});
  EXPECT_THROW(renderPanels({panel}, smallOptions()), UsageError);
  panel = panelOf(sphere);
  panel.vertexValues.assign(sphere.numVertices(), std::nanf(""));
  EXPECT_THROW(renderPanels({panel}, smallOptions()), UsageError);

  IndexedMesh broken = sphere;
  broken.triangles.push_back({0, 1, static_cast<int>(broken.numVertices())});
  EXPECT_THROW(renderPanels({panelOf(broken)}, smallOptions()), InputError);

  EXPECT_THROW(
      {
        std::ostringstream out;
        writePng(Image{}, out);
      },
      UsageError);
}

// Marked vertices show as dots where the camera sees them and not through the surface; an
// unpaired vertex of an otherwise symmetric sphere is found and marked.
TEST(Render, MarkedVerticesShowWhereVisible) {
  IndexedMesh sphere = test::icosphere(3);
  const RenderOptions options = smallOptions("front");
  const auto markerPixels = [&](const RenderPanel& panel) {
    const Image image = renderPanels({panel}, options);
    int count = 0;
    for (int y = 0; y < image.height; ++y)
      for (int x = 0; x < image.width; ++x) count += image.pixel(x, y) == options.markerColor;
    return count;
  };
  // The front view looks along -z at +z's side: the vertex with the largest z is visible, the
  // smallest hidden.
  int front = 0, back = 0;
  for (std::size_t v = 0; v < sphere.numVertices(); ++v) {
    if (sphere.positions[v].z() > sphere.positions[front].z()) front = static_cast<int>(v);
    if (sphere.positions[v].z() < sphere.positions[back].z()) back = static_cast<int>(v);
  }
  RenderPanel panel = panelOf(sphere);
  EXPECT_EQ(markerPixels(panel), 0);
  panel.markedVertices = {front};
  EXPECT_GE(markerPixels(panel), 9);
  panel.markedVertices = {back};
  EXPECT_EQ(markerPixels(panel), 0);
  const Plane plane(Vec3(1, 0, 0), 0.0);
  EXPECT_TRUE(unpairedVertices(sphere, plane).empty());
  sphere.positions[front].x() += 0.05;
  EXPECT_EQ(unpairedVertices(sphere, plane), std::vector<int>{front});
}
