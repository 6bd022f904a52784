// Edge removal of needles in the dual triangulation (paper §3.4). See edge_removal.h.
#include "symremesh/remesh/edge_removal.h"

#include "symremesh/remesh/mesh_validity.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>
#include <utility>

namespace symremesh {
namespace {

constexpr int kMaxPasses = 8;
constexpr double kMaxNormalTurn = 0.7853981633974483;  // radians (45 degrees)
constexpr double kPi = 3.14159265358979323846;

double minAngle(const Vec3& a, const Vec3& b, const Vec3& c) {
  auto angle = [](const Vec3& apex, const Vec3& p, const Vec3& q) {
    const Vec3 u = p - apex, v = q - apex;
    return std::atan2(u.cross(v).norm(), u.dot(v));
  };
  return std::min({angle(a, b, c), angle(b, c, a), angle(c, a, b)});
}

// The dual's faces with per-point incidence, edited by collapses that can be undone.
class CollapsibleDual {
 public:
  CollapsibleDual(const MeshPoints& points, DualMesh& dual, double minHeight)
      : points_(points),
        dual_(dual),
        minHeight_(minHeight),
        alive_(dual.faces.size(), 1),
        facesOf_(points.size()) {
    dual_.mergedInto.resize(points.size(), -1);
    for (int f = 0; f < static_cast<int>(dual_.faces.size()); ++f)
      for (int v : dual_.faces[f]) facesOf_[v].push_back(f);
  }

  const Vec3& pos(int p) const { return points_.points[p].position; }
  bool alive(int f) const { return alive_[f] != 0; }
  const std::vector<int>& facesOf(int p) const { return facesOf_[p]; }

  static bool has(const std::array<int, 3>& t, int p) {
    return t[0] == p || t[1] == p || t[2] == p;
  }

  // Faces holding both a and b.
  int edgeFaces(int a, int b) const {
    int n = 0;
    for (int f : facesOf_[a]) n += has(dual_.faces[f], b) ? 1 : 0;
    return n;
  }

  bool onBorder(int p) const {
    std::set<std::pair<int, int>> once, twice;
    for (int f : facesOf_[p]) {
      const auto& t = dual_.faces[f];
      for (int k = 0; k < 3; ++k) {
        if (t[k] != p) continue;
        for (int q : {t[(k + 1) % 3], t[(k + 2) % 3]}) {
          if (!once.insert({std::min(p, q), std::max(p, q)}).second)
            twice.insert({std::min(p, q), std::max(p, q)});
        }
      }
    }
    return once.size() != twice.size();
  }

  std::set<int> neighbours(int p) const {
    std::set<int> n;
    for (int f : facesOf_[p])
      for (int v : dual_.faces[f])
        if (v != p) n.insert(v);
    return n;
  }

  // The link condition, borders and the tetrahedron (as collapseDegenerateFaces).
  bool topologyAllows(int gone, int keep) const {
    const int shared = edgeFaces(gone, keep);
    if (shared == 0 || shared > 2) return false;
    std::set<int> opposite;
    for (int f : facesOf_[gone])
      if (has(dual_.faces[f], keep))
        for (int v : dual_.faces[f])
          if (v != gone && v != keep) opposite.insert(v);
    std::set<int> nk = neighbours(keep), ng = neighbours(gone);
    nk.erase(gone);
    ng.erase(keep);
    std::vector<int> common;
    std::set_intersection(nk.begin(), nk.end(), ng.begin(), ng.end(), std::back_inserter(common));
    if (common != std::vector<int>(opposite.begin(), opposite.end())) return false;
    const bool borderKeep = onBorder(keep), borderGone = onBorder(gone);
    if (borderGone && !borderKeep) return false;                // the border would move inside
    if (borderKeep && borderGone && shared != 1) return false;  // two borders would join
    if (shared == 2 && nk.size() + ng.size() - common.size() <= 3 && !borderKeep) return false;
    return true;
  }

