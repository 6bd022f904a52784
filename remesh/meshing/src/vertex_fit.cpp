// Least-squares vertex fit (vertex_fit.h): mirror groups by a union-find whose links carry the
// reflection, damped Gauss-Newton on point-to-plane residuals assembled per output triangle, a
// sparse solve in the groups' free coordinates, and a step halved per group where it breaks.
#include "symremesh/remesh/vertex_fit.h"

#include "symremesh/core/errors.h"
#include "symremesh/core/morton.h"
#include "symremesh/core/parallel.h"
#include "symremesh/core/triangle_tree.h"
#include "symremesh/remesh/patch_mesh.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace symremesh {
namespace {

using Mat9 = Eigen::Matrix<double, 9, 9>;
using Vec9 = Eigen::Matrix<double, 9, 1>;

constexpr std::size_t kMaxSamplesPerSide = 10000;  // residuals per side and step at most
constexpr double kMaxTurnCos = 0.17;               // a face may turn by at most 80 degrees (60:
                                                   // holds back steps and leaves 4 ... 5 % more
                                                   // RMSD)

// Mirror groups: δ_v = L_v δ_root, and the root's displacement lies in the span of `basis`.
struct MirrorGroups {
  std::vector<int> root;
  std::vector<Mat3> toRoot;           // L_v
  std::vector<Eigen::MatrixXd> basis; // per vertex that is a root: 3 x d
  std::vector<std::vector<int>> partner;  // per plane, per vertex: its mirror partner or -1
  int groups = 0;
};

MirrorGroups findMirrorGroups(const std::vector<Vec3>& positions, const std::vector<Plane>& planes,
                              double tolerance) {
  const int n = static_cast<int>(positions.size());
  std::vector<int> parent(n);
  std::vector<Mat3> toParent(n, Mat3::Identity());  // δ_v = toParent_v δ_parent
  for (int v = 0; v < n; ++v) parent[v] = v;
  // Find with path compression; returns the root and sets toParent_v to the map to it.
  auto find = [&](int v) {
    std::vector<int> path;
    while (parent[v] != v) {
      path.push_back(v);
      v = parent[v];
    }
    for (auto it = path.rbegin(); it != path.rend(); ++it) {
      const int u = *it;
      if (parent[u] != v) {
        toParent[u] = toParent[u] * toParent[parent[u]];
        parent[u] = v;
      }
    }
    return v;
  };
  std::vector<std::vector<Mat3>> constraints(n);  // per root: matrices C with C δ_root = 0

  std::vector<char> linked(n, 0);
  std::vector<std::vector<int>> partners;
  for (const Plane& plane : planes) {
    const Vec3 m = plane.normal();
    const Mat3 reflection = Mat3::Identity() - 2.0 * m * m.transpose();
    // One partner each, closest first: coincident vertices (touching pieces of a soup) would make
    // a nearest-vertex map one-sided.
    const std::vector<int>& partner = partners.emplace_back(mirrorVertices(positions, plane, tolerance));
    for (int v = 0; v < n; ++v) {
      const int w = partner[v];
      if (w < 0 || w < v) continue;  // each pair once (w == v: on the plane)
      linked[v] = linked[w] = 1;
      // δ_w = R δ_v.
      const int rv = find(v), rw = find(w);
      const Mat3 lvRoot = rv == v ? Mat3::Identity() : toParent[v];
      const Mat3 lwRoot = rw == w ? Mat3::Identity() : toParent[w];
      if (rv != rw) {
        // δ_rw = lwRoot^T R lvRoot δ_rv (the maps are orthogonal).
        parent[rw] = rv;
        toParent[rw] = lwRoot.transpose() * reflection * lvRoot;
        for (const Mat3& c : constraints[rw]) constraints[rv].push_back(c * toParent[rw]);
        constraints[rw].clear();
      } else {
        constraints[rv].push_back(lwRoot - reflection * lvRoot);
      }
    }
  }
  MirrorGroups groups;
  groups.root.resize(n);
  groups.toRoot.resize(n);
  groups.basis.resize(n);
  for (int v = 0; v < n; ++v) {
    groups.root[v] = find(v);
    groups.toRoot[v] = groups.root[v] == v ? Mat3::Identity() : toParent[v];
  }
  for (int v = 0; v < n; ++v) {
    if (groups.root[v] != v) continue;
    if (linked[v]) ++groups.groups;
    Mat3 normal = Mat3::Zero();
    for (const Mat3& c : constraints[v]) normal += c.transpose() * c;
    if (normal.isZero(0.0)) {
      groups.basis[v] = Eigen::MatrixXd::Identity(3, 3);
      continue;
    }
    Eigen::SelfAdjointEigenSolver<Mat3> eig(normal);
    const double scale = std::max(1.0, eig.eigenvalues().maxCoeff());
    std::vector<int> free;
    for (int k = 0; k < 3; ++k)
      if (eig.eigenvalues()[k] < 1e-9 * scale) free.push_back(k);
    groups.basis[v].resize(3, static_cast<int>(free.size()));
    for (std::size_t k = 0; k < free.size(); ++k) groups.basis[v].col(static_cast<int>(k)) = eig.eigenvectors().col(free[k]);
  }
  groups.partner = std::move(partners);
  return groups;
}

// One residual: weight, signed distance along `direction`, the triangle and the barycentric weights
// of the moving point.
struct Residual {
  double weight = 0.0;
  double value = 0.0;
  Vec3 direction = Vec3::Zero();
  int face = -1;
  Vec3 bary = Vec3::Zero();
};

struct Samples {
  std::vector<Vec3> points;     // the input side: points on the surface
  std::vector<double> weights;  // the area each stands for
};

// The input side's points: area-uniform, stratified and drawn by a fixed generator. Not the
// input's vertices: on a curved surface they lie off its faces, and a fit to them pulls the
// output off the surface.
Samples surfaceSamples(const IndexedMesh& surface) {
  Samples s;
  std::vector<double> cumulative(surface.numFaces());
  double total = 0.0;
  for (std::size_t f = 0; f < surface.numFaces(); ++f) cumulative[f] = total += triangleArea(surface, f);
  if (!(total > 0.0)) return s;
  std::uint64_t state = 0x5eed;
  auto uniform = [&state] {  // splitmix64
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  };
  const std::size_t count = kMaxSamplesPerSide;
  for (std::size_t i = 0; i < count; ++i) {
    const double target = (static_cast<double>(i) + uniform()) / static_cast<double>(count) * total;
    const std::size_t f = std::min<std::size_t>(
        std::lower_bound(cumulative.begin(), cumulative.end(), target) - cumulative.begin(), surface.numFaces() - 1);
    const auto& t = surface.triangles[f];
    const double r1 = std::sqrt(uniform()), r2 = uniform();
    s.points.push_back((1.0 - r1) * surface.positions[t[0]] + r1 * (1.0 - r2) * surface.positions[t[1]] +
                       r1 * r2 * surface.positions[t[2]]);
    s.weights.push_back(total / static_cast<double>(count));
  }
  return s;
}

// Barycentric quadrature of the output triangles: the centroids of an L x L subdivision, L from
// the triangle's share of `count` points.
std::vector<Residual> outputQuadrature(const std::vector<Vec3>& x, const std::vector<std::array<int, 3>>& faces,
                                       std::size_t count) {
  std::vector<double> area(faces.size());
  double total = 0.0;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const auto& t = faces[f];
    area[f] = 0.5 * (x[t[1]] - x[t[0]]).cross(x[t[2]] - x[t[0]]).norm();
    total += area[f];
  }
  std::vector<Residual> q;
  if (!(total > 0.0)) return q;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const double share = area[f] / total * static_cast<double>(count);
    const int level = std::clamp(static_cast<int>(std::ceil(std::sqrt(share))), 1, 16);
    const double w = area[f] / (level * level);
    for (int i = 0; i < level; ++i)
      for (int j = 0; i + j < level; ++j) {
        const Vec3 up((i + 1.0 / 3.0) / level, (j + 1.0 / 3.0) / level, 0.0);
        q.push_back({w, 0.0, Vec3::Zero(), static_cast<int>(f), Vec3(1.0 - up.x() - up.y(), up.x(), up.y())});
        if (i + j <= level - 2) {
          const Vec3 down((i + 2.0 / 3.0) / level, (j + 2.0 / 3.0) / level, 0.0);
          q.push_back({w, 0.0, Vec3::Zero(), static_cast<int>(f), Vec3(1.0 - down.x() - down.y(), down.x(), down.y())});
        }
      }
  }
  return q;
}

