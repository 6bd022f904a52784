// Soup → 2-manifold oriented Surface_mesh. Phases: weld (spatial hash, tolerance relative to the
// diagonal, in lexicographic order of the positions), drop degenerate faces, sort the faces along a
// Morton curve, drop duplicate faces and two-faced flaps, orient and split non-manifold
// simplices (CGAL Polygon_mesh_processing::orient_polygon_soup), build the mesh, orient closed
// components outward.
#include "symremesh/pipeline/repair.h"

#include "symremesh/core/errors.h"
#include "symremesh/core/morton.h"
#include "symremesh/pipeline/mesh_io.h"

#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <map>
#include <sstream>
#include <unordered_map>

namespace PMP = CGAL::Polygon_mesh_processing;

namespace symremesh {
namespace {

struct CellHash {
  std::size_t operator()(const std::array<long long, 3>& c) const {
    std::size_t h = static_cast<std::size_t>(c[0]) * 73856093u;
    h ^= static_cast<std::size_t>(c[1]) * 19349663u;
    h ^= static_cast<std::size_t>(c[2]) * 83492791u;
    return h;
  }
};

std::array<long long, 3> sortedKey(const std::array<int, 3>& t) {
  std::array<long long, 3> key{t[0], t[1], t[2]};
  std::sort(key.begin(), key.end());
  return key;
}

// Keeps the first face on every vertex set. A face and its reversed copy that hang off one edge
// as a flap of zero thickness are both dropped: the flap's other two edges belong to no other
// face, and the edge it hangs from has exactly two other faces, none of them duplicated (so
// two-sided sheets, whose every face has a reversed copy, are kept). A fan triangulation of a
// quad pinched onto a symmetry plane makes such flaps, and keeping one copy of one would orient
// the plane's face towards one side and leave the other side without its mirror image.
std::vector<std::array<int, 3>> dropDuplicatesAndFlaps(const std::vector<std::array<int, 3>>& faces,
                                                       RepairReport& report) {
  struct Copies {
    int first = -1;  // index of the kept face
    int same = 0;    // later copies in the first one's orientation
    int reversed = 0;
  };
  std::unordered_map<std::array<long long, 3>, Copies, CellHash> copies;
  copies.reserve(faces.size());
  bool anyReversedPair = false;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const auto& t = faces[f];
    Copies& c = copies[sortedKey(t)];
    if (c.first < 0) {
      c.first = static_cast<int>(f);
      continue;
    }
    const auto& u = faces[c.first];
    const int k = static_cast<int>(std::find(u.begin(), u.end(), t[0]) - u.begin());
    (u[(k + 1) % 3] == t[1] ? c.same : c.reversed) += 1;
    anyReversedPair = anyReversedPair || (c.same == 0 && c.reversed == 1);
  }
  // Edge uses (the first four faces of each edge), only when some face has a reversed copy.
  struct EdgeUse {
    int count = 0;
    std::array<int, 4> faces{};
  };
  std::unordered_map<std::array<long long, 3>, EdgeUse, CellHash> edgeUse;  // key {lo, hi, 0}
  auto edgeKey = [](int a, int b) {
    return std::array<long long, 3>{std::min(a, b), std::max(a, b), 0};
  };
  if (anyReversedPair) {
    edgeUse.reserve(2 * faces.size());
    for (std::size_t f = 0; f < faces.size(); ++f) {
      const auto& t = faces[f];
      for (int k = 0; k < 3; ++k) {
        EdgeUse& e = edgeUse[edgeKey(t[k], t[(k + 1) % 3])];
        if (e.count < 4) e.faces[e.count] = static_cast<int>(f);
        ++e.count;
      }
    }
  }
  auto isDuplicated = [&](const std::array<int, 3>& t) {
    const Copies& c = copies.at(sortedKey(t));
    return c.same + c.reversed > 0;
  };
  auto isFlap = [&](const std::array<int, 3>& t, const Copies& c) {
    if (c.same != 0 || c.reversed != 1) return false;
    int hinges = 0;
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      const EdgeUse& e = edgeUse.at(edgeKey(a, b));
      if (e.count == 2) continue;
      if (e.count != 4 || ++hinges > 1) return false;
      for (int f : e.faces) {
        if (sortedKey(faces[f]) != sortedKey(t) && isDuplicated(faces[f])) return false;
      }
    }
    return hinges == 1;
  };
  std::vector<std::array<int, 3>> out;
  out.reserve(faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const Copies& c = copies.at(sortedKey(faces[f]));
    if (c.first != static_cast<int>(f)) {
      if (isFlap(faces[c.first], c)) {
        ++report.flapFaces;
      } else {
        ++report.duplicateFaces;
      }
      continue;
    }
    if (isFlap(faces[f], c)) {
      ++report.flapFaces;
      continue;
    }
    out.push_back(faces[f]);
  }
  return out;
}

