// Validity checks of the dual mesh and the local repair (issue 5; REFERENCE.md §3 on CGAL VSA's
// failures: non-manifold and self-intersecting output at low and high proxy counts). The dual is
// a contraction of label cells; adding points splits cells, and with every vertex a point the
// dual is the input itself, so repeated local refinement always ends in a valid mesh when the
// input is valid.
#include "symremesh/remesh/mesh_validity.h"

#include "symremesh/core/surface_mesh.h"

#include "symremesh/core/parallel.h"
#include "symremesh/core/triangle_tree.h"
#include "symremesh/remesh/face_intersections.h"

#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

namespace symremesh {
namespace {

constexpr int kFallbackLevel = 6;  // repairs of one patch before it falls back to its vertices
// New points of a patch's first fallback (4 times as many at each next one).
constexpr std::size_t kFallbackPoints = 32;

std::uint64_t edgeKey(int a, int b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
         static_cast<std::uint32_t>(b);
}

int findRoot(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

// Faces lower than kDegenerateHeight x diagonal.
std::vector<int> degenerateFaces(const MeshPoints& points, const DualMesh& dual, double diagonal) {
  std::vector<int> out;
  for (int f = 0; f < static_cast<int>(dual.faces.size()); ++f) {
    const Vec3& a = points.points[dual.faces[f][0]].position;
    const Vec3& b = points.points[dual.faces[f][1]].position;
    const Vec3& c = points.points[dual.faces[f][2]].position;
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const double height = longest > 0.0 ? (b - a).cross(c - a).norm() / longest : 0.0;
    if (height < kDegenerateHeight * diagonal) out.push_back(f);
  }
  return out;
}

// Pairs of intersecting faces (face_intersections.h: PMP's rules).
std::vector<std::pair<int, int>> intersectingFaces(const MeshPoints& points, const DualMesh& dual) {
  std::vector<Vec3> positions(points.size());
  for (int p = 0; p < points.size(); ++p) positions[p] = points.points[p].position;
  return intersectingTriangles(positions, dual.faces);
}

}  // namespace

std::string ValidityCheck::summary() const {
  std::ostringstream s;
  s << nonManifoldEdges << " non-manifold edges, " << nonManifoldVertices << " non-manifold vertices, "
    << wrongBorderEdges << " wrong border edges, " << topologyMismatches << " topology mismatches, "
    << degenerateFaces << " degenerate faces, " << folds << " folds, " << selfIntersections
    << " self-intersections, " << deviatingPatches
    << " patches off the surface";
  return s.str();
}

ValidityCheck checkDualMesh(const PatchMesh& mesh, const ChordSet& chords, const MeshPoints& points,
                            const DualMesh& dual, bool selfIntersections, double maxDeviation) {
  ValidityCheck check;
  const int nf = static_cast<int>(dual.faces.size());
  std::vector<char> badFace(nf, 0);
  std::set<int> badPatches, badPoints;

  // Phase 1: directed and undirected edges.
  std::unordered_map<std::uint64_t, int> directed;
  std::unordered_map<std::uint64_t, std::vector<int>> undirected;
  directed.reserve(3 * nf);
  undirected.reserve(3 * nf);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = dual.faces[f][k], b = dual.faces[f][(k + 1) % 3];
      auto [it, inserted] = directed.emplace(edgeKey(a, b), f);
      if (!inserted) {
        check.nonManifoldEdges += 1;
        badFace[f] = badFace[it->second] = 1;
      }
      undirected[edgeKey(std::min(a, b), std::max(a, b))].push_back(f);
    }
  std::unordered_set<std::uint64_t> expectedBorder;
  for (const Chord& chord : chords.chords) {
    if (chord.right >= 0) continue;
    for (std::size_t s = 0; s + 1 < chord.pointIndices.size(); ++s) {
      const int a = dual.resolve(points.pointOfVertex[chord.path[chord.pointIndices[s]]]);
      const int b = dual.resolve(points.pointOfVertex[chord.path[chord.pointIndices[s + 1]]]);
      if (a != b) expectedBorder.insert(edgeKey(std::min(a, b), std::max(a, b)));
    }
  }
  for (const auto& [key, faces] : undirected) {
    if (faces.size() > 2) {
      check.nonManifoldEdges += 1;
      for (int f : faces) badFace[f] = 1;
    } else if (faces.size() == 1 && !expectedBorder.count(key)) {
      check.wrongBorderEdges += 1;
      badFace[faces[0]] = 1;
      // The triangle missing on the other side belongs to the patch across the edge (e.g. the
      // patch around an island, whose flood skipped the island's boundary edge): refine it too.
      const std::vector<int> a = incidentPatches(mesh, points.points[static_cast<int>(key >> 32)].vertex);
      const std::vector<int> b = incidentPatches(mesh, points.points[static_cast<int>(key & 0xffffffffu)].vertex);
      std::vector<int> both;
      std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(both));
      for (int patch : both)
        if (patch != dual.facePatch[faces[0]]) badPatches.insert(patch);
    }
  }
  for (const Chord& chord : chords.chords) {
    if (chord.right >= 0) continue;
    for (std::size_t s = 0; s + 1 < chord.pointIndices.size(); ++s) {
      const int a = dual.resolve(points.pointOfVertex[chord.path[chord.pointIndices[s]]]);
      const int b = dual.resolve(points.pointOfVertex[chord.path[chord.pointIndices[s + 1]]]);
      if (a == b) continue;
      auto it = undirected.find(edgeKey(std::min(a, b), std::max(a, b)));
      if (it == undirected.end() || it->second.size() != 1) {
        check.wrongBorderEdges += 1;
        badPatches.insert(chord.left);
        badPoints.insert(a);
        badPoints.insert(b);
      }
    }
  }

