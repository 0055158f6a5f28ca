// A bounding-volume hierarchy over boxes (private to the boolean engine):
// the candidate search and the ray casts of plane_boolean.cpp. Boxes are in
// grid units and conservative (every exact point of an item lies inside its
// box), so a query never misses an item it should report.
#pragma once

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

namespace versor::plane {

struct Box3 {
  double lo[3] = {0, 0, 0}, hi[3] = {-1, -1, -1};
  bool overlaps(const Box3& b) const {
    for (int k = 0; k < 3; ++k)
      if (lo[k] > b.hi[k] || b.lo[k] > hi[k]) return false;
    return true;
  }
  void add(const double p[3]) {
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  }
  void add(const Box3& b) {
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], b.lo[k]);
      hi[k] = std::max(hi[k], b.hi[k]);
    }
  }
  static Box3 around(const double p[3]) {
    Box3 b;
    for (int k = 0; k < 3; ++k) b.lo[k] = b.hi[k] = p[k];
    return b;
  }
  // Grown by `margin` on every side.
  Box3 grown(double margin) const {
    Box3 b = *this;
    for (int k = 0; k < 3; ++k) {
      b.lo[k] -= margin;
      b.hi[k] += margin;
    }
    return b;
  }
};

class Bvh {
 public:
  void build(const std::vector<Box3>& boxes) {
    items_.resize(boxes.size());
    std::iota(items_.begin(), items_.end(), 0u);
    nodes_.clear();
    if (boxes.empty()) return;
    nodes_.reserve(2 * boxes.size() / kLeaf + 2);
    std::vector<double> center(boxes.size() * 3);
    for (std::size_t i = 0; i < boxes.size(); ++i)
      for (int k = 0; k < 3; ++k) center[3 * i + k] = (boxes[i].lo[k] + boxes[i].hi[k]) / 2;
    struct Todo {
      std::uint32_t node, first, count;
    };
    nodes_.push_back({});
    std::vector<Todo> todo{{0, 0, static_cast<std::uint32_t>(boxes.size())}};
    while (!todo.empty()) {
      const Todo t = todo.back();
      todo.pop_back();
      Box3 box = boxes[items_[t.first]];
      for (std::uint32_t i = t.first + 1; i < t.first + t.count; ++i) box.add(boxes[items_[i]]);
      nodes_[t.node].box = box;
      if (t.count <= kLeaf) {
        nodes_[t.node].first = t.first;
        nodes_[t.node].count = t.count;
        continue;
      }
      int axis = 0;
      for (int k = 1; k < 3; ++k)
        if (box.hi[k] - box.lo[k] > box.hi[axis] - box.lo[axis]) axis = k;
      const std::uint32_t half = t.count / 2;
      auto* b = items_.data() + t.first;
      std::nth_element(b, b + half, b + t.count, [&](std::uint32_t x, std::uint32_t y) {
        return center[3 * x + axis] < center[3 * y + axis];
      });
      const auto left = static_cast<std::uint32_t>(nodes_.size());
      nodes_.push_back({});
      nodes_.push_back({});
      nodes_[t.node].first = left;
      nodes_[t.node].count = 0;
      todo.push_back({left, t.first, half});
      todo.push_back({left + 1, t.first + half, t.count - half});
    }
  }

  // Calls f(item) for every item whose box overlaps q, and for others
  // beside them: the items of every leaf whose box overlaps q (up to kLeaf;
  // the boxes of items are not kept). A caller that needs the exact set
  // tests the item's own box (a boolean of two operands is one leaf: every
  // face was "near" the other operand).
  template <class F>
  void query(const Box3& q, F&& f) const {
    query(q, [](const Box3&) { return true; }, f);
  }

  // As query, skipping every node whose box `keep` turns down (items inside
  // it are not reported either).
  template <class K, class F>
  void query(const Box3& q, K&& keep, F&& f) const {
    if (nodes_.empty()) return;
    std::uint32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top) {
      const Node& n = nodes_[stack[--top]];
      if (!n.box.overlaps(q) || !keep(n.box)) continue;
      if (n.count) {
        for (std::uint32_t i = n.first; i < n.first + n.count; ++i) f(items_[i]);
      } else {
        stack[top++] = n.first;
        stack[top++] = n.first + 1;
      }
    }
  }

  // Calls f(item) for every item whose box meets the ray from (x, y, z)
  // along +x, widened by `margin` across it.
  template <class F>
  void ray_x(double x, double y, double z, double margin, F&& f) const {
    Box3 q;
    q.lo[0] = x - margin;
    q.hi[0] = 1e300;
    q.lo[1] = y - margin;
    q.hi[1] = y + margin;
    q.lo[2] = z - margin;
    q.hi[2] = z + margin;
    query(q, f);
  }

 private:
  static constexpr std::uint32_t kLeaf = 4;
  struct Node {
    Box3 box;
    std::uint32_t first = 0,
                  count = 0;  // leaf: items[first..first+count); else children first, first+1
  };
  std::vector<Node> nodes_;
  std::vector<std::uint32_t> items_;
};

}  // namespace versor::plane
