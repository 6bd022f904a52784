// The blend towards the mirror image (mirror_blend.h).
#include "symremesh/remesh/mirror_blend.h"

#include "symremesh/core/errors.h"
#include "symremesh/core/morton.h"
#include "symremesh/core/parallel.h"
#include "symremesh/core/triangle_tree.h"
#include "symremesh/remesh/face_intersections.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace symremesh {
namespace {

constexpr double kMinTurnCos = 0.5;  // a face may turn by at most 60 degrees
constexpr double kMinShape = 0.1;    // and keep a tenth of its shape (height / longest edge)
constexpr double kDegenerateArea =
    1e-12;                            // x diagonal^2: twice the area below which a face is flat
constexpr int kRegionRings = 2;       // a broken face's vertices and this many rings around
constexpr int kSmoothingRounds = 16;  // rounds that smooth the moves there (Jacobi steps of
constexpr int kSmoothingSteps = 3;    // a one-ring mean per round) ...
constexpr int kMaxHalvings = 6;       // ... then halvings of the moves there before they stay

Vec3 faceCross(const std::vector<Vec3>& x, const std::array<int, 3>& t) {
  return (x[t[1]] - x[t[0]]).cross(x[t[2]] - x[t[0]]);
}

// Twice the area over the longest edge squared: the height over the longest edge, 0 when flat.
double shape(const std::vector<Vec3>& x, const std::array<int, 3>& t, const Vec3& cross) {
  const double longest =
      std::max({(x[t[1]] - x[t[0]]).squaredNorm(), (x[t[2]] - x[t[1]]).squaredNorm(),
                (x[t[0]] - x[t[2]]).squaredNorm()});
  return longest > 0.0 ? cross.norm() / longest : 0.0;
}

std::vector<int> sortedUnique(std::vector<int> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

}  // namespace

void MirrorBlendOptions::validate() const {
  if (!(amount >= 0.0 && amount <= 1.0))
    throw UsageError("mirror blend: the amount must be in [0, 1]");
  if (!(cutoff > 0.0 && std::isfinite(cutoff)))
    throw UsageError("mirror blend: the cutoff must be > 0");
  if (!(exact >= 0.0 && exact < cutoff)) throw UsageError("mirror blend: exact must be in [0, cutoff)");
}

std::vector<Vec3> blendTowardsMirror(const IndexedMesh& mesh, const Plane& plane,
                                     const MirrorBlendOptions& options, MirrorBlendReport* report) {
  options.validate();
  const std::vector<Vec3>& x = mesh.positions;
  const auto& faces = mesh.triangles;
  MirrorBlendReport summary;
  summary.amount = options.amount;
  if (options.amount == 0.0 || x.empty() || faces.empty()) {
    if (report) *report = summary;
    return x;
  }
  const double diagonal = boundingBox(x).diagonal();
  const double cutoff = options.cutoff * diagonal;
  const double exact = options.exact * diagonal;
  const double flat = kDegenerateArea * diagonal * diagonal;

  // The moves: amount / 2 of the way to the reflection of the surface point nearest to the
  // vertex's reflection, faded in between `exact` and twice it and out between half the cutoff
  // and the cutoff.
  std::vector<Vec3> move(x.size(), Vec3::Zero());
  {
    const TriangleTree tree(mesh);
    std::vector<Vec3> images(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) images[i] = plane.reflectPoint(x[i]);
    // Along a Morton curve of the images, each query from its predecessor's answer.
    alongMortonOrder(images, 256, [&](std::size_t i, int hint) {
      const TriangleTree::Closest c = tree.closest(images[i], hint);
      const double d = std::sqrt(c.squaredDistance);
      double w = std::clamp(2.0 - 2.0 * d / cutoff, 0.0, 1.0);
      if (exact > 0.0) w *= std::clamp(d / exact - 1.0, 0.0, 1.0);
      if (w > 0.0) move[i] = 0.5 * options.amount * w * (plane.reflectPoint(c.point) - x[i]);
      return c.triangle;
    });
  }

  // Vetting. The nearest point of a reflection jumps where the surface folds or two sheets come
  // close, so neighbouring moves can disagree by more than an edge and fold faces between them.
  // Where a face breaks (degenerates, turns by more than 60 degrees, loses nine tenths of its
  // height over its longest edge, or intersects a face it did not), the moves of its vertices and
  // two rings around them are smoothed (one-ring means); where faces still break after
  // kSmoothingRounds, those moves are halved, then withheld.
  std::vector<std::vector<int>> ring(x.size());
  for (const auto& t : faces)
    for (int k = 0; k < 3; ++k)
      ring[t[k]].push_back(t[(k + 1) % 3]), ring[t[k]].push_back(t[(k + 2) % 3]);
  std::vector<Vec3> reference(faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f) reference[f] = faceCross(x, faces[f]);
  IncrementalIntersections intersections(faces);
  std::set<std::pair<int, int>> known, old;  // pairs tested against the input, and those it has
  std::vector<int> halvings(x.size(), 0);
  std::vector<char> limited(x.size(), 0);
  std::vector<double> scale(x.size(), 1.0);
  std::vector<Vec3> candidate(x.size());
  for (int round = 0;; ++round) {
    for (std::size_t i = 0; i < x.size(); ++i) candidate[i] = x[i] + scale[i] * move[i];
    std::vector<char> bad(faces.size(), 0);
    parallelFor(faces.size(), [&](std::size_t f) {
      const Vec3& then = reference[f];
      if (then.norm() <= flat) return;  // flat from the start: no direction to keep
      const Vec3 now = faceCross(candidate, faces[f]);
      if (now.norm() <= flat || !(now.dot(then) > kMinTurnCos * now.norm() * then.norm()) ||
          shape(candidate, faces[f], now) < kMinShape * shape(x, faces[f], then))
        bad[f] = 1;
    });
    // Intersections are rare and costly to test (a pass over all faces): only once no face
    // folds. Each intersecting pair of the candidate is tested once against the input.
    const bool folded = std::find(bad.begin(), bad.end(), 1) != bad.end();
    if (!folded) {
      const std::vector<std::pair<int, int>>& pairs = intersections.update(candidate);
      std::vector<std::pair<int, int>> unknown;
      for (const auto& p : pairs)
        if (known.insert(p).second) unknown.push_back(p);
      if (!unknown.empty()) {
        std::vector<int> involved;
        for (const auto& [f, g] : unknown) involved.push_back(f), involved.push_back(g);
        involved = sortedUnique(std::move(involved));
        std::vector<std::array<int, 3>> subset;
        for (int f : involved) subset.push_back(faces[f]);
        for (const auto& [a, b] : intersectingTriangles(x, subset))
          old.insert({involved[a], involved[b]});
      }
      for (const auto& p : pairs)
        if (!old.count(p)) bad[p.first] = bad[p.second] = 1;
    }
    std::vector<int> broken;
    for (std::size_t f = 0; f < faces.size(); ++f)
      if (bad[f]) broken.insert(broken.end(), faces[f].begin(), faces[f].end());
    broken = sortedUnique(std::move(broken));
    if (broken.empty()) break;
    // The broken faces' vertices and two rings around them: a move limited at one vertex alone
    // folds its neighbours' faces instead.
    std::vector<int> region = broken;
    for (int r = 0; r < kRegionRings; ++r) {
      const std::size_t n = region.size();
      for (std::size_t k = 0; k < n; ++k)
        region.insert(region.end(), ring[region[k]].begin(), ring[region[k]].end());
      region = sortedUnique(std::move(region));
    }
    for (int v : region) limited[v] = 1;
    if (round < kSmoothingRounds) {
      std::vector<Vec3> mean(region.size());
      for (int it = 0; it < kSmoothingSteps; ++it) {
        for (std::size_t k = 0; k < region.size(); ++k) {
          Vec3 sum = move[region[k]];
          for (int w : ring[region[k]]) sum += move[w];
          mean[k] = sum / (1.0 + static_cast<double>(ring[region[k]].size()));
        }
        for (std::size_t k = 0; k < region.size(); ++k) move[region[k]] = mean[k];
      }
      continue;
    }
    bool any = false;
    for (int v : region) {
      if (scale[v] == 0.0 || move[v].isZero(0.0)) continue;
      any = true;
      scale[v] = ++halvings[v] > kMaxHalvings ? 0.0 : 0.5 * scale[v];
    }
    if (!any) break;  // cannot happen: with no vertex moved the faces are the input's
  }

  double squares = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double m = (candidate[i] - x[i]).norm();
    if (m > 0.0) ++summary.movedVertices;
    if (limited[i]) ++summary.limitedVertices;
    squares += m * m;
    summary.maxMove = std::max(summary.maxMove, m / diagonal);
  }
  summary.rmsMove = std::sqrt(squares / static_cast<double>(x.size())) / diagonal;
  if (report) *report = summary;
  return candidate;
}

}  // namespace symremesh