Vec3 unitNormal(const std::vector<Vec3>& x, const std::array<int, 3>& t) {
  const Vec3 n = (x[t[1]] - x[t[0]]).cross(x[t[2]] - x[t[0]]);
  const double len = n.norm();
  return len > 0.0 ? Vec3(n / len) : Vec3::Zero();
}

// Both sides' residuals at positions x; returns the objective (mean squared distance, the two
// sides averaged).
// The input surface as the fit reads it: its tree, its area-weighted vertex normals (interpolated
// over a face they are continuous across edges, so a point whose closest point lies on an edge
// gets one direction whichever face the tree returns) and its samples.
struct Target {
  const IndexedMesh& mesh;
  TriangleTree tree;
  std::vector<Vec3> vertexNormals;
  Samples samples;

  explicit Target(const IndexedMesh& surface)
      : mesh(surface), tree(surface.positions, surface.triangles), samples(surfaceSamples(surface)) {
    vertexNormals.assign(surface.numVertices(), Vec3::Zero());
    for (const auto& t : surface.triangles) {
      const Vec3 n = (surface.positions[t[1]] - surface.positions[t[0]]).cross(surface.positions[t[2]] - surface.positions[t[0]]);
      for (int v : t) vertexNormals[v] += n;
    }
    for (Vec3& n : vertexNormals) n.normalize();
  }
};