  // Every face that changes stays non-degenerate and turns by at most kMaxNormalTurn, and the
  // smallest angle around the two points grows (the needle's is the smallest before).
  bool geometryAllows(int gone, int keep) const {
    double before = kPi, after = kPi;
    for (int p : {gone, keep})
      for (int f : facesOf_[p]) {
        const auto& t = dual_.faces[f];
        before = std::min(before, minAngle(pos(t[0]), pos(t[1]), pos(t[2])));
      }
    for (int f : facesOf_[keep]) {
      const auto& t = dual_.faces[f];
      if (!has(t, gone)) after = std::min(after, minAngle(pos(t[0]), pos(t[1]), pos(t[2])));
    }
    for (int f : facesOf_[gone]) {
      const auto& t = dual_.faces[f];
      if (has(t, keep)) continue;
      std::array<int, 3> u = t;
      for (int& v : u)
        if (v == gone) v = keep;
      const Vec3 &a = pos(t[0]), &b = pos(t[1]), &c = pos(t[2]);
      const Vec3 &p = pos(u[0]), &q = pos(u[1]), &r = pos(u[2]);
      const Vec3 n0 = (b - a).cross(c - a), n1 = (q - p).cross(r - p);
      const double longest = std::max({(q - p).norm(), (r - q).norm(), (p - r).norm()});
      if (!(longest > 0.0) || n1.norm() / longest < minHeight_) return false;
      if (n0.dot(n1) < std::cos(kMaxNormalTurn) * n0.norm() * n1.norm()) return false;
      after = std::min(after, minAngle(p, q, r));
    }
    return after > before;
  }

  struct Undo {
    int gone = -1;
    std::vector<std::pair<int, std::array<int, 3>>> faces;  // changed faces, old corners
    std::vector<int> killed;
    std::vector<std::pair<int, std::vector<int>>> incidence;  // saved facesOf_ lists
  };

  Undo collapse(int gone, int keep) {
    Undo undo;
    undo.gone = gone;
    std::set<int> touched{gone, keep};
    for (int f : facesOf_[gone])
      if (has(dual_.faces[f], keep))
        for (int v : dual_.faces[f]) touched.insert(v);
    for (int p : touched) undo.incidence.push_back({p, facesOf_[p]});
    for (int f : facesOf_[gone]) {
      auto& t = dual_.faces[f];
      undo.faces.push_back({f, t});
      if (has(t, keep)) {
        alive_[f] = 0;
        undo.killed.push_back(f);
        for (int v : t) {
          auto& list = facesOf_[v];
          if (v != gone) list.erase(std::remove(list.begin(), list.end(), f), list.end());
        }
      } else {
        for (int& v : t)
          if (v == gone) v = keep;
        facesOf_[keep].push_back(f);
      }
    }
    facesOf_[gone].clear();
    dual_.mergedInto[gone] = keep;
    return undo;
  }

  void revert(const Undo& undo) {
    for (const auto& [f, t] : undo.faces) dual_.faces[f] = t;
    for (int f : undo.killed) alive_[f] = 1;
    for (const auto& [p, list] : undo.incidence) facesOf_[p] = list;
    dual_.mergedInto[undo.gone] = -1;
  }

  // Drops the collapsed faces from the dual.
  void compact() {
    std::vector<char> dead(alive_.size());
    for (std::size_t g = 0; g < alive_.size(); ++g) dead[g] = !alive_[g];
    dual_.dropFaces(dead);
    alive_.assign(dual_.faces.size(), 1);
  }

