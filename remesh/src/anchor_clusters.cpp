// Anchor clusters (anchor_clusters.h): union-find over short chords between unpaired anchors,
// clusters matched by their reflected patch sets and centroids, then merged and compacted.
#include "symremesh/remesh/anchor_clusters.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <utility>

namespace symremesh {
namespace {

// Longest cluster chord as a fraction of the mean patch size sqrt(area / patches). Planted halves
// tessellated differently at 50 proxies need 0.3 (seeds 1 ... 30 exact); at 0.03 of the diagonal
// instead, the decimated Max Planck at 600 proxies (patches 0.033 of the diagonal) lost 8 % RMSD.
// Not capped by the match distance: 5,120-face halves (edges 0.02 of the diagonal) then had 22
// of seeds 1 ... 30 within 1e-4, then 27. 0.6 rather than 0.4: the teapot's halves split a
// four-patch junction 0.041 of the diagonal apart, beyond 0.4 x its patch size (through run,
// seeds 0 ... 23 at 50 proxies: 20 -> 24 exact; seeds 0 ... 11 at 100: 8 -> 12 within 1e-4,
// 4 -> 9 exact; homer at 50, seeds 1, 2: 2.0e-4, 1.1e-4 -> exact), for 1.016x instead of 0.99x
// CGAL 2K's RMSD on Max Planck at 600 (seeds 0 ... 2; 0.5 costs the same there) and 1.0001x
// over the 66 outputs of the validity sweep.
constexpr double kPatchFraction = 0.6;

int findRoot(std::vector<int>& parent, int a) {
  while (parent[a] != a) a = parent[a] = parent[parent[a]];
  return a;
}

struct Cluster {
  std::vector<int> members;  // point indices, ascending
  std::vector<int> patches;  // sorted union of the members' incident patches
  Vec3 centroid = Vec3::Zero();
  int match = -1;  // the corresponding cluster (may be itself)
  int plane = -1;
};

}  // namespace

int mergeAnchorClusters(const PatchMesh& mesh, const ChordSet& chords, MeshPoints& points,
                        double clusterLength, double matchDistance) {
  const int n = points.size();
  // The length scale: the mean edge length (a junction split by a different tessellation lies
  // a few edges apart), at most a fraction of the mean patch size.
  double edges = 0.0, area = 0.0;
  for (const auto& t : mesh.triangles) {
    const Vec3& a = mesh.positions[t[0]];
    area += 0.5 * (mesh.positions[t[1]] - a).cross(mesh.positions[t[2]] - a).norm();
    for (int k = 0; k < 3; ++k)
      edges += (mesh.positions[t[k]] - mesh.positions[t[(k + 1) % 3]]).norm();
  }
  const double meanEdge = edges / std::max(3.0 * mesh.numFaces(), 1.0);
  const double patchSize = std::sqrt(area / std::max<std::size_t>(mesh.patches.size(), 1));
  const double length = std::min(clusterLength * meanEdge, kPatchFraction * patchSize);
  // Phase 1: clusters of unpaired anchors joined by short chords.
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  // Short: its ends close, and not winding far away in between (a jagged boundary's arc is
  // several times its span). A closed chord (an island's rim) is never short.
  auto isShort = [&](const Chord& chord) {
    const double span =
        (mesh.positions[chord.path.front()] - mesh.positions[chord.path.back()]).norm();
    return !chord.closed() && span <= length && chord.arc.back() <= 2.0 * length;
  };
  // The two end points of a chord between two different unpaired anchors, or -1s.
  auto unpairedEnds = [&](const Chord& chord) {
    const int a = points.pointOfVertex[chord.path.front()];
    const int b = points.pointOfVertex[chord.path.back()];
    const bool both =
        a >= 0 && b >= 0 && a != b && points.points[a].partner < 0 && points.points[b].partner < 0;
    return both ? std::make_pair(a, b) : std::make_pair(-1, -1);
  };
  for (const Chord& chord : chords.chords) {
    const auto [a, b] = unpairedEnds(chord);
    if (a >= 0 && isShort(chord)) parent[findRoot(parent, a)] = findRoot(parent, b);
  }
  std::vector<Cluster> clusters;
  std::vector<int> clusterOfRoot(n, -1);
  std::vector<char> loose(n, 0);  // per root: a long chord joins two of its members
  for (const Chord& chord : chords.chords) {
    const auto [a, b] = unpairedEnds(chord);
    if (a >= 0 && findRoot(parent, a) == findRoot(parent, b) && !isShort(chord))
      loose[findRoot(parent, a)] = 1;
  }
  for (int p = 0; p < n; ++p) {
    if (points.points[p].partner >= 0 || loose[findRoot(parent, p)]) continue;
    const int root = findRoot(parent, p);
    if (clusterOfRoot[root] < 0) {
      clusterOfRoot[root] = static_cast<int>(clusters.size());
      clusters.emplace_back();
    }
    clusters[clusterOfRoot[root]].members.push_back(p);
  }
  for (Cluster& c : clusters) {
    for (int p : c.members) {
      const std::vector<int> incident = incidentPatches(mesh, points.points[p].vertex);
      c.patches.insert(c.patches.end(), incident.begin(), incident.end());
      c.centroid += mesh.positions[points.points[p].vertex];
    }
    std::sort(c.patches.begin(), c.patches.end());
    c.patches.erase(std::unique(c.patches.begin(), c.patches.end()), c.patches.end());
    c.centroid /= static_cast<double>(c.members.size());
  }

  // Phase 2: per plane, the nearest cluster with the reflected patch set; mutual matches only.
  // Single anchors on both sides were the anchor pairing's to match.
  std::map<std::vector<int>, std::vector<int>> clustersOfPatches;
  for (int c = 0; c < static_cast<int>(clusters.size()); ++c)
    clustersOfPatches[clusters[c].patches].push_back(c);
  const double limit = matchDistance * mesh.diagonal;
  const int nc = static_cast<int>(clusters.size());
  for (int k = 0; k < static_cast<int>(mesh.planes.size()); ++k) {
    std::vector<int> best(nc, -1);
    for (int c = 0; c < nc; ++c) {
      if (clusters[c].match >= 0) continue;
      std::vector<int> reflected;
      for (int patch : clusters[c].patches) reflected.push_back(mesh.patches[patch].mirror[k]);
      if (std::find(reflected.begin(), reflected.end(), -1) != reflected.end()) continue;
      std::sort(reflected.begin(), reflected.end());
      auto it = clustersOfPatches.find(reflected);
      if (it == clustersOfPatches.end()) continue;
      const Vec3 image = mesh.reflect(k, clusters[c].centroid);
      double bestDistance = limit;
      for (int d : it->second) {
        const std::size_t sizes = clusters[c].members.size() + clusters[d].members.size();
        if (clusters[d].match >= 0 || sizes < (c == d ? 2u : 3u)) continue;
        const double distance = (clusters[d].centroid - image).norm();
        if (distance <= bestDistance) {
          bestDistance = distance;
          best[c] = d;
        }
      }
    }
    for (int c = 0; c < nc; ++c) {
      const int d = best[c];
      if (d < 0 || best[d] != c || clusters[c].match >= 0) continue;
      clusters[c].match = d;
      clusters[d].match = c;
      clusters[c].plane = clusters[d].plane = k;
    }
  }

  // Phase 3: each matched cluster becomes its first member (a plane vertex for a cluster that is
  // its own image), at the mean projection of its centroid onto its patches' planes.
  std::vector<int> mergedInto(n, -1);
  std::vector<int> representative(nc, -1);
  int merged = 0;
  for (int c = 0; c < nc; ++c) {
    const Cluster& cluster = clusters[c];
    if (cluster.match < 0) continue;
    int lead = cluster.members.front();
    if (cluster.match == c) {
      for (int p : cluster.members)
        if (mesh.vertexOnPlane[points.points[p].vertex] >= 0) {
          lead = p;
          break;
        }
    }
    representative[c] = lead;
    points.points[lead].position = meanProjection(mesh, cluster.patches, cluster.centroid);
    for (int p : cluster.members)
      if (p != lead) {
        mergedInto[p] = lead;
        merged += 1;
      }
  }
  for (int c = 0; c < nc; ++c)
    if (clusters[c].match >= 0 && c <= clusters[c].match)
      points.pair(representative[c], representative[clusters[c].match], clusters[c].plane);
  if (merged == 0) return 0;

  // Phase 4: drop the merged points; every vertex of a cluster maps to its representative.
  std::vector<int> newIndex(n, -1);
  MeshPoints out;
  out.pointOfVertex.assign(points.pointOfVertex.size(), -1);
  for (int p = 0; p < n; ++p) {
    if (mergedInto[p] >= 0) continue;
    newIndex[p] = out.size();
    out.points.push_back(points.points[p]);
  }
  for (MeshPoint& point : out.points)
    if (point.partner >= 0) point.partner = newIndex[point.partner];
  for (int v = 0; v < static_cast<int>(points.pointOfVertex.size()); ++v) {
    const int p = points.pointOfVertex[v];
    if (p >= 0) out.pointOfVertex[v] = newIndex[mergedInto[p] >= 0 ? mergedInto[p] : p];
  }
  points = std::move(out);
  return merged;
}

}  // namespace symremesh
