// Intersecting triangles (face_intersections.h): candidate pairs from CGAL's box intersection,
// then CGAL PMP's do_faces_intersect rules on the shared vertex indices, tested in parallel.
#include "symremesh/remesh/face_intersections.h"

#include "symremesh/core/parallel.h"
#include "symremesh/core/surface_mesh.h"

#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>

#include <algorithm>

namespace symremesh {
namespace {

using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, int, CGAL::Box_intersection_d::ID_FROM_BOX_ADDRESS>;

// Below this many boxes a range is scanned, above it split (CGAL's default is 10, PMP's 2000;
// on a 2,600-triangle fit mesh 100 takes a third of PMP's time).
constexpr std::ptrdiff_t kBoxCutoff = 100;

Box boxOf(const std::vector<Vec3>& x, const std::array<int, 3>& t) {
  double lo[3], hi[3];
  for (int i = 0; i < 3; ++i) {
    lo[i] = std::min({x[t[0]][i], x[t[1]][i], x[t[2]][i]});
    hi[i] = std::max({x[t[0]][i], x[t[1]][i], x[t[2]][i]});
  }
  return Box(CGAL::Bbox_3(lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]), 0);
}

bool collinearTriangle(const std::vector<Vec3>& x, const std::array<int, 3>& t) {
  return CGAL::collinear(toPoint3(x[t[0]]), toPoint3(x[t[1]]), toPoint3(x[t[2]]));
}

// Whether points q, r lie strictly on one side of the plane of triangle t, by a margin far above
// the rounding of the double-precision test (then no exact predicate is needed to tell).
bool strictlyOnOneSide(const std::array<Vec3, 3>& t, const Vec3& q, const Vec3& r) {
  const Vec3 u = t[1] - t[0], w = t[2] - t[0];
  const Vec3 n = u.cross(w);
  const double scale = 1e-10 * u.norm() * w.norm();
  const double dq = n.dot(q - t[0]), dr = n.dot(r - t[0]);
  const double mq = scale * (q - t[0]).norm(), mr = scale * (r - t[0]).norm();
  return (dq > mq && dr > mr) || (dq < -mq && dr < -mr);
}

}  // namespace

bool trianglesIntersect(const std::array<Vec3, 3>& pf, const std::array<int, 3>& f,
                        const std::array<Vec3, 3>& pg, const std::array<int, 3>& g) {
  int shared = 0, fi = -1, gi = -1;  // the count and one shared corner (its index in f and in g)
  int fShared[3] = {0, 0, 0}, gShared[3] = {0, 0, 0};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (f[i] == g[j]) {
        ++shared;
        fShared[i] = gShared[j] = 1;
        if (fi < 0) fi = i, gi = j;
      }
  const auto p = [&](int i) { return toPoint3(pf[i]); };
  const auto q = [&](int j) { return toPoint3(pg[j]); };
  if (shared >= 3) return true;  // the same triangle twice
  if (shared == 2) {
    // A shared edge ab: they intersect when they fold onto each other.
    int c = -1, d = -1, a = -1, b = -1;
    for (int i = 0; i < 3; ++i) {
      if (!fShared[i]) c = i;
      if (!gShared[i]) d = i;
      if (fShared[i]) (a < 0 ? a : b) = i;
    }
    return CGAL::coplanar(p(a), p(b), p(c), q(d)) &&
           CGAL::coplanar_orientation(p(a), p(b), p(c), q(d)) == CGAL::POSITIVE;
  }
  if (shared == 1) {
    // The edges opposite the shared corner clear the other triangle's plane: no exact test needed.
    if (strictlyOnOneSide(pf, pg[(gi + 1) % 3], pg[(gi + 2) % 3]) &&
        strictlyOnOneSide(pg, pf[(fi + 1) % 3], pf[(fi + 2) % 3]))
      return false;
  } else if (strictlyOnOneSide(pf, pg[0], pg[1]) && strictlyOnOneSide(pf, pg[1], pg[2])) {
    return false;
  } else if (strictlyOnOneSide(pg, pf[0], pf[1]) && strictlyOnOneSide(pg, pf[1], pf[2])) {
    return false;
  }
  const Kernel::Triangle_3 tf(p(0), p(1), p(2)), tg(q(0), q(1), q(2));
  if (shared == 1) {
    // A shared corner: the edge opposite it in one triangle meets the other.
    const Kernel::Segment_3 sf(p((fi + 1) % 3), p((fi + 2) % 3));
    const Kernel::Segment_3 sg(q((gi + 1) % 3), q((gi + 2) % 3));
    return CGAL::do_intersect(tf, sg) || CGAL::do_intersect(tg, sf);
  }
  return CGAL::do_intersect(tf, tg);
}

