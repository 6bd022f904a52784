// Chords and secondary points. Paper §3.3 (secondary points on proxy boundaries, corresponding
// boundaries get corresponding points, found as the nearest symmetric vertex); REFERENCE.md §3.
// CGAL's VSA subdivides chords the same way; its default threshold is absolute too (5 x the mean
// edge length), ours is a fraction of the bounding-box diagonal, independent of the tessellation.
#include "symremesh/remesh/chords.h"


#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>

namespace symremesh {
namespace {

struct BoundaryEdge {
  int a = -1, b = -1;       // directed as in the face of `left`
  int left = -1, right = -1;
};

double distanceToSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 <= 0.0) return (p - a).norm();
  const double t = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

int ensurePoint(const PatchMesh& mesh, MeshPoints& points, int vertex) {
  if (points.pointOfVertex[vertex] >= 0) return points.pointOfVertex[vertex];
  return points.add(vertex, projectedPosition(mesh, vertex), PointKind::kSecondary);
}

void insertSorted(std::vector<int>& v, int x) {
  auto it = std::lower_bound(v.begin(), v.end(), x);
  if (it == v.end() || *it != x) v.insert(it, x);
}

// The path index of `chord` holding the mirror image of `vertex` (interior indices only), or -1.
int mirrorIndexOnChord(const PatchMesh& mesh, const ChordSet& chords, int chord, int plane, int vertex) {
  const Chord& c = chords.chords[chord];
  const int m = mesh.vertexMirror[plane][vertex];
  if (m >= 0 && chords.chordOfVertex[m] == chord) return chords.indexOnChord[m];
  const Vec3 image = mesh.reflect(plane, mesh.positions[vertex]);
  int best = -1;
  double bestDistance = chords.pairDistance;
  for (int i = 1; i + 1 < static_cast<int>(c.path.size()); ++i) {
    const double d = (mesh.positions[c.path[i]] - image).norm();
    if (d < bestDistance) {
      bestDistance = d;
      best = i;
    }
  }
  return best;
}

// Splits path range [i, j] of a chord at the farthest vertex while its weighted distance from the
// segment exceeds `threshold` (mesh units), or when `force`; appends the split indices.
void splitRange(const PatchMesh& mesh, const Chord& chord, int i, int j, double threshold,
                double weight, bool force, std::vector<int>& out) {
  if (j - i < 2) return;
  const Vec3& a = mesh.positions[chord.path[i]];
  const Vec3& b = mesh.positions[chord.path[j]];
  int farthest = -1;
  double maxDistance = -1.0;
  for (int k = i + 1; k < j; ++k) {
    const double d = distanceToSegment(mesh.positions[chord.path[k]], a, b);
    if (d > maxDistance) {
      maxDistance = d;
      farthest = k;
    }
  }
  if (maxDistance <= 0.0) farthest = (i + j) / 2;
  if (!force && weight * maxDistance <= threshold) return;
  out.push_back(farthest);
  splitRange(mesh, chord, i, farthest, threshold, weight, false, out);
  splitRange(mesh, chord, farthest, j, threshold, weight, false, out);
}

}  // namespace