  // Phase 2: one fan per vertex (the link of a vertex is one path or one cycle).
  std::vector<int> start(points.size() + 1, 0), incident(3 * nf);
  for (const auto& t : dual.faces)
    for (int v : t) start[v + 1] += 1;
  for (int p = 0; p < points.size(); ++p) start[p + 1] += start[p];
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int f = 0; f < nf; ++f)
      for (int v : dual.faces[f]) incident[fill[v]++] = f;
  }
  for (int p = 0; p < points.size(); ++p) {
    const int count = start[p + 1] - start[p];
    if (count == 0) continue;
    std::unordered_map<int, int> next;
    std::unordered_set<int> targets;
    for (int i = start[p]; i < start[p + 1]; ++i) {
      const auto& t = dual.faces[incident[i]];
      const int k = t[0] == p ? 0 : (t[1] == p ? 1 : 2);
      next[t[(k + 1) % 3]] = t[(k + 2) % 3];
      targets.insert(t[(k + 2) % 3]);
    }
    int first = -1, open = 0;
    for (const auto& [from, to] : next) {
      if (targets.count(from)) continue;
      open += 1;
      if (first < 0 || from < first) first = from;
    }
    if (first < 0) first = next.begin()->first;  // a closed fan: start anywhere
    int walked = 0;
    for (int v = first; walked <= count;) {
      auto it = next.find(v);
      if (it == next.end()) break;
      walked += 1;
      v = it->second;
      if (v == first) break;
    }
    if (open > 1 || walked != count) {
      check.nonManifoldVertices += 1;
      badPoints.insert(p);
      for (int i = start[p]; i < start[p + 1]; ++i) badFace[incident[i]] = 1;
    }
  }

  // Phase 3: degenerate faces.
  for (int f : degenerateFaces(points, dual, mesh.diagonal)) {
    check.degenerateFaces += 1;
    badFace[f] = 1;
  }

  // Phase 3b: folds (dropped bubbles): the repair puts a point inside each side, where it lies.
  for (const DualMesh::Fold& fold : dual.folds) {
    check.folds += 1;
    check.foldFaces.insert(check.foldFaces.end(), fold.faces.begin(), fold.faces.end());
    for (int p : fold.points) badPoints.insert(p);
  }

  // Phase 4: per input component one output piece with the same Euler characteristic.
  std::vector<int> parent(points.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (const auto& t : dual.faces) {
    parent[findRoot(parent, t[1])] = findRoot(parent, t[0]);
    parent[findRoot(parent, t[2])] = findRoot(parent, t[0]);
  }
  const int nc = mesh.numComponents();
  std::vector<std::set<int>> pieces(nc);
  std::vector<int> euler(nc, 0);
  for (int p = 0; p < points.size(); ++p) {
    if (start[p + 1] == start[p]) continue;
    const int c = mesh.vertexComponent[points.points[p].vertex];
    pieces[c].insert(findRoot(parent, p));
    euler[c] += 1;
  }
  for (int f = 0; f < nf; ++f) euler[mesh.vertexComponent[points.points[dual.faces[f][0]].vertex]] += 1;
  for (const auto& [key, faces] : undirected) {
    euler[mesh.vertexComponent[points.points[static_cast<int>(key >> 32)].vertex]] -= 1;
  }
  // Local defects say where to repair; a topology mismatch without them marks the smaller pieces
  // (or, when there is one piece, the whole component).
  bool localDefects = !badPatches.empty() || check.folds > 0;
  for (int f = 0; f < nf && !localDefects; ++f) localDefects = badFace[f] != 0;
  std::vector<int> pieceFaces(points.size(), 0);
  for (const auto& t : dual.faces) pieceFaces[findRoot(parent, t[0])] += 1;
  std::vector<int> largestPiece(nc, -1);
  for (int c = 0; c < nc; ++c)
    for (int root : pieces[c])
      if (largestPiece[c] < 0 || pieceFaces[root] > pieceFaces[largestPiece[c]]) largestPiece[c] = root;
  std::vector<char> wholeComponent(nc, 0);
  for (int c = 0; c < nc; ++c) {
    if (pieces[c].size() == 1 && euler[c] == mesh.componentEuler[c]) continue;
    check.topologyMismatches += 1;
    if (pieces[c].size() > 1) {
      for (int f = 0; f < nf; ++f) {
        const int root = findRoot(parent, dual.faces[f][0]);
        if (mesh.vertexComponent[points.points[dual.faces[f][0]].vertex] == c && root != largestPiece[c]) {
          badFace[f] = 1;
        }
      }
    } else if (pieces[c].empty() || !localDefects) {
      wholeComponent[c] = 1;
    }
  }
  for (int f = 0; f < mesh.numFaces(); ++f) {
    if (wholeComponent[mesh.vertexComponent[mesh.triangles[f][0]]]) badPatches.insert(mesh.facePatch[f]);
  }

  // Phase 5: self-intersections, once the mesh is combinatorially sound.
  if (selfIntersections && check.nonManifoldEdges == 0 && check.nonManifoldVertices == 0 &&
      check.degenerateFaces == 0 &&
      check.wrongBorderEdges == 0) {
    const auto pairs = intersectingFaces(points, dual);
    check.selfIntersections = static_cast<int>(pairs.size());
    std::set<int> crossing;
    for (const auto& [f, g] : pairs) {
      Vec3 lo = points.points[dual.faces[f][0]].position, hi = lo;
      for (const int face : {f, g})
        for (const int v : dual.faces[face]) {
          lo = lo.cwiseMin(points.points[v].position);
          hi = hi.cwiseMax(points.points[v].position);
        }
      check.intersectionBoxes.push_back({lo, hi});
      badFace[f] = badFace[g] = 1;
      check.intersectingFaces.push_back(dual.faceSource[f]);
      check.intersectingFaces.push_back(dual.faceSource[g]);
      for (int v : dual.faces[f]) crossing.insert(v);
      for (int v : dual.faces[g]) crossing.insert(v);
    }
    check.intersectingPoints.assign(crossing.begin(), crossing.end());
  }

  // Phase 6: lost features, once everything else holds: per patch, the mesh vertex farthest from
  // the output if it lies beyond maxDeviation x the diagonal (an ear cut off at its base).
  if (maxDeviation > 0.0 && nf > 0 && check.valid() && badPatches.empty()) {
    std::vector<Vec3> positions(points.size());
    for (int p = 0; p < points.size(); ++p) positions[p] = points.points[p].position;
    const TriangleTree tree(positions, dual.faces);
    std::vector<double> distance(mesh.numVertices(), 0.0);
    parallelFor(mesh.numVertices(), [&](std::size_t v) {
      distance[v] = std::sqrt(tree.squaredDistance(mesh.positions[v]));
    }, /*grain=*/512);
    const double limit = maxDeviation * mesh.diagonal;
    std::vector<int> farthest(mesh.patches.size(), -1);
    for (int v = 0; v < mesh.numVertices(); ++v) {
      if (distance[v] <= limit || mesh.vertexFaceStart[v] == mesh.vertexFaceStart[v + 1]) continue;
      const int patch = mesh.facePatch[mesh.vertexFaces[mesh.vertexFaceStart[v]]];
      if (farthest[patch] < 0 || distance[v] > distance[farthest[patch]]) farthest[patch] = v;
    }
    for (int patch = 0; patch < static_cast<int>(farthest.size()); ++patch) {
      if (farthest[patch] < 0) continue;
      check.deviatingPatches += 1;
      check.farVertices.push_back(farthest[patch]);
    }
  }

  for (int f = 0; f < nf; ++f) {
    if (!badFace[f]) continue;
    badPatches.insert(dual.facePatch[f]);
    for (int v : dual.faces[f]) badPoints.insert(v);
  }
  check.badPatches.assign(badPatches.begin(), badPatches.end());
  check.badPoints.assign(badPoints.begin(), badPoints.end());
  return check;
}