namespace {

bool trianglesIntersect(const std::vector<Vec3>& x, const std::array<int, 3>& f, const std::array<int, 3>& g) {
  const std::array<Vec3, 3> pf{x[f[0]], x[f[1]], x[f[2]]}, pg{x[g[0]], x[g[1]], x[g[2]]};
  return symremesh::trianglesIntersect(pf, f, pg, g);
}

// The intersecting pairs among `candidates` (normalised f <= g, sorted, unique).
std::vector<std::pair<int, int>> testPairs(const std::vector<Vec3>& x, const std::vector<std::array<int, 3>>& triangles,
                                           std::vector<std::pair<int, int>> candidates) {
  for (auto& [a, b] : candidates)
    if (a > b) std::swap(a, b);
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  std::vector<char> hit(candidates.size(), 0);
  parallelFor(candidates.size(), [&](std::size_t i) {
    const auto [a, b] = candidates[i];
    hit[i] = a == b ? 1 : trianglesIntersect(x, triangles[a], triangles[b]);
  }, 512);
  std::vector<std::pair<int, int>> out;
  for (std::size_t i = 0; i < candidates.size(); ++i)
    if (hit[i]) out.push_back(candidates[i]);
  return out;
}

// Candidate pairs (boxes that meet) among the triangles, or between `subset` and all of them;
// collinear triangles are (f, f) and take no part otherwise.
std::vector<std::pair<int, int>> candidatePairs(const std::vector<Vec3>& x, const std::vector<std::array<int, 3>>& triangles,
                                                const std::vector<int>* subset) {
  const int n = static_cast<int>(triangles.size());
  std::vector<std::pair<int, int>> candidates;
  std::vector<Box> boxes;
  boxes.reserve(n);
  std::vector<int> boxTriangle;
  boxTriangle.reserve(n);
  std::vector<int> boxOfTriangle(n, -1);
  for (int f = 0; f < n; ++f) {
    if (collinearTriangle(x, triangles[f])) {
      if (!subset) candidates.emplace_back(f, f);
      continue;
    }
    boxOfTriangle[f] = static_cast<int>(boxes.size());
    boxes.push_back(boxOf(x, triangles[f]));
    boxTriangle.push_back(f);
  }
  std::vector<const Box*> all;
  all.reserve(boxes.size());
  for (const Box& b : boxes) all.push_back(&b);
  auto triangleOf = [&](const Box* b) { return boxTriangle[b - boxes.data()]; };
  auto report = [&](const Box* a, const Box* b) { candidates.emplace_back(triangleOf(a), triangleOf(b)); };
  if (!subset) {
    CGAL::box_self_intersection_d(all.begin(), all.end(), report, kBoxCutoff);
    return candidates;
  }
  std::vector<const Box*> some;
  for (int f : *subset) {
    if (boxOfTriangle[f] >= 0) some.push_back(&boxes[boxOfTriangle[f]]);
    else candidates.emplace_back(f, f);
  }
  if (some.empty()) return candidates;
  // Every pair with a box in `some`, once or (both in `some`) twice; a box with itself is dropped.
  CGAL::box_intersection_d(some.begin(), some.end(), all.begin(), all.end(),
                           [&](const Box* a, const Box* b) {
                             if (a != b) report(a, b);
                           },
                           kBoxCutoff);
  return candidates;
}

}  // namespace

std::vector<std::pair<int, int>> intersectingTriangles(const std::vector<Vec3>& positions,
                                                       const std::vector<std::array<int, 3>>& triangles) {
  return testPairs(positions, triangles, candidatePairs(positions, triangles, nullptr));
}

IncrementalIntersections::IncrementalIntersections(std::vector<std::array<int, 3>> triangles)
    : triangles_(std::move(triangles)) {}

const std::vector<std::pair<int, int>>& IncrementalIntersections::update(const std::vector<Vec3>& positions) {
  if (positions_.size() != positions.size()) {
    pairs_ = intersectingTriangles(positions, triangles_);
    positions_ = positions;
    return pairs_;
  }
  std::vector<char> moved(positions.size(), 0);
  for (std::size_t v = 0; v < positions.size(); ++v) moved[v] = positions[v] != positions_[v];
  std::vector<int> changed;
  std::vector<char> isChanged(triangles_.size(), 0);
  for (int f = 0; f < static_cast<int>(triangles_.size()); ++f) {
    const auto& t = triangles_[f];
    if (moved[t[0]] || moved[t[1]] || moved[t[2]]) changed.push_back(f), isChanged[f] = 1;
  }
  std::vector<std::pair<int, int>> kept;
  for (const auto& [a, b] : pairs_)
    if (!isChanged[a] && !isChanged[b]) kept.emplace_back(a, b);
  std::vector<std::pair<int, int>> fresh = testPairs(positions, triangles_, candidatePairs(positions, triangles_, &changed));
  kept.insert(kept.end(), fresh.begin(), fresh.end());
  std::sort(kept.begin(), kept.end());
  pairs_ = std::move(kept);
  positions_ = positions;
  return pairs_;
}

}  // namespace symremesh