ChordSet traceChords(const PatchMesh& mesh, std::vector<char>& isAnchor) {
  ChordSet set;
  const int nv = mesh.numVertices();
  set.chordOfVertex.assign(nv, -1);
  set.indexOnChord.assign(nv, -1);

  // Phase 1: the boundary edges (borders and patch boundaries) and their CSR per vertex.
  std::vector<BoundaryEdge> edges;
  for (int f = 0; f < mesh.numFaces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int g = mesh.oppositeFace[f][k];
      if (g >= 0 && (f > g || mesh.facePatch[f] == mesh.facePatch[g])) continue;
      edges.push_back({mesh.triangles[f][k], mesh.triangles[f][(k + 1) % 3], mesh.facePatch[f],
                       g < 0 ? -1 : mesh.facePatch[g]});
    }
  std::vector<int> start(nv + 1, 0), incident(2 * edges.size());
  for (const BoundaryEdge& e : edges) {
    start[e.a + 1] += 1;
    start[e.b + 1] += 1;
  }
  for (int v = 0; v < nv; ++v) start[v + 1] += start[v];
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int e = 0; e < static_cast<int>(edges.size()); ++e) {
      incident[fill[edges[e].a]++] = e;
      incident[fill[edges[e].b]++] = e;
    }
  }
  std::vector<char> visited(edges.size(), 0);

  // Phase 2: walk from every anchor along every unvisited boundary edge to the next anchor.
  auto traceFrom = [&](int anchor) {
    for (int i = start[anchor]; i < start[anchor + 1]; ++i) {
      int e = incident[i];
      if (visited[e]) continue;
      Chord chord;
      chord.path.push_back(anchor);
      chord.arc.push_back(0.0);
      const bool forward = edges[e].a == anchor;
      chord.left = forward ? edges[e].left : edges[e].right;
      chord.right = forward ? edges[e].right : edges[e].left;
      int current = anchor;
      while (true) {
        visited[e] = 1;
        const int next = edges[e].a == current ? edges[e].b : edges[e].a;
        chord.arc.push_back(chord.arc.back() + (mesh.positions[next] - mesh.positions[current]).norm());
        chord.path.push_back(next);
        current = next;
        if (isAnchor[current]) break;
        int following = -1;
        for (int j = start[current]; j < start[current + 1]; ++j) {
          if (!visited[incident[j]]) {
            following = incident[j];
            break;
          }
        }
        if (following < 0) {  // not a simple boundary vertex: make it an anchor
          isAnchor[current] = 1;
          break;
        }
        e = following;
      }
      if (chord.left < 0) {  // keep a patch on the left: reverse a border chord walked backwards
        std::reverse(chord.path.begin(), chord.path.end());
        const double total = chord.arc.back();
        std::reverse(chord.arc.begin(), chord.arc.end());
        for (double& s : chord.arc) s = total - s;
        std::swap(chord.left, chord.right);
      }
      set.chords.push_back(std::move(chord));
    }
  };
  for (int v = 0; v < nv; ++v)
    if (isAnchor[v]) traceFrom(v);

  // Phase 3: cycles without anchors get one (farthest from the centroid) and its mirror images.
  for (int e0 = 0; e0 < static_cast<int>(edges.size()); ++e0) {
    if (visited[e0]) continue;
    std::vector<int> cycle;
    int current = edges[e0].a, e = e0;
    while (true) {
      cycle.push_back(current);
      const int next = edges[e].a == current ? edges[e].b : edges[e].a;
      if (next == edges[e0].a) break;
      int following = -1;
      for (int j = start[next]; j < start[next + 1]; ++j) {
        const int cand = incident[j];
        if (cand != e && !visited[cand]) {
          following = cand;
          break;
        }
      }
      current = next;
      if (following < 0 || static_cast<int>(cycle.size()) > nv) break;
      e = following;
    }
    Vec3 centroid = Vec3::Zero();
    for (int v : cycle) centroid += mesh.positions[v];
    centroid /= static_cast<double>(cycle.size());
    int chosen = cycle.front();
    double best = -1.0;
    for (int v : cycle) {
      const double d = (mesh.positions[v] - centroid).norm();
      if (d > best || (d == best && v < chosen)) {
        best = d;
        chosen = v;
      }
    }
    std::vector<int> fresh{chosen};
    for (const auto& mirror : mesh.vertexMirror) {
      const int m = mirror[chosen];
      if (m >= 0 && start[m + 1] > start[m] && !isAnchor[m]) fresh.push_back(m);
    }
    for (int v : fresh) isAnchor[v] = 1;
    for (int v : fresh) traceFrom(v);
  }

  // Phase 3b: a mirror image made an anchor in phase 3 can lie inside a chord traced before it;
  // such chords split there, or the dual's border would pass through the anchor where the check
  // expects the chord's points joined, and the meshing would fall back to the input.
  std::vector<Chord> pieces;
  pieces.reserve(set.chords.size());
  for (Chord& chord : set.chords) {
    std::size_t from = 0;
    auto cut = [&](std::size_t to) {
      Chord piece;
      piece.left = chord.left;
      piece.right = chord.right;
      piece.path.assign(chord.path.begin() + from, chord.path.begin() + to + 1);
      for (std::size_t i = from; i <= to; ++i) piece.arc.push_back(chord.arc[i] - chord.arc[from]);
      pieces.push_back(std::move(piece));
      from = to;
    };
    for (std::size_t i = 1; i + 1 < chord.path.size(); ++i)
      if (isAnchor[chord.path[i]]) cut(i);
    if (from == 0) {
      pieces.push_back(std::move(chord));
    } else {
      cut(chord.path.size() - 1);
    }
  }
  set.chords = std::move(pieces);

  // Phase 4: the vertex -> chord maps and the end points.
  for (int c = 0; c < static_cast<int>(set.chords.size()); ++c) {
    Chord& chord = set.chords[c];
    for (int i = 1; i + 1 < static_cast<int>(chord.path.size()); ++i) {
      set.chordOfVertex[chord.path[i]] = c;
      set.indexOnChord[chord.path[i]] = i;
    }
    chord.pointIndices = {0, static_cast<int>(chord.path.size()) - 1};
  }
  return set;
}

