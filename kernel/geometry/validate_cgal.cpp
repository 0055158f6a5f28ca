// Self-intersection test with CGAL Polygon Mesh Processing.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <iterator>
#include <utility>
#include <vector>

#include "geometry/surface_mesh.h"
#include "geometry/validate.h"

namespace versor {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<K::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

}  // namespace

SelfIntersections find_self_intersections(const Mesh& m) {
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

}  // namespace versor
