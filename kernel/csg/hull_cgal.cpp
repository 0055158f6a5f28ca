// Convex hulls with CGAL's convex_hull_3 (exact predicates; the hull's
// points are input points, so no constructions are needed).
#include <versor/csg.h>
#include <versor/error.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <tuple>
#include <vector>

#include "geometry/surface_mesh.h"

namespace versor {

Mesh convex_hull(const std::vector<Vec3>& points) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<K::Point_3> pts;
  pts.reserve(points.size());
  for (const Vec3& p : points) {
    if (!is_finite(p))
      fail(ErrorCode::InvalidArgument, "hull point is not finite: " + to_string(p));
    pts.emplace_back(p.x, p.y, p.z);
  }
  if (pts.size() < 4) fail(ErrorCode::Geometry, "hull needs at least 4 points not in one plane");
  CGAL::Surface_mesh<K::Point_3> sm;
  CGAL::convex_hull_3(pts.begin(), pts.end(), sm);
  Mesh m;
  try {
    m = cgal::from_surface_mesh(sm, [](double x) { return x; });
  } catch (const Error&) {
    fail(ErrorCode::Geometry, "hull of points in one plane has no volume");
  }
  if (m.triangles.size() < 4 || !(volume(m) > 0)) {
    fail(ErrorCode::Geometry, "hull of points in one plane has no volume");
  }
  // In a canonical order: vertices by coordinates, each triangle from its
  // lowest vertex, triangles sorted. CGAL lists them in an order that can
  // depend on where its handles lie in memory (a minkowski sum's file
  // differed with VERSOR_SMALL_PAGES=1), and the same points should always
  // give the same file.
  std::vector<std::uint32_t> order(m.vertices.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    const Vec3 &p = m.vertices[a], &q = m.vertices[b];
    return std::tie(p.x, p.y, p.z) < std::tie(q.x, q.y, q.z);
  });
  std::vector<std::uint32_t> rank(order.size());
  Mesh out;
  out.vertices.reserve(order.size());
  for (std::uint32_t i = 0; i < order.size(); ++i) {
    rank[order[i]] = i;
    out.vertices.push_back(m.vertices[order[i]]);
  }
  out.triangles.reserve(m.triangles.size());
  for (Triangle t : m.triangles) {
    for (std::uint32_t& v : t) v = rank[v];
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    out.triangles.push_back(t);
  }
  std::sort(out.triangles.begin(), out.triangles.end());
  return out;
}

Polygon2 convex_hull_2d(const std::vector<Vec2>& points) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<K::Point_2> pts, hull;
  pts.reserve(points.size());
  for (const Vec2& p : points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
      fail(ErrorCode::InvalidArgument, "hull point is not finite");
    pts.emplace_back(p.x, p.y);
  }
  // Andrew's monotone chain with exact orientation tests: counter-clockwise,
  // collinear points dropped.
  CGAL::ch_graham_andrew(pts.begin(), pts.end(), std::back_inserter(hull));
  Polygon2 r;
  auto& ring = r.rings.emplace_back();
  for (const K::Point_2& p : hull) ring.push_back({p.x(), p.y()});
  if (ring.size() < 3 || !(signed_area(ring) > 0))
    fail(ErrorCode::Geometry, "hull of 2D shapes whose points lie on one line has no area");
  return r;
}

}  // namespace versor