void matchChords(const PatchMesh& mesh, const MeshPoints& points, ChordSet& chords, double matchDistance) {
  chords.pairDistance = matchDistance * mesh.diagonal;
  using Key = std::array<int, 4>;  // sorted end points, sorted patches
  auto keyOf = [](int p, int q, int l, int r) {
    return Key{std::min(p, q), std::max(p, q), std::min(l, r), std::max(l, r)};
  };
  std::map<Key, std::vector<int>> chordsOfKey;
  for (int c = 0; c < static_cast<int>(chords.chords.size()); ++c) {
    const Chord& chord = chords.chords[c];
    chordsOfKey[keyOf(points.pointOfVertex[chord.path.front()], points.pointOfVertex[chord.path.back()],
                      chord.left, chord.right)]
        .push_back(c);
  }
  for (int c = 0; c < static_cast<int>(chords.chords.size()); ++c) {
    Chord& chord = chords.chords[c];
    if (chord.partner >= 0) continue;
    const MeshPoint& front = points.points[points.pointOfVertex[chord.path.front()]];
    const MeshPoint& back = points.points[points.pointOfVertex[chord.path.back()]];
    if (front.partner < 0 || back.partner < 0 || front.plane != back.plane) continue;
    const int k = front.plane;
    const int ml = mesh.patches[chord.left].mirror[k];
    const int mr = chord.right < 0 ? -1 : mesh.patches[chord.right].mirror[k];
    if (ml < 0 || (chord.right >= 0 && mr < 0)) continue;
    auto it = chordsOfKey.find(keyOf(front.partner, back.partner, ml, mr));
    if (it == chordsOfKey.end()) continue;
    // Among parallel candidates, the one whose middle vertex is nearest the reflected middle.
    const Vec3 image = mesh.reflect(k, mesh.positions[chord.path[chord.path.size() / 2]]);
    int best = -1;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (int candidate : it->second) {
      const Chord& other = chords.chords[candidate];
      if (other.partner >= 0 && candidate != c) continue;
      const double d = (mesh.positions[other.path[other.path.size() / 2]] - image).norm();
      if (d < bestDistance) {
        bestDistance = d;
        best = candidate;
      }
    }
    if (best < 0) continue;
    chord.partner = best;
    chord.plane = k;
    chords.chords[best].partner = c;
    chords.chords[best].plane = k;
  }
}