std::vector<int> geometricDefectPoints(const MeshPoints& points, const DualMesh& dual, double diagonal,
                                       IncrementalIntersections* intersections) {
  std::set<int> bad;
  const std::vector<int> degenerate = degenerateFaces(points, dual, diagonal);
  for (int f : degenerate) bad.insert(dual.faces[f].begin(), dual.faces[f].end());
  if (intersections && degenerate.empty()) {
    std::vector<Vec3> positions(points.size());
    for (int p = 0; p < points.size(); ++p) positions[p] = points.points[p].position;
    for (const auto& [f, g] : intersections->update(positions)) {
      bad.insert(dual.faces[f].begin(), dual.faces[f].end());
      bad.insert(dual.faces[g].begin(), dual.faces[g].end());
    }
  }
  return {bad.begin(), bad.end()};
}

bool selfIntersectsNear(const SurfaceMesh& mesh, const std::vector<std::array<Vec3, 2>>& regions,
                        double margin) {
  if (regions.empty()) return false;
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, SurfaceMesh::Face_index,
                                                        CGAL::Box_intersection_d::ID_EXPLICIT>;
  std::vector<Box> faceBoxes;
  faceBoxes.reserve(mesh.number_of_faces());
  for (const auto f : mesh.faces()) {
    CGAL::Bbox_3 box;
    for (const auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      box += mesh.point(v).bbox();
    faceBoxes.emplace_back(box, f);
  }
  std::vector<Box> regionBoxes;
  regionBoxes.reserve(regions.size());
  for (const auto& [lo, hi] : regions) {
    regionBoxes.emplace_back(CGAL::Bbox_3(lo.x() - margin, lo.y() - margin, lo.z() - margin,
                                          hi.x() + margin, hi.y() + margin, hi.z() + margin),
                             SurfaceMesh::Face_index());
  }
  std::vector<char> near(mesh.number_of_faces(), 0);
  CGAL::box_intersection_d(faceBoxes.begin(), faceBoxes.end(), regionBoxes.begin(),
                           regionBoxes.end(),
                           [&](const Box& face, const Box&) { near[face.info()] = 1; });
  std::vector<SurfaceMesh::Face_index> faces;
  for (const auto f : mesh.faces())
    if (near[f]) faces.push_back(f);
  return faces.size() >= 2 &&
         CGAL::Polygon_mesh_processing::does_self_intersect<CGAL::Parallel_if_available_tag>(faces,
                                                                                             mesh);
}

int collapseDegenerateFaces(const PatchMesh& mesh, const MeshPoints& points, DualMesh& dual) {
  dual.mergedInto.resize(points.size(), -1);
  auto pos = [&](int p) -> const Vec3& { return points.points[p].position; };
  auto degenerate = [&](const std::array<int, 3>& t) {
    const Vec3 &a = pos(t[0]), &b = pos(t[1]), &c = pos(t[2]);
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    return !(longest > 0.0) || (b - a).cross(c - a).norm() / longest < kDegenerateHeight * mesh.diagonal;
  };
  int collapses = 0;
  for (int pass = 0; pass < 8; ++pass) {
    // Phase 1: degenerate faces in shared-rank order.
    std::vector<std::pair<std::array<int, 3>, int>> order;
    for (int f = 0; f < static_cast<int>(dual.faces.size()); ++f) {
      if (!degenerate(dual.faces[f])) continue;
      std::array<int, 3> key{points.rank(dual.faces[f][0]), points.rank(dual.faces[f][1]),
                             points.rank(dual.faces[f][2])};
      std::sort(key.begin(), key.end());
      order.push_back({key, f});
    }
    if (order.empty()) break;
    std::sort(order.begin(), order.end());
    std::vector<char> removed(dual.faces.size(), 0);
    std::vector<char> touched(points.size(), 0);
    int collapsesThisPass = 0;
    for (const auto& [key, f] : order) {
      if (removed[f]) continue;
      const auto t = dual.faces[f];
      if (touched[t[0]] || touched[t[1]] || touched[t[2]] || !degenerate(t)) continue;
      // Phase 2: the shortest edge; the lower-ranked end point stays.
      int k = 0;
      for (int i = 1; i < 3; ++i)
        if ((pos(t[(i + 1) % 3]) - pos(t[i])).norm() < (pos(t[(k + 1) % 3]) - pos(t[k])).norm()) k = i;
      int keep = t[k], gone = t[(k + 1) % 3];
      if (std::make_pair(points.rank(gone), gone) < std::make_pair(points.rank(keep), keep)) std::swap(keep, gone);
      // Phase 3: the link condition: common neighbours are exactly the edge's opposite vertices.
      std::set<int> nk, ng, opposite;
      int edgeFaces = 0;
      bool borderKeep = false, borderGone = false;
      std::map<std::pair<int, int>, int> edgeUse;
      for (int g = 0; g < static_cast<int>(dual.faces.size()); ++g) {
        if (removed[g]) continue;
        const auto& u = dual.faces[g];
        const bool hasKeep = u[0] == keep || u[1] == keep || u[2] == keep;
        const bool hasGone = u[0] == gone || u[1] == gone || u[2] == gone;
        if (!hasKeep && !hasGone) continue;
        for (int i = 0; i < 3; ++i) {
          const int a = u[i], b = u[(i + 1) % 3];
          if (a == keep || b == keep || a == gone || b == gone) edgeUse[std::minmax(a, b)] += 1;
          if (hasKeep && u[i] != keep) nk.insert(u[i]);
          if (hasGone && u[i] != gone) ng.insert(u[i]);
        }
        if (hasKeep && hasGone) {
          edgeFaces += 1;
          for (int v : u)
            if (v != keep && v != gone) opposite.insert(v);
        }
      }
      for (const auto& [edge, uses] : edgeUse) {
        if (uses != 1) continue;
        if (edge.first == keep || edge.second == keep) borderKeep = true;
        if (edge.first == gone || edge.second == gone) borderGone = true;
      }
      nk.erase(gone);
      ng.erase(keep);
      std::vector<int> common;
      std::set_intersection(nk.begin(), nk.end(), ng.begin(), ng.end(), std::back_inserter(common));
      const bool borderEdge = edgeFaces == 1;
      if (common != std::vector<int>(opposite.begin(), opposite.end())) continue;
      if (borderKeep && borderGone && !borderEdge) continue;
      if (edgeFaces == 2 && nk.size() + ng.size() - common.size() <= 3 && !borderKeep) continue;  // a tetrahedron
      // Phase 4: merge `gone` into `keep`.
      for (int g = 0; g < static_cast<int>(dual.faces.size()); ++g) {
        if (removed[g]) continue;
        auto& u = dual.faces[g];
        const bool hasKeep = u[0] == keep || u[1] == keep || u[2] == keep;
        for (int& v : u)
          if (v == gone) {
            if (hasKeep) removed[g] = 1;
            v = keep;
          }
      }
      dual.mergedInto[gone] = keep;
      touched[keep] = touched[gone] = 1;
      for (int v : common) touched[v] = 1;
      collapsesThisPass += 1;
    }
    // Phase 5: drop the collapsed faces.
    dual.dropFaces(removed);
    collapses += collapsesThisPass;
    if (collapsesThisPass == 0) break;
  }
  return collapses;
}

// Points reverted onto their vertices stay mirror partners where the two vertices are mirror images
// to within this x the diagonal: spot at 50 proxies, seed 1, lost the pairs of its 7
// self-intersections' points, which the fit then moved apart (symmetry error 3.3e-5, 7.6e-4 at the
// worst vertex). On a mesh symmetric only approximately the mirrored positions stood off the
// surface (and mirrorPartners put them back every round), so farther pairs still split.
constexpr double kRevertedPairOffset = 1e-4;

int repairAtDefects(const PatchMesh& mesh, const VertexLabels& labels, const ValidityCheck& check,
                    ChordSet& chords, MeshPoints& points, RepairState& state) {
  if (state.level.empty()) state.level.assign(mesh.patches.size(), 0);
  if (state.full.empty()) state.full.assign(mesh.patches.size(), 0);
  const int before = points.size();
  std::vector<char> badPatch(mesh.patches.size(), 0), badPoint(points.size(), 0);
  for (int p : check.badPatches) badPatch[p] = 1;
  for (int p : check.badPoints) badPoint[p] = 1;

  // Phase 1: the flooded vertices of the broken patches, and the chords around them.
  std::vector<std::vector<int>> flooded(mesh.patches.size());
  for (int v = 0; v < mesh.numVertices(); ++v) {
    if (!labels.flooded[v] || points.pointOfVertex[v] >= 0) continue;
    const int patch = mesh.facePatch[mesh.vertexFaces[mesh.vertexFaceStart[v]]];
    if (badPatch[patch]) flooded[patch].push_back(v);
  }
  std::vector<std::vector<int>> chordsOf(mesh.patches.size());
  for (int c = 0; c < static_cast<int>(chords.chords.size()); ++c) {
    const Chord& chord = chords.chords[c];
    if (badPatch[chord.left]) chordsOf[chord.left].push_back(c);
    if (chord.right >= 0 && badPatch[chord.right]) chordsOf[chord.right].push_back(c);
  }
  // Flooded vertices of every patch, for mirror partners on meshes that are symmetric only up to
  // their tessellation (built when first needed).
  std::vector<std::vector<int>> floodedOfPatch;
  auto nearestFlooded = [&](int patch, const Vec3& target, double within) {
    if (floodedOfPatch.empty()) {
      floodedOfPatch.resize(mesh.patches.size());
      for (int v = 0; v < mesh.numVertices(); ++v) {
        if (labels.flooded[v]) floodedOfPatch[mesh.facePatch[mesh.vertexFaces[mesh.vertexFaceStart[v]]]].push_back(v);
      }
    }
    int best = -1;
    double bestDistance = within * within;
    for (int w : floodedOfPatch[patch]) {
      const double d = (mesh.positions[w] - target).squaredNorm();
      if (points.pointOfVertex[w] < 0 && d < bestDistance) {
        bestDistance = d;
        best = w;
      }
    }
    return best;
  };
  auto addInterior = [&](int patch, int v) {
    if (points.pointOfVertex[v] >= 0) return;
    const int p = points.add(v, mesh.positions[v], PointKind::kInterior);
    for (int k = 0; k < static_cast<int>(mesh.planes.size()); ++k) {
      const int mirrorPatch = mesh.patches[patch].mirror[k];
      if (mirrorPatch < 0) continue;
      int m = mesh.vertexMirror[k][v];
      if (m < 0) {
        // No exact mirror vertex: the nearest free one within half the local edge length.
        double edges = 0.0;
        for (int i = mesh.neighborStart[v]; i < mesh.neighborStart[v + 1]; ++i) edges += mesh.neighborLength[i];
        const int degree = mesh.neighborStart[v + 1] - mesh.neighborStart[v];
        m = nearestFlooded(mirrorPatch, mesh.reflect(k, mesh.positions[v]), degree > 0 ? 0.5 * edges / degree : 0.0);
      }
      if (m < 0 || m == v || !labels.flooded[m] || points.pointOfVertex[m] >= 0) continue;
      if (mesh.facePatch[mesh.vertexFaces[mesh.vertexFaceStart[m]]] != mirrorPatch) continue;
      const int q = points.add(m, mesh.reflect(k, mesh.positions[v]), PointKind::kInterior);
      points.pair(p, q, k);
      break;
    }
  };
  // The longest chord piece with inner vertices around a patch gets a point at its arc middle.
  auto splitLongestChordPiece = [&](int patch) {
    int bestChord = -1, bestIndex = -1;
    double bestLength = 0.0;
    for (int c : chordsOf[patch]) {
      const Chord& chord = chords.chords[c];
      for (std::size_t s = 0; s + 1 < chord.pointIndices.size(); ++s) {
        const int i = chord.pointIndices[s], j = chord.pointIndices[s + 1];
        if (j - i < 2 || chord.arc[j] - chord.arc[i] <= bestLength) continue;
        bestLength = chord.arc[j] - chord.arc[i];
        bestChord = c;
        const double middle = 0.5 * (chord.arc[i] + chord.arc[j]);
        bestIndex = i + 1;
        for (int k = i + 1; k < j; ++k)
          if (std::abs(chord.arc[k] - middle) < std::abs(chord.arc[bestIndex] - middle)) bestIndex = k;
      }
    }
    if (bestChord >= 0) insertChordPoint(mesh, chords, points, bestChord, bestIndex);
  };

  // A free vertex becomes a point (interior, or on its chord), counted as a refinement of `patch`.
  std::vector<char> refined(mesh.patches.size(), 0);
  auto pointAtVertex = [&](int v, int patch) {
    if (points.pointOfVertex[v] >= 0) return false;
    if (labels.flooded[v]) {
      addInterior(mesh.facePatch[mesh.vertexFaces[mesh.vertexFaceStart[v]]], v);
    } else if (chords.chordOfVertex[v] >= 0) {
      insertChordPoint(mesh, chords, points, chords.chordOfVertex[v], chords.indexOnChord[v]);
    } else {
      return false;
    }
    refined[patch] = 1;
    return true;
  };
  // A point at a vertex of the mesh face that produced a broken output triangle (a free interior
  // vertex, the farthest from its point; else a free chord vertex): that triangle splits in three.
  auto refineAtFace = [&](int f) {
    int best = -1;
    for (int v : mesh.triangles[f]) {
      if (points.pointOfVertex[v] >= 0 || !labels.flooded[v]) continue;
      if (best < 0 || labels.distance[v] > labels.distance[best]) best = v;
    }
    if (best >= 0) {
      pointAtVertex(best, mesh.facePatch[f]);
      return;
    }
    for (int v : mesh.triangles[f])
      if (pointAtVertex(v, mesh.facePatch[f])) return;
  };

  // Phase 1a: each side of a fold gets a point where the fold lies; a patch that lost a feature
  // gets one at its vertex farthest from the output.
  for (int f : check.foldFaces) refineAtFace(f);
  for (int v : check.farVertices) pointAtVertex(v, mesh.facePatch[mesh.vertexFaces[mesh.vertexFaceStart[v]]]);

  // Phase 1b: points of intersecting faces go back onto the surface first (their mesh vertex);
  // patches where that happened are checked again before they are refined.
  // A mirrored pair goes back as two points at their own vertices, no longer mirrored: on a mesh
  // that is symmetric only approximately, the mirrored positions are what stood off the surface
  // (and mirrorPartners would put them back every round).
  std::vector<char> moved(mesh.patches.size(), 0);
  auto markMoved = [&](int vertex) {
    for (int i = mesh.vertexFaceStart[vertex]; i < mesh.vertexFaceStart[vertex + 1]; ++i) {
      moved[mesh.facePatch[mesh.vertexFaces[i]]] = 1;
    }
  };
  // A pair whose vertices are mirror images to within kRevertedPairOffset stays a pair: mirrored
  // at their vertices, they stand off the surface by at most half that.
  auto revertToVertex = [&](int p) {
    MeshPoint& point = points.points[p];
    if (point.atVertex) return;
    const bool stillMirrored = point.partner >= 0 && point.plane >= 0 &&
                               (mesh.reflect(point.plane, mesh.positions[point.vertex]) -
                                mesh.positions[points.points[point.partner].vertex])
                                       .norm() <= kRevertedPairOffset * mesh.diagonal;
    point.atVertex = true;
    point.position = mesh.positions[point.vertex];
    state.revertedPoints += 1;
    markMoved(point.vertex);
    if (point.partner >= 0 && point.partner != p) {
      MeshPoint& image = points.points[point.partner];
      image.atVertex = true;
      image.position = mesh.positions[image.vertex];
      if (!stillMirrored) image.partner = image.plane = -1;
      markMoved(image.vertex);
    }
    if (!stillMirrored) point.partner = point.plane = -1;
  };
  for (int p : check.intersectingPoints) revertToVertex(p);
  // Phase 1c: intersecting triangles whose points were already back on the surface split where
  // they came from.
  for (int f : check.intersectingFaces)
    if (f >= 0 && !moved[mesh.facePatch[f]]) refineAtFace(f);

  for (int patch = 0; patch < static_cast<int>(mesh.patches.size()); ++patch) {
    if (!badPatch[patch] || moved[patch]) continue;
    const int level = ++state.level[patch];
    state.retriangulated += 1;
    if (!state.full[patch] && level > kFallbackLevel) {
      // Phase 3: fall back to more and more of the patch's vertices: every s-th of its free
      // vertices and chord vertices, for kFallbackPoints x 4^j new points at the j-th fallback,
      // up to all of them (its input triangles). A defect the local points did not mend can
      // need far fewer than all: face.obj at 2 proxies with 3 planes jumped from 283 points to
      // 16,612 (32,424 output faces).
      const std::size_t target = kFallbackPoints << (2 * std::min(level - kFallbackLevel - 1, 20));
      const std::size_t free = flooded[patch].size();
      const std::size_t stride = std::max<std::size_t>(1, (free + target - 1) / target);
      if (stride == 1) {
        state.full[patch] = 1;
        state.fullFallbacks += 1;
      }
      const int pointsBefore = points.size();
      for (std::size_t i = 0; i < free; i += stride) addInterior(patch, flooded[patch][i]);
      for (int c : chordsOf[patch]) {
        const int length = static_cast<int>(chords.chords[c].path.size());
        const int step = static_cast<int>(std::min<std::size_t>(stride, length));
        for (int i = step; i + 1 < length; i += step) insertChordPoint(mesh, chords, points, c, i);
      }
      // A fallback that found every vertex a point already goes on to Phase 4 at once (a
      // degenerate triangle of two anchors and a chord point that their projections made
      // collinear: ShapeNet c327cc50 at 100 proxies, seed 1, fell back to the input).
      if (points.size() > pointsBefore) continue;
    }
    if (state.full[patch]) {
      // Phase 4: geometry still broken with every vertex a point: back to the input positions.
      for (int p : check.badPoints) revertToVertex(p);
      continue;
    }
    if (refined[patch] && level < 3) continue;  // refined where it broke: check that first
    // Phase 2: split the broken cells at their farthest vertex (at least one point per patch).
    std::vector<int> farthest(points.size(), -1);
    int overall = -1;
    for (int v : flooded[patch]) {
      const int label = labels.label[v];
      if (label >= 0 && label < static_cast<int>(badPoint.size()) && badPoint[label] &&
          (farthest[label] < 0 || labels.distance[v] > labels.distance[farthest[label]])) {
        farthest[label] = v;
      }
      if (overall < 0 || labels.distance[v] > labels.distance[overall]) overall = v;
    }
    int added = 0;
    for (int label : check.badPoints) {
      if (label < static_cast<int>(farthest.size()) && farthest[label] >= 0) {
        addInterior(patch, farthest[label]);
        added += 1;
      }
    }
    if (added == 0 && overall >= 0) addInterior(patch, overall);
    if (overall < 0 || level >= 3) splitLongestChordPiece(patch);
  }
  const int added = points.size() - before;
  state.addedPoints += added;
  return added + static_cast<int>(std::count(moved.begin(), moved.end(), 1));
}

}  // namespace symremesh
