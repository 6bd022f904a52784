// extractMesh end to end on test partitions: validity at many proxy counts, on closed, open,
// genus-one and multi-component inputs; exact mirror symmetry on planted symmetric cases; plain
// versus symmetric mode on an asymmetric mesh; real meshes.
#include "meshing_checks.h"
#include "meshing_test_partition.h"
#include "shapes.h"
#include "symmetry_shapes.h"
#include "test_paths.h"

#include "symremesh/core/errors.h"
#include "symremesh/detect/detect.h"
#include "symremesh/pipeline/mesh_io.h"
#include "symremesh/pipeline/repair.h"
#include "symremesh/remesh/meshing.h"
#include "symremesh/remesh/remesh.h"
#include "symremesh/remesh/vsa_partition.h"

#include <cstdlib>

namespace symremesh::test {
namespace {

const Plane kPlaneX(Vec3::UnitX(), 0.0);

bool underSanitizer() { return std::getenv("SYMREMESH_SANITIZE") != nullptr; }

// Accuracy figures only: fewer samples, no self-intersection test (validity is checked apart).
EvaluateOptions fastEvaluation() {
  EvaluateOptions options;
  options.samples = 30000;
  options.selfIntersections = false;
  return options;
}

// The one plane `symremesh run --max-planes 1` detects, with detection's face support.
std::vector<SymmetryPlane> topPlane(const SurfaceMesh& mesh) {
  DetectOptions detect;
  detect.maxPlanes = 1;
  return detectSymmetries(toIndexedMesh(mesh), detect).planes;
}

// `mesh` remeshed with `planes` at 50 proxies and `seed`, the other options at their defaults.
RemeshResult remeshAt50Proxies(const SurfaceMesh& mesh, const std::vector<SymmetryPlane>& planes,
                               std::uint64_t seed) {
  RemeshOptions options;
  options.partition.proxies = 50;
  options.partition.seed = seed;
  return remeshSurface(mesh, planes, options);
}

MeshingResult meshOf(const Partition& partition, const MeshingOptions& options = {}) {
  return extractMesh(partition, options);
}

// A planted input remeshed with its plane at 50 proxies (30 Lloyd iterations, 5 under the
// sanitizers), checked valid; the result and its symmetry error (50,000 samples) and fraction of
// faces that are mirror images to 1e-6 of the diagonal. Halves within the mirror tolerance are
// made one triangulation first (mirror_halves.h), as `run` does.
struct PlantedRemesh {
  RemeshResult result;
  double symmetryError = 0.0;
  double mirroredFaces = 0.0;
};
PlantedRemesh remeshPlanted(const IndexedMesh& input, const Plane& plane,
                            const MeshingOptions& meshing = {},
                            double mirrorTolerance = MirrorHalvesOptions{}.tolerance) {
  SymmetryPlane symmetry;
  symmetry.plane = plane;
  RemeshOptions options;
  options.partition.proxies = 50;
  options.partition.mirror.tolerance = mirrorTolerance;
  options.partition.iterations = underSanitizer() ? 5 : 30;
  options.meshing = meshing;
  PlantedRemesh out;
  out.result = remeshSurface(toSurfaceMesh(input), {symmetry}, options);
  expectValidOutput(input, out.result.mesh);
  const double diagonal = boundingBox(input.positions).diagonal();
  out.symmetryError = symmetryError(toIndexedMesh(out.result.mesh), plane, 50000, 3);
  out.mirroredFaces = mirroredFaceFraction(out.result.mesh, plane, 1e-6 * diagonal);
  return out;
}

TEST(Meshing, SymmetricBlobIsValidAtEveryProxyCount) {
  const IndexedMesh blob = symmetricBlob(3);
  for (int proxies : {1, 2, 5, 12, 30, 80}) {
    for (bool symmetric : {false, true}) {
      SCOPED_TRACE(testing::Message() << proxies << " proxies, symmetric " << symmetric);
      const MeshingResult r = meshOf(clusteredPartition(blob, proxies, symmetric ? std::optional<Plane>(kPlaneX) : std::nullopt));
      expectValidOutput(blob, r.mesh);
    }
  }
}

TEST(Meshing, OutputIsSmallerThanInput) {
  const IndexedMesh blob = symmetricBlob(4);
  const MeshingResult r = meshOf(clusteredPartition(blob, 30, kPlaneX));
  EXPECT_LT(r.mesh.number_of_faces(), blob.numFaces() / 4);
  EXPECT_GE(r.report.anchors, 3);
}

TEST(Meshing, PlantedSymmetricInputGivesExactlySymmetricOutput) {
  const IndexedMesh blob = symmetricBlob(4);
  for (int proxies : {10, 50}) {
    SCOPED_TRACE(testing::Message() << proxies << " proxies");
    const MeshingResult r = meshOf(clusteredPartition(blob, proxies, kPlaneX));
    const double diagonal = boundingBox(blob.positions).diagonal();
    EXPECT_EQ(mirroredFaceFraction(r.mesh, kPlaneX, 1e-9 * diagonal), 1.0);
    EXPECT_LE(symmetryError(toIndexedMesh(r.mesh), kPlaneX, 20000, 3), 1e-4);
    EXPECT_GT(r.report.pairedVertices, 0);
  }
}

TEST(Meshing, RotatedSymmetricInputStaysSymmetric) {
  const RigidMotion motion = randomRigidMotion(7, 0.5, 2.0);
  const IndexedMesh blob = transformed(symmetricBlob(3), motion);
  const Plane plane = motion.apply(kPlaneX);
  const MeshingResult r = meshOf(clusteredPartition(blob, 20, plane));
  expectValidOutput(blob, r.mesh);
  EXPECT_LE(symmetryError(toIndexedMesh(r.mesh), plane, 20000, 3), 1e-4);
}

TEST(Meshing, TorusKeepsItsGenus) {
  const IndexedMesh ring = torus(48, 16);
  for (int proxies : {3, 8, 40}) {
    SCOPED_TRACE(testing::Message() << proxies << " proxies");
    const MeshingResult r = meshOf(clusteredPartition(ring, proxies, std::nullopt));
    expectValidOutput(ring, r.mesh);
  }
}

TEST(Meshing, OpenGridKeepsItsBorder) {
  const IndexedMesh grid = gridPatch(24);
  for (int proxies : {1, 4, 16}) {
    SCOPED_TRACE(testing::Message() << proxies << " proxies");
    const MeshingResult r = meshOf(clusteredPartition(grid, proxies, std::nullopt));
    expectValidOutput(grid, r.mesh);
  }
}

TEST(Meshing, EveryComponentSurvives) {
  IndexedMesh second = icosphere(2);
  for (Vec3& p : second.positions) p = 0.3 * p + Vec3(3.0, 0.0, 0.0);
  const IndexedMesh both = combined(symmetricBlob(3), second);
  const MeshingResult r = meshOf(clusteredPartition(both, 12, std::nullopt));
  expectValidOutput(both, r.mesh);
}

TEST(Meshing, AsymmetricMeshPlainVersusSymmetricMode) {
  const IndexedMesh noisy = withNormalNoise(symmetricBlob(3), 0.003, 5);
  const MeshingResult plain = meshOf(clusteredPartition(noisy, 20, std::nullopt));
  const MeshingResult symmetric = meshOf(clusteredPartition(noisy, 20, kPlaneX));
  expectValidOutput(noisy, plain.mesh);
  expectValidOutput(noisy, symmetric.mesh);
  EXPECT_EQ(plain.report.pairedVertices, 0);
  EXPECT_LT(symmetryError(toIndexedMesh(symmetric.mesh), kPlaneX, 20000, 3),
            symmetryError(toIndexedMesh(plain.mesh), kPlaneX, 20000, 3));
}

// An outside partition (labels only, as CGAL's proxy map) is refitted and meshed like our own:
// the labels of a plain VSA partition give back its proxies and energy, and a valid mesh.
TEST(Meshing, PartitionFromLabelsMeshesAnOutsidePartition) {
  const IndexedMesh blob = symmetricBlob(3);
  PartitionOptions options;
  options.proxies = 12;
  options.alpha = 0.0;
  const Partition own = partitionSurface(toSurfaceMesh(blob), {}, options).partition;
  const int k = static_cast<int>(own.proxies.size());
  const Partition outside = partitionFromLabels(own.split.mesh, own.faceProxy, k);
  ASSERT_EQ(outside.proxies.size(), own.proxies.size());
  for (int p = 0; p < k; ++p) EXPECT_GT(outside.proxies[p].normal.dot(own.proxies[p].normal), 1.0 - 1e-9) << p;
  EXPECT_NEAR(outside.energy, own.energy, 1e-9 * own.energy);
  const MeshingResult r = meshOf(outside);
  expectValidOutput(blob, r.mesh);
  std::vector<int> bad = own.faceProxy;
  bad[0] = k;
  EXPECT_THROW(partitionFromLabels(own.split.mesh, bad, k), UsageError);
  bad.pop_back();
  EXPECT_THROW(partitionFromLabels(own.split.mesh, bad, k), UsageError);
}

// Islands: two-face patches inside other patches (the outer one an annulus), kept as
// patches (no speck merging). The check marks the patch across a one-sided edge too, so the
// repair refines the annulus that skipped the island's boundary.
TEST(Meshing, IslandPatchesGiveAValidMesh) {
  const IndexedMesh blob = symmetricBlob(3);
  std::vector<std::vector<int>> facesOfVertex(blob.positions.size());
  for (int f = 0; f < static_cast<int>(blob.numFaces()); ++f)
    for (int v : blob.triangles[f]) facesOfVertex[v].push_back(f);
  for (int proxies : {3, 6}) {
    SCOPED_TRACE(testing::Message() << proxies << " proxies");
    Partition partition = clusteredPartition(blob, proxies, std::nullopt);
    for (int centre = 0; centre < static_cast<int>(blob.positions.size()); centre += 37) {
      // an island of two faces: no interior vertex, every vertex on its boundary
      const int f = facesOfVertex[centre][0], g = facesOfVertex[centre][1];
      partition.proxies.push_back(partition.proxies[partition.faceProxy[f]]);
      partition.faceProxy[f] = partition.faceProxy[g] = static_cast<int>(partition.proxies.size()) - 1;
    }
    MeshingOptions options;
    options.minPatchFraction = 0.0;
    const MeshingResult r = meshOf(partition, options);
    expectValidOutput(blob, r.mesh);
  }
}

TEST(Meshing, ReportsTimingsAndRejectsBadOptions) {
  const MeshingResult r = meshOf(clusteredPartition(symmetricBlob(2), 6, kPlaneX));
  EXPECT_FALSE(r.report.timings.empty());
  MeshingOptions bad;
  bad.chordError = 0.0;
  EXPECT_THROW(bad.validate(), UsageError);
  bad = MeshingOptions{};
  bad.targetFaces = -1;
  EXPECT_THROW(bad.validate(), UsageError);
  bad = MeshingOptions{};
  bad.collapse.maxNormalTurn = 0.0;
  EXPECT_THROW(bad.validate(), UsageError);
}

TEST(Meshing, RealMeshesAreValidAt30And200Proxies) {
  std::vector<std::string> names = {"bunny-small.off", "max-planck-decimated.obj", "fandisk.obj"};
  if (underSanitizer()) names.resize(1);
  for (const std::string& name : names) {
    SYMREMESH_REQUIRE_SHARED_MESH(path, name);
    const RepairResult repaired = repairMesh(readMeshFile(path));
    const IndexedMesh input = toIndexedMesh(repaired.mesh);
    for (int proxies : {30, 200}) {
      SCOPED_TRACE(testing::Message() << name << ", " << proxies << " proxies");
      const MeshingResult r = meshOf(clusteredPartition(repaired.mesh, proxies, std::nullopt));
      expectValidOutput(input, r.mesh);
    }
  }
}

}  // namespace
}  // namespace symremesh::test