// The vertices in lexicographic order of their positions (x, then y, then z; equal positions by
// index): the order the weld visits them in, so that its clusters and representatives depend on
// the positions alone, not on the order the file lists them in.
std::vector<int> lexicographicOrder(const std::vector<Vec3>& pts) {
  std::vector<int> order(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) order[i] = static_cast<int>(i);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const Vec3& p = pts[a];
    const Vec3& q = pts[b];
    if (p.x() != q.x()) return p.x() < q.x();
    if (p.y() != q.y()) return p.y() < q.y();
    if (p.z() != q.z()) return p.z() < q.z();
    return a < b;
  });
  return order;
}

// Maps every vertex to a representative within `tol`, visiting them in `order` (first come, first
// served: the representative is the first of its cluster in that order).
std::vector<int> weldVertices(const std::vector<Vec3>& pts, const std::vector<int>& order,
                              double tol, const Vec3& origin) {
  std::vector<int> rep(pts.size());
  if (tol <= 0.0) {
    std::map<std::array<double, 3>, int> exact;
    for (int i : order) {
      auto [it, inserted] =
          exact.emplace(std::array<double, 3>{pts[i].x(), pts[i].y(), pts[i].z()}, i);
      rep[i] = it->second;
    }
    return rep;
  }
  std::unordered_map<std::array<long long, 3>, std::vector<int>, CellHash> cells;
  cells.reserve(pts.size());
  const double tol2 = tol * tol;
  for (int i : order) {
    const Vec3 q = (pts[i] - origin) / tol;
    const std::array<long long, 3> c{static_cast<long long>(std::floor(q.x())),
                                     static_cast<long long>(std::floor(q.y())),
                                     static_cast<long long>(std::floor(q.z()))};
    int found = -1;
    for (long long dx = -1; dx <= 1 && found < 0; ++dx)
      for (long long dy = -1; dy <= 1 && found < 0; ++dy)
        for (long long dz = -1; dz <= 1 && found < 0; ++dz) {
          auto it = cells.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == cells.end()) continue;
          for (int j : it->second) {
            if ((pts[j] - pts[i]).squaredNorm() <= tol2) {
              found = j;
              break;
            }
          }
        }
    if (found >= 0) {
      rep[i] = found;
    } else {
      rep[i] = i;
      cells[c].push_back(i);
    }
  }
  return rep;
}

// Sorts the faces (vertex indices into `pts`) into an order that depends on the geometry alone: by
// the Morton code of the centroid (a space-filling curve: faces near each other on the surface
// are mostly near in the order, which the partition's flood and the nearest-face queries read
// in), then by the vertices' ranks; each face is first rotated to start at its vertex of lowest
// rank, its orientation kept. With `rank` from the positions, a file whose faces or vertices are
// listed in another order repairs to the same mesh.
void sortFacesCanonically(std::vector<std::array<int, 3>>& faces, const std::vector<Vec3>& pts,
                          const std::vector<int>& rank) {
  std::vector<Vec3> centroids(faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f) {
    std::array<int, 3>& t = faces[f];
    const auto lowest =
        std::min_element(t.begin(), t.end(), [&](int a, int b) { return rank[a] < rank[b]; });
    std::rotate(t.begin(), lowest, t.end());
    centroids[f] = (pts[t[0]] + pts[t[1]] + pts[t[2]]) / 3.0;
  }
  const std::vector<std::uint64_t> codes = mortonCodes(centroids);
  struct Keyed {
    std::uint64_t code;
    std::array<int, 3> ranks;
    std::array<int, 3> face;
  };
  std::vector<Keyed> keyed(faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const std::array<int, 3>& t = faces[f];
    keyed[f] = {codes[f], {rank[t[0]], rank[t[1]], rank[t[2]]}, t};
  }
  std::sort(keyed.begin(), keyed.end(), [](const Keyed& a, const Keyed& b) {
    return a.code != b.code ? a.code < b.code : a.ranks < b.ranks;
  });
  for (std::size_t f = 0; f < faces.size(); ++f) faces[f] = keyed[f].face;
}

