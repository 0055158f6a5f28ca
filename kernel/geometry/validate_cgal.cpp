// Self-intersection test with CGAL Polygon Mesh Processing.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <utility>
#include <vector>

#include <versor/parallel.h>

#include "geometry/surface_mesh.h"
#include "geometry/validate.h"

namespace versor {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<K::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

}  // namespace

namespace {

K::Point_3 point(const Mesh& m, std::uint32_t v) {
  const Vec3& p = m.vertices[v];
  return {p.x, p.y, p.z};
}

// Whether triangles f and g of `m` meet other than in the vertices or the
// edge they share, with CGAL's exact predicates, case by case as CGAL's own
// self-intersection test decides (a shared edge: only when the two fold onto
// each other; a shared vertex: when the edge opposite it in one meets the
// other; none: when they meet at all). Neither is degenerate. Pairs that
// share a star corner (star_corners) meet only there, or along their edge.
bool faces_meet(const Mesh& m, const std::vector<char>& star, std::uint32_t f, std::uint32_t g) {
  const Triangle& a = m.triangles[f];
  const Triangle& b = m.triangles[g];
  int shared = 0, ia = -1, ib = -1;  // ia, ib: a shared corner (the last found)
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (a[i] == b[j]) {
        ++shared;
        ia = i;
        ib = j;
      }
  if (shared >= 2) {
    // p, q: the shared edge; r, s: the corners off it.
    if (shared == 3) return false;  // the same corners: a closed 2-manifold has none
    int ra = 0, sb = 0;
    while (std::find(b.begin(), b.end(), a[ra]) != b.end()) ++ra;
    while (std::find(a.begin(), a.end(), b[sb]) != a.end()) ++sb;
    if (star[a[(ra + 1) % 3]] || star[a[(ra + 2) % 3]]) return false;
    const K::Point_3 p = point(m, a[(ra + 1) % 3]), q = point(m, a[(ra + 2) % 3]),
                     r = point(m, a[ra]), s = point(m, b[sb]);
    return CGAL::coplanar(p, q, r, s) && CGAL::coplanar_orientation(p, q, r, s) == CGAL::POSITIVE;
  }
  const K::Triangle_3 ta(point(m, a[0]), point(m, a[1]), point(m, a[2]));
  const K::Triangle_3 tb(point(m, b[0]), point(m, b[1]), point(m, b[2]));
  if (shared == 1) {
    if (star[a[ia]]) return false;
    const K::Segment_3 sa(point(m, a[(ia + 1) % 3]), point(m, a[(ia + 2) % 3]));
    const K::Segment_3 sb(point(m, b[(ib + 1) % 3]), point(m, b[(ib + 2) % 3]));
    return CGAL::do_intersect(ta, sb) || CGAL::do_intersect(tb, sa);
  }
  return CGAL::do_intersect(ta, tb);
}

bool boxes_meet(const Box& a, const Box& b) {
  for (int i = 0; i < 3; ++i)
    if (a.max[i] < b.min[i] || b.max[i] < a.min[i]) return false;
  return true;
}

// A tree of boxes over triangles, built top-down by splitting at the median
// centroid along the longest side; a leaf holds at most kLeaf triangles.
class BoxTree {
 public:
  static constexpr std::uint32_t kLeaf = 8;

