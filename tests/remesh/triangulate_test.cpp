// The Dijkstra dual, flips and the validity checks and repair, stage by stage.
#include "meshing_test_partition.h"
#include "shapes.h"

#include "symremesh/remesh/edge_flips.h"
#include "symremesh/remesh/mesh_validity.h"
#include "symremesh/remesh/triangulate.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

namespace symremesh::test {
namespace {

const Plane kPlaneX(Vec3::UnitX(), 0.0);

struct Stages {
  PatchMesh mesh;
  ChordSet chords;
  MeshPoints points;
};

Stages pointsOf(const Partition& partition) {
  Stages s;
  s.mesh = buildPatchMesh(partition);
  std::vector<char> isAnchor = findAnchorVertices(s.mesh, true);
  s.chords = traceChords(s.mesh, isAnchor);
  s.points = placeAnchors(s.mesh, isAnchor, 0.05);
  matchChords(s.mesh, s.points, s.chords);
  placeSecondaryPoints(s.mesh, 0.2, true, s.chords, s.points);
  mirrorPartners(s.mesh, s.points);
  return s;
}

TEST(Triangulate, LabelsStayInsideTheirPatch) {
  const Stages s = pointsOf(clusteredPartition(symmetricBlob(3), 10, std::nullopt));
  const VertexLabels labels = labelVertices(s.mesh, s.chords, s.points);
  for (int v = 0; v < s.mesh.numVertices(); ++v) {
    ASSERT_GE(labels.label[v], 0) << v;
    if (!labels.flooded[v]) continue;
    // A flooded vertex lies inside one patch; its point is on that patch's boundary.
    const int patch = s.mesh.facePatch[s.mesh.vertexFaces[s.mesh.vertexFaceStart[v]]];
    const std::vector<int> around = incidentPatches(s.mesh, s.points.points[labels.label[v]].vertex);
    EXPECT_TRUE(std::find(around.begin(), around.end(), patch) != around.end()) << v;
    EXPECT_GT(labels.distance[v], 0.0);
  }
}

TEST(Triangulate, MirroredPatchesGetMirroredCells) {
  const Stages s = pointsOf(clusteredPartition(symmetricBlob(3), 10, kPlaneX));
  const VertexLabels labels = labelVertices(s.mesh, s.chords, s.points);
  for (int v = 0; v < s.mesh.numVertices(); ++v) {
    const int m = s.mesh.vertexMirror[0][v];
    ASSERT_GE(m, 0);
    EXPECT_EQ(labels.label[m], s.points.points[labels.label[v]].partner) << v;
  }
}

TEST(Triangulate, DualOfAllVerticesIsTheInput) {
  const Partition partition = clusteredPartition(symmetricBlob(2), 6, std::nullopt);
  Stages s = pointsOf(partition);
  for (int v = 0; v < s.mesh.numVertices(); ++v) {
    if (s.points.pointOfVertex[v] < 0) s.points.add(v, s.mesh.positions[v], PointKind::kInterior);
  }
  const DualMesh dual = dualTriangles(s.mesh, labelVertices(s.mesh, s.chords, s.points));
  EXPECT_EQ(static_cast<int>(dual.faces.size()), s.mesh.numFaces());
}

TEST(Validity, DetectsBrokenDualsAndAcceptsTheInput) {
  Stages s = pointsOf(clusteredPartition(symmetricBlob(2), 6, std::nullopt));
  for (int v = 0; v < s.mesh.numVertices(); ++v) {
    if (s.points.pointOfVertex[v] < 0) s.points.add(v, s.mesh.positions[v], PointKind::kInterior);
  }
  DualMesh dual = dualTriangles(s.mesh, labelVertices(s.mesh, s.chords, s.points));
  EXPECT_TRUE(checkDualMesh(s.mesh, s.chords, s.points, dual).valid());

  DualMesh missing = dual;  // a hole
  missing.faces.pop_back();
  missing.facePatch.pop_back();
  missing.faceSource.pop_back();
  const ValidityCheck hole = checkDualMesh(s.mesh, s.chords, s.points, missing);
  EXPECT_FALSE(hole.valid());
  EXPECT_GT(hole.wrongBorderEdges, 0);
  EXPECT_FALSE(hole.badPatches.empty());

  DualMesh twice = dual;  // a repeated face
  twice.faces.push_back(dual.faces.front());
  twice.facePatch.push_back(dual.facePatch.front());
  twice.faceSource.push_back(dual.faceSource.front());
  EXPECT_GT(checkDualMesh(s.mesh, s.chords, s.points, twice).nonManifoldEdges, 0);

  DualMesh flat = dual;  // a degenerate face
  const auto t = flat.faces.front();
  s.points.points[t[2]].position = 0.5 * (s.points.points[t[0]].position + s.points.points[t[1]].position);
  EXPECT_GT(checkDualMesh(s.mesh, s.chords, s.points, flat).degenerateFaces, 0);
}

// A triangle that two patches both produce with opposite orientations is dropped from the dual
// but reported as a fold, with its patches and points, so the repair refines it.
TEST(Validity, FoldsAreReportedWithTheirPatches) {
  Stages s = pointsOf(clusteredPartition(symmetricBlob(3), 12, kPlaneX));
  const VertexLabels labels = labelVertices(s.mesh, s.chords, s.points);
  const DualMesh dual = dualTriangles(s.mesh, labels);
  ASSERT_FALSE(dual.folds.empty());
  std::set<std::array<int, 3>> kept;
  for (auto t : dual.faces) {
    std::sort(t.begin(), t.end());
    kept.insert(t);
  }
  const ValidityCheck check = checkDualMesh(s.mesh, s.chords, s.points, dual);
  EXPECT_EQ(check.folds, static_cast<int>(dual.folds.size()));
  EXPECT_FALSE(check.valid());
  for (const DualMesh::Fold& fold : dual.folds) {
    EXPECT_EQ(kept.count(fold.points), 0u);  // dropped from the faces
    EXPECT_NE(fold.patches[0], fold.patches[1]);
    for (int k : {0, 1}) {
      EXPECT_EQ(s.mesh.facePatch[fold.faces[k]], fold.patches[k]);
      EXPECT_TRUE(std::find(check.foldFaces.begin(), check.foldFaces.end(), fold.faces[k]) != check.foldFaces.end());
    }
    for (int p : fold.points)
      EXPECT_TRUE(std::binary_search(check.badPoints.begin(), check.badPoints.end(), p));
  }
  RepairState state;
  EXPECT_GT(repairAtDefects(s.mesh, labels, check, s.chords, s.points, state), 0);
}

// A mirrored pair in an intersecting triangle goes back to its own two mesh vertices and stops
// being mirrored (mirroring would move it off the surface again on the next round).
TEST(Validity, IntersectingMirroredPointsGoBackUnpaired) {
  IndexedMesh blob = symmetricBlob(3);
  for (Vec3& p : blob.positions)
    if (p.x() < 0.0) p *= 1.05;  // symmetric only approximately
  Stages s = pointsOf(clusteredPartition(blob, 12, kPlaneX));
  int paired = -1;
  for (int p = 0; p < s.points.size() && paired < 0; ++p)
    if (s.points.points[p].partner >= 0 && s.points.points[p].partner != p) paired = p;
  ASSERT_GE(paired, 0);
  const int image = s.points.points[paired].partner;
  const VertexLabels labels = labelVertices(s.mesh, s.chords, s.points);
  ValidityCheck check;
  check.selfIntersections = 1;
  check.intersectingPoints = {paired};
  RepairState state;
  EXPECT_GT(repairAtDefects(s.mesh, labels, check, s.chords, s.points, state), 0);
  for (int p : {paired, image}) {
    const MeshPoint& point = s.points.points[p];
    EXPECT_TRUE(point.atVertex);
    EXPECT_EQ(point.partner, -1);
    EXPECT_EQ(point.position, s.mesh.positions[point.vertex]);
  }
  mirrorPartners(s.mesh, s.points);  // leaves them where they are
  EXPECT_EQ(s.points.points[image].position, s.mesh.positions[s.points.points[image].vertex]);
}

TEST(Validity, RepairAddsPointsInBrokenPatches) {
  Stages s = pointsOf(clusteredPartition(symmetricBlob(3), 1, std::nullopt));
  const VertexLabels labels = labelVertices(s.mesh, s.chords, s.points);
  const DualMesh dual = dualTriangles(s.mesh, labels);
  const ValidityCheck check = checkDualMesh(s.mesh, s.chords, s.points, dual);
  ASSERT_FALSE(check.valid());  // one patch, no boundary: nothing to triangulate
  RepairState state;
  const int before = s.points.size();
  EXPECT_GT(repairAtDefects(s.mesh, labels, check, s.chords, s.points, state), 0);
  EXPECT_GT(s.points.size(), before);
}

TEST(EdgeFlips, FlipsKeepFaceCountAndPatches) {
  Stages s = pointsOf(clusteredPartition(symmetricBlob(3), 12, kPlaneX));
  DualMesh dual = dualTriangles(s.mesh, labelVertices(s.mesh, s.chords, s.points));
  const DualMesh before = dual;
  flipEdgesPerPatch(s.mesh, s.points, dual);
  ASSERT_EQ(dual.faces.size(), before.faces.size());
  std::map<int, int> facesPerPatch, facesPerPatchBefore;
  for (int p : dual.facePatch) facesPerPatch[p] += 1;
  for (int p : before.facePatch) facesPerPatchBefore[p] += 1;
  EXPECT_EQ(facesPerPatch, facesPerPatchBefore);
  // Flips add no defect. (The raw dual of this coarse blob has folds, which only the repair
  // removes; flips neither add nor remove those, since the folded triangles are not in the dual.)
  const ValidityCheck check = checkDualMesh(s.mesh, s.chords, s.points, dual);
  const ValidityCheck unflipped = checkDualMesh(s.mesh, s.chords, s.points, before);
  ValidityCheck noFolds = check;
  noFolds.folds = 0;
  EXPECT_TRUE(noFolds.valid()) << check.summary();
  EXPECT_EQ(check.folds, unflipped.folds);
}

}  // namespace
}  // namespace symremesh::test
