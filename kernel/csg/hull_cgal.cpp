// Convex hulls with CGAL's convex_hull_3 (exact predicates; the hull's
// points are input points, so no constructions are needed).
#include <versor/csg.h>
#include <versor/error.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/convex_hull_3.h>

#include <cmath>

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
  return m;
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