// A number for a message, as printf's %g writes it.
std::string shortNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// The most faces any vertex of `polygons` has.
std::size_t largestValence(const std::vector<std::vector<std::size_t>>& polygons, std::size_t points) {
  std::vector<std::size_t> valence(points, 0);
  std::size_t largest = 0;
  for (const auto& poly : polygons)
    for (std::size_t v : poly) largest = std::max(largest, ++valence[v]);
  return largest;
}

// Builds `mesh` from an oriented triangle soup in which each directed edge has at most one face
// (what orient_polygon_soup returns) in time linear in its size: the same vertices, faces and
// face corners, in the same order, as PMP::polygon_soup_to_polygon_mesh gives, with another
// numbering of the halfedges. CGAL's Euler::add_face finds each edge and each border gap by
// walking around the vertex, so a vertex shared by a million faces (a fanned disc) costs 10^12
// steps there. Returns false, leaving `mesh` empty, if the soup is not a polygon mesh.
bool buildMeshInLinearTime(const std::vector<Point3>& points,
                           const std::vector<std::vector<std::size_t>>& polygons, SurfaceMesh& mesh) {
  using Halfedge = SurfaceMesh::Halfedge_index;
  using Vertex = SurfaceMesh::Vertex_index;
  mesh.clear();
  mesh.reserve(points.size(), 3 * polygons.size() / 2 + 3, polygons.size());
  for (const Point3& p : points) mesh.add_vertex(p);
  // Faces: each directed edge gets the halfedge of its face; a new edge unless its reverse exists.
  std::unordered_map<std::uint64_t, Halfedge> directed;
  directed.reserve(3 * polygons.size());
  const std::uint64_t n = points.size();
  for (const auto& poly : polygons) {
    const SurfaceMesh::Face_index f = mesh.add_face();
    std::array<Halfedge, 3> h;
    for (int k = 0; k < 3; ++k) {
      const std::uint64_t a = poly[k], b = poly[(k + 1) % 3];
      const auto reverse = directed.find(b * n + a);
      h[k] = reverse != directed.end() ? mesh.opposite(reverse->second)
                                       : mesh.add_edge(Vertex(a), Vertex(b));
      if (!directed.emplace(a * n + b, h[k]).second || !mesh.is_border(h[k])) {
        mesh.clear();
        return false;
      }
      mesh.set_face(h[k], f);
      mesh.set_halfedge(Vertex(b), h[k]);
    }
    for (int k = 0; k < 3; ++k) mesh.set_next(h[k], h[(k + 1) % 3]);
    mesh.set_halfedge(f, h[2]);  // as add_face: the face's corners start at poly[0]
  }
  // Borders: a border halfedge into v continues with the border halfedge out of v that closes
  // its fan of faces (a vertex may have several fans); border vertices point at a border halfedge.
  for (Halfedge h : mesh.halfedges()) {
    if (!mesh.is_border(h)) continue;
    Halfedge out = mesh.opposite(h);
    do {
      out = mesh.opposite(mesh.prev(out));
    } while (!mesh.is_border(out));
    mesh.set_next(h, out);
    mesh.set_halfedge(mesh.target(h), h);
  }
  return true;
}

// Above this many faces on one vertex, the mesh is built in linear time instead of by CGAL.
// CGAL's build stays the rule because the halfedge numbering reaches every later stage, and so
// the outputs; it costs about the sum of the squared valences.
constexpr std::size_t kLargestValenceForCgalBuild = 1024;

}  // namespace

void RepairOptions::validate() const {
  if (!(weldTolerance >= 0.0 && weldTolerance < 0.1)) {
    throw UsageError("weld tolerance must be in [0, 0.1) of the bounding-box diagonal");
  }
}

bool RepairReport::changedAnything() const {
  return weldedVertices || unreferencedVertices || degenerateFaces || duplicateFaces ||
         flapFaces || reorientedFaces || splitVertices;
}

