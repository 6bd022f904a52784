// Least-squares vertex fit (vertex_fit.h): mirror groups by a union-find whose links carry the
// reflection, damped Gauss-Newton on point-to-plane residuals assembled per output triangle, a
// sparse solve in the groups' free coordinates, and a step halved per group where it breaks.
#include "symremesh/remesh/vertex_fit.h"

#include "symremesh/core/errors.h"
#include "symremesh/core/parallel.h"
#include "symremesh/core/triangle_tree.h"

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
                                                   // 4 ... 5 % more RMSD on the bunny, Igea and
                                                   // the sacrum-sized mesh, the steps held back)

// Closest point of a triangle to p, as barycentric weights (Ericson, Real-Time Collision
// Detection §5.1.5).
Vec3 closestBarycentric(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return {1.0, 0.0, 0.0};
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return {0.0, 1.0, 0.0};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double v = d1 / (d1 - d3);
    return {1.0 - v, v, 0.0};
  }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return {0.0, 0.0, 1.0};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double w = d2 / (d2 - d6);
    return {1.0 - w, 0.0, w};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {0.0, 1.0 - w, w};
  }
  const double denom = 1.0 / (va + vb + vc);
  const double v = vb * denom, w = vc * denom;
  return {1.0 - v - w, v, w};
}

// Mirror groups: δ_v = L_v δ_root, and the root's displacement lies in the span of `basis`.
struct MirrorGroups {
  std::vector<int> root;
  std::vector<Mat3> toRoot;           // L_v
  std::vector<Eigen::MatrixXd> basis; // per vertex that is a root: 3 x d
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