namespace symremesh::test {
namespace {

// The one call, partitionSurface then extractMesh, with the VSA partition.
TEST(RemeshSurface, SymmetricBlobGivesValidSymmetricOutput) {
  const IndexedMesh blob = symmetricBlob(4);
  SymmetryPlane plane;
  plane.plane = kPlaneX;
  RemeshOptions options;
  options.partition.proxies = 50;
  options.partition.iterations = underSanitizer() ? 5 : 30;
  const RemeshResult r = remeshSurface(toSurfaceMesh(blob), {plane}, options);
  expectValidOutput(blob, r.mesh);
  EXPECT_GT(r.meshing.pairedVertices, 0);
  EXPECT_LE(symmetryError(toIndexedMesh(r.mesh), kPlaneX, 20000, 3), 1e-4);
  EXPECT_FALSE(r.timings.empty());
}

// A real head, symmetric only approximately: the patches of a symmetric proxy keep their own
// offsets, so symmetric mode is about as close to the input as plain mode.
TEST(RemeshSurface, SymmetricModeIsAsAccurateAsPlainOnARealMesh) {
  SYMREMESH_REQUIRE_SHARED_MESH(path, "max-planck-decimated.obj");
  const RepairResult repaired = repairMesh(readMeshFile(path));
  SymmetryPlane plane;  // the plane symremesh detect finds on this mesh
  plane.plane = Plane(Vec3(0.99995498, -0.00880215, -0.00354486).normalized(), 27.9071146);
  const EvaluateOptions fast = fastEvaluation();
  const IndexedMesh input = toIndexedMesh(repaired.mesh);
  RemeshOptions options;
  options.partition.proxies = underSanitizer() ? 100 : 600;
  options.partition.iterations = underSanitizer() ? 3 : 15;
  const RemeshResult plain = remeshSurface(repaired.mesh, {}, options);
  options.symmetry.mode = SymmetryOptions::Mode::kAmount;  // the partition's pairing alone
  options.symmetry.amount = 0.0;
  const RemeshResult symmetric = remeshSurface(repaired.mesh, {plane}, options);
  const double plainError = evaluate(input, toIndexedMesh(plain.mesh), {}, fast).rmsd;
  const double symmetricError = evaluate(input, toIndexedMesh(symmetric.mesh), {}, fast).rmsd;
  EXPECT_LE(symmetricError, 1.25 * plainError) << plainError;
}

// The target on planted inputs, through the real VSA partition at 50 proxies: exactly
// mirror-symmetric inputs with their plane (moved rigidly) give an output whose symmetry error is
// at most 1e-4 of the diagonal, and whose faces are all mirror images of each other to 1e-6; with
// the halves tessellated differently too, since corresponding anchor clusters merge.
// Under the sanitizers (5,120 faces, 5 iterations) the coarser halves' junctions lie farther
// apart and seed 2 keeps 4 anchors unpaired: 8.2e-5 there (seed 1 exact).
TEST(RemeshSurface, PlantedMirrorInputsGiveSymmetricOutputs) {
  const int levels = underSanitizer() ? 4 : 5;
  for (std::uint64_t seed : {1u, 2u}) {
    const MirrorSymmetricShape shape(seed);
    const RigidMotion motion = randomRigidMotion(seed, 0.5, 1.7);
    for (bool jittered : {false, true}) {
      SCOPED_TRACE(testing::Message() << "seed " << seed << (jittered ? ", halves tessellated differently" : ""));
      const IndexedMesh input = transformed(
          jittered ? jitteredHalfTessellated(shape, levels, 0.3, seed) : mirrorTessellated(shape, levels), motion);
      const PlantedRemesh r = remeshPlanted(input, motion.apply(MirrorSymmetricShape::symmetryPlane()));
      EXPECT_LE(r.symmetryError, 1e-4);
      // Which output faces lie in proxies that pair: here every one.
      ASSERT_EQ(r.result.facePairedPlanes.size(), r.result.mesh.number_of_faces());
      EXPECT_EQ(std::count(r.result.facePairedPlanes.begin(), r.result.facePairedPlanes.end(), 1u),
                static_cast<long>(r.result.mesh.number_of_faces()));
      if (!jittered || !underSanitizer()) {
        EXPECT_EQ(r.mirroredFaces, 1.0);
        EXPECT_EQ(r.result.meshing.pairedVertices, static_cast<int>(r.result.mesh.number_of_vertices()));
      }
    }
  }
}

// A box whose flat faces are triangulated along one diagonal on the x > 0 side and along the
// other on the x < 0 side (a CAD model tessellated after modelling): the same surface on both
// sides, but no quad's triangles have mirror images. Mirroring one side onto the other first (the
// default) makes every face pair, so every output is exact; the twins and clusters alone leave
// some outputs off.
TEST(RemeshSurface, BoxWithSidesTriangulatedApartComesOutAnExactMirrorImage) {
  for (std::uint64_t seed : {1u, 2u}) {
    SCOPED_TRACE(testing::Message() << "seed " << seed);
    const RigidMotion motion = randomRigidMotion(seed, 0.5, 1.7);
    const IndexedMesh input = transformed(boxWithSidesTriangulatedApart(6), motion);
    const Plane plane = motion.apply(MirrorSymmetricShape::symmetryPlane());
    const PlantedRemesh r = remeshPlanted(input, plane, {}, MirrorHalvesOptions{}.tolerance);
    EXPECT_EQ(r.result.partition.mirror.plane, 0);
    EXPECT_EQ(r.result.meshing.pairedVertices, static_cast<int>(r.result.mesh.number_of_vertices()));
    EXPECT_EQ(r.mirroredFaces, 1.0);
    EXPECT_LE(r.symmetryError, 1e-12);
  }
}

// A mirror-for-mirror tessellation whose seam vertices sit a hair (1e-3 of an edge) off the plane,
// as a scanned midline does: the split snaps them back onto it, so the output is still an exact
// mirror image (without the snap a sliver strip on one side left corners unpaired).
TEST(RemeshSurface, SeamAHairOffThePlaneStaysExactlySymmetric) {
  const int levels = underSanitizer() ? 4 : 5;
  const MirrorSymmetricShape shape(3);
  IndexedMesh base = mirrorTessellated(shape, levels);
  double edges = 0.0;
  for (const auto& t : base.triangles) edges += (base.positions[t[0]] - base.positions[t[1]]).norm();
  const double hair = 1e-3 * edges / static_cast<double>(base.triangles.size());
  int seam = 0;
  for (Vec3& p : base.positions)
    if (std::abs(p.x()) < 1e-12) p.x() += hair, ++seam;
  ASSERT_GT(seam, 10);
  const RigidMotion motion = randomRigidMotion(5, 0.5, 1.7);
  const PlantedRemesh r = remeshPlanted(transformed(base, motion), motion.apply(MirrorSymmetricShape::symmetryPlane()));
  EXPECT_LE(r.symmetryError, 1e-4);
  EXPECT_EQ(r.mirroredFaces, 1.0);
  EXPECT_EQ(r.result.meshing.pairedVertices, static_cast<int>(r.result.mesh.number_of_vertices()));
}

// The bunny at 30 proxies with its (partial) left-right plane: its ears are not mirror images,
// and one ear's patch capped at its base would be 21 % of the diagonal off; the lost-feature check
// puts a point at the vertex farthest from the output instead.
TEST(RemeshSurface, NoFeatureIsLostOnTheBunny) {
  if (underSanitizer()) GTEST_SKIP() << "slow under the sanitizers";
  SYMREMESH_REQUIRE_SHARED_MESH(path, "stanford-bunny.obj");
  const RepairResult repaired = repairMesh(readMeshFile(path));
  const std::vector<SymmetryPlane> planes = topPlane(repaired.mesh);
  ASSERT_EQ(planes.size(), 1u);
  RemeshOptions options;
  options.partition.proxies = 30;
  const RemeshResult r = remeshSurface(repaired.mesh, planes, options);
  const EvaluateOptions fast = fastEvaluation();
  const EvaluateResult e = evaluate(toIndexedMesh(repaired.mesh), toIndexedMesh(r.mesh), {}, fast);
  EXPECT_LT(e.hausdorff, 0.08);
  EXPECT_LT(e.rmsd, 0.015);
}

// Spot is a mirror image to 5.9e-6 of its diagonal, vertex for vertex, with its plane as
// `remesh --planes` gives it: the output is an exact mirror image at every seed.
TEST(RemeshSurface, SpotComesOutAnExactMirrorImage) {
  SYMREMESH_REQUIRE_SHARED_MESH(path, "spot.obj");
  const RepairResult repaired = repairMesh(readMeshFile(path));
  SymmetryPlane plane;  // `symremesh detect --max-planes 1` on spot.obj
  plane.plane = Plane(Vec3(0.9999999999886774, -4.682187331702432e-06, -8.499821943080098e-07),
                      -5.773343804020721e-06);
  for (std::uint64_t seed = 0; seed < (underSanitizer() ? 2 : 4); ++seed) {
    SCOPED_TRACE(testing::Message() << "seed " << seed);
    RemeshOptions options;
    options.partition.proxies = 50;
    options.partition.seed = seed;
    const RemeshResult r = remeshSurface(repaired.mesh, {plane}, options);
    expectValidOutput(toIndexedMesh(repaired.mesh), r.mesh, true);
    EXPECT_EQ(r.meshing.pairedVertices, static_cast<int>(r.mesh.number_of_vertices()));
    EXPECT_LE(symmetryError(toIndexedMesh(r.mesh), plane.plane, 50000, 3), 1e-12);
  }
}

// At 50 proxies and each seed: a valid output, every anchor paired, an exact mirror image in the
// first plane.
void expectExactMirrorAt50Proxies(const SurfaceMesh& mesh, const std::vector<SymmetryPlane>& planes,
                                  std::initializer_list<std::uint64_t> seeds, double bound = 1e-12) {
  for (std::uint64_t seed : seeds) {
    SCOPED_TRACE(testing::Message() << "seed " << seed);
    RemeshOptions options;
    options.partition.proxies = 50;
    options.partition.seed = seed;
    const RemeshResult r = remeshSurface(mesh, planes, options);
    EXPECT_EQ(r.meshing.pairedVertices, static_cast<int>(r.mesh.number_of_vertices()));
    EXPECT_LE(symmetryError(toIndexedMesh(r.mesh), planes[0].plane, 50000, 3), bound);
  }
}

// Suzanne is a mirror image vertex for vertex to 1e-7 (after the repair drops the flap its fanned
// quads make on the plane); its eyes, which pass through the head, are each other's image face for
// face. Mirrored like the head (their twins are 1e-7 apart, not exact), they come out exact too.
TEST(RemeshSurface, SuzanneWithDetectionSupportIsAnExactMirrorImage) {
  SYMREMESH_REQUIRE_SHARED_MESH(path, "suzanne.obj");
  const RepairResult repaired = repairMesh(readMeshFile(path));
  EXPECT_EQ(repaired.report.flapFaces, 2);
  EXPECT_EQ(repaired.report.components, 3);
  const std::vector<SymmetryPlane> planes = topPlane(repaired.mesh);
  ASSERT_EQ(planes.size(), 1u);
  ASSERT_FALSE(planes[0].faceSupport.empty());
  expectExactMirrorAt50Proxies(repaired.mesh, planes, {1, 4, 5, 7, 15});
}

// face.obj's halves share most vertex positions but not their triangles: only about 78 % of its
// faces have a twin. With the plane given (support computed from the mesh, as `remesh --planes`
// does) a seed without a twin can leave its proxy's mirror patch to a seed of its own elsewhere,
// and the proxy keep two patches that are not mirror images; the smaller patch restarts at the
// mirror face of the larger one's seed, so these seeds come out exact.
TEST(RemeshSurface, FaceScanWithItsPlaneGivenIsAnExactMirrorImage) {
  SYMREMESH_REQUIRE_SHARED_MESH(path, "face.obj");
  const RepairResult repaired = repairMesh(readMeshFile(path));
  std::vector<SymmetryPlane> planes = topPlane(repaired.mesh);
  ASSERT_EQ(planes.size(), 1u);
  planes[0].faceSupport.clear();  // as read from a planes file
  expectExactMirrorAt50Proxies(repaired.mesh, planes, {0, 3});
}

// A ShapeNet soup (one component once repaired) that is its own mirror image within 5.4e-6 of
// the diagonal but triangulated differently on the two sides: only 71 % of its faces have a twin,
// so meshed as it is many anchors go unpaired. Its finer side mirrored onto the other, every face
// pairs: exact.
TEST(RemeshSurface, SoupTriangulatedApartOnItsTwoSidesComesOutAnExactMirrorImage) {
  SYMREMESH_REQUIRE_SHARED_MESH(path, "shapenet/cadd6125bf30f513e10a48f2bbb9bef4.obj");
  const RepairResult repaired = repairMesh(readMeshFile(path));
  const std::vector<SymmetryPlane> planes = topPlane(repaired.mesh);
  ASSERT_EQ(planes.size(), 1u);
  for (std::uint64_t seed : {0u, 1u}) {
    SCOPED_TRACE(testing::Message() << "seed " << seed);
    const RemeshResult r = remeshAt50Proxies(repaired.mesh, planes, seed);
    EXPECT_EQ(r.partition.mirror.plane, 0);
    EXPECT_EQ(r.partition.mirror.components[0], 1);
    expectValidOutput(toIndexedMesh(repaired.mesh), r.mesh);
    EXPECT_EQ(r.meshing.pairedVertices, static_cast<int>(r.mesh.number_of_vertices()));
    EXPECT_LE(symmetryError(toIndexedMesh(r.mesh), planes[0].plane, 50000, 3), 1e-12);
  }
}

// A ShapeNet soup, a thin curved slab of 5 components, mirrored before the partition: at 50
// proxies one proxy's mirror pair of strips bends round its rim, and the strips' planes lie 0.15
// of the diagonal from the junction where they meet the border. Projected onto them in full, that
// anchor would leave the surface (Hausdorff 5 % of the diagonal); limited to maxProjection the
// output stays within 1e-3 RMSD and 2 % Hausdorff, an exact mirror image still.
TEST(RemeshSurface, JunctionsOfACurvedStripStayOnTheSurface) {
  SYMREMESH_REQUIRE_SHARED_MESH(path, "shapenet/afa806973174e442ac4f72bf08dc79a6.obj");
  const RepairResult repaired = repairMesh(readMeshFile(path));
  const std::vector<SymmetryPlane> planes = topPlane(repaired.mesh);
  ASSERT_EQ(planes.size(), 1u);
  const EvaluateOptions fast = fastEvaluation();
  for (std::uint64_t seed : {1u, 2u}) {
    SCOPED_TRACE(testing::Message() << "seed " << seed);
    const RemeshResult r = remeshAt50Proxies(repaired.mesh, planes, seed);
    EXPECT_EQ(r.partition.mirror.plane, 0);
    const EvaluateResult e =
        evaluate(toIndexedMesh(repaired.mesh), toIndexedMesh(r.mesh), {}, fast);
    EXPECT_LT(e.rmsd, 1e-3);
    EXPECT_LT(e.hausdorff, 0.02);
    EXPECT_LE(symmetryError(toIndexedMesh(r.mesh), planes[0].plane, 50000, 3), 1e-12);
  }
}

// face.obj at 2 proxies with its 3 detected planes: each proxy has 4 patches, and a defect at a
// border that the local points do not mend must not send a patch to all of its vertices: the
// fallback grows by 32 x 4^j points per round, and where the projections limited to 2 % of the
// diagonal still need all of them the meshing runs once more unlimited.
TEST(RemeshSurface, AFewProxiesOverSeveralPlanesStaySimplified) {
  if (underSanitizer())
    GTEST_SKIP() << "face.obj's detection and repair are slow under the sanitizers";
  SYMREMESH_REQUIRE_SHARED_MESH(path, "face.obj");
  const RepairResult repaired = repairMesh(readMeshFile(path));
  const std::vector<SymmetryPlane> planes =
      detectSymmetries(toIndexedMesh(repaired.mesh), DetectOptions{}).planes;
  ASSERT_GE(planes.size(), 2u);
  RemeshOptions options;
  options.partition.proxies = 2;
  const RemeshResult r = remeshSurface(repaired.mesh, planes, options);
  EXPECT_LT(r.mesh.number_of_faces(), 4000u);
  expectValidOutput(toIndexedMesh(repaired.mesh), r.mesh);
}

TEST(RemeshSurface, PlainModeOnARealMesh) {
  SYMREMESH_REQUIRE_SHARED_MESH(path, "bunny-small.off");
  const RepairResult repaired = repairMesh(readMeshFile(path));
  for (int proxies : {30, 200}) {
    SCOPED_TRACE(testing::Message() << proxies << " proxies");
    RemeshOptions options;
    options.partition.proxies = proxies;
    options.partition.iterations = underSanitizer() ? 3 : 10;
    const RemeshResult r = remeshSurface(repaired.mesh, {}, options);
    EXPECT_EQ(r.meshing.pairedVertices, 0);
    expectValidOutput(toIndexedMesh(repaired.mesh), r.mesh);
  }
}

}  // namespace
}  // namespace symremesh::test

