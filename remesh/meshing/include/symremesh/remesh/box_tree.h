// A dynamic bounding-box tree: boxes are inserted, moved and removed one at a time, and a query
// returns every box that meets a given one. The edge collapse keeps one box per face in it to test
// the faces a collapse moves against the rest of the mesh (Catto's dynamic AABB tree of Box2D:
// leaves hold fattened boxes so small moves need no update; inserts descend by the surface-area
// cost and the path up is rebalanced by rotations, so depth stays O(log n)). A whole set of boxes
// is built top down instead, by median splits, its nodes laid out depth first.
#pragma once

#include "symremesh/core/types.h"

#include <cmath>
#include <limits>
#include <vector>

namespace symremesh {

// Single precision rounded down / up: boxes stored in floats still hold what they bound.
inline float roundDown(double x) {
  const float f = static_cast<float>(x);
  return f > x ? std::nextafter(f, -std::numeric_limits<float>::infinity()) : f;
}
inline float roundUp(double x) {
  const float f = static_cast<float>(x);
  return f < x ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
}

struct Box3 {
  Vec3 min = Vec3::Constant(0.0);
  Vec3 max = Vec3::Constant(0.0);

  bool overlaps(const Box3& o) const {
    return min.x() <= o.max.x() && o.min.x() <= max.x() && min.y() <= o.max.y() &&
           o.min.y() <= max.y() && min.z() <= o.max.z() && o.min.z() <= max.z();
  }
  bool contains(const Box3& o) const {
    return min.x() <= o.min.x() && min.y() <= o.min.y() && min.z() <= o.min.z() &&
           o.max.x() <= max.x() && o.max.y() <= max.y() && o.max.z() <= max.z();
  }
  static Box3 merged(const Box3& a, const Box3& b) { return {a.min.cwiseMin(b.min), a.max.cwiseMax(b.max)}; }
  double halfArea() const {
    const Vec3 e = max - min;
    return e.x() * e.y() + e.y() * e.z() + e.z() * e.x();
  }
};

class BoxTree {
 public:
  // `margin`: how much a leaf's box is grown on every side when it is (re)inserted (mesh units).
  explicit BoxTree(double margin = 0.0) : margin_(margin) {}

  // Inserts the box of item `id` (ids are small non-negative integers chosen by the caller).
  void insert(int id, const Box3& box);
  // Replaces the tree by one holding these items (id, box), built top down.
  void build(const std::vector<std::pair<int, Box3>>& items);
  // Removes item `id` (no-op when it is not in the tree).
  void remove(int id);
  // Updates item `id`'s box: re-inserted only when the new box leaves the fattened one.
  void update(int id, const Box3& box);
  // Calls visit(id) for every item whose fattened box meets `box`.
  template <class Visit>
  void query(const Box3& box, Visit&& visit) const {
    if (root_ < 0) return;
    const Vec3f lo(roundDown(box.min.x()), roundDown(box.min.y()), roundDown(box.min.z()));
    const Vec3f hi(roundUp(box.max.x()), roundUp(box.max.y()), roundUp(box.max.z()));
    stack_.clear();
    stack_.push_back(root_);
    while (!stack_.empty()) {
      const int n = stack_.back();
      stack_.pop_back();
      const Node& node = nodes_[n];
      if (!node.overlaps(lo, hi)) continue;
      if (node.left < 0) {
        visit(node.right);
      } else {
        stack_.push_back(node.left);
        stack_.push_back(node.right);
      }
    }
  }
  int size() const { return count_; }
  int height() const { return root_ < 0 ? 0 : nodes_[root_].height; }

 private:
  // Boxes in single precision, rounded outwards (a node fits in 40 bytes); a leaf has left = -1
  // and its item in `right`.
  struct Node {
    Vec3f min = Vec3f::Zero(), max = Vec3f::Zero();
    int parent = -1, left = -1, right = -1;
    int height = 0;  // 0 for a leaf, -1 when free
    bool overlaps(const Vec3f& lo, const Vec3f& hi) const {
      return min.x() <= hi.x() && lo.x() <= max.x() && min.y() <= hi.y() && lo.y() <= max.y() &&
             min.z() <= hi.z() && lo.z() <= max.z();
    }
    bool contains(const Box3& b) const {
      return min.x() <= b.min.x() && min.y() <= b.min.y() && min.z() <= b.min.z() &&
             b.max.x() <= max.x() && b.max.y() <= max.y() && b.max.z() <= max.z();
    }
    void merge(const Node& a, const Node& b) {
      min = a.min.cwiseMin(b.min);
      max = a.max.cwiseMax(b.max);
    }
    float halfArea() const {
      const Vec3f e = max - min;
      return e.x() * e.y() + e.y() * e.z() + e.z() * e.x();
    }
  };
  int allocate();
  int buildRange(const std::vector<Node>& leaves, std::vector<std::pair<Vec3, int>>& centres, int begin,
                 int end, int parent);
  void release(int n);
  void insertLeaf(int leaf);
  void removeLeaf(int leaf);
  int balance(int a);
  void refit(int n);

  double margin_;
  std::vector<Node> nodes_;
  std::vector<int> leafOf_;  // per item id: its leaf or -1
  int root_ = -1;
  int free_ = -1;
  int count_ = 0;
  mutable std::vector<int> stack_;
};

}  // namespace symremesh