// The triangles the previous evaluation found, as hints for the next: per input point its output
// triangle, per output quadrature point its input triangle.
struct Hints {
  std::vector<int> forward;
  std::vector<int> backwardStart;  // per output triangle: where its points start (faces + 1)
  std::vector<int> backwardPoint;  // per quadrature point
  std::vector<int> mirrored;  // per output triangle: the output triangle nearest to its mirror image
};

// The optional symmetry term: the output's quadrature points reflected in `plane`, pulled towards
// the output itself where they land within `cutoff` (a length) of it.
struct SymmetryTerm {
  const Plane* plane = nullptr;
  double weight = 0.0;
  double cutoff = 0.0;
};

// The objective's parts: the mean squared two-sided distance and the symmetry term's.
struct Objective {
  double distance = 0.0;
  double symmetry = 0.0;
  double total(double weight) const { return distance + weight * symmetry; }
};

// Point-to-point where a mirror pair's two input sheets (a side and the other's image) disagree:
// their tangent planes can meet far off, and point-to-plane alone slides the pair there, folding
// its faces; the point term keeps it between the sheets.
struct PointTerm {
  const std::vector<double>* faces = nullptr;  // per output face: the term's weight (0: none)
};
constexpr double kConflictStart = 2e-3;

Objective residuals(const Target& target, const std::vector<Vec3>& x, const std::vector<std::array<int, 3>>& faces,
                    const SymmetryTerm& symmetry, const PointTerm& point, std::vector<Residual>& out,
                    Hints& hints) {
  const IndexedMesh& surface = target.mesh;
  const Samples& input = target.samples;
  const bool first = hints.forward.empty();
  hints.forward.resize(input.points.size(), -1);
  hints.mirrored.resize(faces.size(), -1);
  // Queries i = 0 ... n-1 with their hints; without any (the first evaluation), along a Morton
  // curve of the points, each from its predecessor's answer.
  auto queryAll = [](const std::vector<Vec3>& points, const std::vector<int>& hint, auto&& query) {
    if (hint.empty()) alongMortonOrder(points, 256, query);
    else parallelFor(points.size(), [&](std::size_t i) { query(i, hint[i]); }, 256);
  };
  // Input -> output.
  const TriangleTree outputTree(x, faces);
  std::vector<Residual> forward(input.points.size());
  queryAll(input.points, first ? std::vector<int>{} : hints.forward, [&](std::size_t i, int hint) {
    const Vec3& p = input.points[i];
    const TriangleTree::Closest c = outputTree.closest(p, hint);
    hints.forward[i] = c.triangle;
    const Vec3 d = c.point - p;
    const double len = d.norm();
    const Vec3 dir = len > 1e-300 ? Vec3(d / len) : unitNormal(x, faces[c.triangle]);
    forward[i] = {input.weights[i], dir.dot(d), dir, c.triangle, c.barycentric};
    return c.triangle;
  });
  // Output -> input.
  // As many points as on the input side, 4 per face at least.
  const std::size_t count = std::min(kMaxSamplesPerSide, std::max(input.points.size(), 4 * faces.size()));
  std::vector<Residual> backward = outputQuadrature(x, faces, count);
  std::vector<int> nearest(backward.size());
  // Per point, the previous answer for the same point when its face kept its point count, else
  // the previous answer for the face's first point.
  std::vector<int> pointHint(backward.size(), -1);
  {
    std::vector<int> firstPoint(faces.size() + 1, 0);
    for (const Residual& r : backward) ++firstPoint[r.face + 1];
    for (std::size_t f = 0; f < faces.size(); ++f) firstPoint[f + 1] += firstPoint[f];
    const bool same = hints.backwardStart.size() == firstPoint.size();
    for (std::size_t f = 0; f < faces.size() && same; ++f) {
      const int begin = firstPoint[f], end = firstPoint[f + 1];
      const int before = hints.backwardStart[f], count = hints.backwardStart[f + 1] - before;
      for (int i = begin; i < end; ++i)
        pointHint[i] = count == end - begin ? hints.backwardPoint[before + (i - begin)]
                                            : (count > 0 ? hints.backwardPoint[before] : -1);
    }
    hints.backwardStart = std::move(firstPoint);
  }
  std::vector<Vec3> offsets(backward.size(), Vec3::Zero());  // s - its nearest input point
  std::vector<Vec3> quadraturePoints(backward.size());
  for (std::size_t i = 0; i < backward.size(); ++i) {
    const Residual& r = backward[i];
    const auto& t = faces[r.face];
    quadraturePoints[i] = r.bary[0] * x[t[0]] + r.bary[1] * x[t[1]] + r.bary[2] * x[t[2]];
  }
  queryAll(quadraturePoints, first ? std::vector<int>{} : pointHint, [&](std::size_t i, int hint) {
    Residual& r = backward[i];
    const Vec3& s = quadraturePoints[i];
    const TriangleTree::Closest c = target.tree.closest(s, hint);
    nearest[i] = c.triangle;
    const Vec3& b = c.barycentric;
    const auto& u = surface.triangles[c.triangle];
    Vec3 n = b[0] * target.vertexNormals[u[0]] + b[1] * target.vertexNormals[u[1]] + b[2] * target.vertexNormals[u[2]];
    const double length = n.norm();
    n = length > 1e-12 ? Vec3(n / length) : unitNormal(surface.positions, u);
    if (n.isZero(0.0)) {
      const double len = (s - c.point).norm();
      n = len > 1e-300 ? Vec3((s - c.point) / len) : Vec3::Zero();
    }
    r.direction = n;
    r.value = n.dot(s - c.point);
    offsets[i] = s - c.point;
    return c.triangle;
  });
  hints.backwardPoint = std::move(nearest);
  auto meanSquare = [](const std::vector<Residual>& rs) {
    double sw = 0.0, s = 0.0;
    for (const Residual& r : rs) sw += r.weight, s += r.weight * r.value * r.value;
    return sw > 0.0 ? s / sw : 0.0;
  };
  // Output -> its mirror image: a quadrature point s reflected, R(s), against the output's nearest
  // point q (held fixed for the step, as ICP does); the residual moves s's triangle.
  std::vector<Residual> mirrored;
  if (symmetry.plane && symmetry.weight > 0.0) {
    const Plane& plane = *symmetry.plane;
    mirrored.resize(backward.size());
    std::vector<int> nearestMirror(backward.size(), -1);
    parallelFor(backward.size(), [&](std::size_t i) {
      const Residual& b = backward[i];
      const Vec3 image = plane.reflectPoint(quadraturePoints[i]);
      const TriangleTree::Closest c = outputTree.closest(image, hints.mirrored[b.face]);
      nearestMirror[i] = c.triangle;
      Residual& r = mirrored[i];
      r.face = b.face;
      r.bary = b.bary;
      if (!(c.squaredDistance <= symmetry.cutoff * symmetry.cutoff)) return;  // no partner here
      const Vec3 n = unitNormal(x, faces[c.triangle]);
      r.weight = b.weight;
      r.value = n.dot(image - c.point);
      r.direction = plane.reflectVector(n);  // d r / d s
    }, 256);
    for (std::size_t i = backward.size(); i-- > 0;) hints.mirrored[backward[i].face] = nearestMirror[i];
  }
  Objective objective;
  objective.distance = 0.5 * (meanSquare(forward) + meanSquare(backward));
  // The symmetry term per unit area of the output (points without a partner count as zero).
  double totalWeight = 0.0, mirroredSquares = 0.0;
  for (const Residual& r : backward) totalWeight += r.weight;
  for (const Residual& r : mirrored) mirroredSquares += r.weight * r.value * r.value;
  objective.symmetry = totalWeight > 0.0 ? mirroredSquares / totalWeight : 0.0;
  // Both distance sides with unit total weight each, as the RMSD averages them; the symmetry
  // term with weight / 2 over the output's area, so the squares sum to objective.total(weight).
  auto divide = [](std::vector<Residual>& rs, double by, double times = 1.0) {
    if (by > 0.0)
      for (Residual& r : rs) r.weight = times * r.weight / by;
  };
  double forwardWeight = 0.0;
  for (const Residual& r : forward) forwardWeight += r.weight;
  divide(forward, forwardWeight);
  divide(backward, totalWeight);
  divide(mirrored, totalWeight, 2.0 * symmetry.weight);
  out = std::move(forward);
  out.insert(out.end(), backward.begin(), backward.end());
  // The point term: the same output-to-input offsets along the two tangent directions too.
  if (point.faces)
    for (std::size_t i = 0; i < backward.size(); ++i) {
      const Residual& r = backward[i];
      const double weight = (*point.faces)[r.face];
      if (!(weight > 0.0) || r.direction.isZero(0.0)) continue;
      const Vec3 helper = std::abs(r.direction.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
      const Vec3 t1 = r.direction.cross(helper).normalized(), t2 = r.direction.cross(t1);
      for (const Vec3& t : {t1, t2}) out.push_back({weight * r.weight, t.dot(offsets[i]), t, r.face, r.bary});
    }
  for (const Residual& r : mirrored)
    if (r.weight > 0.0) out.push_back(r);
  return objective;
}

// Faces that turned by more than 80 degrees from `reference`, as their vertices.
std::vector<int> turnedVertices(const std::vector<Vec3>& x, const std::vector<Vec3>& reference,
                                const std::vector<std::array<int, 3>>& faces) {
  std::vector<int> bad;
  for (const auto& t : faces) {
    const Vec3 a = unitNormal(x, t), b = unitNormal(reference, t);
    if (b.isZero(0.0)) continue;  // degenerate from the start: no direction to keep
    if (!(a.dot(b) > kMaxTurnCos)) bad.insert(bad.end(), t.begin(), t.end());
  }
  return bad;
}

}  // namespace