  // (Built on the boxes' centres, 16 bytes an item: each level's median
  // split moves those, and the nodes' boxes are made afterwards, from the
  // leaves up. The items' boxes are copied in the tree's order, so that a
  // node's are side by side.)
  BoxTree(const std::vector<Box>& boxes, const std::vector<std::uint32_t>& items,
          const Budget& budget) {
    if (items.empty()) return;
    struct Entry {
      float c[3];
      std::uint32_t item;
    };
    std::vector<Entry> e(items.size());
    for (std::size_t i = 0; i < items.size(); ++i) {
      const Box& b = boxes[items[i]];
      for (int k = 0; k < 3; ++k) e[i].c[k] = static_cast<float>((b.min[k] + b.max[k]) * 0.5);
      e[i].item = items[i];
    }
    nodes_.push_back({});
    struct Job {
      std::uint32_t node, begin, end;
    };
    std::vector<Job> todo{{0, 0, static_cast<std::uint32_t>(e.size())}};
    std::size_t steps = 0;
    while (!todo.empty()) {
      const Job job = todo.back();
      todo.pop_back();
      steps += job.end - job.begin;
      if (steps > 1 << 16) {
        budget.check();
        steps = 0;
      }
      nodes_[job.node].begin = job.begin;
      nodes_[job.node].end = job.end;
      if (job.end - job.begin <= kLeaf) continue;
      float lo[3], hi[3];
      for (int k = 0; k < 3; ++k) lo[k] = hi[k] = e[job.begin].c[k];
      for (std::uint32_t i = job.begin + 1; i < job.end; ++i)
        for (int k = 0; k < 3; ++k) {
          lo[k] = std::min(lo[k], e[i].c[k]);
          hi[k] = std::max(hi[k], e[i].c[k]);
        }
      const float x = hi[0] - lo[0], y = hi[1] - lo[1], z = hi[2] - lo[2];
      const int axis = x >= y && x >= z ? 0 : y >= z ? 1 : 2;
      const std::uint32_t mid = job.begin + (job.end - job.begin) / 2;
      std::nth_element(e.begin() + job.begin, e.begin() + mid, e.begin() + job.end,
                       [&](const Entry& a, const Entry& b) { return a.c[axis] < b.c[axis]; });
      const auto left = static_cast<std::uint32_t>(nodes_.size());
      nodes_.push_back({});
      nodes_.push_back({});
      nodes_[job.node].left = left;
      todo.push_back({left, job.begin, mid});
      todo.push_back({left + 1, mid, job.end});
    }
    items_.resize(e.size());
    boxes_.resize(e.size());
    for (std::size_t i = 0; i < e.size(); ++i) {
      items_[i] = e[i].item;
      boxes_[i] = boxes[e[i].item];
    }
    // (Children come after their parent.)
    for (std::size_t k = nodes_.size(); k-- > 0;) {
      Node& n = nodes_[k];
      n.box = Box{};
      if (n.left == 0) {
        for (std::uint32_t i = n.begin; i < n.end; ++i) n.box.add(boxes_[i]);
      } else {
        n.box.add(nodes_[n.left].box);
        n.box.add(nodes_[n.left + 1].box);
      }
    }
  }

  // A pair of nodes whose items' pairs are still to be found; a == b: the
  // pairs within one node.
  struct NodePair {
    std::uint32_t a, b;
  };

  // Node pairs whose items' pairs are together all the pairs of items whose
  // boxes meet, each once: the root with itself opened, pair by pair, until there
  // are at least `want` (or only pairs of leaves are left).
  std::vector<NodePair> split_pairs(std::size_t want) const {
    std::vector<NodePair> out;
    if (nodes_.empty()) return out;
    out.push_back({0, 0});
    for (std::size_t k = 0; k < out.size() && out.size() < want;) {
      const NodePair p = out[k];
      std::vector<NodePair> more;
      if (!open(p, more)) {
        ++k;  // two leaves: kept
        continue;
      }
      out[k] = out.back();
      out.pop_back();
      out.insert(out.end(), more.begin(), more.end());
    }
    return out;
  }

  // Calls visit(i, j) for every pair of items, i in node pair p's first
  // node and j in its second (i before j within one node), whose boxes
  // meet. (Each pair of items is reached once, where a query per item finds
  // it from both sides: half the box tests.)
  template <class F>
  void join(NodePair p, F&& visit) const {
    std::vector<NodePair> todo{p};
    std::vector<NodePair> more;
    while (!todo.empty()) {
      const NodePair q = todo.back();
      todo.pop_back();
      more.clear();
      if (open(q, more)) {
        todo.insert(todo.end(), more.begin(), more.end());
        continue;
      }
      const Node &na = nodes_[q.a], &nb = nodes_[q.b];
      for (std::uint32_t i = na.begin; i < na.end; ++i) {
        const Box& bi = boxes_[i];
        for (std::uint32_t j = q.a == q.b ? i + 1 : nb.begin; j < nb.end; ++j)
          if (boxes_meet(bi, boxes_[j])) visit(items_[i], items_[j]);
      }
    }
  }

 private:
  struct Node {
    Box box;
    std::uint32_t begin = 0, end = 0;
    std::uint32_t left = 0;  // 0: a leaf (the root is never a child)
  };

