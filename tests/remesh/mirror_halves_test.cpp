// Mirroring near-exact mirror images: a faceted shape whose two sides are triangulated apart
// comes out vertex for vertex and face for face symmetric, with its surface and topology, under
// rigid motions; a pair of components is mirrored too; what is not a mirror image within the
// tolerance is left alone; through the partition every face pairs with its image.
#include "symremesh/remesh/mirror_halves.h"

#include "shapes.h"
#include "symmetry_shapes.h"
#include "symremesh/core/errors.h"
#include "symremesh/remesh/split_faces.h"
#include "symremesh/remesh/vsa_metric.h"
#include "symremesh/remesh/vsa_partition.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace symremesh {
namespace {

// The split, its maps and its components (joined through shared vertices), then mirrorHalves.
MirroredHalves mirrorOf(const IndexedMesh& mesh, const Plane& plane,
                        const MirrorHalvesOptions& options = {}) {
  const SplitMesh split = splitFacesAtPlanes(toSurfaceMesh(mesh), {plane});
  const MirrorMaps maps = computeMirrorMaps(split.mesh, computeFaceGeometry(split.mesh), {plane});
  const IndexedMesh cut = toIndexedMesh(split.mesh);
  std::vector<int> parent(cut.numVertices());
  for (std::size_t v = 0; v < parent.size(); ++v) parent[v] = static_cast<int>(v);
  auto find = [&](int v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (const auto& t : cut.triangles) parent[find(t[1])] = parent[find(t[2])] = find(t[0]);
  std::map<int, int> label;
  std::vector<int> component;
  for (const auto& t : cut.triangles)
    component.push_back(label.emplace(find(t[0]), static_cast<int>(label.size())).first->second);
  return mirrorHalves(split, {plane}, maps, component, static_cast<int>(label.size()), options);
}

// Positions rounded to a grid 1e-9 of the diagonal fine.
using Key = std::tuple<long, long, long>;
Key keyOf(const Vec3& p, double step) {
  return {std::lround(p.x() / step), std::lround(p.y() / step), std::lround(p.z() / step)};
}

// The fraction of vertices whose reflection is a vertex and of faces whose reflection, reversed,
// is a face (both up to 1e-9 of the diagonal).
std::pair<double, double> mirroredFractions(const IndexedMesh& mesh, const Plane& plane) {
  const double step = 1e-9 * boundingBox(mesh.positions).diagonal();
  std::map<Key, int> vertexAt;
  for (std::size_t v = 0; v < mesh.positions.size(); ++v)
    vertexAt[keyOf(mesh.positions[v], step)] = static_cast<int>(v);
  std::vector<int> image(mesh.positions.size(), -1);
  int vertices = 0;
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const auto found = vertexAt.find(keyOf(plane.reflectPoint(mesh.positions[v]), step));
    if (found != vertexAt.end()) image[v] = found->second, ++vertices;
  }
  std::map<std::array<int, 3>, int> faceOf;
  auto rotated = [](std::array<int, 3> t) {
    while (t[0] != std::min({t[0], t[1], t[2]})) t = {t[1], t[2], t[0]};
    return t;
  };
  for (const auto& t : mesh.triangles) faceOf[rotated(t)] = 1;
  int faces = 0;
  for (const auto& t : mesh.triangles) {
    if (image[t[0]] < 0 || image[t[1]] < 0 || image[t[2]] < 0) continue;
    faces += faceOf.count(rotated({image[t[0]], image[t[2]], image[t[1]]}));
  }
  return {double(vertices) / mesh.positions.size(), double(faces) / mesh.triangles.size()};
}

long eulerOf(const IndexedMesh& m) {
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) edges[std::minmax(t[k], t[(k + 1) % 3])] = 1;
  return static_cast<long>(m.positions.size()) - static_cast<long>(edges.size()) +
         static_cast<long>(m.triangles.size());
}

// The mirrored mesh: every vertex and every face has its mirror image, the input's surface area
// and the given Euler characteristic. Returns it.
IndexedMesh expectExactMirrorOf(const IndexedMesh& input, const MirroredHalves& m, const Plane& plane, long euler) {
  const IndexedMesh out = toIndexedMesh(m.split.mesh);
  const auto [vertices, faces] = mirroredFractions(out, plane);
  EXPECT_EQ(vertices, 1.0);
  EXPECT_EQ(faces, 1.0);
  EXPECT_NEAR(surfaceArea(out), surfaceArea(input), 1e-9 * surfaceArea(input));
  EXPECT_EQ(eulerOf(out), euler);
  return out;
}

