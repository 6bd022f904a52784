// Constrained, mirror-paired edge collapses (edge_collapse.h). One private class whose methods are
// the phases: quadrics, the plan of an operation (its mirror orbit, where its vertex goes, what it
// costs), the operation as a transaction (topology checks per collapse, geometry and intersection
// checks on the result, rolled back when any fails), and the priority loop.
#include "symremesh/remesh/edge_collapse.h"

#include "symremesh/core/errors.h"
#include "symremesh/remesh/box_tree.h"
#include "symremesh/remesh/face_intersections.h"
#include "symremesh/remesh/lindstrom_turk.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <limits>
#include <queue>

namespace symremesh {

void CollapseOptions::validate() const {
  if (targetFaces < 0) throw UsageError("collapse: targetFaces must be >= 0");
  if (!(maxNormalTurn > 0.0 && maxNormalTurn <= 180.0))
    throw UsageError("collapse: maxNormalTurn must be in (0, 180] degrees");
  if (!(minQuality >= 0.0 && minQuality < 1.0)) throw UsageError("collapse: minQuality must be in [0, 1)");
}

namespace {

constexpr int kMaxPlanes = 3;                 // mirror planes used together (a group of 8)
constexpr int kGroup = 1 << kMaxPlanes;
constexpr int kMaxPasses = 8;                 // heap rebuilds per phase without the budget met
constexpr int kRelaxations = 2;               // looser checks tried when the budget is not met
constexpr double kOnPlaneTolerance = 1e-12;   // x diagonal: a fixed vertex lies on a plane
const double kQualityScale = 4.0 * std::sqrt(3.0);

struct FaceShape {
  Vec3 normal = Vec3::Zero();  // unit, zero when degenerate
  double quality = 0.0;        // 4√3·area / Σ edge², 1 for an equilateral triangle
};

FaceShape shapeOf(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = (b - a).cross(c - a);
  const double twiceArea = n.norm();
  const double squares = (b - a).squaredNorm() + (c - b).squaredNorm() + (a - c).squaredNorm();
  FaceShape s;
  if (twiceArea > 0.0 && squares > 0.0) {
    s.normal = n / twiceArea;
    s.quality = kQualityScale * 0.5 * twiceArea / squares;
  }
  return s;
}

Box3 boxOf(const Vec3& a, const Vec3& b, const Vec3& c) {
  return {a.cwiseMin(b).cwiseMin(c), a.cwiseMax(b).cwiseMax(c)};
}

// The mirror images of an edge under the group the planes generate, merged into classes: the
// vertices that become one (an edge and its image share a vertex on the plane, or an edge is its
// own image), each class placed at the image of the representative's position.
struct Orbit {
  int size = 1;                    // group elements: 2^planes
  std::array<int, kGroup> a{}, b{};  // per element: the image of each end (current ids) or -1
  std::array<int, kGroup> cls{};   // per element: its class, -1 when neither end has an image
  int classes = 0;
  std::array<int, kGroup> classElement{};  // per class: the smallest element that maps onto it
  int fixedPlanes = 0;             // bit mask: the representative's vertex stays on these planes
};

struct Plan {
  bool ok = false;
  double cost = 0.0;
  Vec3 x = Vec3::Zero();
};

struct HeapEntry {
  double cost;
  int a, b;
  std::uint32_t va, vb;
  bool operator<(const HeapEntry& o) const {
    if (cost != o.cost) return cost > o.cost;  // smallest cost on top
    if (a != o.a) return a > o.a;
    return b > o.b;
  }
};

class Collapser {
 public:
  Collapser(const IndexedMesh& mesh, const CollapseConstraints& constraints, const CollapseOptions& options);
  CollapseResult run();

 private:
  // Set-up.
  void buildAdjacency();
  void buildComponents();
  void buildMirrors(const CollapseConstraints& constraints);
  void rebuildTree();
  // Local queries on the current mesh.
  int edgeFaces(int u, int w, int* faces) const;
  bool isLineEdge(int u, int w) const;
  bool isBorderVertex(int v) const;
  int rank(int v) const;
  // The vertex's neighbours (sorted), whether each edge to them is a line, and its rank without
  // the fixed flag; cached until the vertex's faces change.
  struct Link {
    std::vector<int> vertices;
    std::vector<char> line;
    char rank = 0;
  };
  const Link& link(int v) const;
  // The vertex's faces as the Lindstrom-Turk sums need them, and its neighbours; cached until
  // its faces or a neighbour's position change.
  struct Fan {
    Mat3 squares = Mat3::Zero();  // Σ n nᵀ over its faces, n the area normal
    Vec3 sum = Vec3::Zero();      // Σ n
    Vec3 linkSum = Vec3::Zero();  // Σ (x − v) over its neighbours x
    int linkCount = 0;
    Eigen::AlignedBox3d box;      // of it and its neighbours
  };
  const Fan& fan(int v) const;
  // Operations.
  Orbit orbit(int a, int b) const;
  Plan plan(int a, int b) const;
  void starOf(int a, int b, const std::vector<int>& on, EdgeStar& star) const;
  bool canCollapse(int u, int w);
  void collapse(int u, int w);
  bool apply(int a, int b, const Plan& plan);
  void rollback();
  void pushEdgesOf(int v, const std::vector<int>& skip);
  void rebuildHeap();
  CollapseResult output() const;
  // Journal of one operation.
  void saveFace(int f);
  void saveVertex(int v);

