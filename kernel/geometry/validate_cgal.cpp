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

SelfIntersections cgal_self_intersections(const Mesh& m) {
  SurfaceMesh sm;
  cgal::to_surface_mesh(m, sm);  // the caller checked the topology

  SelfIntersections r;
  if (!PMP::does_self_intersect(sm)) return r;  // the common case, with early exit
  std::vector<std::pair<SurfaceMesh::Face_index, SurfaceMesh::Face_index>> pairs;
  PMP::self_intersections(sm, std::back_inserter(pairs));
  r.pairs = pairs.size();
  if (!pairs.empty()) {
    const auto h = sm.halfedge(pairs.front().first);
    const K::Point_3 a = sm.point(sm.source(h)), b = sm.point(sm.target(h)),
                     c = sm.point(sm.target(sm.next(h)));
    r.sample = {(a.x() + b.x() + c.x()) / 3, (a.y() + b.y() + c.y()) / 3,
                (a.z() + b.z() + c.z()) / 3};
  }
  return r;
}

std::uint32_t find_root(std::vector<std::uint32_t>& parent, std::uint32_t x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

// Closed boxes that share no point: no triangle in one meets one in the
// other (the coordinates are the doubles the predicates see).
bool boxes_apart(const Box& a, const Box& b) {
  for (int i = 0; i < 3; ++i)
    if (a.max[i] < b.min[i] || b.max[i] < a.min[i]) return true;
  return false;
}

// The triangles of `m` in groups that cannot meet each other: connected by
// shared vertices, then joined while their boxes touch. In the order of each
// group's first triangle.
std::vector<std::vector<std::uint32_t>> apart_groups(const Mesh& m, const Budget& budget) {
  const auto nv = static_cast<std::uint32_t>(m.vertices.size());
  std::vector<std::uint32_t> parent(nv);
  for (std::uint32_t i = 0; i < nv; ++i) parent[i] = i;
  for (const Triangle& t : m.triangles) {
    const std::uint32_t a = find_root(parent, t[0]);
    parent[find_root(parent, t[1])] = a;
    parent[find_root(parent, t[2])] = a;
  }
  // Each part's box, indexed by its root vertex.
  std::vector<std::uint32_t> part_of(nv, UINT32_MAX);
  std::vector<Box> boxes;
  std::vector<std::uint32_t> part_of_triangle(m.triangles.size());
  for (std::size_t f = 0; f < m.triangles.size(); ++f) {
    const Triangle& t = m.triangles[f];
    std::uint32_t& p = part_of[find_root(parent, t[0])];
    if (p == UINT32_MAX) {
      p = static_cast<std::uint32_t>(boxes.size());
      boxes.emplace_back();
    }
    for (int k = 0; k < 3; ++k) boxes[p].add(m.vertices[t[k]]);
    part_of_triangle[f] = p;
  }
  // Join parts whose boxes touch (a sweep along x).
  const auto np = static_cast<std::uint32_t>(boxes.size());
  std::vector<std::uint32_t> group(np);
  for (std::uint32_t i = 0; i < np; ++i) group[i] = i;
  std::vector<std::uint32_t> order(np);
  for (std::uint32_t i = 0; i < np; ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::uint32_t a, std::uint32_t b) { return boxes[a].min.x < boxes[b].min.x; });
  for (std::uint32_t i = 0; i < np; ++i) {
    if ((i & 1023) == 0) budget.check();
    const Box& a = boxes[order[i]];
    for (std::uint32_t j = i + 1; j < np && boxes[order[j]].min.x <= a.max.x; ++j) {
      if (!boxes_apart(a, boxes[order[j]]))
        group[find_root(group, order[i])] = find_root(group, order[j]);
    }
  }
  std::vector<std::vector<std::uint32_t>> out;
  std::vector<std::uint32_t> slot(np, UINT32_MAX);
  for (std::size_t f = 0; f < m.triangles.size(); ++f) {
    std::uint32_t& s = slot[find_root(group, part_of_triangle[f])];
    if (s == UINT32_MAX) {
      s = static_cast<std::uint32_t>(out.size());
      out.emplace_back();
    }
    out[s].push_back(static_cast<std::uint32_t>(f));
  }
  return out;
}

}  // namespace

SelfIntersections find_self_intersections(const Mesh& m, const Budget& budget) {
  budget.check();
  const std::vector<std::vector<std::uint32_t>> groups = apart_groups(m, budget);
  if (groups.size() <= 1) return cgal_self_intersections(m);
  // Each vertex is in one group: its number there.
  std::vector<std::uint32_t> local(m.vertices.size(), UINT32_MAX);
  std::vector<std::uint32_t> count(groups.size(), 0);
  for (std::size_t g = 0; g < groups.size(); ++g)
    for (const std::uint32_t f : groups[g])
      for (const std::uint32_t v : m.triangles[f])
        if (local[v] == UINT32_MAX) local[v] = count[g]++;
  std::vector<SelfIntersections> found(groups.size());
  parallel_for(
      groups.size(),
      [&](std::size_t g) {
        Mesh part;
        part.vertices.resize(count[g]);
        part.triangles.reserve(groups[g].size());
        for (const std::uint32_t f : groups[g]) {
          Triangle t = m.triangles[f];
          for (std::uint32_t& v : t) {
            part.vertices[local[v]] = m.vertices[v];
            v = local[v];
          }
          part.triangles.push_back(t);
        }
        found[g] = cgal_self_intersections(part);
      },
      budget);
  SelfIntersections r;
  for (const SelfIntersections& f : found) {
    if (f.pairs > 0 && r.pairs == 0) r.sample = f.sample;
    r.pairs += f.pairs;
  }
  return r;
}

bool remove_almost_degenerate_faces(Mesh& m, double tolerance) {
  SurfaceMesh sm;
  if (!cgal::to_surface_mesh(m, sm)) return false;
  const bool done = PMP::experimental::remove_almost_degenerate_faces(
      faces(sm), sm, std::cos(160 * CGAL_PI / 180), 4, tolerance,
      CGAL::parameters::flip_triangle_height_threshold(tolerance));
  sm.collect_garbage();
  m = cgal::from_surface_mesh(sm, [](double x) { return x; });
  return done;
}

bool remove_almost_degenerate_faces(Mesh& m, double tolerance,
                                    const std::vector<std::uint32_t>& triangles) {
  SurfaceMesh sm;
  if (!cgal::to_surface_mesh(m, sm)) return false;
  std::vector<SurfaceMesh::Face_index> only;  // faces are numbered as they were added
  only.reserve(triangles.size());
  for (const std::uint32_t f : triangles) only.emplace_back(f);
  const bool done = PMP::experimental::remove_almost_degenerate_faces(
      only, sm, std::cos(160 * CGAL_PI / 180), 4, tolerance,
      CGAL::parameters::flip_triangle_height_threshold(tolerance));
  sm.collect_garbage();
  m = cgal::from_surface_mesh(sm, [](double x) { return x; });
  return done;
}

}  // namespace versor
