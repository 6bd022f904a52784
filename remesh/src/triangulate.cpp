// Dijkstra dual triangulation. Paper §3.4 (flooding from anchor and secondary points, edges
// weighted by length, adjacency of regions gives the triangles), CSAD04 §5; REFERENCE.md §3.
// One global Dijkstra is the same as one flood per patch: a flooded vertex has all its faces in one
// patch, so two flooded vertices of different patches are never adjacent.
#include "symremesh/remesh/triangulate.h"

#include "symremesh/remesh/anchor_clusters.h"

#include <algorithm>
#include <limits>
#include <map>
#include <queue>

namespace symremesh {

void symmetrizeLabels(const PatchMesh& mesh, const ChordSet& chords, const MeshPoints& points,
                      VertexLabels& labels) {
  for (int k = 0; k < static_cast<int>(mesh.planes.size()); ++k) {
    const std::vector<int>& mirror = mesh.vertexMirror[k];
    for (int v = 0; v < mesh.numVertices(); ++v) {
      const int m = mirror[v];
      if (m < 0 || m == v || mirror[m] != v || points.pointOfVertex[v] >= 0 || points.pointOfVertex[m] >= 0) continue;
      // The leading vertex: in the lower patch (flooded) or on the lower chord (chord vertices).
      if (labels.flooded[v] != labels.flooded[m]) continue;
      if (labels.flooded[v]) {
        const int pv = mesh.facePatch[mesh.vertexFaces[mesh.vertexFaceStart[v]]];
        const int pm = mesh.facePatch[mesh.vertexFaces[mesh.vertexFaceStart[m]]];
        if (mesh.patches[pv].mirror[k] != pm || pv > pm || (pv == pm && v > m)) continue;
      } else {
        const int cv = chords.chordOfVertex[v], cm = chords.chordOfVertex[m];
        if (cv < 0 || cm < 0 || chords.chords[cv].partner != cm || chords.chords[cv].plane != k) continue;
        if (cv > cm || (cv == cm && chords.indexOnChord[v] > chords.indexOnChord[m])) continue;
      }
      const int label = labels.label[v];
      if (label < 0) continue;
      const MeshPoint& point = points.points[label];
      if (point.partner < 0 || point.plane != k) continue;
      labels.label[m] = point.partner;
      labels.distance[m] = labels.distance[v];
    }
  }
}

VertexLabels labelVertices(const PatchMesh& mesh, const ChordSet& chords, const MeshPoints& points) {
  const int nv = mesh.numVertices();
  VertexLabels out;
  out.label.assign(nv, -1);
  out.distance.assign(nv, std::numeric_limits<double>::infinity());
  out.flooded.assign(nv, 1);

  // Phase 1: points label their vertices (a merged anchor cluster has several).
  for (int v = 0; v < nv; ++v) {
    const int p = points.pointOfVertex[v];
    if (p < 0) continue;
    out.label[v] = p;
    out.distance[v] = 0.0;
    out.flooded[v] = 0;
  }
  // Phase 2: chord vertices take the nearer point along the chord (ties: lower rank).
  for (const Chord& chord : chords.chords) {
    for (std::size_t s = 0; s + 1 < chord.pointIndices.size(); ++s) {
      const int i = chord.pointIndices[s], j = chord.pointIndices[s + 1];
      const int pi = points.pointOfVertex[chord.path[i]], pj = points.pointOfVertex[chord.path[j]];
      for (int k = i + 1; k < j; ++k) {
        const int v = chord.path[k];
        if (points.pointOfVertex[v] >= 0) continue;
        const double di = chord.arc[k] - chord.arc[i], dj = chord.arc[j] - chord.arc[k];
        const bool first = di < dj || (di == dj && points.rank(pi) <= points.rank(pj));
        out.label[v] = first ? pi : pj;
        out.distance[v] = first ? di : dj;
        out.flooded[v] = 0;
      }
    }
  }
  // Phase 3: the flood into patch interiors from every fixed vertex.
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  for (int v = 0; v < nv; ++v)
    if (!out.flooded[v] && out.label[v] >= 0) queue.push({out.distance[v], v});
  std::vector<char> settled(nv, 0);
  while (!queue.empty()) {
    const auto [d, u] = queue.top();
    queue.pop();
    if (settled[u] || d > out.distance[u]) continue;
    settled[u] = 1;
    const int ru = points.rank(out.label[u]);
    for (int i = mesh.neighborStart[u]; i < mesh.neighborStart[u + 1]; ++i) {
      const int w = mesh.neighbors[i];
      if (!out.flooded[w] || settled[w]) continue;
      const double nd = d + mesh.neighborLength[i];
      if (nd < out.distance[w] ||
          (nd == out.distance[w] && ru < points.rank(out.label[w]))) {
        out.distance[w] = nd;
        out.label[w] = out.label[u];
        queue.push({nd, w});
      }
    }
  }
  symmetrizeLabels(mesh, chords, points, out);
  return out;
}

DualMesh dualTriangles(const PatchMesh& mesh, const VertexLabels& labels) {
  // Phase 1: faces with three labels, keyed by their sorted labels.
  struct Candidate {
    std::array<int, 3> face;
    int patch;
    int orientation;  // +1: an even permutation of the sorted labels
    int meshFace;
  };
  std::map<std::array<int, 3>, std::vector<Candidate>> byKey;
  for (int f = 0; f < mesh.numFaces(); ++f) {
    const auto& t = mesh.triangles[f];
    const std::array<int, 3> face{labels.label[t[0]], labels.label[t[1]], labels.label[t[2]]};
    if (face[0] < 0 || face[1] < 0 || face[2] < 0) continue;
    if (face[0] == face[1] || face[1] == face[2] || face[0] == face[2]) continue;
    std::array<int, 3> key = face;
    std::sort(key.begin(), key.end());
    // Rotate so the smallest label leads; then (s, m, l) is even, (s, l, m) odd.
    std::array<int, 3> rotated = face;
    while (rotated[0] != key[0]) std::rotate(rotated.begin(), rotated.begin() + 1, rotated.end());
    byKey[key].push_back({face, mesh.facePatch[f], rotated[1] == key[1] ? 1 : -1, f});
  }
  // Phase 2: drop bubbles (both orientations), keep one of each repeat, in mesh face order.
  DualMesh out;
  for (const auto& [key, candidates] : byKey) {
    bool positive = false, negative = false;
    for (const Candidate& c : candidates) (c.orientation > 0 ? positive : negative) = true;
    if (positive && negative) {
      const auto other = std::find_if(candidates.begin(), candidates.end(), [&](const Candidate& c) {
        return c.orientation != candidates.front().orientation;
      });
      const Candidate& first = candidates.front();
      out.folds.push_back({key, {first.patch, other->patch}, {first.meshFace, other->meshFace}});
      continue;
    }
    out.faces.push_back(candidates.front().face);
    out.facePatch.push_back(candidates.front().patch);
    out.faceSource.push_back(candidates.front().meshFace);
  }
  return out;
}

int mirrorFollowingPatches(const PatchMesh& mesh, const ChordSet& chords, const MeshPoints& points,
                           DualMesh& dual, const std::vector<char>& allowed) {
  const int np = static_cast<int>(mesh.patches.size());
  // Phase 1: candidate pairs (lead, follower, plane).
  std::vector<int> follower(np, -1), planeOf(np, -1);
  for (int a = 0; a < np; ++a)
    for (int k = 0; k < static_cast<int>(mesh.planes.size()); ++k) {
      const int b = mesh.patches[a].mirror[k];
      if (b > a && mesh.patches[b].mirror[k] == a && follower[a] < 0) {
        follower[a] = b;
        planeOf[a] = k;
      }
    }
  // Phase 2: the chords around a lead must all correspond, point for point.
  std::vector<char> eligible(np, 0);
  for (int a = 0; a < np; ++a) eligible[a] = follower[a] >= 0 && (allowed.empty() || allowed[a]);
  auto partnerOf = [&](int p, int k) {
    const MeshPoint& point = points.points[p];
    return point.partner >= 0 && point.plane == k ? point.partner : -1;
  };
  for (const Chord& chord : chords.chords) {
    if (collapsedChord(points, chord)) continue;  // inside a merged anchor cluster: gone
    for (int side : {chord.left, chord.right}) {
      if (side < 0 || !eligible[side]) continue;
      const int k = planeOf[side];
      bool ok = chord.partner >= 0 && chord.plane == k;
      if (ok) {
        const Chord& other = chords.chords[chord.partner];
        ok = other.left == follower[side] || other.right == follower[side];
        std::vector<int> mine, theirs;
        for (int i : chord.pointIndices) mine.push_back(partnerOf(points.pointOfVertex[chord.path[i]], k));
        for (int i : other.pointIndices) theirs.push_back(points.pointOfVertex[other.path[i]]);
        std::sort(mine.begin(), mine.end());
        std::sort(theirs.begin(), theirs.end());
        ok = ok && mine == theirs;
      }
      if (!ok) eligible[side] = 0;
    }
  }
  // Phase 3: every point of a lead's triangles needs a partner.
  for (std::size_t f = 0; f < dual.faces.size(); ++f) {
    const int a = dual.facePatch[f];
    if (!eligible[a]) continue;
    for (int p : dual.faces[f])
      if (partnerOf(p, planeOf[a]) < 0) eligible[a] = 0;
  }
  // Phase 4: drop the followers' triangles and add the mirrored leads' (orientation reversed).
  std::vector<char> replaced(np, 0);
  int replayed = 0;
  for (int a = 0; a < np; ++a)
    if (eligible[a]) {
      replaced[follower[a]] = 1;
      replayed += 1;
    }
  if (replayed == 0) return 0;
  DualMesh out;
  out.mergedInto = dual.mergedInto;
  for (const DualMesh::Fold& fold : dual.folds) {
    // The follower's folds are gone with its triangles.
    if (!replaced[fold.patches[0]] && !replaced[fold.patches[1]]) out.folds.push_back(fold);
  }
  for (std::size_t f = 0; f < dual.faces.size(); ++f) {
    const int a = dual.facePatch[f];
    if (replaced[a]) continue;
    out.faces.push_back(dual.faces[f]);
    out.facePatch.push_back(a);
    out.faceSource.push_back(dual.faceSource[f]);
    if (eligible[a]) {
      const auto& t = dual.faces[f];
      const int k = planeOf[a];
      out.faces.push_back({partnerOf(t[0], k), partnerOf(t[2], k), partnerOf(t[1], k)});
      out.facePatch.push_back(follower[a]);
      out.faceSource.push_back(dual.faceSource[f]);
    }
  }
  dual = std::move(out);
  return replayed;
}

void DualMesh::dropFaces(const std::vector<char>& drop) {
  std::size_t w = 0;
  for (std::size_t g = 0; g < faces.size(); ++g) {
    if (drop[g]) continue;
    faces[w] = faces[g];
    facePatch[w] = facePatch[g];
    faceSource[w] = faceSource[g];
    ++w;
  }
  faces.resize(w);
  facePatch.resize(w);
  faceSource.resize(w);
}

}  // namespace symremesh