  CollapseOptions options_;
  std::vector<Vec3> pos_;
  std::vector<std::array<int, 3>> tri_;
  std::vector<char> faceAlive_;
  std::vector<std::vector<int>> vfaces_;
  std::vector<char> vertexAlive_;
  std::vector<int> origin_;  // per vertex: itself; kept for the output
  std::vector<std::uint32_t> version_;
  std::vector<int> component_;
  std::vector<int> componentVertices_;
  std::vector<char> componentClosed_;
  std::vector<int> label_;
  std::vector<int> labelFaces_;
  std::vector<char> fixed_;
  std::vector<Plane> planes_;
  std::vector<std::vector<int>> mirror_;
  bool keepStructure_ = true;
  // With a budget, a face may come to meet one that met the operation's region before: the
  // input's own intersections move along (held in place, they keep the faces there from
  // collapsing). Without one the structure's triangulation keeps them where they are.
  bool movingIntersections_ = false;
  int faces_ = 0;
  double diagonal_ = 1.0;
  double cosMaxTurn_ = 0.5;
  double minQuality_ = 0.05;
  BoxTree tree_;
  int treeFaces_ = 0;  // faces when the tree was built
  std::priority_queue<HeapEntry> heap_;
  CollapseReport report_;

  // The open operation's journal: first-touch copies of what it changes.
  std::uint32_t stamp_ = 0;
  std::vector<std::uint32_t> faceStamp_, vertexStamp_;
  struct SavedFace {
    int f;
    std::array<int, 3> tri;
    char alive;
  };
  struct SavedVertex {
    int v;
    std::vector<int> faces;
    Vec3 pos;
    char alive, fixed, border;
    std::array<int, kMaxPlanes> mirror;
  };
  std::vector<SavedFace> savedFaces_;
  std::vector<SavedVertex> savedVertices_;
  int savedFaceCount_ = 0;
  std::vector<std::pair<int, int>> savedComponentVertices_;
  std::vector<int> alias_;  // per vertex killed by the open operation: the vertex it went into
  std::vector<int> scratchC_;
  struct Work {  // apply()'s arrays, kept between operations
    std::vector<int> region, affected, alive, ring;
    std::vector<FaceShape> before;
    std::vector<std::array<Vec3, 3>> beforeCorners, now;
    std::vector<std::array<int, 3>> beforeTri;
    std::vector<Box3> boxes;
  } work_;
  mutable std::vector<std::pair<int, int>> linkScratch_;
  mutable EdgeStar star_;
  mutable std::vector<Link> link_;
  mutable std::vector<char> linkValid_;  // per vertex, valid until its faces change
  mutable std::vector<Fan> fan_;
  mutable std::vector<char> fanValid_;
  std::vector<char> border_;                     // per vertex: on a mesh border
};

Collapser::Collapser(const IndexedMesh& mesh, const CollapseConstraints& constraints,
                     const CollapseOptions& options)
    : options_(options), pos_(mesh.positions), tri_(mesh.triangles) {
  const int n = static_cast<int>(pos_.size());
  const int m = static_cast<int>(tri_.size());
  for (const auto& t : tri_)
    for (int v : t)
      if (v < 0 || v >= n) throw UsageError("collapse: a face refers to a vertex that does not exist");
  if (!constraints.faceLabel.empty() && static_cast<int>(constraints.faceLabel.size()) != m)
    throw UsageError("collapse: faceLabel needs one label per face");
  if (!constraints.fixedVertex.empty() && static_cast<int>(constraints.fixedVertex.size()) != n)
    throw UsageError("collapse: fixedVertex needs one flag per vertex");
  if (constraints.mirror.size() != constraints.planes.size())
    throw UsageError("collapse: one mirror map per plane");
  for (const auto& map : constraints.mirror)
    if (static_cast<int>(map.size()) != n) throw UsageError("collapse: a mirror map needs one entry per vertex");

  faceAlive_.assign(m, 1);
  faces_ = m;
  vertexAlive_.assign(n, 1);
  origin_.resize(n);
  std::iota(origin_.begin(), origin_.end(), 0);
  version_.assign(n, 0);
  faceStamp_.assign(m, 0);
  vertexStamp_.assign(n, 0);
  alias_.assign(n, -1);
  link_.assign(n, {});
  linkValid_.assign(n, 0);
  fan_.resize(n);
  fanValid_.assign(n, 0);
  label_ = constraints.faceLabel.empty() ? std::vector<int>(m, 0) : constraints.faceLabel;
  int labels = 0;
  for (int l : label_) labels = std::max(labels, l + 1);
  labelFaces_.assign(labels, 0);
  for (int l : label_) {
    if (l < 0) throw UsageError("collapse: face labels must be >= 0");
    ++labelFaces_[l];
  }
  fixed_ = constraints.fixedVertex.empty() ? std::vector<char>(n, 0) : constraints.fixedVertex;
  diagonal_ = std::max(boundingBox(pos_).diagonal(), 1e-300);
  keepStructure_ = options_.keepStructure;
  movingIntersections_ = options_.targetFaces > 0;
  cosMaxTurn_ = std::cos(options_.maxNormalTurn * M_PI / 180.0);
  minQuality_ = options_.minQuality;

  buildAdjacency();
  buildComponents();
  buildMirrors(constraints);

  if (options_.checkSelfIntersections) rebuildTree();
}

// The face boxes, fattened by a tenth of the mean edge length, built anew whenever the face
// count has halved (the faces have grown, and the tree's updates have worn its balance).
void Collapser::rebuildTree() {
  double edgeSum = 0.0;
  std::vector<std::pair<int, Box3>> boxes;
  boxes.reserve(faces_);
  for (int f = 0; f < static_cast<int>(tri_.size()); ++f) {
    if (!faceAlive_[f]) continue;
    const auto& t = tri_[f];
    for (int k = 0; k < 3; ++k) edgeSum += (pos_[t[k]] - pos_[t[(k + 1) % 3]]).norm();
    boxes.emplace_back(f, boxOf(pos_[t[0]], pos_[t[1]], pos_[t[2]]));
  }
  tree_ = BoxTree(boxes.empty() ? 0.0 : 0.1 * edgeSum / (3.0 * boxes.size()));
  tree_.build(boxes);
  treeFaces_ = faces_;
}

void Collapser::buildAdjacency() {
  vfaces_.assign(pos_.size(), {});
  for (int f = 0; f < static_cast<int>(tri_.size()); ++f)
    for (int v : tri_[f]) vfaces_[v].push_back(f);
}

void Collapser::buildComponents() {
  const int n = static_cast<int>(pos_.size());
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const auto& t : tri_) {
    parent[find(t[1])] = find(t[0]);
    parent[find(t[2])] = find(t[0]);
  }
  component_.assign(n, -1);
  std::vector<int> id(n, -1);
  int count = 0;
  for (int v = 0; v < n; ++v) {
    if (vfaces_[v].empty()) {
      vertexAlive_[v] = 0;  // unreferenced: not part of the surface
      continue;
    }
    const int r = find(v);
    if (id[r] < 0) id[r] = count++;
    component_[v] = id[r];
  }
  componentVertices_.assign(count, 0);
  componentClosed_.assign(count, 1);
  border_.assign(n, 0);
  for (int v = 0; v < n; ++v)
    if (component_[v] >= 0) {
      ++componentVertices_[component_[v]];
      border_[v] = isBorderVertex(v);
      if (border_[v]) componentClosed_[component_[v]] = 0;
    }
}

void Collapser::buildMirrors(const CollapseConstraints& constraints) {
  const int n = static_cast<int>(pos_.size());
  for (std::size_t k = 0; k < constraints.planes.size() && planes_.size() < kMaxPlanes; ++k) {
    // Only planes perpendicular to those already taken generate a finite group of reflections.
    bool perpendicular = true;
    for (const Plane& p : planes_)
      if (std::abs(p.normal().dot(constraints.planes[k].normal())) > 1e-12) perpendicular = false;
    if (!perpendicular) continue;
    std::vector<int> map = constraints.mirror[k];
    for (int v = 0; v < n; ++v) {
      const int w = map[v];
      if (w < -1 || w >= n) throw UsageError("collapse: a mirror map refers to a vertex that does not exist");
      if (w >= 0 && (map[w] != v || !vertexAlive_[w] || !vertexAlive_[v])) map[v] = -1;
    }
    for (int v = 0; v < n; ++v)
      if (map[v] >= 0 && map[map[v]] != v) map[v] = -1;
    planes_.push_back(constraints.planes[k]);
    mirror_.push_back(std::move(map));
  }
  // The maps of different planes must commute where both are defined.
  for (std::size_t i = 0; i < mirror_.size(); ++i)
    for (std::size_t j = i + 1; j < mirror_.size(); ++j)
      for (int v = 0; v < n; ++v) {
        const int vi = mirror_[i][v], vj = mirror_[j][v];
        if (vi < 0 || vj < 0) continue;
        if (mirror_[j][vi] != mirror_[i][vj]) mirror_[j][v] = -1;
      }
  for (auto& map : mirror_)
    for (int v = 0; v < n; ++v)
      if (map[v] >= 0 && map[map[v]] != v) map[v] = -1;
}

// The faces (at most two in a 2-manifold) holding both u and w; returns their count.
int Collapser::edgeFaces(int u, int w, int* faces) const {
  int count = 0;
  for (int f : vfaces_[u]) {
    const auto& t = tri_[f];
    if (t[0] == w || t[1] == w || t[2] == w) {
      if (count < 2) faces[count] = f;
      ++count;
    }
  }
  return count;
}

bool Collapser::isLineEdge(int u, int w) const {
  const Link& l = link(u);
  const auto it = std::lower_bound(l.vertices.begin(), l.vertices.end(), w);
  return it != l.vertices.end() && *it == w && l.line[it - l.vertices.begin()];
}

bool Collapser::isBorderVertex(int v) const {
  int faces[2];
  for (int f : vfaces_[v])
    for (int x : tri_[f])
      if (x != v && edgeFaces(v, x, faces) == 1) return true;
  return false;
}

// 0: inside a patch; 1: on one line (a patch border or a mesh border); 2: a corner.
int Collapser::rank(int v) const {
  if (keepStructure_ && fixed_[v]) return 2;
  return link(v).rank;
}

const Collapser::Link& Collapser::link(int v) const {
  Link& l = link_[v];
  if (linkValid_[v]) return l;
  // Every face at v names two neighbours; the faces an edge (v, x) has are those naming x.
  linkScratch_.clear();
  for (int f : vfaces_[v])
    for (int x : tri_[f])
      if (x != v) linkScratch_.emplace_back(x, f);
  std::sort(linkScratch_.begin(), linkScratch_.end());
  l.vertices.clear();
  l.line.clear();
  int lines = 0;
  for (std::size_t i = 0; i < linkScratch_.size();) {
    std::size_t j = i;
    while (j < linkScratch_.size() && linkScratch_[j].first == linkScratch_[i].first) ++j;
    const int x = linkScratch_[i].first;
    // A border edge is a line; with the structure kept so is an edge between two patches.
    bool line = j - i == 1;
    if (j - i == 2) line = keepStructure_ && label_[linkScratch_[i].second] != label_[linkScratch_[i + 1].second];
    l.vertices.push_back(x);
    l.line.push_back(line ? 1 : 0);
    lines += line ? 1 : 0;
    i = j;
  }
  l.rank = static_cast<char>(lines == 0 ? 0 : lines == 2 ? 1 : 2);
  linkValid_[v] = 1;
  return l;
}

const Collapser::Fan& Collapser::fan(int v) const {
  Fan& fan = fan_[v];
  if (fanValid_[v]) return fan;
  fan.squares.setZero();
  fan.sum.setZero();
  for (int f : vfaces_[v]) {
    const auto& t = tri_[f];
    const Vec3 n = (pos_[t[1]] - pos_[t[0]]).cross(pos_[t[2]] - pos_[t[0]]);
    fan.squares += n * n.transpose();
    fan.sum += n;
  }
  fan.linkSum.setZero();
  fan.box = Eigen::AlignedBox3d(pos_[v]);
  const std::vector<int>& around = link(v).vertices;
  for (int x : around) {
    fan.linkSum += pos_[x] - pos_[v];
    fan.box.extend(pos_[x]);
  }
  fan.linkCount = static_cast<int>(around.size());
  fanValid_[v] = 1;
  return fan;
}

Orbit Collapser::orbit(int a, int b) const {
  Orbit o;
  const int planes = static_cast<int>(planes_.size());
  o.size = 1 << planes;
  auto image = [&](int g, int v) {
    for (int i = 0; i < planes && v >= 0; ++i)
      if (g & (1 << i)) v = mirror_[i][v];
    return v;
  };
  for (int g = 0; g < o.size; ++g) o.a[g] = image(g, a), o.b[g] = image(g, b);
  // Classes: the images that share a vertex are one.
  std::array<int, kGroup> parent{};
  for (int g = 0; g < o.size; ++g) parent[g] = g;
  auto find = [&](int g) {
    while (parent[g] != g) g = parent[g];
    return g;
  };
  for (int g = 0; g < o.size; ++g)
    for (int h = 0; h < g; ++h) {
      const bool meet = (o.a[g] >= 0 && (o.a[g] == o.a[h] || o.a[g] == o.b[h])) ||
                        (o.b[g] >= 0 && (o.b[g] == o.a[h] || o.b[g] == o.b[h]));
      if (meet) parent[find(g)] = find(h);
    }
  std::array<int, kGroup> classOfRoot{};
  classOfRoot.fill(-1);
  for (int g = 0; g < o.size; ++g) {
    if (o.a[g] < 0 && o.b[g] < 0) {
      o.cls[g] = -1;
      continue;
    }
    const int r = find(g);
    if (classOfRoot[r] < 0) {
      classOfRoot[r] = o.classes;
      o.classElement[o.classes] = g;
      ++o.classes;
    }
    o.cls[g] = classOfRoot[r];
  }
  // Two elements g, h on one class put it at g(x) and h(x): x must be fixed by g∘h, i.e. lie on
  // the planes of g xor h.
  for (int g = 0; g < o.size; ++g)
    for (int h = 0; h < g; ++h)
      if (o.cls[g] >= 0 && o.cls[g] == o.cls[h]) o.fixedPlanes |= g ^ h;
  return o;
}

Plan Collapser::plan(int a, int b) const {
  Plan p;
  const int ra = rank(a), rb = rank(b);
  if (ra == 2 && rb == 2) return p;
  if (ra >= 1 && rb >= 1 && !isLineEdge(a, b)) return p;
  const Orbit o = orbit(a, b);
  // The affine subspace the vertex must stay in: the planes of fixedPlanes (perpendicular).
  std::vector<int> on;
  for (int i = 0; i < static_cast<int>(planes_.size()); ++i)
    if (o.fixedPlanes & (1 << i)) on.push_back(i);
  auto project = [&](Vec3 x) {
    for (int i : on) x -= planes_[i].signedDistance(x) * planes_[i].normal();
    return x;
  };
  starOf(a, b, on, star_);
  const Vec3 mid = project(0.5 * (pos_[a] + pos_[b]));
  if (ra == 2 || rb == 2) {
    p.x = ra == 2 ? pos_[a] : pos_[b];
    for (int i : on)
      if (std::abs(planes_[i].signedDistance(p.x)) > kOnPlaneTolerance * diagonal_) return p;
  } else {
    const LindstromTurkPlacement lt = lindstromTurkPlacement(star_);
    p.x = lt.ok ? project(lt.position) : mid;
    // Far from the edge means the star is nearly flat: stay near it. Outside the box of the
    // edge's neighbourhood, repeated placements on a thin flap (an ear) walk outwards into a spike.
    const Eigen::AlignedBox3d box = fan(a).box.merged(fan(b).box);
    if ((p.x - mid).norm() > 2.0 * std::sqrt(star_.squaredLength) || !box.contains(p.x)) p.x = mid;
  }
  p.cost = lindstromTurkCost(star_, p.x);
  p.ok = true;
  return p;
}

// The faces around edge (a, b), the two it removes too (their swept volume is part of the
// error, as in Lindstrom and Turk), the lines from its ends, its link: the ends' fans, less the
// faces both hold.
void Collapser::starOf(int a, int b, const std::vector<int>& on, EdgeStar& star) const {
  const Vec3 o = 0.5 * (pos_[a] + pos_[b]);
  star.clear(o);
  const Fan& fa = fan(a);
  const Fan& fb = fan(b);
  star.addFan(fa.squares, fa.sum, pos_[a]);
  star.addFan(fb.squares, fb.sum, pos_[b]);
  for (int f : vfaces_[a]) {
    const auto& t = tri_[f];
    if (t[0] == b || t[1] == b || t[2] == b) star.addTriangle({pos_[t[0]], pos_[t[1]], pos_[t[2]]}, -1.0);
  }
  // The link: each end's neighbours but the other end.
  star.linkSum = fa.linkSum + fa.linkCount * (pos_[a] - o) - (pos_[b] - o) + fb.linkSum +
                 fb.linkCount * (pos_[b] - o) - (pos_[a] - o);
  star.linkCount = fa.linkCount + fb.linkCount - 2;
  for (int end : {a, b}) {
    const Link& l = link(end);
    if (l.rank == 0) continue;  // no line at it
    for (std::size_t i = 0; i < l.vertices.size(); ++i) {
      const int x = l.vertices[i];
      if (x != a && x != b && l.line[i]) star.lines.push_back({pos_[end], pos_[x]});
    }
  }
  for (int i : on) star.planes.push_back(planes_[i]);
  star.squaredLength = (pos_[a] - pos_[b]).squaredNorm();
}

void Collapser::saveFace(int f) {
  if (faceStamp_[f] == stamp_) return;
  faceStamp_[f] = stamp_;
  savedFaces_.push_back({f, tri_[f], faceAlive_[f]});
}

void Collapser::saveVertex(int v) {
  linkValid_[v] = 0;  // its faces are about to change (and back, on a rollback)
  fanValid_[v] = 0;
  if (vertexStamp_[v] == stamp_) return;
  vertexStamp_[v] = stamp_;
  SavedVertex s{v, vfaces_[v], pos_[v], vertexAlive_[v], fixed_[v], border_[v], {}};
  s.mirror.fill(-1);
  for (std::size_t i = 0; i < mirror_.size(); ++i) s.mirror[i] = mirror_[i][v];
  savedVertices_.push_back(std::move(s));
}

void Collapser::rollback() {
  for (auto it = savedFaces_.rbegin(); it != savedFaces_.rend(); ++it) {
    if (it->alive && !faceAlive_[it->f]) ++labelFaces_[label_[it->f]];
    tri_[it->f] = it->tri;
    faceAlive_[it->f] = it->alive;
  }
  for (auto it = savedVertices_.rbegin(); it != savedVertices_.rend(); ++it) {
    vfaces_[it->v] = std::move(it->faces);
    pos_[it->v] = it->pos;
    vertexAlive_[it->v] = it->alive;
    fixed_[it->v] = it->fixed;
    border_[it->v] = it->border;
    for (std::size_t i = 0; i < mirror_.size(); ++i) mirror_[i][it->v] = it->mirror[i];
    alias_[it->v] = -1;
    linkValid_[it->v] = 0;
    fanValid_[it->v] = 0;
  }
  for (auto it = savedComponentVertices_.rbegin(); it != savedComponentVertices_.rend(); ++it)
    componentVertices_[it->first] = it->second;
  faces_ = savedFaceCount_;
}

// The topology of collapsing edge (u, w): the link condition, borders, components, patches.
bool Collapser::canCollapse(int u, int w) {
  int shared[2];
  const int count = edgeFaces(u, w, shared);
  if (count < 1 || count > 2) return false;
  const std::vector<int>& nu = link(u).vertices;
  const std::vector<int>& nw = link(w).vertices;
  scratchC_.clear();
  std::set_intersection(nu.begin(), nu.end(), nw.begin(), nw.end(), std::back_inserter(scratchC_));
  std::array<int, 2> opposite{-1, -1};
  for (int k = 0; k < count; ++k)
    for (int x : tri_[shared[k]])
      if (x != u && x != w) opposite[k] = x;
  if (static_cast<int>(scratchC_.size()) != count) return false;
  for (int k = 0; k < count; ++k)
    if (!std::binary_search(scratchC_.begin(), scratchC_.end(), opposite[k])) return false;
  // Two border vertices joined across the surface would pinch it.
  if (count == 2 && border_[u] && border_[w]) return false;
  // No component shrinks below a tetrahedron (closed) or a triangle (open).
  const int c = component_[u];
  if (componentVertices_[c] <= (componentClosed_[c] ? 4 : 3)) return false;
  // While the structure is kept, no patch loses its last face.
  if (keepStructure_) {
    for (int k = 0; k < count; ++k) {
      int same = 0;
      for (int j = 0; j < count; ++j) same += label_[shared[j]] == label_[shared[k]] ? 1 : 0;
      if (labelFaces_[label_[shared[k]]] <= same) return false;
    }
  }
  return true;
}

// Collapses u into w (u goes), journaled.
void Collapser::collapse(int u, int w) {
  saveVertex(u);
  saveVertex(w);
  const std::vector<int> around = vfaces_[u];
  for (int f : around) {
    saveFace(f);
    auto& t = tri_[f];
    const bool shared = t[0] == w || t[1] == w || t[2] == w;
    if (shared) {
      faceAlive_[f] = 0;
      --faces_;
      --labelFaces_[label_[f]];
      for (int x : t) {
        if (x == u) continue;
        saveVertex(x);
        auto& list = vfaces_[x];
        list.erase(std::remove(list.begin(), list.end(), f), list.end());
      }
    } else {
      for (int& x : t) {
        if (x == u) x = w;
        else if (x != w) saveVertex(x);  // its neighbour u becomes w
      }
      vfaces_[w].push_back(f);
    }
  }
  vfaces_[u].clear();
  vertexAlive_[u] = 0;
  fixed_[w] = fixed_[w] || fixed_[u];
  border_[w] = border_[w] || border_[u];
  alias_[u] = w;
  const int c = component_[u];
  savedComponentVertices_.emplace_back(c, componentVertices_[c]);
  --componentVertices_[c];
}

bool Collapser::apply(int a, int b, const Plan& plan) {
  const Orbit o = orbit(a, b);
  ++stamp_;
  savedFaces_.clear();
  savedVertices_.clear();
  savedComponentVertices_.clear();
  savedFaceCount_ = faces_;

  // The region: every vertex of the orbit, and its faces with their shapes before the operation.
  std::vector<int>& region = work_.region;
  region.clear();
  for (int g = 0; g < o.size; ++g) {
    if (o.a[g] >= 0) region.push_back(o.a[g]);
    if (o.b[g] >= 0) region.push_back(o.b[g]);
  }
  std::sort(region.begin(), region.end());
  region.erase(std::unique(region.begin(), region.end()), region.end());
  std::vector<int>& affected = work_.affected;
  affected.clear();
  for (int v : region) affected.insert(affected.end(), vfaces_[v].begin(), vfaces_[v].end());
  std::sort(affected.begin(), affected.end());
  affected.erase(std::unique(affected.begin(), affected.end()), affected.end());
  std::vector<FaceShape>& before = work_.before;
  std::vector<std::array<Vec3, 3>>& beforeCorners = work_.beforeCorners;
  std::vector<std::array<int, 3>>& beforeTri = work_.beforeTri;
  before.resize(affected.size());
  beforeCorners.resize(affected.size());
  beforeTri.resize(affected.size());
  for (std::size_t i = 0; i < affected.size(); ++i) {
    const auto& t = tri_[affected[i]];
    beforeTri[i] = t;
    beforeCorners[i] = {pos_[t[0]], pos_[t[1]], pos_[t[2]]};
    before[i] = shapeOf(pos_[t[0]], pos_[t[1]], pos_[t[2]]);
  }

  // Where each class goes: the representative's position mapped by the class's first element.
  auto reflect = [&](int g, Vec3 x) {
    for (int i = 0; i < static_cast<int>(planes_.size()); ++i)
      if (g & (1 << i)) x = planes_[i].reflectPoint(x);
    return x;
  };
  std::array<Vec3, kGroup> target;
  for (int c = 0; c < o.classes; ++c) target[c] = reflect(o.classElement[c], plan.x);
  const double still = kOnPlaneTolerance * diagonal_;

  auto current = [&](int v) {
    while (v >= 0 && alias_[v] >= 0) v = alias_[v];
    return v;
  };
  auto refuse = [&](int& counter) {
    ++counter;
    rollback();
    return false;
  };

  // The collapses, one per element whose image is an edge; the rules of the structure per edge.
  int done = 0;
  for (int g = 0; g < o.size; ++g) {
    if (o.a[g] < 0 || o.b[g] < 0) continue;
    const int u0 = current(o.a[g]), w0 = current(o.b[g]);
    if (u0 == w0) continue;
    const int ru = rank(u0), rw = rank(w0);
    if (ru == 2 && rw == 2) return refuse(report_.refusedTopology);
    if (ru >= 1 && rw >= 1 && !isLineEdge(u0, w0)) return refuse(report_.refusedTopology);
    const Vec3& x = target[o.cls[g]];
    if ((ru == 2 && (pos_[u0] - x).norm() > still) || (rw == 2 && (pos_[w0] - x).norm() > still))
      return refuse(report_.refusedTopology);
    if (!canCollapse(u0, w0)) return refuse(report_.refusedTopology);
    // The end of higher rank stays (its lines and flags are the merged vertex's).
    if (ru > rw) collapse(w0, u0);
    else collapse(u0, w0);
    ++done;
  }
  // Positions; a class of one vertex (an image without its partner) moves, if it may.
  std::array<int, kGroup> survivor;
  survivor.fill(-1);
  for (int g = 0; g < o.size; ++g) {
    if (o.cls[g] < 0) continue;
    const int v = current(o.a[g] >= 0 ? o.a[g] : o.b[g]);
    const int c = o.cls[g];
    if (survivor[c] < 0) {
      survivor[c] = v;
      if (rank(v) == 2 && (pos_[v] - target[c]).norm() > still) return refuse(report_.refusedTopology);
      saveVertex(v);
      pos_[v] = target[c];
    }
  }

  // Geometry: no degenerate face, no face turned over.
  std::vector<int>& alive = work_.alive;
  alive.clear();
  for (std::size_t i = 0; i < affected.size(); ++i) {
    const int f = affected[i];
    if (!faceAlive_[f]) continue;
    alive.push_back(static_cast<int>(i));
    const auto& t = tri_[f];
    const FaceShape now = shapeOf(pos_[t[0]], pos_[t[1]], pos_[t[2]]);
    if (now.quality <= 0.0) return refuse(report_.refusedGeometry);
    if (now.quality < minQuality_ && now.quality < before[i].quality)
      return refuse(report_.refusedGeometry);
    if (before[i].quality > 0.0 && now.normal.dot(before[i].normal) < cosMaxTurn_)
      return refuse(report_.refusedGeometry);
  }
  // Self-intersections: the moved faces against the others and against each other; a pair that
  // met before the operation may still meet (the input's own intersections).
  if (options_.checkSelfIntersections) {
    auto corners = [&](int f) {
      const auto& t = tri_[f];
      return std::array<Vec3, 3>{pos_[t[0]], pos_[t[1]], pos_[t[2]]};
    };
    auto indexOf = [&](int f) {
      const auto it = std::lower_bound(affected.begin(), affected.end(), f);
      return it != affected.end() && *it == f ? static_cast<int>(it - affected.begin()) : -1;
    };
    std::vector<std::array<Vec3, 3>>& now = work_.now;
    std::vector<Box3>& boxes = work_.boxes;
    now.resize(alive.size());
    boxes.resize(alive.size());
    Box3 all{Vec3::Constant(std::numeric_limits<double>::infinity()),
             Vec3::Constant(-std::numeric_limits<double>::infinity())};
    for (std::size_t k = 0; k < alive.size(); ++k) {
      now[k] = corners(affected[alive[k]]);
      boxes[k] = boxOf(now[k][0], now[k][1], now[k][2]);
      all = Box3::merged(all, boxes[k]);
    }
    bool bad = false;
    // The others: one query for the box of all moved faces.
    tree_.query(all, [&](int g) {
      if (bad || !faceAlive_[g] || indexOf(g) >= 0) return;  // the tree holds moved faces' old boxes
      const std::array<Vec3, 3> pg = corners(g);
      const Box3 box = boxOf(pg[0], pg[1], pg[2]);
      if (!box.overlaps(all)) return;
      // Whether g met a face of the region before (an intersection that may move along it).
      auto metBefore = [&] {
        for (std::size_t i = 0; i < affected.size(); ++i)
          if (trianglesIntersect(beforeCorners[i], beforeTri[i], pg, tri_[g])) return true;
        return false;
      };
      for (std::size_t k = 0; k < alive.size() && !bad; ++k) {
        const int i = alive[k];
        if (box.overlaps(boxes[k]) && trianglesIntersect(now[k], tri_[affected[i]], pg, tri_[g]) &&
            !trianglesIntersect(beforeCorners[i], beforeTri[i], pg, tri_[g]) &&
            !(movingIntersections_ && metBefore()))
          bad = true;
      }
    });
    // The moved faces pairwise.
    for (std::size_t k = 0; k < alive.size() && !bad; ++k)
      for (std::size_t l = k + 1; l < alive.size() && !bad; ++l) {
        const int i = alive[k], j = alive[l];
        if (boxes[k].overlaps(boxes[l]) &&
            trianglesIntersect(now[k], tri_[affected[i]], now[l], tri_[affected[j]]) &&
            !trianglesIntersect(beforeCorners[i], beforeTri[i], beforeCorners[j], beforeTri[j]))
          bad = true;
      }
    if (bad) return refuse(report_.refusedIntersection);
  }

  // Commit: mirror maps of the survivors, boxes, versions.
  for (int c = 0; c < o.classes; ++c) {
    const int s = survivor[c];
    for (int i = 0; i < static_cast<int>(planes_.size()); ++i) {
      const int image = o.cls[o.classElement[c] ^ (1 << i)];
      mirror_[i][s] = image >= 0 ? survivor[image] : -1;
    }
  }
  for (int v : region) alias_[v] = -1;
  for (std::size_t i = 0; i < affected.size(); ++i) {
    const int f = affected[i];
    if (!options_.checkSelfIntersections) break;
    if (!faceAlive_[f]) {
      tree_.remove(f);
    } else {
      const auto& t = tri_[f];
      tree_.update(f, boxOf(pos_[t[0]], pos_[t[1]], pos_[t[2]]));
    }
  }
  report_.collapses += done;
  if (o.classes > 1) ++report_.mirroredOperations;
  // Every edge whose star changed gets its new cost: those at the survivors and at their
  // neighbours (a memoryless cost that fell would otherwise wait behind its old one).
  std::vector<int>& ring = work_.ring;
  ring.clear();
  for (int c = 0; c < o.classes; ++c) {
    ring.push_back(survivor[c]);
    const std::vector<int>& around = link(survivor[c]).vertices;
    ring.insert(ring.end(), around.begin(), around.end());
  }
  std::sort(ring.begin(), ring.end());
  ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
  for (int v : ring) {
    ++version_[v];
    fanValid_[v] = 0;  // its faces moved
  }
  for (int v : ring) pushEdgesOf(v, ring);
  return true;
}

// Pushes the edges at v, except those to a vertex of `skip` (sorted) below v: pushed from there.
void Collapser::pushEdgesOf(int v, const std::vector<int>& skip) {
  for (int x : link(v).vertices) {
    if (x < v && std::binary_search(skip.begin(), skip.end(), x)) continue;
    const Plan p = plan(v, x);
    if (p.ok) heap_.push({p.cost, v, x, version_[v], version_[x]});
  }
}

void Collapser::rebuildHeap() {
  heap_ = {};
  for (int v = 0; v < static_cast<int>(pos_.size()); ++v) {
    if (!vertexAlive_[v]) continue;
    for (int x : link(v).vertices) {
      if (x < v) continue;
      const Plan p = plan(v, x);
      if (p.ok) heap_.push({p.cost, v, x, version_[v], version_[x]});
    }
  }
}

CollapseResult Collapser::run() {
  report_.inputFaces = faces_;
  const int target = options_.targetFaces;
  auto done = [&] { return target > 0 && faces_ <= target; };
  int passes = 0;
  int applied = 0;
  int relaxations = 0;
  rebuildHeap();
  while (!done()) {
    if (heap_.empty()) {
      if (applied > 0 && passes < kMaxPasses) {
        ++passes;
        applied = 0;
        rebuildHeap();
        continue;
      }
      if (keepStructure_ && target > 0) {
        report_.structureFaces = faces_;
        keepStructure_ = false;
        std::fill(linkValid_.begin(), linkValid_.end(), 0);
        passes = 0;
        applied = 0;
        rebuildHeap();
        continue;
      }
      if (keepStructure_) report_.structureFaces = faces_;
      // Still above the budget: the same checks, looser (a face may turn up to 90 and then 120
      // degrees, keep a fifth and then a 25th of the quality), before giving up.
      if (target > 0 && relaxations < kRelaxations) {
        ++relaxations;
        cosMaxTurn_ = std::cos((options_.maxNormalTurn + 30.0 * relaxations) * M_PI / 180.0);
        minQuality_ = options_.minQuality * std::pow(0.2, relaxations);
        passes = 0;
        applied = 0;
        rebuildHeap();
        continue;
      }
      break;
    }
    const HeapEntry e = heap_.top();
    heap_.pop();
    if (!vertexAlive_[e.a] || !vertexAlive_[e.b] || version_[e.a] != e.va || version_[e.b] != e.vb) continue;
    const Plan p = plan(e.a, e.b);
    if (!p.ok) continue;
    if (p.cost > e.cost * (1.0 + 1e-9) + 1e-300) {
      heap_.push({p.cost, e.a, e.b, e.va, e.vb});
      continue;
    }
    if (apply(e.a, e.b, p)) {
      ++applied;
      if (options_.checkSelfIntersections && 2 * faces_ <= treeFaces_) rebuildTree();
    }
  }
  report_.reachedTarget = done();
  if (target > 0 && !report_.reachedTarget)
    report_.note = "the budget of " + std::to_string(target) + " faces is below what the input's topology and "
                   "geometry allow here: " + std::to_string(faces_) + " faces";
  return output();
}

CollapseResult Collapser::output() const {
  CollapseResult r;
  std::vector<int> index(pos_.size(), -1);
  for (int f = 0; f < static_cast<int>(tri_.size()); ++f) {
    if (!faceAlive_[f]) continue;
    std::array<int, 3> t{};
    for (int k = 0; k < 3; ++k) {
      const int v = tri_[f][k];
      if (index[v] < 0) {
        index[v] = static_cast<int>(r.mesh.positions.size());
        r.mesh.positions.push_back(pos_[v]);
        r.vertexOrigin.push_back(origin_[v]);
      }
      t[k] = index[v];
    }
    r.mesh.triangles.push_back(t);
    r.faceOrigin.push_back(f);
  }
  r.report = report_;
  r.report.outputFaces = faces_;
  return r;
}

}  // namespace

CollapseResult collapseEdges(const IndexedMesh& mesh, const CollapseConstraints& constraints,
                             const CollapseOptions& options) {
  options.validate();
  Collapser collapser(mesh, constraints, options);
  return collapser.run();
}

}  // namespace symremesh