  // The node pairs under p whose boxes meet (p itself when both are leaves:
  // false), into `more`. A node with itself: its children each with itself
  // and with each other; two nodes: the larger's children with the other.
  bool open(NodePair p, std::vector<NodePair>& more) const {
    const Node &na = nodes_[p.a], &nb = nodes_[p.b];
    if (p.a == p.b) {
      if (na.left == 0) return false;
      const std::uint32_t l = na.left, r = na.left + 1;
      more.push_back({l, l});
      more.push_back({r, r});
      if (boxes_meet(nodes_[l].box, nodes_[r].box)) more.push_back({l, r});
      return true;
    }
    if (na.left == 0 && nb.left == 0) return false;
    const bool split_a = nb.left == 0 || (na.left != 0 && na.end - na.begin >= nb.end - nb.begin);
    const std::uint32_t c = split_a ? na.left : nb.left;
    for (const std::uint32_t k : {c, c + 1}) {
      const NodePair q = split_a ? NodePair{k, p.b} : NodePair{p.a, k};
      if (boxes_meet(nodes_[q.a].box, nodes_[q.b].box)) more.push_back(q);
    }
    return true;
  }
  std::vector<std::uint32_t> items_;  // the triangles in the tree's order
  std::vector<Box> boxes_;            // and their boxes
  std::vector<Node> nodes_;
};

// The corners whose triangles lie around them as a star over a coordinate
// plane: one closed fan, each triangle seen from the same side (strictly) in
// the projection along the axis its normals sum points most along, the
// fan's angles together one turn exactly. Then every two of the triangles
// project into angles at the corner that meet only in a shared side, each
// triangle's projection is one to one, and so two triangles of the fan meet
// only at the corner or along the edge they share: the pairs at a star
// corner need no test. (A sphere grid's result: most of the check's time
// went to the pairs that share a corner, two triangle-segment tests each.)
// All decided exactly: orientations by CGAL's filtered predicate, the turn
// by comparing coordinates as they are.
std::vector<char> star_corners(const Mesh& m, const std::vector<char>& flat, const Budget& budget) {
  const auto nv = static_cast<std::uint32_t>(m.vertices.size());
  const auto n = static_cast<std::uint32_t>(m.triangles.size());
  std::vector<std::uint32_t> first(nv + 1, 0), at(3 * static_cast<std::size_t>(n));
  for (const Triangle& t : m.triangles)
    for (const std::uint32_t v : t) ++first[v + 1];
  for (std::uint32_t v = 0; v < nv; ++v) first[v + 1] += first[v];
  {
    std::vector<std::uint32_t> fill(first.begin(), first.end() - 1);
    for (std::uint32_t f = 0; f < n; ++f)
      for (const std::uint32_t v : m.triangles[f]) at[fill[v]++] = f;
  }
  std::vector<char> star(nv, 0);
  constexpr std::uint32_t kChunk = 4096, kMost = 32;
  parallel_for(
      (nv + kChunk - 1) / kChunk,
      [&](std::size_t c) {
        std::uint32_t from[kMost], to[kMost];
        for (std::uint32_t v = static_cast<std::uint32_t>(c * kChunk);
             v < std::min(nv, static_cast<std::uint32_t>((c + 1) * kChunk)); ++v) {
          const std::uint32_t k = first[v + 1] - first[v];
          if (k < 3 || k > kMost) continue;
          // Each triangle as v -> from -> to (its turn kept).
          bool ok = true;
          Vec3 normal{};
          const Vec3& pv = m.vertices[v];
          for (std::uint32_t i = 0; i < k && ok; ++i) {
            const std::uint32_t f = at[first[v] + i];
            const Triangle& t = m.triangles[f];
            ok = !flat[f];
            const int j = t[0] == v ? 0 : t[1] == v ? 1 : 2;
            from[i] = t[(j + 1) % 3];
            to[i] = t[(j + 2) % 3];
            ok = ok && from[i] != v && to[i] != v;
            normal = normal + cross(m.vertices[from[i]] - pv, m.vertices[to[i]] - pv);
          }
          if (!ok) continue;
          // One closed fan: `from` all different, and following from -> to
          // comes back after exactly k steps.
          auto index_of = [&](std::uint32_t w) {
            for (std::uint32_t i = 0; i < k; ++i)
              if (from[i] == w) return i;
            return kMost;
          };
          for (std::uint32_t i = 0; i < k && ok; ++i)
            for (std::uint32_t j = i + 1; j < k && ok; ++j) ok = from[i] != from[j];
          std::uint32_t i = 0, steps = 0;
          do {
            i = ok ? index_of(to[i]) : kMost;
            ok = i != kMost;
            ++steps;
          } while (ok && i != 0 && steps <= k);
          if (!ok || steps != k) continue;
          // Along axis `ax`: (u, w) are the next two coordinates in turn, so
          // that a triangle's turn there has the sign of its normal's
          // component along ax.
          const double na[3] = {std::fabs(normal.x), std::fabs(normal.y), std::fabs(normal.z)};
          const int ax = na[0] >= na[1] && na[0] >= na[2] ? 0 : na[1] >= na[2] ? 1 : 2;
          const double dir = ax == 0 ? normal.x : ax == 1 ? normal.y : normal.z;
          if (dir == 0) continue;
          const int u = (ax + 1) % 3, w = (ax + 2) % 3;
          auto flat_point = [&](std::uint32_t q) {
            const Vec3& p = m.vertices[q];
            return K::Point_2(p[u], p[w]);
          };
          const K::Point_2 o = flat_point(v);
          const CGAL::Orientation want = dir > 0 ? CGAL::LEFT_TURN : CGAL::RIGHT_TURN;
          int turns = 0;
          const double ow = pv[w];
          for (std::uint32_t t = 0; t < k && ok; ++t) {
            ok = CGAL::orientation(o, flat_point(from[t]), flat_point(to[t])) == want;
            // The angle from `from` to `to` holds the direction +u (from its
            // start on, not its end): counted once a turn.
            const double fw = m.vertices[from[t]][w], tw = m.vertices[to[t]][w];
            if (dir > 0 ? fw <= ow && tw > ow : fw >= ow && tw < ow) ++turns;
          }
          if (ok && turns == 1) {
            star[v] = 1;
            continue;
          }
          // Along the normals' sum itself (a box's corner or edge, whose
          // faces are seen edge on along every axis): the same tests in 3D,
          // with the direction q - v and, for the turn, the side of the plane
          // through v, q and p (p - v across the direction) each corner is
          // on. (Points q and p are rounded; the tests are exact for them
          // as they are, and a p - v that ends up along q - v counts no turn.)
          double len = 0;
          for (std::uint32_t t = 0; t < k; ++t) {
            const Vec3 e = m.vertices[from[t]] - pv;
            len = std::max({len, std::fabs(e.x), std::fabs(e.y), std::fabs(e.z)});
          }
          const Vec3 d = normal * (len / na[ax]);
          const int least = na[0] <= na[1] && na[0] <= na[2] ? 0 : na[1] <= na[2] ? 1 : 2;
          Vec3 axis{};
          axis[least] = 1;
          const Vec3 e = cross(d, axis);
          const double ne = std::max({std::fabs(e.x), std::fabs(e.y), std::fabs(e.z)});
          if (!(ne > 0)) continue;
          const Vec3 q = pv + d, p = pv + e * (len / ne);
          const K::Point_3 kv = point(m, v), kq(q.x, q.y, q.z), kp(p.x, p.y, p.z);
          if (kq == kv || kp == kv) continue;
          ok = true;
          turns = 0;
          for (std::uint32_t t = 0; t < k && ok; ++t) {
            const K::Point_3 a = point(m, from[t]), b = point(m, to[t]);
            ok = CGAL::orientation(kv, a, b, kq) == CGAL::POSITIVE;
            if (ok && CGAL::orientation(kv, kp, a, kq) != CGAL::POSITIVE &&
                CGAL::orientation(kv, kp, b, kq) == CGAL::POSITIVE)
              ++turns;
          }
          star[v] = ok && turns == 1;
        }
      },
      budget);
  return star;
}

Vec3 centroid(const Mesh& m, std::uint32_t f) {
  const Triangle& t = m.triangles[f];
  return (m.vertices[t[0]] + m.vertices[t[1]] + m.vertices[t[2]]) / 3.0;
}

}  // namespace