 private:
  const MeshPoints& points_;
  DualMesh& dual_;
  double minHeight_;
  std::vector<char> alive_;
  std::vector<std::vector<int>> facesOf_;
};

int importance(PointKind kind) {
  switch (kind) {
    case PointKind::kAnchor:
      return 2;
    case PointKind::kSecondary:
      return 1;
    case PointKind::kInterior:
      return 0;
  }
  return 0;
}

}  // namespace

EdgeRemovalReport removeNeedleEdges(const PatchMesh& mesh, const MeshPoints& points,
                                    double needleAngle, double maxLength,
                                    const std::vector<char>& frozen, DualMesh& dual) {
  EdgeRemovalReport report;
  if (!(needleAngle > 0.0)) return report;
  const double needle = needleAngle * kPi / 180.0;
  const double ratio = std::sin(needle);
  CollapsibleDual editor(points, dual, 10.0 * kDegenerateHeight * mesh.diagonal);
  auto isNeedleEdge = [&](int a, int b, const std::array<int, 3>& t) {
    const int c = t[0] != a && t[0] != b ? t[0] : (t[1] != a && t[1] != b ? t[1] : t[2]);
    const double e = (editor.pos(a) - editor.pos(b)).norm();
    const double others =
        std::min((editor.pos(a) - editor.pos(c)).norm(), (editor.pos(b) - editor.pos(c)).norm());
    return e <= maxLength && e < ratio * others;
  };
  auto selfImage = [&](int p) { return points.points[p].partner == p; };
  auto isFrozen = [&](int p) {
    const int image = points.points[p].partner;
    return (p < static_cast<int>(frozen.size()) && frozen[p]) ||
           (image >= 0 && image < static_cast<int>(frozen.size()) && frozen[image]);
  };
  // The end point that stays: a point on a plane, then the more important kind, then the lower
  // shared rank (so an edge and its mirror image choose alike).
  auto stays = [&](int a, int b) {
    if (selfImage(a) != selfImage(b)) return selfImage(a);
    const int ia = importance(points.points[a].kind), ib = importance(points.points[b].kind);
    if (ia != ib) return ia > ib;
    return std::make_pair(points.rank(a), a) < std::make_pair(points.rank(b), b);
  };
  auto tryCollapse = [&](int gone, int keep, CollapsibleDual::Undo& undo) {
    if (!editor.topologyAllows(gone, keep) || !editor.geometryAllows(gone, keep)) return false;
    undo = editor.collapse(gone, keep);
    return true;
  };

  for (int pass = 0; pass < kMaxPasses; ++pass) {
    // Phase 1: the needle edges, in shared-rank order.
    std::set<std::tuple<int, int, int, int>> candidates;
    for (int f = 0; f < static_cast<int>(dual.faces.size()); ++f) {
      if (!editor.alive(f)) continue;
      const auto& t = dual.faces[f];
      for (int k = 0; k < 3; ++k) {
        const int a = t[k], b = t[(k + 1) % 3];
        if (!isNeedleEdge(a, b, t)) continue;
        const int ra = points.rank(a), rb = points.rank(b);  // (minmax of temporaries dangles)
        candidates.insert({std::min(ra, rb), std::max(ra, rb), std::min(a, b), std::max(a, b)});
      }
    }
    int removedThisPass = 0;
    for (const auto& [ra, rb, a, b] : candidates) {
      // Phase 2: still an edge of a needle after the collapses before it?
      if (dual.mergedInto[a] >= 0 || dual.mergedInto[b] >= 0 || editor.edgeFaces(a, b) == 0)
        continue;
      if (isFrozen(a) || isFrozen(b)) continue;
      bool stillNeedle = false;
      for (int f : editor.facesOf(a))
        if (CollapsibleDual::has(dual.faces[f], b))
          stillNeedle = stillNeedle || isNeedleEdge(a, b, dual.faces[f]);
      if (!stillNeedle) continue;
      // Phase 3: which end stays (the other one if that fails), and the mirror image of the
      // collapse, made with it or not at all.
      const int preferred = stays(a, b) ? a : b;
      bool mirrored = false, done = false;
      for (int keep : {preferred, preferred == a ? b : a}) {
        const int gone = keep == a ? b : a;
        const int goneImage = points.points[gone].partner, keepImage = points.points[keep].partner;
        mirrored = goneImage >= 0 && goneImage != gone;
        if (selfImage(gone) && !selfImage(keep)) continue;
        // Paired (or on a plane): the other end must map by the same plane, or the image of the
        // collapse is another one.
        if (goneImage >= 0 && points.points[keep].plane != points.points[gone].plane) continue;
        if (mirrored &&
            (keepImage < 0 || goneImage == keep || dual.mergedInto[goneImage] >= 0 ||
             dual.mergedInto[keepImage] >= 0 || editor.edgeFaces(goneImage, keepImage) == 0))
          continue;
        CollapsibleDual::Undo first, second;
        if (!tryCollapse(gone, keep, first)) continue;
        if (mirrored && !tryCollapse(goneImage, keepImage, second)) {
          editor.revert(first);
          continue;
        }
        done = true;
        break;
      }
      if (!done) continue;
      removedThisPass += mirrored ? 2 : 1;
      report.mirroredPairs += mirrored ? 1 : 0;
    }
    report.removed += removedThisPass;
    if (removedThisPass == 0) break;
  }
  editor.compact();
  for (const auto& t : dual.faces)
    for (int k = 0; k < 3; ++k) report.left += isNeedleEdge(t[k], t[(k + 1) % 3], t) ? 1 : 0;
  return report;
}

}  // namespace symremesh
