// Planned evaluation of n-ary booleans: disjoint groups without
// corefinement, the rest in balanced trees ordered by spatial locality.
#include <versor/csg.h>

#include "csg/engine.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

#include <versor/error.h>
#include <versor/parallel.h>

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

// A union whose operands may touch each other only along edges or at
// points: joins any two that can be joined, as long as some can.
Solid patient_union(std::vector<Solid> s, const Budget& budget) {
  while (s.size() > 1) {
    bool joined = false;
    for (std::size_t i = 0; i < s.size(); ++i) {
      for (std::size_t j = i + 1; j < s.size();) {
        budget.check();
        if (std::optional<Solid> u = try_boolean(s[i], s[j], BoolOp::Union, budget)) {
          s[i] = *std::move(u);
          s.erase(s.begin() + static_cast<std::ptrdiff_t>(j));
          joined = true;
        } else {
          ++j;
        }
      }
    }
    if (!joined) {
      // Two that meet at a point only may still be the whole result.
      if (s.size() == 2) return boolean(s[0], s[1], BoolOp::Union, budget);
      fail(ErrorCode::Geometry,
           "the union has no valid result: " + std::to_string(s.size()) +
               " of its parts touch each other only along edges or at points, and no "
               "order of joining them gives a closed 2-manifold");
    }
  }
  return s.front();
}

// Pairs neighbours level by level: ⌈log2 n⌉ rounds, each operand joins once
// a round. A union of two that touch only along an edge or at a point has no
// 2-manifold result, but the whole may have one (a third operand bridges
// them), so such a pair goes up unjoined, and the next round pairs the other
// neighbours, so it meets another partner. A round that joins nothing
// leaves the rest to patient_union.
Solid balanced(std::vector<Solid> s, BoolOp op, const Budget& budget) {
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
  std::size_t first = 0;
  while (level.size() > 1) {
    // Pairs (first + 2i, first + 2i + 1); the ones outside go up as they are.
    const std::size_t pairs = (level.size() - first) / 2;
    std::vector<std::optional<Solid>> joined(pairs);
    // The pairs of a level are independent: both cores take them.
    parallel_for(
        pairs,
        [&](std::size_t i) {
          const Solid& a = level[first + 2 * i];
          const Solid& b = level[first + 2 * i + 1];
          joined[i] =
              op == BoolOp::Union ? try_boolean(a, b, op, budget) : boolean(a, b, op, budget);
        },
        budget);
    std::vector<Solid> next;
    next.reserve(level.size());
    if (first) next.push_back(level.front());
    for (std::size_t i = 0; i < pairs; ++i) {
      if (joined[i]) {
        next.push_back(*std::move(joined[i]));
      } else {
        next.push_back(level[first + 2 * i]);
        next.push_back(level[first + 2 * i + 1]);
      }
    }
    for (std::size_t i = first + 2 * pairs; i < level.size(); ++i) next.push_back(level[i]);
    if (next.size() == level.size()) return patient_union(std::move(next), budget);
    // After a refused pair the next round pairs the other neighbours.
    const bool refused = next.size() > level.size() - pairs;
    first = refused && first == 0 && next.size() > 2 ? 1 : 0;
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

// The CGAL engine's plans (the plane engine's n-ary operations are one pass:
// csg/engine.cpp).
namespace cgal {

Solid unite_all(std::vector<Solid> operands, const Budget& budget) {
  operands = non_empty(std::move(operands));
  if (operands.empty()) return {};
  if (operands.size() == 1) return operands.front();
  std::vector<Solid> parts;
  for (auto& group : overlap_groups(operands))
    parts.push_back(balanced(std::move(group), BoolOp::Union, budget));
  return parts.size() == 1 ? parts.front() : Solid::disjoint_union(parts);
}

Solid intersect_all(std::vector<Solid> operands, const Budget& budget) {
  if (operands.empty()) return {};
  for (const Solid& s : operands)
    if (s.empty()) return {};
  for (std::size_t i = 0; i < operands.size(); ++i)
    for (std::size_t j = i + 1; j < operands.size(); ++j)
      if (apart(operands[i].bounds(), operands[j].bounds())) return {};
  return balanced(std::move(operands), BoolOp::Intersection, budget);
}

Solid subtract_all(const Solid& from, std::vector<Solid> subtrahends, const Budget& budget) {
  if (from.empty()) return from;
  std::erase_if(subtrahends,
                [&](const Solid& s) { return s.empty() || apart(s.bounds(), from.bounds()); });
  if (subtrahends.empty()) return from;
  std::optional<Solid> cut;
  try {
    cut = cgal::unite_all(subtrahends, budget);
  } catch (const Error& e) {
    if (e.code() != ErrorCode::Geometry) throw;
  }
  if (cut && !cut->pinch()) return boolean(from, *cut, BoolOp::Difference, budget);
  // Subtrahends that touch along an edge or meet at a corner only have no
  // union to subtract: one by one instead (and if the result itself is not
  // a 2-manifold, the difference says so).
  Solid rest = from;
  for (const Solid& s : subtrahends) rest = boolean(rest, s, BoolOp::Difference, budget);
  return rest;
}

}  // namespace cgal

}  // namespace versor
