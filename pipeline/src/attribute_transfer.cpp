// Attribute transfer by closest point: phases per output vertex: the closest point on the input
// (TriangleTree, hinted by the previous vertex's answer), barycentric interpolation of the input's
// colours and normals there; then per plane, mirror partners found in a spatial hash of the output
// vertices get one mirrored normal pair. Colours are interpolated as floats and rounded once.
#include "symremesh/pipeline/attribute_transfer.h"

#include "symremesh/core/errors.h"
#include "symremesh/core/parallel.h"
#include "symremesh/core/triangle_tree.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace symremesh {
namespace {

struct CellHash {
  std::size_t operator()(const std::array<long long, 3>& c) const {
    return static_cast<std::size_t>(c[0]) * 73856093u ^ static_cast<std::size_t>(c[1]) * 19349663u ^
           static_cast<std::size_t>(c[2]) * 83492791u;
  }
};

// The output vertices in cells of the tolerance's size: the vertex within `tol` of a point, if any.
class VertexHash {
 public:
  VertexHash(const std::vector<Vec3>& points, double tol, double cell)
      : points_(points), cell_(cell), tol2_(tol * tol) {
    cells_.reserve(points.size());
    for (std::size_t i = 0; i < points.size(); ++i)
      cells_[cellOf(points[i])].push_back(static_cast<int>(i));
  }
  int near(const Vec3& p) const {
    const auto c = cellOf(p);
    int best = -1;
    double bestD = tol2_;
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy)
        for (long long dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == cells_.end()) continue;
          for (int j : it->second) {
            const double d = (points_[j] - p).squaredNorm();
            if (d <= bestD) {
              bestD = d;
              best = j;
            }
          }
        }
    return best;
  }

 private:
  std::array<long long, 3> cellOf(const Vec3& p) const {
    // Clamped: far points share the outermost cells rather than overflow.
    auto index = [this](double x) {
      return static_cast<long long>(std::clamp(std::floor(x / cell_), -1e18, 1e18));
    };
    return {index(p.x()), index(p.y()), index(p.z())};
  }
  const std::vector<Vec3>& points_;
  double cell_;
  double tol2_;
  std::unordered_map<std::array<long long, 3>, std::vector<int>, CellHash> cells_;
};

std::uint8_t roundedByte(double v) {
  return static_cast<std::uint8_t>(std::clamp(v, 0.0, 255.0) + 0.5);
}

}  // namespace

void AttributeTransferOptions::validate() const {
  if (!(mirrorTolerance >= 0.0 && mirrorTolerance <= 1e-3)) {
    throw UsageError(
        "the attribute transfer's mirror tolerance must be in [0, 1e-3] of the bounding-box "
        "diagonal");
  }
}

