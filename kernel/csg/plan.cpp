// Planned evaluation of n-ary booleans: disjoint groups without
// corefinement, the rest in balanced trees ordered by spatial locality.
#include <versor/csg.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "csg/parallel.h"

namespace versor {
namespace {

// Boxes that do not overlap even after widening by a relative epsilon: the
// exact solids inside them cannot touch, whatever the rounding of the bounds.
bool apart(const Box& a, const Box& b) {
  for (int i = 0; i < 3; ++i) {
    const double scale = std::max(
        {1.0, std::fabs(a.min[i]), std::fabs(a.max[i]), std::fabs(b.min[i]), std::fabs(b.max[i])});
    const double eps = 1e-9 * scale;
    if (a.max[i] + eps < b.min[i] || b.max[i] + eps < a.min[i]) return true;
  }
  return false;
}

// Interleaved bits of the box center (21 bits an axis) within the union box.
std::uint64_t morton(const Box& b, const Box& all) {
  std::uint64_t code = 0;
  std::uint32_t q[3];
  for (int i = 0; i < 3; ++i) {
    const double extent = all.max[i] - all.min[i];
    const double t = extent > 0 ? ((b.min[i] + b.max[i]) / 2 - all.min[i]) / extent : 0;
    q[i] = static_cast<std::uint32_t>(std::clamp(t, 0.0, 1.0) * ((1u << 21) - 1));
  }
  for (int bit = 20; bit >= 0; --bit)
    for (int i = 0; i < 3; ++i) code = (code << 1) | ((q[i] >> bit) & 1u);
  return code;
}

// Pairs neighbours level by level: ⌈log2 n⌉ rounds, each operand joins once a round.
Solid balanced(std::vector<Solid> s, BoolOp op) {
  if (s.empty()) return {};
  Box all;
  for (const Solid& x : s) all.add(x.bounds());
  std::vector<std::uint64_t> key(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) key[i] = morton(s[i].bounds(), all);
  std::vector<std::size_t> order(s.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
  std::vector<Solid> level;
  level.reserve(s.size());
  for (std::size_t i : order) level.push_back(s[i]);
  while (level.size() > 1) {
    // The pairs of a level are independent: both cores take them.
    std::vector<Solid> next((level.size() + 1) / 2);
    parallel_for(level.size() / 2,
                 [&](std::size_t i) { next[i] = boolean(level[2 * i], level[2 * i + 1], op); });
    if (level.size() % 2) next.back() = level.back();
    level = std::move(next);
  }
  return level.front();
}

// Connected groups of the box-overlap graph (sweep along x).
std::vector<std::vector<Solid>> overlap_groups(const std::vector<Solid>& s) {
  const std::size_t n = s.size();
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](std::size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return s[a].bounds().min.x < s[b].bounds().min.x;
  });
  for (std::size_t i = 0; i < n; ++i) {
    const Box a = s[order[i]].bounds();
    for (std::size_t j = i + 1; j < n; ++j) {
      const Box b = s[order[j]].bounds();
      if (b.min.x > a.max.x + 1e-9 * std::max({1.0, std::fabs(a.max.x), std::fabs(b.min.x)})) break;
      if (!apart(a, b)) parent[find(order[i])] = find(order[j]);
    }
  }
  std::vector<std::vector<Solid>> groups;
  std::vector<std::size_t> slot(n, SIZE_MAX);
  for (std::size_t i = 0; i < n; ++i) {  // input order, for determinism
    const std::size_t r = find(i);
    if (slot[r] == SIZE_MAX) {
      slot[r] = groups.size();
      groups.emplace_back();
    }
    groups[slot[r]].push_back(s[i]);
  }
  return groups;
}

std::vector<Solid> non_empty(std::vector<Solid> s) {
  std::erase_if(s, [](const Solid& x) { return x.empty(); });
  return s;
}

}  // namespace

Solid unite_all(std::vector<Solid> operands) {
  operands = non_empty(std::move(operands));
  if (operands.empty()) return {};
  if (operands.size() == 1) return operands.front();
  std::vector<Solid> parts;
  for (auto& group : overlap_groups(operands))
    parts.push_back(balanced(std::move(group), BoolOp::Union));
  return parts.size() == 1 ? parts.front() : Solid::disjoint_union(parts);
}

Solid intersect_all(std::vector<Solid> operands) {
  if (operands.empty()) return {};
  for (const Solid& s : operands)
    if (s.empty()) return {};
  for (std::size_t i = 0; i < operands.size(); ++i)
    for (std::size_t j = i + 1; j < operands.size(); ++j)
      if (apart(operands[i].bounds(), operands[j].bounds())) return {};
  return balanced(std::move(operands), BoolOp::Intersection);
}

Solid subtract_all(const Solid& from, std::vector<Solid> subtrahends) {
  if (from.empty()) return from;
  std::erase_if(subtrahends,
                [&](const Solid& s) { return s.empty() || apart(s.bounds(), from.bounds()); });
  if (subtrahends.empty()) return from;
  return boolean(from, unite_all(std::move(subtrahends)), BoolOp::Difference);
}

}  // namespace versor