std::string RepairReport::summary() const {
  std::ostringstream s;
  s << "repair: " << inputFaces << " faces in, " << outputFaces << " out; welded " << weldedVertices
    << " vertices, dropped " << unreferencedVertices << " unused vertices, " << degenerateFaces
    << " degenerate, " << duplicateFaces << " duplicate and " << flapFaces
    << " flap faces, flipped " << reorientedFaces
    << " faces, split " << splitVertices << " non-manifold vertex copies; " << components
    << (components == 1 ? " component, " : " components, ") << borderEdges << " border edges";
  return s.str();
}

RepairResult repairMesh(const IndexedMesh& soup, const RepairOptions& options) {
  options.validate();
  RepairResult result;
  RepairReport& report = result.report;
  report.inputVertices = static_cast<long>(soup.numVertices());
  report.inputFaces = static_cast<long>(soup.numFaces());
  if (soup.triangles.empty()) throw InputError("mesh has no faces");
  for (const auto& t : soup.triangles)
    for (int v : t)
      if (v < 0 || v >= static_cast<int>(soup.numVertices())) throw InputError("face index out of range");

  // 1. Weld, relative to the diagonal of the referenced vertices.
  const BoundingBox box = boundingBox(soup.positions);
  const double diag = box.diagonal();
  const double largest = std::max(box.min.cwiseAbs().maxCoeff(), box.max.cwiseAbs().maxCoeff());
  if (!(largest <= kMaxCoordinate)) {
    throw InputError("coordinates reach " + shortNumber(largest) + ", beyond the " +
                     shortNumber(kMaxCoordinate) +
                     " symremesh computes with (scale the mesh down)");
  }
  const double extent = (box.max - box.min).stableNorm();  // the diagonal, even below 1e-154
  if (!(extent > 0.0)) throw InputError("all faces are degenerate (the mesh has zero extent)");
  if (extent < kMinExtent) {
    throw InputError("the mesh spans only " + shortNumber(extent) +
                     " (its bounding-box diagonal), below the " + shortNumber(kMinExtent) +
                     " symremesh computes with (scale the mesh up)");
  }
  const std::vector<int> order = lexicographicOrder(soup.positions);
  const std::vector<int> rep =
      weldVertices(soup.positions, order, options.weldTolerance * diag, box.min);
  for (std::size_t i = 0; i < rep.size(); ++i) report.weldedVertices += rep[i] != static_cast<int>(i);

  // 2. Drop degenerate faces (repeated vertex or no area relative to the longest edge); sort the
  //    rest canonically; drop duplicates (same vertex set, either orientation: the first in that
  //    order stays) and flaps. The vertices are then numbered in the order the faces use them.
  std::vector<std::array<int, 3>> kept;
  kept.reserve(soup.numFaces());
  for (const auto& t0 : soup.triangles) {
    const std::array<int, 3> t{rep[t0[0]], rep[t0[1]], rep[t0[2]]};
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
      ++report.degenerateFaces;
      continue;
    }
    const Vec3& a = soup.positions[t[0]];
    const Vec3& b = soup.positions[t[1]];
    const Vec3& c = soup.positions[t[2]];
    const double longest2 = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
    if (!((b - a).cross(c - a).norm() > 1e-12 * longest2)) {
      ++report.degenerateFaces;
      continue;
    }
    kept.push_back(t);
  }
  std::vector<int> rank(soup.numVertices());
  for (std::size_t i = 0; i < order.size(); ++i) rank[order[i]] = static_cast<int>(i);
  sortFacesCanonically(kept, soup.positions, rank);
  const std::vector<std::array<int, 3>> faces = dropDuplicatesAndFlaps(kept, report);
  if (faces.empty()) throw InputError("all faces are degenerate");

  // Compact the vertices.
  std::vector<int> newIndex(soup.numVertices(), -1);
  std::vector<Point3> points;
  std::vector<std::vector<std::size_t>> polygons;
  polygons.reserve(faces.size());
  for (const auto& t : faces) {
    std::vector<std::size_t> poly(3);
    for (int k = 0; k < 3; ++k) {
      if (newIndex[t[k]] < 0) {
        newIndex[t[k]] = static_cast<int>(points.size());
        points.push_back(toPoint3(soup.positions[t[k]]));
      }
      poly[k] = static_cast<std::size_t>(newIndex[t[k]]);
    }
    polygons.push_back(std::move(poly));
  }
  report.unreferencedVertices =
      static_cast<long>(soup.numVertices()) - report.weldedVertices - static_cast<long>(points.size());

  // 3. Orient; non-manifold edges and vertices are split by duplicating points.
  const std::size_t pointsBefore = points.size();
  const std::vector<std::vector<std::size_t>> before = polygons;
  PMP::orient_polygon_soup(points, polygons);
  report.splitVertices = static_cast<long>(points.size() - pointsBefore);
  // A polygon was flipped when its (point-copy-resolved) cyclic order reversed.
  std::map<std::array<double, 3>, std::size_t> original;
  if (report.splitVertices > 0) {
    for (std::size_t i = 0; i < pointsBefore; ++i)
      original.emplace(std::array<double, 3>{points[i].x(), points[i].y(), points[i].z()}, i);
  }
  auto resolve = [&](std::size_t i) {
    if (i < pointsBefore) return i;
    auto it = original.find({points[i].x(), points[i].y(), points[i].z()});
    return it == original.end() ? i : it->second;
  };
  for (std::size_t f = 0; f < polygons.size(); ++f) {
    const auto& p = polygons[f];
    const auto& q = before[f];
    const std::size_t a = resolve(p[0]), b = resolve(p[1]);
    for (int k = 0; k < 3; ++k) {
      if (q[k] == a) {
        report.reorientedFaces += q[(k + 1) % 3] != b;
        break;
      }
    }
  }

  // 4. Build the mesh; split any remaining non-manifold vertex.
  SurfaceMesh& mesh = result.mesh;
  if (largestValence(polygons, points.size()) <= kLargestValenceForCgalBuild ||
      !buildMeshInLinearTime(points, polygons, mesh)) {
    PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  }
  report.splitVertices += static_cast<long>(PMP::duplicate_non_manifold_vertices(mesh));

  // 5. Closed components face outward (positive signed volume).
  auto fcc = mesh.add_property_map<SurfaceMesh::Face_index, std::size_t>("f:cc", 0).first;
  const std::size_t ncc = PMP::connected_components(mesh, fcc);
  report.components = static_cast<long>(ncc);
  std::vector<double> volume(ncc, 0.0);
  std::vector<bool> closed(ncc, true);
  for (auto f : mesh.faces()) {
    const auto h = mesh.halfedge(f);
    const Vec3 a = toVec3(mesh.point(mesh.source(h)));
    const Vec3 b = toVec3(mesh.point(mesh.target(h)));
    const Vec3 c = toVec3(mesh.point(mesh.target(mesh.next(h))));
    const Vec3 o = box.center();
    volume[fcc[f]] += (a - o).dot((b - o).cross(c - o));
  }
  for (auto h : mesh.halfedges()) {
    if (mesh.is_border(h)) {
      closed[fcc[mesh.face(mesh.opposite(h))]] = false;
      ++report.borderEdges;
    }
  }
  std::vector<SurfaceMesh::Face_index> flip;
  for (auto f : mesh.faces())
    if (closed[fcc[f]] && volume[fcc[f]] < 0.0) flip.push_back(f);
  if (!flip.empty()) {
    PMP::reverse_face_orientations(flip, mesh);
    report.reorientedFaces += static_cast<long>(flip.size());
  }
  mesh.remove_property_map(fcc);

  // 6. Where each vertex came from: its point is exactly its weld representative's position (the
  //    orientation and the non-manifold splits copy points), and no two representatives share one.
  std::unordered_map<std::array<long long, 3>, int, CellHash> sourceOf;
  sourceOf.reserve(newIndex.size());
  auto positionKey = [](const Vec3& p) {
    std::array<long long, 3> key;
    std::memcpy(key.data(), p.data(), sizeof key);
    return key;
  };
  for (std::size_t i = 0; i < newIndex.size(); ++i)
    if (newIndex[i] >= 0) sourceOf.emplace(positionKey(soup.positions[i]), static_cast<int>(i));
  result.weldedInto = rep;
  result.vertexSource.reserve(mesh.number_of_vertices());
  for (auto v : mesh.vertices()) {
    const auto it = sourceOf.find(positionKey(toVec3(mesh.point(v))));
    result.vertexSource.push_back(it == sourceOf.end() ? -1 : it->second);
  }
  report.outputVertices = static_cast<long>(mesh.number_of_vertices());
  report.outputFaces = static_cast<long>(mesh.number_of_faces());
  if (mesh.number_of_faces() == 0) throw InputError("no usable faces after repair");
  return result;
}

}  // namespace symremesh