void VertexFitOptions::validate() const {
  if (iterations < 0) throw UsageError("vertex fit: iterations must be >= 0");
  if (!(damping > 0.0)) throw UsageError("vertex fit: damping must be > 0");
  if (!(mirrorTolerance >= 0.0)) throw UsageError("vertex fit: mirrorTolerance must be >= 0");
  if (maxHalvings < 0) throw UsageError("vertex fit: maxHalvings must be >= 0");
  if (!(symmetryWeight >= 0.0)) throw UsageError("vertex fit: the symmetry weight must be >= 0");
  if (!(symmetryCutoff > 0.0)) throw UsageError("vertex fit: the symmetry cutoff must be > 0");
}

struct VertexFitTarget::Data {
  IndexedMesh mesh;
  Target target;  // refers to mesh
  explicit Data(IndexedMesh surface) : mesh(std::move(surface)), target(mesh) {}
};

VertexFitTarget::VertexFitTarget(IndexedMesh surface) : data_(std::make_unique<Data>(std::move(surface))) {}
VertexFitTarget::~VertexFitTarget() = default;

VertexFitReport fitVertexPositions(const IndexedMesh& surface, const std::vector<Plane>& planes,
                                   const std::vector<std::array<int, 3>>& faces,
                                   std::vector<Vec3>& positions, const VertexFitOptions& options,
                                   const BrokenVertices& broken) {
  options.validate();
  if (options.iterations == 0) return {};
  return fitVertexPositions(VertexFitTarget(surface), planes, faces, positions, options, broken);
}