std::vector<std::pair<std::uint32_t, std::uint32_t>> self_intersecting_pairs(const Mesh& m,
                                                                             const Budget& budget) {
  budget.check();
  const auto n = static_cast<std::uint32_t>(m.triangles.size());
  std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
  std::vector<Box> boxes(n);
  std::vector<std::uint32_t> items;
  std::vector<char> flat(n, 0);
  items.reserve(n);
  for (std::uint32_t f = 0; f < n; ++f) {
    const Triangle& t = m.triangles[f];
    // A degenerate triangle is reported with itself, as CGAL does.
    if (CGAL::collinear(point(m, t[0]), point(m, t[1]), point(m, t[2]))) {
      out.emplace_back(f, f);
      flat[f] = 1;
      continue;
    }
    for (const std::uint32_t v : t) boxes[f].add(m.vertices[v]);
    items.push_back(f);
  }
  const std::vector<char> star = star_corners(m, flat, budget);
  const BoxTree tree(boxes, items, budget);
  // Each task takes some pairs of the tree's nodes and finds the pairs of
  // triangles under them; the budget is checked before each task and every
  // few hundred candidate pairs inside one (a pile of coincident triangles
  // is n^2 pairs).
  const std::vector<BoxTree::NodePair> tasks = tree.split_pairs(64);
  std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> found(tasks.size());
  parallel_for(
      tasks.size(),
      [&](std::size_t t) {
        std::size_t candidates = 0;
        tree.join(tasks[t], [&](std::uint32_t f, std::uint32_t g) {
          if ((++candidates & 255) == 0) budget.check();
          if (g < f) std::swap(f, g);
          if (faces_meet(m, star, f, g)) found[t].emplace_back(f, g);
        });
      },
      budget);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> crossing;
  for (auto& f : found) crossing.insert(crossing.end(), f.begin(), f.end());
  std::sort(crossing.begin(), crossing.end());
  out.insert(out.end(), crossing.begin(), crossing.end());
  return out;
}

