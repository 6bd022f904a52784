// Dynamic bounding-box tree (box_tree.h): Catto's insertion by the surface-area heuristic and
// AVL-style rotations on the way up.
#include "symremesh/remesh/box_tree.h"

#include <algorithm>
#include <cassert>

namespace symremesh {

int BoxTree::allocate() {
  if (free_ < 0) {
    nodes_.emplace_back();
    return static_cast<int>(nodes_.size()) - 1;
  }
  const int n = free_;
  free_ = nodes_[n].parent;
  nodes_[n] = Node{};
  return n;
}

void BoxTree::release(int n) {
  nodes_[n].height = -1;
  nodes_[n].parent = free_;
  free_ = n;
}

void BoxTree::insert(int id, const Box3& box) {
  if (id >= static_cast<int>(leafOf_.size())) leafOf_.resize(id + 1, -1);
  assert(leafOf_[id] < 0);
  const int leaf = allocate();
  const Vec3 grow = Vec3::Constant(margin_);
  const Vec3 lo = box.min - grow, hi = box.max + grow;
  nodes_[leaf].min = Vec3f(roundDown(lo.x()), roundDown(lo.y()), roundDown(lo.z()));
  nodes_[leaf].max = Vec3f(roundUp(hi.x()), roundUp(hi.y()), roundUp(hi.z()));
  nodes_[leaf].right = id;
  nodes_[leaf].height = 0;
  leafOf_[id] = leaf;
  insertLeaf(leaf);
  ++count_;
}

void BoxTree::build(const std::vector<std::pair<int, Box3>>& items) {
  nodes_.clear();
  free_ = -1;
  root_ = -1;
  count_ = 0;
  std::fill(leafOf_.begin(), leafOf_.end(), -1);
  if (items.empty()) return;
  nodes_.reserve(2 * items.size());
  // Leaves first, at the end of the node array once the inner nodes are laid out.
  std::vector<std::pair<Vec3, int>> centres;
  centres.reserve(items.size());
  std::vector<Node> leaves(items.size());
  const Vec3 grow = Vec3::Constant(margin_);
  for (std::size_t k = 0; k < items.size(); ++k) {
    const auto& [id, box] = items[k];
    if (id >= static_cast<int>(leafOf_.size())) leafOf_.resize(id + 1, -1);
    const Vec3 lo = box.min - grow, hi = box.max + grow;
    leaves[k].min = Vec3f(roundDown(lo.x()), roundDown(lo.y()), roundDown(lo.z()));
    leaves[k].max = Vec3f(roundUp(hi.x()), roundUp(hi.y()), roundUp(hi.z()));
    leaves[k].right = id;
    leaves[k].height = 0;
    centres.emplace_back(0.5 * (box.min + box.max), static_cast<int>(k));
  }
  root_ = buildRange(leaves, centres, 0, static_cast<int>(centres.size()), -1);
  count_ = static_cast<int>(items.size());
}

// The subtree of centres[begin, end): split at the median of the longest axis of their centres.
int BoxTree::buildRange(const std::vector<Node>& leaves, std::vector<std::pair<Vec3, int>>& centres,
                        int begin, int end, int parent) {
  if (end - begin == 1) {
    const int leaf = allocate();
    nodes_[leaf] = leaves[centres[begin].second];
    nodes_[leaf].parent = parent;
    leafOf_[nodes_[leaf].right] = leaf;
    return leaf;
  }
  Vec3 lo = centres[begin].first, hi = lo;
  for (int k = begin + 1; k < end; ++k) {
    lo = lo.cwiseMin(centres[k].first);
    hi = hi.cwiseMax(centres[k].first);
  }
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  const int middle = begin + (end - begin) / 2;
  std::nth_element(centres.begin() + begin, centres.begin() + middle, centres.begin() + end,
                   [axis](const auto& x, const auto& y) { return x.first[axis] < y.first[axis]; });
  const int n = allocate();
  nodes_[n].parent = parent;
  const int left = buildRange(leaves, centres, begin, middle, n);
  const int right = buildRange(leaves, centres, middle, end, n);
  nodes_[n].left = left;
  nodes_[n].right = right;
  refit(n);
  return n;
}

void BoxTree::remove(int id) {
  if (id < 0 || id >= static_cast<int>(leafOf_.size()) || leafOf_[id] < 0) return;
  const int leaf = leafOf_[id];
  removeLeaf(leaf);
  release(leaf);
  leafOf_[id] = -1;
  --count_;
}

void BoxTree::update(int id, const Box3& box) {
  if (id < static_cast<int>(leafOf_.size()) && leafOf_[id] >= 0 &&
      nodes_[leafOf_[id]].contains(box))
    return;
  remove(id);
  insert(id, box);
}

void BoxTree::refit(int n) {
  Node& node = nodes_[n];
  node.merge(nodes_[node.left], nodes_[node.right]);
  node.height = 1 + std::max(nodes_[node.left].height, nodes_[node.right].height);
}

void BoxTree::insertLeaf(int leaf) {
  if (root_ < 0) {
    root_ = leaf;
    nodes_[leaf].parent = -1;
    return;
  }
  // Descend to the sibling that costs least to pair with (surface-area heuristic).
  const Node box = nodes_[leaf];
  int index = root_;
  while (nodes_[index].left >= 0) {
    const Node& node = nodes_[index];
    Node combinedBox;
    combinedBox.merge(node, box);
    const double area = node.halfArea();
    const double combined = combinedBox.halfArea();
    const double cost = 2.0 * combined;                // a new parent here
    const double inherited = 2.0 * (combined - area);  // pushing the leaf further down
    auto childCost = [&](int c) {
      Node merged;
      merged.merge(box, nodes_[c]);
      return nodes_[c].left < 0 ? merged.halfArea() + inherited
                                : merged.halfArea() - nodes_[c].halfArea() + inherited;
    };
    const double costLeft = childCost(node.left), costRight = childCost(node.right);
    if (cost < costLeft && cost < costRight) break;
    index = costLeft < costRight ? node.left : node.right;
  }
  // A new parent for the sibling and the leaf.
  const int sibling = index;
  const int oldParent = nodes_[sibling].parent;
  const int parent = allocate();
  nodes_[parent].parent = oldParent;
  nodes_[parent].merge(box, nodes_[sibling]);
  nodes_[parent].height = nodes_[sibling].height + 1;
  nodes_[parent].left = sibling;
  nodes_[parent].right = leaf;
  nodes_[sibling].parent = parent;
  nodes_[leaf].parent = parent;
  if (oldParent < 0) {
    root_ = parent;
  } else if (nodes_[oldParent].left == sibling) {
    nodes_[oldParent].left = parent;
  } else {
    nodes_[oldParent].right = parent;
  }
  // Walk back up, rebalancing and refitting.
  for (int n = nodes_[leaf].parent; n >= 0; n = nodes_[n].parent) {
    n = balance(n);
    refit(n);
  }
}

void BoxTree::removeLeaf(int leaf) {
  if (leaf == root_) {
    root_ = -1;
    return;
  }
  const int parent = nodes_[leaf].parent;
  const int grandParent = nodes_[parent].parent;
  const int sibling = nodes_[parent].left == leaf ? nodes_[parent].right : nodes_[parent].left;
  if (grandParent < 0) {
    root_ = sibling;
    nodes_[sibling].parent = -1;
    release(parent);
    return;
  }
  if (nodes_[grandParent].left == parent) nodes_[grandParent].left = sibling;
  else nodes_[grandParent].right = sibling;
  nodes_[sibling].parent = grandParent;
  release(parent);
  for (int n = grandParent; n >= 0; n = nodes_[n].parent) {
    n = balance(n);
    refit(n);
  }
}

// Rotates node a's taller grandchild up when a's children differ in height by more than one;
// returns the node now in a's place.
int BoxTree::balance(int a) {
  Node& A = nodes_[a];
  if (A.left < 0 || A.height < 2) return a;
  const int b = A.left, c = A.right;
  const int diff = nodes_[c].height - nodes_[b].height;
  auto rotateUp = [&](int up) {
    // `up` (a child of a, taller by two) replaces a; a takes up's shorter child.
    Node& U = nodes_[up];
    const int f = U.left, g = U.right;
    U.left = a;
    U.parent = A.parent;
    A.parent = up;
    if (U.parent < 0) root_ = up;
    else if (nodes_[U.parent].left == a) nodes_[U.parent].left = up;
    else nodes_[U.parent].right = up;
    const bool fTaller = nodes_[f].height > nodes_[g].height;
    const int keep = fTaller ? f : g, give = fTaller ? g : f;
    U.right = keep;
    if (A.left == up) A.left = give; else A.right = give;
    nodes_[give].parent = a;
    refit(a);
    refit(up);
    return up;
  };
  if (diff > 1) return rotateUp(c);
  if (diff < -1) return rotateUp(b);
  return a;
}

}  // namespace symremesh