void placeSecondaryPoints(const PatchMesh& mesh, double chordError, bool dihedralWeight,
                          ChordSet& chords, MeshPoints& points) {
  // Phase 1: minimum counts: two on closed chords, one on chords sharing both end points.
  std::map<std::pair<int, int>, int> parallel;
  auto ends = [&](const Chord& chord) {
    const int a = points.pointOfVertex[chord.path.front()],
              b = points.pointOfVertex[chord.path.back()];
    return std::make_pair(std::min(a, b), std::max(a, b));
  };
  for (const Chord& chord : chords.chords)
    if (!chord.closed()) parallel[ends(chord)] += 1;

  for (int c = 0; c < static_cast<int>(chords.chords.size()); ++c) {
    Chord& chord = chords.chords[c];
    const int last = static_cast<int>(chord.path.size()) - 1;
    std::vector<int> splits;
    if (chord.partner >= 0 && chord.partner < c) {
      // Phase 2a: the mirror images of the partner's points (the partner leads).
      const Chord& lead = chords.chords[chord.partner];
      for (int i : lead.pointIndices) {
        if (i == 0 || i == static_cast<int>(lead.path.size()) - 1) continue;
        const int j = mirrorIndexOnChord(mesh, chords, c, chord.plane, lead.path[i]);
        if (j < 0) continue;
        insertSorted(chord.pointIndices, j);
        const int p = ensurePoint(mesh, points, chord.path[j]);
        const int q = points.pointOfVertex[lead.path[i]];
        if (points.points[p].partner < 0 && points.points[q].partner < 0) points.pair(p, q, chord.plane);
      }
      continue;
    }
    // Phase 2b: recursive split of a leading chord.
    const double threshold = chordError * mesh.diagonal;
    double weight = 1.0;
    if (dihedralWeight && chord.right >= 0) {
      // sin of the dihedral bend, and full weight past 90 degrees: a fold (a thin ear, normals
      // nearly opposite) must split like a crease, not like a flat continuation.
      const Vec3& nl = mesh.patches[chord.left].normal;
      const Vec3& nr = mesh.patches[chord.right].normal;
      weight = nl.dot(nr) < 0.0 ? 1.0 : nl.cross(nr).norm();
    }
    if (chord.closed()) {
      int farthest = 1;
      double best = -1.0;
      for (int i = 1; i < last; ++i) {
        const double d = (mesh.positions[chord.path[i]] - mesh.positions[chord.path[0]]).norm();
        if (d > best) {
          best = d;
          farthest = i;
        }
      }
      if (last >= 2) {
        splits.push_back(farthest);
        splitRange(mesh, chord, 0, farthest, threshold, weight, false, splits);
        splitRange(mesh, chord, farthest, last, threshold, weight, false, splits);
      }
    } else {
      splitRange(mesh, chord, 0, last, threshold, weight, false, splits);
    }
    for (int i : splits) insertSorted(chord.pointIndices, i);
    // Phase 3: enforce the minimum by splitting the longest splittable piece.
    int needed = chord.closed() ? 2 : (parallel[ends(chord)] > 1 ? 1 : 0);
    while (static_cast<int>(chord.pointIndices.size()) - 2 < needed) {
      int bestPiece = -1;
      double bestLength = -1.0;
      for (int s = 0; s + 1 < static_cast<int>(chord.pointIndices.size()); ++s) {
        const int i = chord.pointIndices[s], j = chord.pointIndices[s + 1];
        if (j - i >= 2 && chord.arc[j] - chord.arc[i] > bestLength) {
          bestLength = chord.arc[j] - chord.arc[i];
          bestPiece = s;
        }
      }
      if (bestPiece < 0) break;
      std::vector<int> forced;
      splitRange(mesh, chord, chord.pointIndices[bestPiece], chord.pointIndices[bestPiece + 1], threshold,
                 weight, true, forced);
      insertSorted(chord.pointIndices, forced.front());
    }
    std::vector<int> own(chord.pointIndices.begin() + 1, chord.pointIndices.end() - 1);
    for (int i : own) ensurePoint(mesh, points, chord.path[i]);
    // Phase 2c: a chord that is its own mirror image carries the images of its points too.
    if (chord.partner == c) {
      for (int i : own) {
        const int j = mirrorIndexOnChord(mesh, chords, c, chord.plane, chord.path[i]);
        if (j < 0) continue;
        insertSorted(chord.pointIndices, j);
        const int p = ensurePoint(mesh, points, chord.path[i]);
        const int q = ensurePoint(mesh, points, chord.path[j]);
        if (points.points[p].partner < 0 && points.points[q].partner < 0) points.pair(p, q, chord.plane);
      }
    }
  }
}

int insertChordPoint(const PatchMesh& mesh, ChordSet& chords, MeshPoints& points, int chord, int index) {
  int added = 0;
  Chord& c = chords.chords[chord];
  const int v = c.path[index];
  if (points.pointOfVertex[v] < 0) added += 1;
  insertSorted(c.pointIndices, index);
  const int p = ensurePoint(mesh, points, v);
  if (c.partner >= 0 && points.points[p].partner < 0) {
    const int j = mirrorIndexOnChord(mesh, chords, c.partner, c.plane, v);
    if (j >= 0) {
      Chord& other = chords.chords[c.partner];
      const int w = other.path[j];
      if (points.pointOfVertex[w] < 0) added += 1;
      insertSorted(other.pointIndices, j);
      const int q = ensurePoint(mesh, points, w);
      if (points.points[q].partner < 0) points.pair(p, q, c.plane);
    }
  }
  return added;
}

}  // namespace symremesh