TEST(MirrorHalves, MakesSidesTriangulatedApartExactMirrorImagesUnderRigidMotions) {
  const test::MirrorSymmetricShape shape(3);
  const IndexedMesh base = test::facetedHalvesTriangulatedApart(shape, 2);
  for (std::uint64_t seed : {0, 5, 9}) {
    SCOPED_TRACE(testing::Message() << "motion " << seed);
    const test::RigidMotion motion =
        seed == 0 ? test::RigidMotion{} : test::randomRigidMotion(seed, 2.0, 0.6);
    const IndexedMesh input = test::transformed(base, motion);
    const Plane plane = motion.apply(test::MirrorSymmetricShape::symmetryPlane());
    // Differently triangulated: few faces have a mirror image.
    EXPECT_LT(mirroredFractions(input, plane).second, 0.2);
    const MirroredHalves m = mirrorOf(input, plane);
    ASSERT_EQ(m.plane, 0);
    EXPECT_EQ(m.components[0], 1);
    EXPECT_NEAR(m.area[0], 1.0, 1e-12);
    // Closed, a sphere; the side kept is the one with more faces (six per facet), so the
    // output has that many.
    const IndexedMesh out = expectExactMirrorOf(input, m, plane, 2);
    EXPECT_GT(out.numFaces(), input.numFaces());
    EXPECT_EQ(m.split.originalFace.size(), out.numFaces());
    for (int f : m.split.originalFace) {
      EXPECT_GE(f, 0);
      EXPECT_LT(f, static_cast<int>(input.numFaces()));
    }
    int onPlane = 0;
    for (std::size_t v = 0; v < out.numVertices(); ++v)
      if (m.split.vertexOnPlane[v] == 0) {
        ++onPlane;
        EXPECT_LT(std::abs(plane.signedDistance(out.positions[v])), 1e-12);
      }
    EXPECT_GT(onPlane, 0);
  }
}

TEST(MirrorHalves, ReplacesOneOfTwoComponentsThatAreEachOthersImage) {
  // Two faceted shapes on either side of x = 0, the left the mirror image of the right but
  // triangulated the other way round.
  const test::MirrorSymmetricShape shape(4);
  test::RigidMotion right;
  right.translation = Vec3(3.0, 0.2, -0.1);
  const IndexedMesh a = test::transformed(test::facetedHalvesTriangulatedApart(shape, 2), right);
  // The shape is its own image in x = 0, so reflecting it there first swaps which side has
  // which triangles; two reflections keep the orientation.
  const Plane plane(Vec3::UnitX(), 0.0);
  IndexedMesh b = test::facetedHalvesTriangulatedApart(shape, 2);
  for (Vec3& p : b.positions) p = plane.reflectPoint(right.apply(Vec3(-p.x(), p.y(), p.z())));
  const IndexedMesh input = test::combined(a, b);
  EXPECT_LT(mirroredFractions(input, plane).second, 0.2);
  const MirroredHalves m = mirrorOf(input, plane);
  ASSERT_EQ(m.plane, 0);
  EXPECT_EQ(m.totalComponents, 2);
  EXPECT_EQ(m.components[0], 2);
  expectExactMirrorOf(input, m, plane, 4);  // two spheres
}

TEST(MirrorHalves, LeavesWhatIsNotAMirrorImageWithinTheToleranceAlone) {
  const test::MirrorSymmetricShape shape(3);
  const IndexedMesh faceted = test::facetedHalvesTriangulatedApart(shape, 2);
  const Plane plane = test::MirrorSymmetricShape::symmetryPlane();
  const double diagonal = boundingBox(faceted.positions).diagonal();
  // A vertex on the x > 0 side moved outwards by 1e-2 of the diagonal, then by 1e-4: beyond the
  // tolerance (1e-3) when every point must be within it, and within it.
  std::size_t moved = 0;
  for (std::size_t v = 0; v < faceted.numVertices(); ++v)
    if (faceted.positions[v].x() > 0.3) moved = v;
  MirrorHalvesOptions every;
  every.coverage = 1.0;
  for (double offset : {1e-2, 1e-4}) {
    IndexedMesh bumped = faceted;
    bumped.positions[moved] += offset * diagonal * bumped.positions[moved].normalized();
    const MirroredHalves m = mirrorOf(bumped, plane, every);
    EXPECT_EQ(m.plane, offset > 1e-3 ? -1 : 0) << offset;
    EXPECT_EQ(m.components[0], offset > 1e-3 ? 0 : 1) << offset;
  }
  // An extra component without an image is kept as it is; the symmetric one is mirrored.
  test::RigidMotion aside;
  aside.translation = Vec3(2.5, 0.0, 0.0);
  aside.scale = 0.3;
  const IndexedMesh extra = test::transformed(test::icosphere(1), aside);
  const IndexedMesh input = test::combined(faceted, extra);
  const MirroredHalves m = mirrorOf(input, plane);
  ASSERT_EQ(m.plane, 0);
  EXPECT_EQ(m.components[0], 1);
  EXPECT_EQ(m.totalComponents, 2);
  const IndexedMesh out = toIndexedMesh(m.split.mesh);
  int keptAsIs = 0;
  for (std::size_t f = 0; f < out.numFaces(); ++f) keptAsIs += !m.mirroredFace[f];
  EXPECT_EQ(keptAsIs, static_cast<int>(extra.numFaces()));
  // Unless the symmetric part is less of the area than minArea asks.
  MirrorHalvesOptions most;
  most.minArea = std::min(1.0, m.area[0] + 0.01);
  const MirroredHalves partial = mirrorOf(input, plane, most);
  EXPECT_EQ(partial.plane, -1);
  EXPECT_NE(partial.rejected.find("% of the area"), std::string::npos) << partial.rejected;
  // Sides already triangulated alike (every face has its exact mirror image) are left as they are.
  const MirroredHalves alike = mirrorOf(test::mirrorTessellated(shape, 3), plane);
  EXPECT_EQ(alike.plane, -1);
  EXPECT_EQ(alike.components[0], 0);
  EXPECT_NEAR(alike.twinned[0], 1.0, 1e-9);
  EXPECT_LT(m.twinned[0], 0.2);
  // Tolerance 0: never.
  MirrorHalvesOptions never;
  never.tolerance = 0.0;
  EXPECT_EQ(mirrorOf(faceted, plane, never).plane, -1);
  EXPECT_THROW(MirrorHalvesOptions{0.5}.validate(), UsageError);
  MirrorHalvesOptions bad;
  bad.coverage = 0.0;
  EXPECT_THROW(bad.validate(), UsageError);
  bad = MirrorHalvesOptions{};
  bad.minArea = 2.0;
  EXPECT_THROW(bad.validate(), UsageError);
}

