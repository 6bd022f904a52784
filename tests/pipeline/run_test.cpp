// runPipelineOnMesh is runPipeline from the repair on: the same mesh and report from a mesh held
// in memory as from its file, and nothing written without an output path.
#include "symremesh/pipeline/demo_model.h"
#include "symremesh/pipeline/mesh_io.h"
#include "symremesh/pipeline/run.h"
#include "test_paths.h"

#include <gtest/gtest.h>

#include <filesystem>

using namespace symremesh;

namespace {

// The report less what differs between two runs of the same work: times and paths.
nlohmann::json withoutTimes(nlohmann::json r) {
  for (const char* key : {"timings", "detect_timings", "input"}) r.erase(key);
  r["remesh"].erase("timings");
  r["output"].erase("path");
  return r;
}

// A run of the demo mask's mirror plane (x = 0) given, to 300 faces.
RunOptions maskTo300Faces() {
  RunOptions o;
  o.planeSource = PlaneSource::kGiven;
  SymmetryPlane mirror;
  mirror.plane = Plane(Vec3::UnitX(), 0.0);
  o.givenPlanes = {mirror};
  o.target = TargetKind::kFaces;
  o.targetFaces = 300;
  return o;
}

}  // namespace

TEST(Run, OnMeshEqualsOnItsFile) {
  const std::string dir = test::makeTempDir("run_on_mesh");
  DemoModelOptions demo;
  demo.faces = 3000;
  const std::string input = dir + "/mask.ply";
  writeMeshFile(input, makeDemoMask(demo));

  RunOptions o = maskTo300Faces();
  o.input = input;
  o.output = dir + "/file.ply";
  resolveDependentOptions(o);
  const RunResult fromFile = runPipeline(o);

  RunOptions m = o;
  m.output.clear();
  const RunResult fromMesh = runPipelineOnMesh(readMeshFile(input), m);
  EXPECT_EQ(fromMesh.output.positions, readMeshFile(o.output).positions);
  EXPECT_EQ(fromMesh.output.triangles, readMeshFile(o.output).triangles);
  EXPECT_EQ(fromMesh.output.positions, fromFile.output.positions);
  EXPECT_EQ(fromMesh.faceProxy.size(), fromMesh.output.numFaces());
  EXPECT_EQ(withoutTimes(fromMesh.report), withoutTimes(fromFile.report));
  // Only the file run wrote a mesh.
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) files += entry.is_regular_file();
  EXPECT_EQ(files, 2);
}

// With a face budget the collapses do not follow the patches: the Lloyd iterations are skipped
// unless asked for, and asked for they change nothing in the mesh.
TEST(Run, AFaceBudgetSkipsTheLloydIterationsThatChangeNothing) {
  DemoModelOptions demo;
  demo.faces = 3000;
  const IndexedMesh mask = makeDemoMask(demo);
  RunOptions o = maskTo300Faces();
  o.evaluate = false;
  resolveDependentOptions(o);
  const RunResult skipped = runPipelineOnMesh(mask, o);
  RunOptions asked = o;
  asked.lloydWithBudget = true;
  const RunResult lloyd = runPipelineOnMesh(mask, asked);
  EXPECT_EQ(skipped.report["remesh"]["iterations"], 0);
  EXPECT_GT(lloyd.report["remesh"]["iterations"].get<int>(), 0);
  EXPECT_EQ(skipped.output.positions, lloyd.output.positions);
  EXPECT_EQ(skipped.output.triangles, lloyd.output.triangles);
}

TEST(Run, ResolveDependentOptions) {
  RunOptions o;
  o.detect.gridSize = 32;
  o.remeshOptions.partition.supportDistance = 0.02;
  resolveDependentOptions(o);
  EXPECT_EQ(o.detect.coarseGridSize, 32);
  EXPECT_EQ(o.evaluation.supportDistance, 0.02);
}
