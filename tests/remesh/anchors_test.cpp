// Anchors, correspondences, chords and secondary points on planted partitions.
#include "meshing_test_partition.h"
#include "shapes.h"

#include "symremesh/remesh/anchors.h"
#include "symremesh/remesh/chords.h"
#include "symremesh/remesh/patch_mesh.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

namespace symremesh::test {
namespace {

const Plane kPlaneX(Vec3::UnitX(), 0.0);

struct Stages {
  PatchMesh mesh;
  std::vector<char> isAnchor;
  ChordSet chords;
  MeshPoints points;
};

Stages runStages(const Partition& partition, bool planeAnchors = true) {
  Stages s;
  s.mesh = buildPatchMesh(partition);
  s.isAnchor = findAnchorVertices(s.mesh, planeAnchors);
  s.chords = traceChords(s.mesh, s.isAnchor);
  s.points = placeAnchors(s.mesh, s.isAnchor, 0.05);
  matchChords(s.mesh, s.points, s.chords);
  placeSecondaryPoints(s.mesh, 0.2, true, s.chords, s.points);
  mirrorPartners(s.mesh, s.points);
  return s;
}

TEST(Anchors, JunctionsOfThreePatchesAreAnchors) {
  const Stages s = runStages(clusteredPartition(symmetricBlob(3), 12, std::nullopt));
  const std::vector<int> degree = boundaryDegree(s.mesh);
  int anchors = 0;
  for (int v = 0; v < s.mesh.numVertices(); ++v) {
    if (incidentPatches(s.mesh, v).size() >= 3) {
      EXPECT_TRUE(s.isAnchor[v]) << v;
    }
    if (degree[v] >= 3) {
      EXPECT_TRUE(s.isAnchor[v]) << v;
    }
    if (s.isAnchor[v]) {
      anchors += 1;
      EXPECT_GE(degree[v], 2) << v;  // on a boundary
      EXPECT_GE(s.points.pointOfVertex[v], 0);
    }
  }
  EXPECT_GE(anchors, 3);
}

TEST(Anchors, PositionsAverageTheIncidentPlanes) {
  const Stages s = runStages(clusteredPartition(symmetricBlob(3), 12, std::nullopt));
  for (const MeshPoint& p : s.points.points) {
    if (p.kind != PointKind::kAnchor) continue;
    // The projection average moves a vertex by at most its largest distance to the planes.
    double largest = 0.0;
    for (int patch : incidentPatches(s.mesh, p.vertex)) {
      const Patch& q = s.mesh.patches[patch];
      largest = std::max(largest, std::abs((s.mesh.positions[p.vertex] - q.center).dot(q.normal)));
    }
    EXPECT_LE((p.position - s.mesh.positions[p.vertex]).norm(), largest + 1e-12);
  }
}

TEST(Anchors, MirroredConfigurationsCorrespondExactly) {
  const Stages s = runStages(clusteredPartition(symmetricBlob(3), 12, kPlaneX));
  int paired = 0;
  for (int a = 0; a < s.points.size(); ++a) {
    const MeshPoint& p = s.points.points[a];
    ASSERT_GE(p.partner, 0) << "every point of an exactly symmetric partition has a partner";
    paired += 1;
    const MeshPoint& q = s.points.points[p.partner];
    EXPECT_EQ(q.partner, a);
    // Partners sit on mirror vertices and at exactly mirrored positions.
    EXPECT_EQ(s.mesh.vertexMirror[0][p.vertex], q.vertex);
    EXPECT_EQ((kPlaneX.reflectPoint(p.position) - q.position).norm(), 0.0);
  }
  EXPECT_GT(paired, 0);
}

TEST(Anchors, PlaneVerticesBetweenPatchesBecomeAnchors) {
  const Partition partition = clusteredPartition(symmetricBlob(3), 12, kPlaneX);
  const Stages with = runStages(partition, true);
  const Stages without = runStages(partition, false);
  int planeAnchors = 0;
  for (int v = 0; v < with.mesh.numVertices(); ++v) {
    if (with.mesh.vertexOnPlane[v] >= 0 && incidentPatches(with.mesh, v).size() >= 2) {
      EXPECT_TRUE(with.isAnchor[v]) << v;
      planeAnchors += 1;
    }
  }
  EXPECT_GT(planeAnchors, 0);
  EXPECT_GT(with.points.size(), without.points.size());
}

TEST(Chords, ChordsRunBetweenAnchorsAlongBoundaries) {
  const Stages s = runStages(clusteredPartition(symmetricBlob(3), 12, kPlaneX));
  const std::vector<int> degree = boundaryDegree(s.mesh);
  ASSERT_FALSE(s.chords.chords.empty());
  for (const Chord& chord : s.chords.chords) {
    EXPECT_TRUE(s.isAnchor[chord.path.front()]);
    EXPECT_TRUE(s.isAnchor[chord.path.back()]);
    for (std::size_t i = 1; i + 1 < chord.path.size(); ++i) {
      EXPECT_FALSE(s.isAnchor[chord.path[i]]);
      EXPECT_EQ(degree[chord.path[i]], 2);
    }
    EXPECT_GE(chord.left, 0);
    EXPECT_NE(chord.left, chord.right);
    EXPECT_EQ(chord.pointIndices.front(), 0);
    EXPECT_EQ(chord.pointIndices.back(), static_cast<int>(chord.path.size()) - 1);
    if (chord.closed()) {
      EXPECT_GE(chord.pointIndices.size(), 4u) << "closed chords carry two points";
    }
  }
}

TEST(Chords, EveryBoundaryLoopOfAPatchHasThreePoints) {
  // Two nested clusters: an island patch whose only boundary is one loop without junctions.
  const Stages s = runStages(clusteredPartition(symmetricBlob(3), 2, std::nullopt));
  std::map<int, int> pointsAroundPatch;
  for (const Chord& chord : s.chords.chords) {
    pointsAroundPatch[chord.left] += static_cast<int>(chord.pointIndices.size()) - 1;
    if (chord.right >= 0) pointsAroundPatch[chord.right] += static_cast<int>(chord.pointIndices.size()) - 1;
  }
  ASSERT_FALSE(pointsAroundPatch.empty());
  for (const auto& [patch, count] : pointsAroundPatch) EXPECT_GE(count, 3) << patch;
}

TEST(Chords, CorrespondingChordsGetMirroredSecondaryPoints) {
  const Stages s = runStages(clusteredPartition(symmetricBlob(4), 20, kPlaneX), false);
  int secondary = 0;
  for (int c = 0; c < static_cast<int>(s.chords.chords.size()); ++c) {
    const Chord& chord = s.chords.chords[c];
    ASSERT_GE(chord.partner, 0);
    const Chord& other = s.chords.chords[chord.partner];
    EXPECT_EQ(chord.pointIndices.size(), other.pointIndices.size());
    std::set<int> mirrored;
    for (int i : other.pointIndices) mirrored.insert(s.mesh.vertexMirror[0][other.path[i]]);
    for (int i : chord.pointIndices) EXPECT_TRUE(mirrored.count(chord.path[i])) << "chord " << c;
    secondary += static_cast<int>(chord.pointIndices.size()) - 2;
  }
  EXPECT_GT(secondary, 0);
}

// A one-face island patch merges into the patch around it before meshing; with the fraction 0
// nothing merges.
TEST(PatchMesh, SpeckPatchesMergeIntoTheirNeighbour) {
  Partition partition = clusteredPartition(symmetricBlob(3), 8, std::nullopt);
  partition.proxies.push_back(partition.proxies.front());
  const int speck = 0;
  const int around = partition.faceProxy[speck];
  partition.faceProxy[speck] = static_cast<int>(partition.proxies.size()) - 1;
  const PatchMesh kept = buildPatchMesh(partition, 0.0);
  EXPECT_EQ(kept.patches.size(), 9u);
  const PatchMesh merged = buildPatchMesh(partition, 0.1);
  ASSERT_EQ(merged.patches.size(), 8u);
  EXPECT_EQ(merged.patches[merged.facePatch[speck]].proxy, around);
  std::map<int, int> faces;
  for (int p : merged.facePatch) faces[p] += 1;
  for (const auto& [patch, count] : faces) EXPECT_GE(count, 4) << patch;
}

TEST(Chords, SmallerThresholdGivesMorePoints) {
  const Partition partition = clusteredPartition(symmetricBlob(3), 8, std::nullopt);
  auto count = [&](double chordError) {
    PatchMesh mesh = buildPatchMesh(partition);
    std::vector<char> isAnchor = findAnchorVertices(mesh, true);
    ChordSet chords = traceChords(mesh, isAnchor);
    MeshPoints points = placeAnchors(mesh, isAnchor, 0.05);
    placeSecondaryPoints(mesh, chordError, false, chords, points);
    return points.size();
  };
  EXPECT_GT(count(0.01), count(0.5));
}

}  // namespace
}  // namespace symremesh::test