SelfIntersections find_self_intersections(const Mesh& m, const Budget& budget) {
  const auto pairs = self_intersecting_pairs(m, budget);
  SelfIntersections r;
  r.pairs = pairs.size();
  if (!pairs.empty()) r.sample = centroid(m, pairs.front().first);
  return r;
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> cgal_self_intersecting_pairs(const Mesh& m) {
  SurfaceMesh sm;
  cgal::to_surface_mesh(m, sm);  // the caller checked the topology
  std::vector<std::pair<SurfaceMesh::Face_index, SurfaceMesh::Face_index>> pairs;
  PMP::self_intersections(sm, std::back_inserter(pairs));
  std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
  for (const auto& [f, g] : pairs) {
    const auto a = static_cast<std::uint32_t>(f.idx()), b = static_cast<std::uint32_t>(g.idx());
    out.emplace_back(std::min(a, b), std::max(a, b));
  }
  std::sort(out.begin(), out.end());
  return out;
}

namespace {

// CGAL's remove_almost_degenerate_faces asks this before each edge collapse
// or flip it makes, once for every triangle the change would make: the
// budget is checked at each, and after `most` of them every change is
// refused, which ends CGAL's rounds (it stops when a round changes
// nothing), so a mesh where flips undo each other cannot keep it busy.
class BoundedChanges {
 public:
  BoundedChanges(const Budget& budget, std::size_t most, std::size_t& asked)
      : budget_(&budget), most_(most), asked_(&asked) {}
  bool operator()(const K::Point_3&, const K::Point_3&, const K::Point_3&) const {
    budget_->check();
    return ++*asked_ <= most_;
  }

 private:
  const Budget* budget_;
  std::size_t most_;
  std::size_t* asked_;
};

template <class FaceRange>
bool remove_degenerate(Mesh& m, SurfaceMesh& sm, const FaceRange& faces, std::size_t count,
                       double tolerance, const Budget& budget) {
  budget.check();
  std::size_t asked = 0;
  const BoundedChanges bounded(budget, 64 * count + 1024, asked);
  const bool done = PMP::experimental::remove_almost_degenerate_faces(
      faces, sm, std::cos(160 * CGAL_PI / 180), 4, tolerance,
      CGAL::parameters::flip_triangle_height_threshold(tolerance).filter(bounded));
  sm.collect_garbage();
  m = cgal::from_surface_mesh(sm, [](double x) { return x; });
  return done;
}

}  // namespace

bool remove_almost_degenerate_faces(Mesh& m, double tolerance, const Budget& budget) {
  SurfaceMesh sm;
  if (!cgal::to_surface_mesh(m, sm)) return false;
  return remove_degenerate(m, sm, faces(sm), sm.number_of_faces(), tolerance, budget);
}

bool remove_almost_degenerate_faces(Mesh& m, double tolerance,
                                    const std::vector<std::uint32_t>& triangles,
                                    const Budget& budget) {
  SurfaceMesh sm;
  if (!cgal::to_surface_mesh(m, sm)) return false;
  std::vector<SurfaceMesh::Face_index> only;  // faces are numbered as they were added
  only.reserve(triangles.size());
  for (const std::uint32_t f : triangles) only.emplace_back(f);
  return remove_degenerate(m, sm, only, only.size(), tolerance, budget);
}

}  // namespace versor
