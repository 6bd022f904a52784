// Anchors, correspondences, chords and secondary points on planted partitions.
#include "meshing_checks.h"
#include "meshing_test_partition.h"
#include "shapes.h"

#include "symremesh/core/surface_mesh.h"
#include "symremesh/remesh/anchors.h"
#include "symremesh/remesh/chords.h"
#include "symremesh/remesh/meshing.h"
#include "symremesh/remesh/patch_mesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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

// Few proxies on a blob: curved patches whose planes lie far from their junctions. The limit moves
// every anchor and secondary point the same way at most maxProjection, and the points that pair
// stay exact mirror images.
TEST(Anchors, ProjectionsMoveAPointAtMostTheLimit) {
  const Partition partition = clusteredPartition(symmetricBlob(3), 4, kPlaneX);
  PatchMesh mesh = buildPatchMesh(partition);
  const double limit = 0.01 * mesh.diagonal;
  int beyond = 0;
  for (int v = 0; v < mesh.numVertices(); ++v)
    if ((projectedPosition(mesh, v) - mesh.positions[v]).norm() > limit) beyond += 1;
  ASSERT_GT(beyond, 0) << "the test needs projections beyond the limit";
  const PatchMesh unlimited = mesh;
  mesh.maxProjection = limit;
  std::vector<char> isAnchor = findAnchorVertices(mesh, false);
  ChordSet chords = traceChords(mesh, isAnchor);
  MeshPoints points = placeAnchors(mesh, isAnchor, 0.05);
  matchChords(mesh, points, chords);
  placeSecondaryPoints(mesh, 0.02, true, chords, points);
  int limited = 0;
  for (const MeshPoint& p : points.points) {
    const Vec3& at = mesh.positions[p.vertex];
    const Vec3 shift = p.position - at;
    const Vec3 full = projectedPosition(unlimited, p.vertex) - at;
    EXPECT_LE(shift.norm(), limit * (1.0 + 1e-12)) << p.vertex;
    EXPECT_LE(shift.cross(full).norm(), 1e-12 * mesh.diagonal * mesh.diagonal) << p.vertex;
    EXPECT_GE(shift.dot(full), 0.0) << p.vertex;
    if (full.norm() > limit) {
      limited += 1;
      EXPECT_NEAR(shift.norm(), limit, 1e-12 * mesh.diagonal) << p.vertex;
    } else {
      EXPECT_NEAR((shift - full).norm(), 0.0, 1e-12 * mesh.diagonal) << p.vertex;
    }
  }
  EXPECT_GT(limited, 0);
  mirrorPartners(mesh, points);
  int paired = 0;
  for (const MeshPoint& p : points.points) {
    if (p.partner < 0) continue;
    paired += 1;
    const Vec3 image = mesh.reflect(p.plane, points.points[p.partner].position);
    EXPECT_LE((p.position - image).norm(), 1e-12 * mesh.diagonal);
  }
  EXPECT_GT(paired, 0);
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

// A corresponding junction displaced along the surface (as two floods over halves tessellated
// differently place it) pairs within twice the match distance while the patches around are
// mirror images of their mirror patches; where one of them is not (its plane moved off its
// mirror's), only within the match distance.
TEST(Anchors, DisplacedJunctionsPairWhereThePatchesAreMirrorImages) {
  const PatchMesh symmetric = buildPatchMesh(clusteredPartition(symmetricBlob(3), 12, kPlaneX));
  const std::vector<char> isAnchor = findAnchorVertices(symmetric, false);
  // An anchor off the plane and its mirror vertex, which is an anchor too.
  int lead = -1;
  for (int v = 0; v < symmetric.numVertices() && lead < 0; ++v)
    if (isAnchor[v] && symmetric.positions[v].x() > 0.1 * symmetric.diagonal) lead = v;
  ASSERT_GE(lead, 0);
  const int follower = symmetric.vertexMirror[0][lead];
  ASSERT_GE(follower, 0);
  ASSERT_TRUE(isAnchor[follower]);
  auto partnerOf = [&](const PatchMesh& mesh, double matchDistance) {
    const MeshPoints points = placeAnchors(mesh, isAnchor, matchDistance);
    const int p = points.pointOfVertex[lead];
    return points.points[p].partner < 0 ? -1 : points.points[points.points[p].partner].vertex;
  };
  // 1.5 x the match distance of 0.02 away, along the surface (tangent to the follower's patches).
  PatchMesh displaced = symmetric;
  const Patch& around =
      displaced
          .patches[displaced.facePatch[displaced.vertexFaces[displaced.vertexFaceStart[follower]]]];
  const Vec3 tangent = around.normal.cross(Vec3::UnitX()).normalized();
  displaced.positions[follower] += 0.03 * symmetric.diagonal * tangent;
  EXPECT_EQ(partnerOf(symmetric, 0.02), follower);
  EXPECT_EQ(partnerOf(displaced, 0.02), follower);
  EXPECT_EQ(partnerOf(displaced, 0.01), -1);  // 3x: too far
  // One of the follower's patches 0.01 of the diagonal off its mirror: the input differs there.
  PatchMesh differing = displaced;
  Patch& moved =
      differing
          .patches[differing.facePatch[differing.vertexFaces[differing.vertexFaceStart[follower]]]];
  moved.center += 0.01 * symmetric.diagonal * moved.normal;
  EXPECT_EQ(partnerOf(differing, 0.02), -1);
  EXPECT_EQ(partnerOf(differing, 0.04), follower);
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

// Two squares, mirror images across x = 0: one a single patch, whose border is a cycle without
// anchors, the other cut into two patches, whose border chords are traced from their junctions
// first. The anchor the cycle gets has its mirror image on the other square's border, inside one
// of those chords: that chord splits there, and no anchor lies inside a chord (else the dual's
// border would pass through the anchor where the check expects the chord's ends joined, and the
// meshing would fall back to the input).
TEST(Chords, AMirrorAnchorAddedToACycleSplitsTheChordItLiesOn) {
  IndexedMesh right = gridPatch(6);
  for (Vec3& p : right.positions) p.x() += 1.0;
  IndexedMesh left = right;
  for (Vec3& p : left.positions) p.x() = -p.x();
  for (auto& t : left.triangles) std::swap(t[1], t[2]);
  Partition partition = clusteredPartition(combined(right, left), 2, kPlaneX);
  const IndexedMesh split = toIndexedMesh(partition.split.mesh);
  for (std::size_t f = 0; f < split.numFaces(); ++f) {
    const auto& t = split.triangles[f];
    const Vec3 centroid =
        (split.positions[t[0]] + split.positions[t[1]] + split.positions[t[2]]) / 3.0;
    const bool leftSide = centroid.x() < 0.0;
    partition.faceProxy[f] = leftSide && centroid.y() > 0.5 ? 1 : 0;
    partition.faceTransform[f] = leftSide ? 1 : 0;
  }
  const PatchMesh mesh = buildPatchMesh(partition);
  ASSERT_EQ(mesh.patches.size(), 3u);
  std::vector<char> isAnchor = findAnchorVertices(mesh, false);
  int junctions = 0;
  for (int v = 0; v < mesh.numVertices(); ++v) junctions += isAnchor[v];
  ASSERT_EQ(junctions, 2) << "the cut meets the left square's border twice";
  const ChordSet chords = traceChords(mesh, isAnchor);
  int cycleAnchors = 0, mirrored = 0;
  for (int v = 0; v < mesh.numVertices(); ++v) {
    if (!isAnchor[v] || mesh.positions[v].x() < 0.0) continue;
    cycleAnchors += 1;
    const int m = mesh.vertexMirror[0][v];
    ASSERT_GE(m, 0);
    mirrored += isAnchor[m];
  }
  EXPECT_GE(cycleAnchors, 1);
  EXPECT_EQ(mirrored, cycleAnchors);
  std::size_t chordEdges = 0;
  for (const Chord& chord : chords.chords) {
    ASSERT_GE(chord.path.size(), 2u);
    EXPECT_TRUE(isAnchor[chord.path.front()]);
    EXPECT_TRUE(isAnchor[chord.path.back()]);
    for (std::size_t i = 1; i + 1 < chord.path.size(); ++i)
      EXPECT_FALSE(isAnchor[chord.path[i]]) << "anchor " << chord.path[i] << " inside a chord";
    EXPECT_EQ(chord.arc.size(), chord.path.size());
    EXPECT_EQ(chord.arc.front(), 0.0);
    chordEdges += chord.path.size() - 1;
  }
  EXPECT_EQ(chordEdges, 4u * 6u * 2u + 6u) << "every border and patch boundary edge once";
  const MeshingResult r = extractMesh(partition, MeshingOptions{});
  expectValidOutput(toIndexedMesh(partition.split.mesh), r.mesh);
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

// Mirror specks merge as mirror images. A mirror pair of 5-face patches (the fan of a vertex but
// one face, and its image) next to a mirrorless one-face speck that fills the first fan: merged
// one at a time, the speck grows the first patch to the minimum size, the second merges alone and
// the first is left without its mirror. Merged as a pair, both go and the layout stays mirrored.
TEST(PatchMesh, MirrorSpecksMergeAsMirrorImages) {
  const IndexedMesh blob = symmetricBlob(3);
  Partition partition = clusteredPartition(blob, 8, kPlaneX);
  const PatchMesh before = buildPatchMesh(partition, 0.0);
  const int nf = before.numFaces();
  auto centroid = [&](int f) {
    const auto& t = before.triangles[f];
    return Vec3((before.positions[t[0]] + before.positions[t[1]] + before.positions[t[2]]) / 3.0);
  };
  auto mirrorFace = [&](int f) {
    const Vec3 image = kPlaneX.reflectPoint(centroid(f));
    int best = 0;
    for (int g = 1; g < nf; ++g)
      if ((centroid(g) - image).norm() < (centroid(best) - image).norm()) best = g;
    return best;
  };
  // A vertex well off the plane with six faces, in fan order.
  double maxX = 0.0;
  for (const Vec3& p : before.positions) maxX = std::max(maxX, p.x());
  std::vector<int> fan;
  for (int v = 0; v < before.numVertices() && fan.empty(); ++v) {
    if (before.positions[v].x() < 0.5 * maxX) continue;
    std::vector<int> around;
    for (int i = before.vertexFaceStart[v]; i < before.vertexFaceStart[v + 1]; ++i)
      around.push_back(before.vertexFaces[i]);
    if (around.size() != 6) continue;
    fan.push_back(around.front());
    while (fan.size() < 6) {
      int next = -1;
      for (int g : before.oppositeFace[fan.back()])
        if (g >= 0 && std::count(around.begin(), around.end(), g) &&
            !std::count(fan.begin(), fan.end(), g))
          next = g;
      if (next < 0) break;
      fan.push_back(next);
    }
    if (fan.size() != 6) fan.clear();
  }
  ASSERT_EQ(fan.size(), 6u);
  const int pair = static_cast<int>(partition.proxies.size());
  const int single = pair + 1;
  partition.proxies.push_back(partition.proxies[partition.faceProxy[fan[0]]]);
  partition.proxies.push_back(partition.proxies[partition.faceProxy[fan[0]]]);
  for (int i = 0; i < 5; ++i) {
    partition.faceProxy[fan[i]] = pair;
    partition.faceProxy[mirrorFace(fan[i])] = pair;
  }
  partition.faceProxy[fan[5]] = single;
  const int np = static_cast<int>(buildPatchMesh(partition, 0.0).patches.size());
  const double fraction = 5.5 * np / nf;  // the minimum patch size is 6
  const PatchMesh merged = buildPatchMesh(partition, fraction, true);
  for (const Patch& patch : merged.patches) {
    EXPECT_NE(patch.proxy, pair);
    EXPECT_NE(patch.proxy, single);
    EXPECT_GE(patch.mirror[0], 0) << "proxy " << patch.proxy << " transform " << patch.transform;
  }
  for (int f = 0; f < nf; ++f) {
    if (kPlaneX.signedDistance(centroid(f)) >= 0.0) continue;
    EXPECT_EQ(merged.facePatch[f], merged.patches[merged.facePatch[mirrorFace(f)]].mirror[0]) << f;
  }
}

// Where the input is a mirror image at a face, the follower (negative) side takes the lead side's
// labels even where the face fits its own patch's plane better; where the halves differ, the fit
// guard keeps them. On the lead side, two rings of a proxy's faces next to a neighbouring proxy go
// to that neighbour (as two floods over exactly mirrored halves can part ways); the mirror faces
// keep their own proxy.
TEST(PatchMesh, MirrorLabelsFollowTheLeadWhereTheFacesAreMirrorImages) {
  auto build = [](const IndexedMesh& mesh, std::vector<int>* moved) {
    Partition partition = clusteredPartition(mesh, 24, kPlaneX);
    const PatchMesh flat = buildPatchMesh(partition, 0.0);
    const int nf = flat.numFaces();
    std::vector<Vec3> centroid(nf), normal(nf);
    for (int f = 0; f < nf; ++f) {
      const auto& t = flat.triangles[f];
      const Vec3 &a = flat.positions[t[0]], &b = flat.positions[t[1]], &c = flat.positions[t[2]];
      centroid[f] = (a + b + c) / 3.0;
      normal[f] = (b - a).cross(c - a).normalized();
    }
    std::vector<int> mirror(nf, 0);
    for (int f = 0; f < nf; ++f) {
      const Vec3 image = kPlaneX.reflectPoint(centroid[f]);
      for (int g = 1; g < nf; ++g)
        if ((centroid[g] - image).norm() < (centroid[mirror[f]] - image).norm()) mirror[f] = g;
    }
    partition.mirrorFace = {mirror};
    // The lead-side proxy pair (a, b) sharing most edges whose planes differ by 15 ... 35 degrees.
    std::map<std::pair<int, int>, int> shared;
    for (int f = 0; f < nf; ++f)
      for (int g : flat.oppositeFace[f])
        if (g >= 0 && partition.faceTransform[f] == 0 && partition.faceTransform[g] == 0 &&
            partition.faceProxy[f] != partition.faceProxy[g])
          shared[{partition.faceProxy[f], partition.faceProxy[g]}] += 1;
    std::pair<int, int> pair{-1, -1};
    for (const auto& [ab, count] : shared) {
      const double cosine =
          partition.proxies[ab.first].normal.dot(partition.proxies[ab.second].normal);
      if (cosine < std::cos(35.0 * M_PI / 180.0) || cosine > std::cos(15.0 * M_PI / 180.0))
        continue;
      if (pair.first < 0 || count > shared[pair]) pair = ab;
    }
    const auto [a, b] = pair;
    EXPECT_GE(a, 0);
    for (int ring = 0; ring < 2 && a >= 0; ++ring) {
      std::vector<int> next;
      for (int f = 0; f < nf; ++f) {
        if (partition.faceProxy[f] != b || partition.faceTransform[f] != 0) continue;
        for (int g : flat.oppositeFace[f])
          if (g >= 0 && partition.faceProxy[g] == a && partition.faceTransform[g] == 0)
            next.push_back(f);
      }
      for (int f : next) partition.faceProxy[f] = a, moved->push_back(f);
    }
    std::sort(moved->begin(), moved->end());
    moved->erase(std::unique(moved->begin(), moved->end()), moved->end());
    return std::pair{partition, mirror};
  };
  // Exact mirror halves: every face whose mirror face moved follows it into the proxy's mirror
  // patch.
  std::vector<int> moved;
  const auto [partition, mirror] = build(symmetricBlob(3), &moved);
  ASSERT_GE(moved.size(), 10u);
  const PatchMesh mesh = buildPatchMesh(partition, 0.0, true);
  std::vector<int> follower(mesh.numFaces(), -1);  // the follower face of each lead face
  for (int f = 0; f < mesh.numFaces(); ++f)
    if (partition.faceTransform[f] == 1) follower[mirror[f]] = f;
  int followed = 0;
  for (int g : moved) {
    const int f = follower[g];
    if (f < 0) continue;
    EXPECT_EQ(mesh.facePatch[f], mesh.patches[mesh.facePatch[g]].mirror[0]) << "face " << f;
    followed += mesh.facePatch[f] == mesh.patches[mesh.facePatch[g]].mirror[0];
  }
  EXPECT_GE(followed, 10);

  // The negative half 0.3 % larger (a mirror image within 1e-3 of the diagonal, not 1e-4): the fit
  // guard keeps some of those faces in their own proxy.
  IndexedMesh unequal = symmetricBlob(3);
  for (Vec3& p : unequal.positions)
    if (p.x() < 0.0) p *= 1.003;
  std::vector<int> movedUnequal;
  const auto [partitionUnequal, mirrorUnequal] = build(unequal, &movedUnequal);
  const PatchMesh meshUnequal = buildPatchMesh(partitionUnequal, 0.0, true);
  std::fill(follower.begin(), follower.end(), -1);
  for (int f = 0; f < meshUnequal.numFaces(); ++f)
    if (partitionUnequal.faceTransform[f] == 1) follower[mirrorUnequal[f]] = f;
  int kept = 0;
  for (int g : movedUnequal) {
    const int f = follower[g];
    if (f >= 0)
      kept += meshUnequal.facePatch[f] != meshUnequal.patches[meshUnequal.facePatch[g]].mirror[0];
  }
  EXPECT_GE(kept, 1);
}

// A small patch that is a whole component stays where it is, though its mirror patch is small
// too and has neighbours: no patch may span two components.
TEST(PatchMesh, AComponentPatchStaysWhenItsMirrorMerges) {
  IndexedMesh island = icosphere(0);  // 20 faces, off the plane on the positive side
  for (Vec3& p : island.positions) p = 0.1 * p + Vec3(3.0, 0.0, 0.0);
  const IndexedMesh blob = symmetricBlob(3);
  Partition partition = clusteredPartition(combined(blob, island), 8, kPlaneX);
  const PatchMesh before = buildPatchMesh(partition, 0.0);
  const int nf = before.numFaces();
  const int component = static_cast<int>(partition.proxies.size());
  partition.proxies.push_back(partition.proxies.front());
  int islandFaces = 0, mirrorFaces = 0;
  for (int f = 0; f < nf; ++f) {
    const Vec3 c = before.positions[before.triangles[f][0]];
    if (before.vertexComponent[before.triangles[f][0]] ==
        before.vertexComponent[before.triangles.back()[0]]) {
      partition.faceProxy[f] = component, partition.faceTransform[f] = 0, ++islandFaces;
    } else if (c.x() < -0.5 && mirrorFaces < 25) {
      partition.faceProxy[f] = component, partition.faceTransform[f] = 1, ++mirrorFaces;
    }
  }
  ASSERT_EQ(islandFaces, 20);
  const int np = static_cast<int>(buildPatchMesh(partition, 0.0).patches.size());
  const PatchMesh merged = buildPatchMesh(partition, 30.5 * np / nf);  // the minimum is 31
  std::map<int, std::set<int>> components;
  for (int f = 0; f < nf; ++f)
    components[merged.facePatch[f]].insert(merged.vertexComponent[merged.triangles[f][0]]);
  for (const auto& [patch, in] : components) EXPECT_EQ(in.size(), 1u) << "patch " << patch;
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