TEST(MirrorHalves, ThePartitionPairsEveryFaceOfTheMirroredMesh) {
  const test::MirrorSymmetricShape shape(3);
  const SurfaceMesh mesh = toSurfaceMesh(test::facetedHalvesTriangulatedApart(shape, 2));
  SymmetryPlane plane;
  plane.plane = test::MirrorSymmetricShape::symmetryPlane();
  PartitionOptions options;
  options.proxies = 20;
  const PartitionResult r = partitionSurface(mesh, {plane}, options);
  EXPECT_EQ(r.mirror.plane, 0);
  const Partition& p = r.partition;
  int paired = 0;
  for (std::size_t f = 0; f < p.faceProxy.size(); ++f) {
    const int g = p.mirrorFace[0][f];
    paired += p.faceSymmetry[f] == 0 && p.faceProxy[g] == p.faceProxy[f] &&
              p.mirrorFace[0][g] == static_cast<int>(f);
  }
  EXPECT_EQ(paired, static_cast<int>(p.faceProxy.size()));
  options.mirror.tolerance = 0.0;
  EXPECT_EQ(partitionSurface(mesh, {plane}, options).mirror.plane, -1);
}

// With more planes than the mirror plane: the mirrored mesh stays its own mirror image. The
// kept side was cut at a plane 30 degrees off the mirror plane and the reflected side along that
// plane's image; cutting the reflected side at the plane too would make it no mirror image. A
// plane perpendicular to the mirror plane cuts both sides alike.
TEST(MirrorHalves, OtherPlanesLeaveTheMirroredMeshAMirrorImage) {
  const test::MirrorSymmetricShape shape(3);
  const SurfaceMesh mesh = toSurfaceMesh(test::facetedHalvesTriangulatedApart(shape, 2));
  std::vector<SymmetryPlane> planes(3);
  planes[0].plane = test::MirrorSymmetricShape::symmetryPlane();
  planes[1].plane = Plane(Vec3(std::cos(0.52), std::sin(0.52), 0.0), 0.05);
  planes[2].plane = Plane(Vec3::UnitZ(), 0.03);
  PartitionOptions options;
  options.proxies = 20;
  const PartitionResult r = partitionSurface(mesh, planes, options);
  ASSERT_EQ(r.mirror.plane, 0);
  const IndexedMesh out = toIndexedMesh(r.partition.split.mesh);
  const auto [vertices, faces] = mirroredFractions(out, planes[0].plane);
  EXPECT_EQ(vertices, 1.0);
  EXPECT_EQ(faces, 1.0);
  // The perpendicular plane cut the mirrored mesh: its vertices are marked and on it.
  int onLevel = 0;
  for (std::size_t v = 0; v < out.numVertices(); ++v)
    if (r.partition.split.vertexOnPlane[v] == 2) {
      ++onLevel;
      EXPECT_LT(std::abs(planes[2].plane.signedDistance(out.positions[v])), 1e-12);
    }
  EXPECT_GT(onLevel, 0);
}

}  // namespace
}  // namespace symremesh
