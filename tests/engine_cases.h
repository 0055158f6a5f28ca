// Random boolean cases for the differential test of the two boolean engines
// (tests/engine_diff_test.cpp) and the soak in bench/ (engine_soak.cpp):
// each case is a Shape tree built through the same calls a Lua script makes,
// with that script's text, so a disagreement prints as a reproducer.
#pragma once

#include <versor/shape.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace versor::test {

struct EngineCase {
  std::string family;
  std::vector<Shape> leaves;  // operands, in order
  struct Node {
    bool leaf = true;
    std::uint32_t operand = 0;
    BoolOp op = BoolOp::Union;
    std::vector<std::uint32_t> children;
  };
  std::vector<Node> nodes;  // node 0 is the root
  std::vector<std::string> leaf_lua;
  bool integer = false;  // every input coordinate is a whole number
  std::string lua() const;
};

inline std::string lua_number(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

inline std::string EngineCase::lua() const {
  // Explicitly, without recursion.
  std::vector<std::string> text(nodes.size());
  std::vector<std::pair<std::uint32_t, bool>> todo{{0, false}};
  while (!todo.empty()) {
    auto [n, done] = todo.back();
    todo.pop_back();
    const Node& node = nodes[n];
    if (node.leaf) {
      text[n] = leaf_lua[node.operand];
      continue;
    }
    if (!done) {
      todo.push_back({n, true});
      for (std::uint32_t c : node.children) todo.push_back({c, false});
      continue;
    }
    std::string s = std::string(name_of(node.op)) + "{";
    for (std::size_t i = 0; i < node.children.size(); ++i)
      s += (i ? ", " : "") + text[node.children[i]];
    text[n] = s + "}";
  }
  return "-- engine case (" + family + ")\nreturn " + text[0] + "\n";
}

class CaseMaker {
 public:
  explicit CaseMaker(std::uint64_t seed) : g_(seed) {}

  EngineCase make() {
    EngineCase c;
    const int family = pick(0, 10);
    switch (family) {
      case 0:
      case 1:
        c.family = "integer boxes";
        c.integer = true;
        leaves(c, pick(2, 8), [&] { return int_box(); });
        tree(c, pick(1, 3));
        break;
      case 2:
        c.family = "touching and identical boxes";
        c.integer = true;
        leaves(c, pick(2, 6), [&] { return touching_box(c); });
        tree(c, pick(1, 3));
        break;
      case 3:
        c.family = "rotated cubes";
        leaves(c, pick(2, 6), [&] { return rotated_cube(); });
        tree(c, pick(1, 3));
        break;
      case 4:
        c.family = "spheres";
        leaves(c, pick(2, 4), [&] { return sphere(); });
        tree(c, pick(1, 2));
        break;
      case 5:
        c.family = "cylinders and cones";
        leaves(c, pick(2, 4), [&] { return cylinder(); });
        tree(c, pick(1, 2));
        break;
      case 6:
        c.family = "mixed";
        leaves(c, pick(2, 5), [&] {
          switch (pick(0, 3)) {
            case 0:
              return int_box();
            case 1:
              return rotated_cube();
            case 2:
              return sphere();
            default:
              return cylinder();
          }
        });
        tree(c, pick(1, 3));
        break;
      case 7:
        c.family = "nested chain";
        c.integer = true;
        leaves(c, 11, [&] { return int_box(); });
        chain(c);
        break;
      case 8:
        c.family = "n-ary union";
        c.integer = pick(0, 1) == 0;
        {
          // Spread over a region that grows with the count, so that each
          // operand meets a few others, as in a real model.
          const int n = pick(2, 50);
          spread_ = 3 * std::cbrt(static_cast<double>(n));
          leaves(c, n,
                 [&] { return c.integer ? int_box(static_cast<int>(spread_)) : rotated_cube(); });
          spread_ = 3;
        }
        flat(c, pick(0, 3) == 0 ? BoolOp::Difference : BoolOp::Union);
        break;
      case 10:
        c.family = "pins";
        pin(c);
        tree(c, pick(1, 2));
        break;
      default:
        c.family = "coplanar stacks";
        c.integer = true;
        leaves(c, pick(2, 6), [&] { return stacked_box(); });
        tree(c, pick(1, 2));
        break;
    }
    return c;
  }

 private:
  struct Leaf {
    Shape shape;
    std::string lua;
  };

  int pick(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(g_); }
  double real(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(g_); }

  template <class F>
  void leaves(EngineCase& c, int n, F make) {
    for (int i = 0; i < n; ++i) {
      Leaf l = make();
      c.leaves.push_back(l.shape);
      c.leaf_lua.push_back(l.lua);
    }
  }

  Leaf int_box(int range = 4) {
    const int sx = pick(1, 4), sy = pick(1, 4), sz = pick(1, 4);
    const int x = pick(0, range), y = pick(0, range), z = pick(0, range);
    return {Shape::cube({double(sx), double(sy), double(sz)})
                .translated({double(x), double(y), double(z)}),
            "cube{" + std::to_string(sx) + ", " + std::to_string(sy) + ", " + std::to_string(sz) +
                "}:translate(" + std::to_string(x) + ", " + std::to_string(y) + ", " +
                std::to_string(z) + ")"};
  }
  // A box on the faces of an earlier one, or the same one again.
  Leaf touching_box(const EngineCase& c) {
    if (!c.leaves.empty() && pick(0, 3) == 0) {
      const std::size_t k =
          static_cast<std::size_t>(pick(0, static_cast<int>(c.leaves.size()) - 1));
      return {c.leaves[k], c.leaf_lua[k]};
    }
    const int s = pick(1, 3);
    const int x = 2 * pick(0, 2), y = 2 * pick(0, 2), z = 2 * pick(0, 1);
    return {Shape::cube({double(s), 2, 2}).translated({double(x), double(y), double(z)}),
            "cube{" + std::to_string(s) + ", 2, 2}:translate(" + std::to_string(x) + ", " +
                std::to_string(y) + ", " + std::to_string(z) + ")"};
  }
  Leaf stacked_box() {
    const int w = pick(1, 5), d = pick(1, 5), h = pick(1, 2);
    const int x = pick(0, 3), y = pick(0, 3), z = pick(0, 3);
    return {Shape::cube({double(w), double(d), double(h)})
                .translated({double(x), double(y), double(z)}),
            "cube{" + std::to_string(w) + ", " + std::to_string(d) + ", " + std::to_string(h) +
                "}:translate(" + std::to_string(x) + ", " + std::to_string(y) + ", " +
                std::to_string(z) + ")"};
  }
  // Angles sometimes tiny, so that faces meet at slivers.
  double angle() {
    switch (pick(0, 4)) {
      case 0:
        return real(-1e-6, 1e-6);
      case 1:
        return 90.0 * pick(-2, 2) + real(-1e-3, 1e-3);
      default:
        return real(-180, 180);
    }
  }
  Vec3 axis() {
    for (;;) {
      const Vec3 v{real(-1, 1), real(-1, 1), real(-1, 1)};
      if (norm(v) > 0.2) return v;
    }
  }
  std::string lua_vec(Vec3 v) {
    return "{" + lua_number(v.x) + ", " + lua_number(v.y) + ", " + lua_number(v.z) + "}";
  }
  Leaf placed(const Shape& s, const std::string& lua) {
    const double a = angle();
    const Vec3 ax = axis();
    const Vec3 t{real(-spread_, spread_), real(-spread_, spread_), real(-spread_, spread_)};
    return {s.rotated(Quat::from_axis_angle(ax, a)).translated(t),
            lua + ":rotate(" + lua_number(a) + ", " + lua_vec(ax) + "):translate(" +
                lua_number(t.x) + ", " + lua_number(t.y) + ", " + lua_number(t.z) + ")"};
  }
  Leaf rotated_cube() {
    const double s = real(2, 6);
    return placed(Shape::cube({s, s, s}, true), "cube({" + lua_number(s) + ", " + lua_number(s) +
                                                    ", " + lua_number(s) + "}, true)");
  }
  Leaf sphere() {
    const double r = real(1.5, 4);
    const int fn = pick(6, 16);
    Resolution res;
    res.fn = fn;
    return placed(Shape::sphere(r, res),
                  "sphere{r = " + lua_number(r) + ", fn = " + std::to_string(fn) + "}");
  }
  Leaf cylinder() {
    const double h = real(2, 8), r1 = real(0.5, 3);
    const double r2 = pick(0, 2) == 0 ? 0 : pick(0, 1) ? r1 : real(0.5, 3);
    const int fn = pick(5, 16);
    Resolution res;
    res.fn = fn;
    return placed(Shape::cylinder(h, r1, r2, res, true),
                  "cylinder{h = " + lua_number(h) + ", r1 = " + lua_number(r1) + ", r2 = " +
                      lua_number(r2) + ", fn = " + std::to_string(fn) + ", center = true}");
  }

  // A pin: cylinders and cones of one fn stacked on one axis, each ring on
  // the one below (rings on sides, edges along edges), all turned by one
  // rotation (often a quarter turn), and a box cut or joined to it.
  void pin(EngineCase& c) {
    const int fn = pick(5, 24);
    double r = real(1, 3), z = real(-3, 0);
    const double a = pick(0, 1) ? 90.0 * pick(-2, 2) : real(-180, 180);
    const int k = pick(0, 3);
    const Vec3 ax = k == 0   ? Vec3{1, 0, 0}
                    : k == 1 ? Vec3{0, 1, 0}
                    : k == 2 ? Vec3{0, 0, 1}
                             : axis();
    const Vec3 t{real(-2, 2), real(-2, 2), real(-2, 2)};
    const int n = pick(2, 3);
    for (int i = 0; i < n; ++i) {
      const double h = real(1, 4);
      const double r2 = pick(0, 2) == 0 ? r : real(0.5, 4);
      Resolution res;
      res.fn = fn;
      c.leaves.push_back(Shape::cylinder(h, r, r2, res, false)
                             .translated({0, 0, z})
                             .rotated(Quat::from_axis_angle(ax, a))
                             .translated(t));
      c.leaf_lua.push_back("cylinder{h = " + lua_number(h) + ", r1 = " + lua_number(r) +
                           ", r2 = " + lua_number(r2) + ", fn = " + std::to_string(fn) +
                           "}:translate(0, 0, " + lua_number(z) + "):rotate(" + lua_number(a) +
                           ", " + lua_vec(ax) + "):translate(" + lua_number(t.x) + ", " +
                           lua_number(t.y) + ", " + lua_number(t.z) + ")");
      // The next starts at this one's top (ring on ring) or part way down
      // (its bottom ring on this one's side).
      z += pick(0, 1) ? h : h * real(0.2, 0.8);
      r = pick(0, 1) ? r2 : r;
    }
    leaves(c, 1, [&] { return int_box(); });
  }

  BoolOp op() {
    const int k = pick(0, 2);
    return k == 0 ? BoolOp::Union : k == 1 ? BoolOp::Difference : BoolOp::Intersection;
  }

  // A random tree over all leaves, depth at most `depth`.
  void tree(EngineCase& c, int depth) {
    c.nodes.clear();
    std::vector<std::uint32_t> all(c.leaves.size());
    for (std::uint32_t i = 0; i < all.size(); ++i) all[i] = i;
    c.nodes.push_back({});
    grow(c, 0, all, depth);
  }
  void grow(EngineCase& c, std::uint32_t at, const std::vector<std::uint32_t>& ops, int depth) {
    if (ops.size() == 1) {
      c.nodes[at] = {true, ops[0], BoolOp::Union, {}};
      return;
    }
    const std::size_t groups =
        depth <= 1 ? ops.size()
                   : static_cast<std::size_t>(
                         pick(2, static_cast<int>(std::min<std::size_t>(ops.size(), 3))));
    std::vector<std::vector<std::uint32_t>> parts(groups);
    for (std::size_t i = 0; i < ops.size(); ++i)
      parts[i < groups ? i : pick(0, static_cast<int>(groups) - 1)].push_back(ops[i]);
    c.nodes[at].leaf = false;
    c.nodes[at].op = op();
    for (const auto& p : parts) {
      const auto child = static_cast<std::uint32_t>(c.nodes.size());
      c.nodes.push_back({});
      c.nodes[at].children.push_back(child);
      grow(c, child, p, depth - 1);
    }
  }
  // ((((a op b) op c) op d) ...) ten deep.
  void chain(EngineCase& c) {
    c.nodes.clear();
    c.nodes.push_back({true, 0, BoolOp::Union, {}});
    std::uint32_t top = 0;
    for (std::uint32_t i = 1; i < c.leaves.size(); ++i) {
      const auto leaf = static_cast<std::uint32_t>(c.nodes.size());
      c.nodes.push_back({true, i, BoolOp::Union, {}});
      c.nodes.push_back({false, 0, op(), {top, leaf}});
      top = leaf + 1;
    }
    // node 0 must be the root: swap it with the top.
    std::swap(c.nodes[0], c.nodes[top]);
    for (auto& n : c.nodes)
      for (auto& ch : n.children) ch = ch == 0 ? top : ch == top ? 0 : ch;
  }
  void flat(EngineCase& c, BoolOp o) {
    c.nodes.clear();
    c.nodes.push_back({false, 0, o, {}});
    for (std::uint32_t i = 0; i < c.leaves.size(); ++i) {
      c.nodes[0].children.push_back(static_cast<std::uint32_t>(c.nodes.size()));
      c.nodes.push_back({true, i, BoolOp::Union, {}});
    }
  }

  std::mt19937_64 g_;
  double spread_ = 3;  // translations are within ±spread_
};

}  // namespace versor::test
