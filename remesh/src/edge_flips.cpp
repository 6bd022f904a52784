// Per-proxy Delaunay edge flips. Paper §3.4 (flips run on each proxy separately so that flips in
// one proxy cannot alter the triangulation of its mirror); CSAD04 §5.
#include "symremesh/remesh/edge_flips.h"

#include "symremesh/remesh/mesh_validity.h"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <unordered_map>

namespace symremesh {
namespace {

constexpr int kMaxPasses = 8;
constexpr double kAngleMargin = 1e-9;  // radians above pi before an edge flips

std::uint64_t edgeKey(int a, int b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
         static_cast<std::uint32_t>(b);
}

double angleAt(const Vec3& apex, const Vec3& p, const Vec3& q) {
  const Vec3 u = p - apex, v = q - apex;
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

}  // namespace

int flipEdgesPerPatch(const PatchMesh& mesh, const MeshPoints& points, DualMesh& dual) {
  auto pos = [&](int p) -> const Vec3& { return points.points[p].position; };
  std::unordered_map<std::uint64_t, int> faceOfDirected;  // directed edge -> face
  auto rebuild = [&]() {
    faceOfDirected.clear();
    for (int f = 0; f < static_cast<int>(dual.faces.size()); ++f)
      for (int k = 0; k < 3; ++k) faceOfDirected[edgeKey(dual.faces[f][k], dual.faces[f][(k + 1) % 3])] = f;
  };
  auto thirdOf = [&](int f, int a, int b) {
    for (int v : dual.faces[f])
      if (v != a && v != b) return v;
    return -1;
  };
  const double minHeight = 10.0 * kDegenerateHeight * mesh.diagonal;
  auto height = [&](const Vec3& a, const Vec3& b, const Vec3& c) {
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    return longest > 0.0 ? (b - a).cross(c - a).norm() / longest : 0.0;
  };

  // The flip of edge (a, b): faces f1 = (a, b, c), f2 = (b, a, d) become (a, d, c), (d, b, c).
  struct Flip {
    int a, b, c, d, f1, f2;
  };
  auto findFlip = [&](int a, int b, Flip& flip) {
    auto i1 = faceOfDirected.find(edgeKey(a, b));
    auto i2 = faceOfDirected.find(edgeKey(b, a));
    if (i1 == faceOfDirected.end() || i2 == faceOfDirected.end()) return false;
    flip = {a, b, thirdOf(i1->second, a, b), thirdOf(i2->second, a, b), i1->second, i2->second};
    if (dual.facePatch[flip.f1] != dual.facePatch[flip.f2]) return false;
    if (flip.c < 0 || flip.d < 0 || flip.c == flip.d) return false;
    return !faceOfDirected.count(edgeKey(flip.c, flip.d)) && !faceOfDirected.count(edgeKey(flip.d, flip.c));
  };
  auto flipFor = [&](int a, int b, Flip& flip) {
    if (!findFlip(a, b, flip)) return false;
    const int c = flip.c, d = flip.d;
    const double opposite = angleAt(pos(c), pos(a), pos(b)) + angleAt(pos(d), pos(a), pos(b));
    if (opposite <= M_PI + kAngleMargin) return false;
    const Vec3 n1 = (pos(d) - pos(a)).cross(pos(c) - pos(a));
    const Vec3 n2 = (pos(b) - pos(d)).cross(pos(c) - pos(d));
    const Vec3 old = (pos(b) - pos(a)).cross(pos(c) - pos(a)) + (pos(a) - pos(b)).cross(pos(d) - pos(b));
    if (n1.dot(n2) <= 0.0 || n1.dot(old) <= 0.0 || n2.dot(old) <= 0.0) return false;
    return height(pos(a), pos(d), pos(c)) >= minHeight && height(pos(d), pos(b), pos(c)) >= minHeight;
  };
  auto apply = [&](const Flip& flip) {
    for (int f : {flip.f1, flip.f2})
      for (int k = 0; k < 3; ++k) faceOfDirected.erase(edgeKey(dual.faces[f][k], dual.faces[f][(k + 1) % 3]));
    dual.faces[flip.f1] = {flip.a, flip.d, flip.c};
    dual.faces[flip.f2] = {flip.d, flip.b, flip.c};
    for (int f : {flip.f1, flip.f2})
      for (int k = 0; k < 3; ++k) faceOfDirected[edgeKey(dual.faces[f][k], dual.faces[f][(k + 1) % 3])] = f;
  };

  int flips = 0;
  for (int pass = 0; pass < kMaxPasses; ++pass) {
    // Phase 1: candidate edges inside one patch, in shared-rank order.
    rebuild();
    std::vector<std::tuple<int, int, int, int>> candidates;  // rank lo, rank hi, a, b
    for (const auto& [key, f] : faceOfDirected) {
      const int a = static_cast<int>(key >> 32), b = static_cast<int>(key & 0xffffffffu);
      if (a > b) continue;
      auto it = faceOfDirected.find(edgeKey(b, a));
      if (it == faceOfDirected.end() || dual.facePatch[f] != dual.facePatch[it->second]) continue;
      const int ra = points.rank(a), rb = points.rank(b);
      candidates.emplace_back(std::min(ra, rb), std::max(ra, rb), a, b);
    }
    std::sort(candidates.begin(), candidates.end());

    // Phase 2: flip where the Delaunay criterion asks and the pair stays sound; a patch with a
    // mirror flips only as the leading (lower) patch of the pair, together with its mirror edge.
    int flipsThisPass = 0;
    for (const auto& [rlo, rhi, a, b] : candidates) {
      Flip lead;
      if (!flipFor(a, b, lead)) continue;
      const int patch = dual.facePatch[lead.f1];
      const MeshPoint& pa = points.points[a];
      const MeshPoint& pb = points.points[b];
      int mirrorPatch = -1;
      if (pa.partner >= 0 && pb.partner >= 0 && pa.plane == pb.plane) {
        mirrorPatch = mesh.patches[patch].mirror[pa.plane];
      }
      if (mirrorPatch >= 0 && mirrorPatch < patch) continue;  // its mirror leads
      if (mirrorPatch >= 0) {
        Flip image;
        const bool found = findFlip(pa.partner, pb.partner, image);
        if (!found || dual.facePatch[image.f1] != mirrorPatch ||
            std::minmax(image.c, image.d) !=
                std::minmax(points.points[lead.c].partner, points.points[lead.d].partner)) {
          continue;
        }
        apply(lead);
        apply(image);
        flipsThisPass += 2;
      } else {
        apply(lead);
        flipsThisPass += 1;
      }
    }
    flips += flipsThisPass;
    if (flipsThisPass == 0) break;
  }
  return flips;
}

}  // namespace symremesh