VertexFitReport fitVertexPositions(const VertexFitTarget& prepared, const std::vector<Plane>& planes,
                                   const std::vector<std::array<int, 3>>& faces,
                                   std::vector<Vec3>& positions, const VertexFitOptions& options,
                                   const BrokenVertices& broken) {
  options.validate();
  VertexFitReport report;
  const IndexedMesh& surface = prepared.data().mesh;
  const Target& target = prepared.data().target;
  if (options.iterations == 0 || faces.empty() || surface.numFaces() == 0) return report;
  const int n = static_cast<int>(positions.size());
  const double diagonal = boundingBox(surface.positions).diagonal();
  if (!(diagonal > 0.0)) return report;

  const MirrorGroups groups = findMirrorGroups(positions, options.mirrorTolerance > 0.0 ? planes : std::vector<Plane>{},
                                               options.mirrorTolerance * diagonal);
  report.mirrorGroups = groups.groups;
  // Columns of the reduced unknowns: per root, its free coordinates.
  std::vector<int> column(n, -1);
  int unknowns = 0;
  for (int v = 0; v < n; ++v) {
    if (groups.root[v] != v) continue;
    column[v] = unknowns;
    unknowns += static_cast<int>(groups.basis[v].cols());
  }
  if (unknowns == 0) return report;
  // δ_v = J_v z[col_v .. col_v + k_v): J_v = (map to the root) x (the root's free basis), 3 x k_v,
  // stored zero-padded to 3 x 3.
  std::vector<Mat3> vertexMap(n, Mat3::Zero());
  std::vector<int> vertexColumn(n), vertexFree(n);
  for (int v = 0; v < n; ++v) {
    const int r = groups.root[v];
    vertexFree[v] = static_cast<int>(groups.basis[r].cols());
    vertexColumn[v] = column[r];
    vertexMap[v].leftCols(vertexFree[v]) = groups.toRoot[v] * groups.basis[r];
  }
  const std::vector<Vec3> start = positions;
  std::vector<Vec3> x = positions;
  std::vector<Residual> rs;
  Hints hints;
  SymmetryTerm symmetry;
  if (options.symmetryWeight > 0.0 && !planes.empty())
    symmetry = {&planes.front(), options.symmetryWeight, options.symmetryCutoff * diagonal};
  // Where the input is not its own mirror image the two sheets of a pair disagree: per vertex, how
  // far the reflection of its nearest input point lies from the input; the point term fades in
  // from kConflictStart to twice it (x diagonal), so exact mirror inputs fit as plain ones do.
  std::vector<double> pointFaces(faces.size(), 0.0);
  if (options.pointWeight > 0.0 && !groups.partner.empty()) {
    std::vector<double> conflict(n, 0.0);
    parallelFor(n, [&](std::size_t v) {
      for (std::size_t k = 0; k < groups.partner.size(); ++k) {
        if (groups.partner[k][v] < 0) continue;
        const Vec3 here = target.tree.closest(positions[v]).point;
        const double there = std::sqrt(target.tree.closest(planes[k].reflectPoint(here)).squaredDistance);
        conflict[v] = std::max(conflict[v], there / diagonal);
      }
    }, 256);
    for (std::size_t f = 0; f < faces.size(); ++f) {
      double c = 0.0;
      for (int v : faces[f]) c = std::max(c, conflict[v]);
      pointFaces[f] = options.pointWeight * std::clamp(c / kConflictStart - 1.0, 0.0, 1.0);
    }
  }
  const PointTerm point{&pointFaces};
  Objective parts = residuals(target, x, faces, symmetry, point, rs, hints);
  double objective = parts.total(symmetry.weight);
  report.objectiveBefore = std::sqrt(parts.distance) / diagonal;
  report.symmetryBefore = std::sqrt(parts.symmetry) / diagonal;

  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  Eigen::SparseMatrix<double> reduced;
  std::vector<int> slots;  // per contribution, its index among reduced's values
  for (int step = 0; step < options.iterations; ++step) {
    // Per-face 9 x 9 blocks of the normal equations, accumulated face by face.
    std::vector<int> faceStart(faces.size() + 1, 0);
    for (const Residual& r : rs) ++faceStart[r.face + 1];
    for (std::size_t f = 0; f < faces.size(); ++f) faceStart[f + 1] += faceStart[f];
    std::vector<int> order(rs.size());
    {
      std::vector<int> fill(faceStart.begin(), faceStart.end() - 1);
      for (int i = 0; i < static_cast<int>(rs.size()); ++i) order[fill[rs[i].face]++] = i;
    }
    std::vector<Mat9> blocks(faces.size());
    std::vector<Vec9> gradients(faces.size());
    parallelFor(faces.size(), [&](std::size_t f) {
      Mat9 h = Mat9::Zero();
      Vec9 g = Vec9::Zero();
      for (int k = faceStart[f]; k < faceStart[f + 1]; ++k) {
        const Residual& r = rs[order[k]];
        Vec9 a;
        for (int c = 0; c < 3; ++c) a.segment<3>(3 * c) = r.bary[c] * r.direction;
        h.noalias() += r.weight * a * a.transpose();
        g.noalias() += r.weight * r.value * a;
      }
      blocks[f] = h;
      gradients[f] = g;
    }, 16);
    // The normal equations in the reduced unknowns, J^T H J z = -J^T g, assembled block by block
    // (J_a^T H_ab J_b per face and vertex pair); the pattern is the same at every step, so it is
    // analysed once.
    double trace = 0.0;
    for (const Mat9& h : blocks) trace += h.trace();
    // Pull back to the start: damping x the mean diagonal, on |x + δ - x0|^2.
    const double lambda = options.damping * trace / (3.0 * n);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(unknowns);
    // Every contribution (row >= col: the solver reads the lower triangle), in a fixed order.
    auto contributions = [&](auto&& emit) {
      auto add = [&](int a, int b, const Mat3& block) {
        const Mat3 m = vertexMap[a].transpose() * block * vertexMap[b];
        for (int i = 0; i < vertexFree[a]; ++i)
          for (int j = 0; j < vertexFree[b]; ++j) {
            const int row = vertexColumn[a] + i, col = vertexColumn[b] + j;
            if (row >= col) emit(row, col, m(i, j));
          }
      };
      for (std::size_t f = 0; f < faces.size(); ++f) {
        const auto& t = faces[f];
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b) add(t[a], t[b], blocks[f].block<3, 3>(3 * a, 3 * b));
      }
      for (int v = 0; v < n; ++v) add(v, v, lambda * Mat3::Identity());
    };
    for (std::size_t f = 0; f < faces.size(); ++f)
      for (int a = 0; a < 3; ++a) {
        const int v = faces[f][a];
        const Vec3 r = vertexMap[v].transpose() * gradients[f].segment<3>(3 * a);
        for (int i = 0; i < vertexFree[v]; ++i) rhs[vertexColumn[v] + i] -= r[i];
      }
    for (int v = 0; v < n; ++v) {
      const Vec3 r = vertexMap[v].transpose() * (lambda * (x[v] - start[v]));
      for (int i = 0; i < vertexFree[v]; ++i) rhs[vertexColumn[v] + i] -= r[i];
    }
    // The pattern is the same at every step: built and analysed once, with each contribution's
    // slot among the stored values.
    if (step == 0) {
      std::vector<Eigen::Triplet<double>> entries;
      entries.reserve(45 * faces.size() + 6 * n);
      contributions([&](int row, int col, double) { entries.emplace_back(row, col, 0.0); });
      reduced.resize(unknowns, unknowns);
      reduced.setFromTriplets(entries.begin(), entries.end());
      slots.reserve(entries.size());
      const int* outer = reduced.outerIndexPtr();
      const int* inner = reduced.innerIndexPtr();
      for (const auto& e : entries)
        slots.push_back(static_cast<int>(std::lower_bound(inner + outer[e.col()], inner + outer[e.col() + 1], e.row()) - inner));
    }
    std::fill(reduced.valuePtr(), reduced.valuePtr() + reduced.nonZeros(), 0.0);
    {
      double* values = reduced.valuePtr();
      std::size_t k = 0;
      contributions([&](int, int, double value) { values[slots[k++]] += value; });
    }
    if (step == 0) solver.analyzePattern(reduced);
    solver.factorize(reduced);
    if (solver.info() != Eigen::Success) break;
    const Eigen::VectorXd z = solver.solve(rhs);
    if (solver.info() != Eigen::Success || !z.allFinite()) break;
    std::vector<Vec3> delta(n);
    for (int v = 0; v < n; ++v) delta[v] = vertexMap[v].leftCols(vertexFree[v]) * z.segment(vertexColumn[v], vertexFree[v]);

    // The step, halved per group where it breaks the output.
    std::vector<double> scale(n, 1.0);  // per root
    std::vector<Vec3> candidate(n);
    for (int attempt = 0;; ++attempt) {
      for (int v = 0; v < n; ++v) candidate[v] = x[v] + scale[groups.root[v]] * delta[v];
      std::vector<int> bad = turnedVertices(candidate, start, faces);
      if (bad.empty() && broken) bad = broken(candidate);
      if (bad.empty()) break;
      // Each group once per attempt, however many of its vertices the check named.
      std::vector<int> roots;
      for (int v : bad) roots.push_back(groups.root[v]);
      std::sort(roots.begin(), roots.end());
      roots.erase(std::unique(roots.begin(), roots.end()), roots.end());
      bool changed = false;
      for (int r : roots) {
        double& s = scale[r];
        if (s == 0.0) continue;
        s = attempt >= options.maxHalvings ? 0.0 : 0.5 * s;
        changed = true;
        ++report.halvedMoves;
      }
      if (!changed) {
        candidate = x;  // broken without any move left to take back: no step
        break;
      }
    }
    const Objective nextParts = residuals(target, candidate, faces, symmetry, point, rs, hints);
    const double next = nextParts.total(symmetry.weight);
    if (!(next < objective)) break;
    const double gain = 1.0 - next / objective;
    x = std::move(candidate);
    objective = next;
    parts = nextParts;
    ++report.steps;
    if (gain < 1e-2) break;  // what is left is below what the evaluation resolves
  }
  report.objectiveAfter = std::sqrt(parts.distance) / diagonal;
  report.symmetryAfter = std::sqrt(parts.symmetry) / diagonal;
  if (report.steps > 0) {
    positions = std::move(x);
  } else {
    report.objectiveAfter = report.objectiveBefore;
    report.symmetryAfter = report.symmetryBefore;
  }
  return report;
}

}  // namespace symremesh
