// Anchors and symmetric correspondences. Paper §3.3 (anchor vertices, correspondences by proxy
// configuration), §3.5 (split vertices on a plane become anchors); REFERENCE.md §3.
#include "symremesh/remesh/anchors.h"

#include <algorithm>
#include <limits>
#include <map>

namespace symremesh {

int MeshPoints::add(int vertex, const Vec3& position, PointKind kind) {
  MeshPoint p;
  p.vertex = vertex;
  p.position = position;
  p.kind = kind;
  points.push_back(p);
  pointOfVertex[vertex] = size() - 1;
  return size() - 1;
}

void MeshPoints::pair(int a, int b, int plane) {
  points[a].partner = b;
  points[a].plane = plane;
  points[b].partner = a;
  points[b].plane = plane;
}

std::vector<int> boundaryDegree(const PatchMesh& mesh) {
  std::vector<int> degree(mesh.numVertices(), 0);
  for (int f = 0; f < mesh.numFaces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int g = mesh.oppositeFace[f][k];
      const bool boundary = g < 0 || (f < g && mesh.facePatch[f] != mesh.facePatch[g]);
      if (!boundary) continue;
      degree[mesh.triangles[f][k]] += 1;
      degree[mesh.triangles[f][(k + 1) % 3]] += 1;
    }
  return degree;
}

std::vector<int> incidentPatches(const PatchMesh& mesh, int vertex) {
  std::vector<int> patches;
  for (int i = mesh.vertexFaceStart[vertex]; i < mesh.vertexFaceStart[vertex + 1]; ++i) {
    patches.push_back(mesh.facePatch[mesh.vertexFaces[i]]);
  }
  std::sort(patches.begin(), patches.end());
  patches.erase(std::unique(patches.begin(), patches.end()), patches.end());
  return patches;
}

Vec3 meanProjection(const PatchMesh& mesh, const std::vector<int>& patches, const Vec3& p) {
  if (patches.empty()) return p;
  Vec3 sum = Vec3::Zero();
  for (int patch : patches) sum += mesh.patches[patch].project(p);
  const Vec3 shift = sum / static_cast<double>(patches.size()) - p;
  const double length = shift.norm();
  if (length <= mesh.maxProjection) return p + shift;
  return p + shift * (mesh.maxProjection / length);
}

Vec3 projectedPosition(const PatchMesh& mesh, int vertex) {
  return meanProjection(mesh, incidentPatches(mesh, vertex), mesh.positions[vertex]);
}

std::vector<char> findAnchorVertices(const PatchMesh& mesh, bool planeVertices) {
  const std::vector<int> degree = boundaryDegree(mesh);
  std::vector<char> anchor(mesh.numVertices(), 0);
  for (int v = 0; v < mesh.numVertices(); ++v) {
    // Three or more boundary edges: three patches meet, or a region boundary meets a border.
    if (degree[v] >= 3) anchor[v] = 1;
    // A split vertex on a plane between two patches (paper §3.5).
    if (planeVertices && mesh.vertexOnPlane[v] >= 0 && degree[v] >= 2 &&
        incidentPatches(mesh, v).size() >= 2) {
      anchor[v] = 1;
    }
  }
  return anchor;
}

namespace {
// Where the patches around an anchor are mirror images of their mirror patches
// (kMirroredPatchOffset) the input is symmetric there, and a corresponding anchor may lie this x
// the match distance away: on halves tessellated differently, two floods put the junction of the
// same three patches a few edges apart.
constexpr double kWideMatchFactor = 2.0;
}  // namespace

MeshPoints placeAnchors(const PatchMesh& mesh, const std::vector<char>& isAnchor, double matchDistance) {
  MeshPoints points;
  points.pointOfVertex.assign(mesh.numVertices(), -1);

  // Phase 1: one point per anchor at its projected position, grouped by patch configuration.
  std::map<std::vector<int>, std::vector<int>> anchorsOfConfiguration;
  std::vector<std::vector<int>> configuration;
  for (int v = 0; v < mesh.numVertices(); ++v) {
    if (!isAnchor[v]) continue;
    points.add(v, projectedPosition(mesh, v), PointKind::kAnchor);
    configuration.push_back(incidentPatches(mesh, v));
    anchorsOfConfiguration[configuration.back()].push_back(points.size() - 1);
  }

  // Phase 2: per plane, the nearest anchor with the reflected configuration; mutual pairs only.
  const double limit = matchDistance * mesh.diagonal;
  const double offsetLimit = kMirroredPatchOffset * mesh.diagonal;
  const double wideLimit = kWideMatchFactor * limit;
  for (int k = 0; k < static_cast<int>(mesh.planes.size()); ++k) {
    // How far each patch's plane lies from its mirror patch's reflected plane.
    std::vector<double> offset(mesh.patches.size(), std::numeric_limits<double>::infinity());
    for (std::size_t i = 0; i < mesh.patches.size(); ++i) {
      const int m = mesh.patches[i].mirror[k];
      if (m < 0) continue;
      const Patch& mirror = mesh.patches[m];
      offset[i] =
          mirrorOffset(mesh.planes[k], mesh.patches[i].center, mirror.center, mirror.normal);
    }
    std::vector<int> best(points.size(), -1);
    for (int a = 0; a < points.size(); ++a) {
      if (points.points[a].partner >= 0) continue;
      std::vector<int> reflected;
      double worstOffset = 0.0;
      for (int patch : configuration[a]) {
        reflected.push_back(mesh.patches[patch].mirror[k]);
        worstOffset = std::max(worstOffset, offset[patch]);
      }
      if (std::find(reflected.begin(), reflected.end(), -1) != reflected.end()) continue;
      std::sort(reflected.begin(), reflected.end());
      auto it = anchorsOfConfiguration.find(reflected);
      if (it == anchorsOfConfiguration.end()) continue;
      const Vec3 image = mesh.reflect(k, mesh.positions[points.points[a].vertex]);
      double bestDistance = worstOffset <= offsetLimit ? wideLimit : limit;
      for (int b : it->second) {
        if (points.points[b].partner >= 0) continue;
        const double d = (mesh.positions[points.points[b].vertex] - image).norm();
        if (d <= bestDistance) {
          bestDistance = d;
          best[a] = b;
        }
      }
    }
    for (int a = 0; a < points.size(); ++a) {
      const int b = best[a];
      if (b >= 0 && best[b] == a && points.points[a].partner < 0) points.pair(a, b, k);
    }
  }
  return points;
}

void mirrorPartners(const PatchMesh& mesh, MeshPoints& points) {
  for (int a = 0; a < points.size(); ++a) {
    const int b = points.points[a].partner;
    if (b < a) continue;
    const int k = points.points[a].plane;
    if (b == a) {
      // Its own mirror image: onto the plane.
      const Vec3 p = points.points[a].position;
      points.points[a].position = 0.5 * (p + mesh.reflect(k, p));
      continue;
    }
    const Vec3 lead = 0.5 * (points.points[a].position + mesh.reflect(k, points.points[b].position));
    points.points[a].position = lead;
    points.points[b].position = mesh.reflect(k, lead);
  }
}

}  // namespace symremesh