namespace symremesh::test {
namespace {

// Partial symmetry: halves of one shape triangulated apart, with a dent on the x > 0 side only (a
// gash, the paper's Figure 5). Made symmetric (--symmetry 1), the halves become one triangulation
// but the dent and the undented patch across from it keep their own faces, zipped in: the output
// keeps the dent (no input point farther than a third of its depth), and outside it the vertices
// are exact mirror pairs.
TEST(RemeshSurface, AOneSidedDentStaysWhileTheRestIsMirrored) {
  const int levels = underSanitizer() ? 4 : 5;
  const MirrorSymmetricShape shape(3);
  IndexedMesh input = jitteredHalfTessellated(shape, levels, 0.3, 3);
  const double diagonal = boundingBox(input.positions).diagonal();
  // The dent: vertices within 10 % of the diagonal of a point on the x > 0 side, pushed inwards by
  // up to 8 % of the diagonal (beyond the reach of the move towards the midway surface).
  Vec3 centre = Vec3::Zero();
  for (const Vec3& p : input.positions)
    if (p.x() > centre.x()) centre = p;
  centre = 0.5 * centre + 0.5 * Vec3(centre.x(), 0.0, 0.0);
  Vec3 nearest = input.positions.front();
  for (const Vec3& p : input.positions)
    if ((p - centre).norm() < (nearest - centre).norm()) nearest = p;
  centre = nearest;
  const double radius = 0.1 * diagonal, depth = 0.08 * diagonal;
  for (Vec3& p : input.positions) {
    const double r = (p - centre).norm();
    if (r < radius) p -= depth * (1.0 - r / radius) * (1.0 - r / radius) * p.normalized();
  }
  SymmetryPlane plane;
  plane.plane = MirrorSymmetricShape::symmetryPlane();
  RemeshOptions options;
  options.partition.proxies = 50;
  options.partition.iterations = underSanitizer() ? 5 : 20;
  options.symmetry.mode = SymmetryOptions::Mode::kAmount;
  options.symmetry.amount = 1.0;
  const RemeshResult r = remeshSurface(toSurfaceMesh(input), {plane}, options);
  expectValidOutput(input, r.mesh);
  EXPECT_EQ(r.partition.mirror.plane, 0);
  const IndexedMesh output = toIndexedMesh(r.mesh);
  const EvaluateResult e = evaluate(input, output, {plane.plane}, fastEvaluation());
  EXPECT_LT(e.hausdorff * diagonal, depth / 3.0);
  EXPECT_GT(r.meshing.pairedVertices, static_cast<int>(0.8 * output.numVertices()));
  EXPECT_LT(r.meshing.pairedVertices, static_cast<int>(output.numVertices()));
}

// A plane that supports too little of the surface: auto is the plain result, bit for bit, and the
// report says why.
TEST(Meshing, AutoLeavesAPoorlySupportedPlaneOut) {
  const IndexedMesh input = withNormalNoise(symmetricBlob(3), 0.01, 5);
  SymmetryPlane weak;
  weak.plane = kPlaneX;
  weak.support = 0.4;
  RemeshOptions options;
  options.partition.proxies = 30;
  options.partition.iterations = underSanitizer() ? 5 : 15;
  const RemeshResult autoResult = remeshSurface(toSurfaceMesh(input), {weak}, options);
  options.symmetry.mode = SymmetryOptions::Mode::kOff;
  const RemeshResult plain = remeshSurface(toSurfaceMesh(input), {weak}, options);
  EXPECT_FALSE(autoResult.symmetry.planesUsed);
  EXPECT_NE(autoResult.symmetry.reason.find("below 60 %"), std::string::npos) << autoResult.symmetry.reason;
  const IndexedMesh a = toIndexedMesh(autoResult.mesh), b = toIndexedMesh(plain.mesh);
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.positions, b.positions);
}

}  // namespace
}  // namespace symremesh::test
