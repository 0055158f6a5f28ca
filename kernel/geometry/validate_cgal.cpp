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
// other; none: when they meet at all). Neither is degenerate.
bool faces_meet(const Mesh& m, std::uint32_t f, std::uint32_t g) {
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
    const K::Point_3 p = point(m, a[(ra + 1) % 3]), q = point(m, a[(ra + 2) % 3]),
                     r = point(m, a[ra]), s = point(m, b[sb]);
    return CGAL::coplanar(p, q, r, s) && CGAL::coplanar_orientation(p, q, r, s) == CGAL::POSITIVE;
  }
  const K::Triangle_3 ta(point(m, a[0]), point(m, a[1]), point(m, a[2]));
  const K::Triangle_3 tb(point(m, b[0]), point(m, b[1]), point(m, b[2]));
  if (shared == 1) {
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

  BoxTree(const std::vector<Box>& boxes, std::vector<std::uint32_t> items, const Budget& budget)
      : boxes_(boxes), items_(std::move(items)) {
    if (items_.empty()) return;
    nodes_.push_back({});
    struct Job {
      std::uint32_t node, begin, end;
    };
    std::vector<Job> todo{{0, 0, static_cast<std::uint32_t>(items_.size())}};
    std::size_t steps = 0;
    while (!todo.empty()) {
      const Job job = todo.back();
      todo.pop_back();
      steps += job.end - job.begin;
      if (steps > 1 << 16) {
        budget.check();
        steps = 0;
      }
      Box box, centers;
      for (std::uint32_t i = job.begin; i < job.end; ++i) {
        const Box& b = boxes_[items_[i]];
        box.add(b);
        centers.add((b.min + b.max) * 0.5);
      }
      nodes_[job.node].box = box;
      nodes_[job.node].begin = job.begin;
      nodes_[job.node].end = job.end;
      if (job.end - job.begin <= kLeaf) continue;
      const Vec3 extent = centers.max - centers.min;
      const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0
                       : extent.y >= extent.z                       ? 1
                                                                    : 2;
      const std::uint32_t mid = job.begin + (job.end - job.begin) / 2;
      std::nth_element(items_.begin() + job.begin, items_.begin() + mid, items_.begin() + job.end,
                       [&](std::uint32_t x, std::uint32_t y) {
                         return boxes_[x].min[axis] + boxes_[x].max[axis] <
                                boxes_[y].min[axis] + boxes_[y].max[axis];
                       });
      const auto left = static_cast<std::uint32_t>(nodes_.size());
      nodes_.push_back({});
      nodes_.push_back({});
      nodes_[job.node].left = left;
      todo.push_back({left, job.begin, mid});
      todo.push_back({left + 1, mid, job.end});
    }
  }

  // Calls visit(j) for every item j whose box meets `box`.
  template <class F>
  void query(const Box& box, F&& visit) const {
    if (nodes_.empty()) return;
    std::uint32_t stack[128];  // depth is about log2(n / kLeaf); far below 128
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& n = nodes_[stack[--top]];
      if (!boxes_meet(n.box, box)) continue;
      if (n.left == 0) {
        for (std::uint32_t i = n.begin; i < n.end; ++i)
          if (boxes_meet(boxes_[items_[i]], box)) visit(items_[i]);
      } else {
        stack[top++] = n.left;
        stack[top++] = n.left + 1;
      }
    }
  }

 private:
  struct Node {
    Box box;
    std::uint32_t begin = 0, end = 0;
    std::uint32_t left = 0;  // 0: a leaf (the root is never a child)
  };
  const std::vector<Box>& boxes_;
  std::vector<std::uint32_t> items_;
  std::vector<Node> nodes_;
};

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
  items.reserve(n);
  for (std::uint32_t f = 0; f < n; ++f) {
    const Triangle& t = m.triangles[f];
    // A degenerate triangle is reported with itself, as CGAL does.
    if (CGAL::collinear(point(m, t[0]), point(m, t[1]), point(m, t[2]))) {
      out.emplace_back(f, f);
      continue;
    }
    for (const std::uint32_t v : t) boxes[f].add(m.vertices[v]);
    items.push_back(f);
  }
  const BoxTree tree(boxes, items, budget);
  // Each task takes a run of triangles and finds their pairs with later
  // ones; the budget is checked before each task and every few hundred
  // candidate pairs inside one (a pile of coincident triangles is n^2 pairs).
  constexpr std::size_t kChunk = 1024;
  std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> found(
      (items.size() + kChunk - 1) / kChunk);
  parallel_for(
      found.size(),
      [&](std::size_t c) {
        std::size_t candidates = 0;
        std::vector<std::uint32_t> hits;
        for (std::size_t k = c * kChunk; k < std::min(items.size(), (c + 1) * kChunk); ++k) {
          const std::uint32_t f = items[k];
          hits.clear();
          tree.query(boxes[f], [&](std::uint32_t g) {
            if (g <= f) return;
            if ((++candidates & 255) == 0) budget.check();
            if (faces_meet(m, f, g)) hits.push_back(g);
          });
          std::sort(hits.begin(), hits.end());
          for (const std::uint32_t g : hits) found[c].emplace_back(f, g);
        }
      },
      budget);
  for (auto& f : found) out.insert(out.end(), f.begin(), f.end());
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