  // Hash grid of cell `tolerance` x 4 over the positions.
  const double cell = 4.0 * tolerance;
  auto key = [&](const Vec3& p) {
    const auto q = [&](double x) {
      const double c = std::clamp(std::floor(x / cell), -1e18, 1e18);  // far cells may share a key
      return static_cast<std::int64_t>(c) & 0x1fffff;
    };
    return (q(p.x()) << 42) | (q(p.y()) << 21) | q(p.z());
  };
  std::unordered_multimap<std::int64_t, int> grid;
  grid.reserve(2 * n);
  for (int v = 0; v < n; ++v) grid.emplace(key(positions[v]), v);
  auto near = [&](const Vec3& p) {
    int best = -1;
    double bestD = tolerance;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto range = grid.equal_range(key(p + cell * Vec3(dx, dy, dz)));
          for (auto it = range.first; it != range.second; ++it) {
            const double d = (positions[it->second] - p).norm();
            if (d <= bestD) bestD = d, best = it->second;
          }
        }
    return best;
  };
  std::vector<char> linked(n, 0);
  for (const Plane& plane : planes) {
    const Vec3 m = plane.normal();
    const Mat3 reflection = Mat3::Identity() - 2.0 * m * m.transpose();
    for (int v = 0; v < n; ++v) {
      const int w = near(plane.reflectPoint(positions[v]));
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
  std::vector<Vec3> points;     // the input side: surface vertices
  std::vector<double> weights;  // their areas
};

// The input side's points: every vertex, weighted by its area, up to kMaxSamplesPerSide vertices;
// on a larger input as many area-uniform points, stratified and drawn by a fixed generator (a
// stride over the vertices follows the order they were made in: on a subdivided mesh it kept
// mostly one kind of vertex).
Samples surfaceSamples(const IndexedMesh& surface) {
  Samples s;
  if (surface.numVertices() <= kMaxSamplesPerSide) {
    std::vector<double> area(surface.numVertices(), 0.0);
    for (std::size_t f = 0; f < surface.numFaces(); ++f) {
      const double a = triangleArea(surface, f) / 3.0;
      for (int v : surface.triangles[f]) area[v] += a;
    }
    for (std::size_t v = 0; v < surface.numVertices(); ++v) {
      if (!(area[v] > 0.0)) continue;
      s.points.push_back(surface.positions[v]);
      s.weights.push_back(area[v]);
    }
    return s;
  }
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
// gets one direction whichever face the tree returns) and its vertex samples.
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

double residuals(const Target& target, const std::vector<Vec3>& x, const std::vector<std::array<int, 3>>& faces,
                 std::vector<Residual>& out) {
  const IndexedMesh& surface = target.mesh;
  const Samples& input = target.samples;
  // Input -> output.
  const TriangleTree outputTree(x, faces);
  std::vector<Residual> forward(input.points.size());
  parallelFor(input.points.size(), [&](std::size_t i) {
    const Vec3& p = input.points[i];
    const int f = outputTree.closestTriangle(p);
    const auto& t = faces[f];
    const Vec3 b = closestBarycentric(p, x[t[0]], x[t[1]], x[t[2]]);
    const Vec3 s = b[0] * x[t[0]] + b[1] * x[t[1]] + b[2] * x[t[2]];
    const Vec3 d = s - p;
    const double len = d.norm();
    const Vec3 dir = len > 1e-300 ? Vec3(d / len) : unitNormal(x, t);
    forward[i] = {input.weights[i], dir.dot(d), dir, f, b};
  }, 256);
  // Output -> input.
  // As many points as on the input side, 4 per face at least.
  const std::size_t count = std::min(kMaxSamplesPerSide, std::max(input.points.size(), 4 * faces.size()));
  std::vector<Residual> backward = outputQuadrature(x, faces, count);
  parallelFor(backward.size(), [&](std::size_t i) {
    Residual& r = backward[i];
    const auto& t = faces[r.face];
    const Vec3 s = r.bary[0] * x[t[0]] + r.bary[1] * x[t[1]] + r.bary[2] * x[t[2]];
    const int g = target.tree.closestTriangle(s);
    const auto& u = surface.triangles[g];
    const Vec3 b = closestBarycentric(s, surface.positions[u[0]], surface.positions[u[1]], surface.positions[u[2]]);
    const Vec3 q = b[0] * surface.positions[u[0]] + b[1] * surface.positions[u[1]] + b[2] * surface.positions[u[2]];
    Vec3 n = b[0] * target.vertexNormals[u[0]] + b[1] * target.vertexNormals[u[1]] + b[2] * target.vertexNormals[u[2]];
    const double length = n.norm();
    n = length > 1e-12 ? Vec3(n / length) : unitNormal(surface.positions, u);
    if (n.isZero(0.0)) {
      const double len = (s - q).norm();
      n = len > 1e-300 ? Vec3((s - q) / len) : Vec3::Zero();
    }
    r.direction = n;
    r.value = n.dot(s - q);
  }, 256);
  auto meanSquare = [](const std::vector<Residual>& rs) {
    double sw = 0.0, s = 0.0;
    for (const Residual& r : rs) sw += r.weight, s += r.weight * r.value * r.value;
    return sw > 0.0 ? s / sw : 0.0;
  };
  const double objective = 0.5 * (meanSquare(forward) + meanSquare(backward));
  // Both sides with unit total weight each, as the RMSD averages them.
  auto normalise = [](std::vector<Residual>& rs) {
    double sw = 0.0;
    for (const Residual& r : rs) sw += r.weight;
    if (sw > 0.0)
      for (Residual& r : rs) r.weight /= sw;
  };
  normalise(forward);
  normalise(backward);
  out = std::move(forward);
  out.insert(out.end(), backward.begin(), backward.end());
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
  // J: 3n x unknowns, δ = J z.
  Eigen::SparseMatrix<double> jacobian(3 * n, unknowns);
  {
    std::vector<Eigen::Triplet<double>> entries;
    for (int v = 0; v < n; ++v) {
      const int r = groups.root[v];
      const Eigen::MatrixXd block = groups.toRoot[v] * groups.basis[r];
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < block.cols(); ++j)
          if (block(i, j) != 0.0) entries.emplace_back(3 * v + i, column[r] + j, block(i, j));
    }
    jacobian.setFromTriplets(entries.begin(), entries.end());
  }

  const std::vector<Vec3> start = positions;
  std::vector<Vec3> x = positions;
  std::vector<Residual> rs;
  double objective = residuals(target, x, faces, rs);
  report.objectiveBefore = std::sqrt(objective) / diagonal;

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
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(81 * faces.size() + 3 * n);
    Eigen::VectorXd g = Eigen::VectorXd::Zero(3 * n);
    double trace = 0.0;
    for (std::size_t f = 0; f < faces.size(); ++f) {
      const auto& t = faces[f];
      for (int a = 0; a < 3; ++a) {
        g.segment<3>(3 * t[a]) += gradients[f].segment<3>(3 * a);
        for (int b = 0; b < 3; ++b)
          for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) entries.emplace_back(3 * t[a] + i, 3 * t[b] + j, blocks[f](3 * a + i, 3 * b + j));
      }
      trace += blocks[f].trace();
    }
    // Pull back to the start: damping x the mean diagonal, on |x + δ - x0|^2.
    const double lambda = options.damping * trace / (3.0 * n);
    for (int v = 0; v < n; ++v) {
      for (int i = 0; i < 3; ++i) entries.emplace_back(3 * v + i, 3 * v + i, lambda);
      g.segment<3>(3 * v) += lambda * (x[v] - start[v]);
    }
    Eigen::SparseMatrix<double> hessian(3 * n, 3 * n);
    hessian.setFromTriplets(entries.begin(), entries.end());
    const Eigen::SparseMatrix<double> reduced = jacobian.transpose() * hessian * jacobian;
    const Eigen::VectorXd rhs = -(jacobian.transpose() * g);
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(reduced);
    if (solver.info() != Eigen::Success) break;
    const Eigen::VectorXd z = solver.solve(rhs);
    if (solver.info() != Eigen::Success || !z.allFinite()) break;
    const Eigen::VectorXd delta = jacobian * z;

    // The step, halved per group where it breaks the output.
    std::vector<double> scale(n, 1.0);  // per root
    std::vector<Vec3> candidate(n);
    for (int attempt = 0;; ++attempt) {
      for (int v = 0; v < n; ++v) candidate[v] = x[v] + scale[groups.root[v]] * delta.segment<3>(3 * v);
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
    const double next = residuals(target, candidate, faces, rs);
    if (!(next < objective)) break;
    const double gain = 1.0 - next / objective;
    x = std::move(candidate);
    objective = next;
    ++report.steps;
    if (gain < 1e-3) break;
  }
  report.objectiveAfter = std::sqrt(objective) / diagonal;
  if (report.steps > 0) positions = std::move(x);
  else report.objectiveAfter = report.objectiveBefore;
  return report;
}

}  // namespace symremesh