AttributeTransferResult transferAttributes(const IndexedMesh& input,
                                           const MeshAttributes& inputAttributes,
                                           const IndexedMesh& output,
                                           const std::vector<Plane>& planes,
                                           const AttributeTransferOptions& options) {
  options.validate();
  AttributeTransferResult result;
  const bool colors = !inputAttributes.vertexColors.empty() &&
                      inputAttributes.vertexColors.size() == input.numVertices();
  const bool normals = !inputAttributes.vertexNormals.empty() &&
                       inputAttributes.vertexNormals.size() == input.numVertices();
  if ((!colors && !normals) || input.triangles.empty() || output.positions.empty()) return result;
  MeshAttributes& out = result.attributes;
  const std::size_t n = output.numVertices();
  if (colors) out.vertexColors.resize(n);
  if (normals) out.vertexNormals.resize(n);

  // 1. Closest point and interpolation, in chunks that each walk their vertices with a hint.
  const TriangleTree tree(input);
  parallelForChunks(n, 256, [&](std::size_t begin, std::size_t end) {
    int hint = -1;
    for (std::size_t v = begin; v < end; ++v) {
      const TriangleTree::Closest c = tree.closest(output.positions[v], hint);
      hint = c.triangle;
      const auto& t = input.triangles[c.triangle];
      const Vec3& w = c.barycentric;
      if (colors) {
        for (int k = 0; k < 3; ++k) {
          double value = 0.0;
          for (int j = 0; j < 3; ++j) value += w[j] * inputAttributes.vertexColors[t[j]][k];
          out.vertexColors[v][k] = roundedByte(value);
        }
      }
      if (normals) {
        Vec3 m = Vec3::Zero();
        for (int j = 0; j < 3; ++j) m += w[j] * inputAttributes.vertexNormals[t[j]].cast<double>();
        // Opposite normals at a crease can cancel: fall back on the triangle's own normal.
        if (!(m.norm() > 1e-6)) {
          m = (input.positions[t[1]] - input.positions[t[0]])
                  .cross(input.positions[t[2]] - input.positions[t[0]]);
          if (m.dot(inputAttributes.vertexNormals[t[0]].cast<double>()) < 0.0) m = -m;
        }
        out.vertexNormals[v] = m.normalized().cast<float>();
      }
    }
  });

  // 2. Mirror partners' normals: the mean of one and the other's reflection, and its reflection.
  const double diagonal = boundingBox(output.positions).diagonal();
  if (normals && !planes.empty() && diagonal > 0.0) {
    const double tol = options.mirrorTolerance * diagonal;
    const VertexHash hash(output.positions, tol, std::max(tol, 1e-12 * diagonal));
    std::vector<char> done(n, 0);
    for (const Plane& plane : planes) {
      std::fill(done.begin(), done.end(), 0);
      for (std::size_t v = 0; v < n; ++v) {
        if (done[v]) continue;
        const int u = hash.near(plane.reflectPoint(output.positions[v]));
        if (u < 0 || done[u]) continue;
        const Vec3 a = out.vertexNormals[v].cast<double>();
        const Vec3 b = plane.reflectVector(out.vertexNormals[u].cast<double>());
        Vec3 m = a + b;
        if (!(m.norm() > 1e-9)) m = a;  // opposite: keep this one's
        m.normalize();
        if (u == static_cast<int>(v)) {
          // On the plane, its own mirror image: the normal lies in the plane.
          Vec3 inPlane = m - m.dot(plane.normal()) * plane.normal();
          if (inPlane.norm() > 1e-9) m = inPlane.normalized();
        }
        out.vertexNormals[v] = m.cast<float>();
        out.vertexNormals[u] = plane.reflectVector(m).cast<float>();
        done[v] = done[u] = 1;
        result.mirroredNormals += u == static_cast<int>(v) ? 1 : 2;
      }
    }
  }
  return result;
}

MeshAttributes repairedAttributes(const MeshAttributes& soup, const RepairResult& repaired) {
  MeshAttributes out;
  const std::size_t soupVertices = repaired.weldedInto.size();
  const bool colors = !soup.vertexColors.empty() && soup.vertexColors.size() == soupVertices;
  const bool normals = !soup.vertexNormals.empty() && soup.vertexNormals.size() == soupVertices;
  if (!colors && !normals) return out;
  // Sums over each weld cluster, kept at its representative.
  std::vector<Vec3> colorSum(colors ? soupVertices : 0, Vec3::Zero());
  std::vector<Vec3> normalSum(normals ? soupVertices : 0, Vec3::Zero());
  std::vector<int> members(soupVertices, 0);
  for (std::size_t i = 0; i < soupVertices; ++i) {
    const int r = repaired.weldedInto[i];
    ++members[r];
    if (colors)
      colorSum[r] +=
          Vec3(soup.vertexColors[i][0], soup.vertexColors[i][1], soup.vertexColors[i][2]);
    if (normals) normalSum[r] += soup.vertexNormals[i].cast<double>();
  }
  for (int source : repaired.vertexSource) {
    const int s = source >= 0 ? source : 0;
    if (colors) {
      const Vec3 c = colorSum[s] / std::max(1, members[s]);
      out.vertexColors.push_back({roundedByte(c[0]), roundedByte(c[1]), roundedByte(c[2])});
    }
    if (normals) {
      // Opposite normals welded together (a two-sided sheet) cancel: keep the representative's.
      const Vec3 m = normalSum[s];
      out.vertexNormals.push_back(m.norm() > 1e-6 ? m.normalized().cast<float>()
                                                  : soup.vertexNormals[s]);
    }
  }
  return out;
}

}  // namespace symremesh
