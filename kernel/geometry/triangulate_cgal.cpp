// Polygon triangulation and validation with CGAL's constrained Delaunay
// triangulation. The only translation unit of geometry/ that includes CGAL.
// A large polygon takes seconds, and one insertion can cost as much as the
// points already in (a point inside a ring of cocircular points conflicts
// with every triangle): the budget is checked before every insertion and
// constraint, and every kCheckEvery edges and faces, between CGAL's calls.
#include <versor/error.h>
#include <versor/polygon.h>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/cdt_nesting.h"

namespace versor {
namespace {

constexpr std::uint32_t kNoIndex = std::numeric_limits<std::uint32_t>::max();
constexpr std::size_t kCheckEvery = 1024;

struct VertexInfo {
  std::uint32_t index = kNoIndex;
};
struct FaceInfo {
  int nesting = -1;  // rings crossed from the outside; odd = inside
};

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<VertexInfo, K>;
using Fbb = CGAL::Triangulation_face_base_with_info_2<FaceInfo, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K, Fbb>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;

std::string point_text(double x, double y) {
  return "(" + format_number(x) + ", " + format_number(y) + ")";
}

bool collinear(const std::vector<Vec2>& ring) {
  std::size_t j = 1;
  while (j < ring.size() && ring[j] == ring[0]) ++j;
  if (j == ring.size()) return true;
  const Vec2 d = ring[j] - ring[0];
  for (const Vec2& v : ring)
    if (cross(v - ring[0], d) != 0) return false;
  return true;
}

// The validated triangulation of a polygon, with a handle per input point.
struct Built {
  Cdt cdt;
  std::vector<std::vector<Cdt::Vertex_handle>> handles;  // [ring][point]
};

void build(const Polygon2& p, Built& b, const Budget& budget) {
  Cdt& cdt = b.cdt;
  std::uint32_t index = 0;
  std::size_t edges = 0;
  for (std::size_t r = 0; r < p.rings.size(); ++r) {
    const auto& ring = p.rings[r];
    const std::string which = "polygon ring " + std::to_string(r + 1);
    if (ring.size() < 3) fail(ErrorCode::Geometry, which + " has fewer than 3 points");
    if (collinear(ring)) fail(ErrorCode::Geometry, which + " is flat (all its points on one line)");
    auto& handles = b.handles.emplace_back();
    handles.reserve(ring.size());
    for (Vec2 v : ring) {
      budget.check();
      if (!std::isfinite(v.x) || !std::isfinite(v.y)) {
        fail(ErrorCode::Geometry, "polygon point " + std::to_string(index + 1) + " is not finite");
      }
      const Cdt::Vertex_handle h = cdt.insert(K::Point_2(v.x, v.y));
      if (h->info().index != kNoIndex) {
        fail(ErrorCode::Geometry, "polygon repeats the point " + point_text(v.x, v.y) +
                                      " (points " + std::to_string(h->info().index + 1) + " and " +
                                      std::to_string(index + 1) + ")");
      }
      h->info().index = index++;
      handles.push_back(h);
    }
  }
  for (const auto& handles : b.handles) {
    for (std::size_t i = 0; i < handles.size(); ++i) {
      budget.check();
      cdt.insert_constraint(handles[i], handles[(i + 1) % handles.size()]);
    }
  }
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) {
    if (v->info().index == kNoIndex) {
      fail(ErrorCode::Geometry,
           "polygon edges cross near " + point_text(v->point().x(), v->point().y()));
    }
  }
  // A point lying on another ring's edge (or a later edge of its own ring)
  // splits that constraint: the input edge is then no edge of the result.
  for (const auto& handles : b.handles) {
    for (std::size_t i = 0; i < handles.size(); ++i) {
      if ((++edges % kCheckEvery) == 0) budget.check();
      const auto a = handles[i], c = handles[(i + 1) % handles.size()];
      if (!cdt.is_edge(a, c)) {
        fail(ErrorCode::Geometry, "polygon touches itself: an edge from " +
                                      point_text(a->point().x(), a->point().y()) + " to " +
                                      point_text(c->point().x(), c->point().y()) +
                                      " passes through another point");
      }
    }
  }
  cgal::mark_nesting(cdt, budget);
}

}  // namespace

std::vector<Triangle> triangulate(const Polygon2& p, const Budget& budget) {
  if (p.rings.empty()) return {};  // an empty region (a boolean can leave nothing)
  Built b;
  build(p, b, budget);
  std::vector<Triangle> out;
  std::size_t faces = 0;
  for (auto f = b.cdt.finite_faces_begin(); f != b.cdt.finite_faces_end(); ++f) {
    if ((++faces % kCheckEvery) == 0) budget.check();
    if (f->info().nesting % 2 != 1) continue;
    Triangle t{f->vertex(0)->info().index, f->vertex(1)->info().index, f->vertex(2)->info().index};
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());  // keeps the winding
    out.push_back(t);
  }
  // Canonical order (each triangle starts at its smallest index), so output
  // does not depend on CGAL's internal face order.
  std::sort(out.begin(), out.end());
  return out;
}

std::optional<std::vector<Triangle>> triangulate_edges(
    const std::vector<Vec2>& points, const std::vector<std::array<std::uint32_t, 2>>& edges) {
  try {
    Cdt cdt;
    std::vector<Cdt::Vertex_handle> h;
    h.reserve(points.size());
    for (std::uint32_t i = 0; i < points.size(); ++i) {
      h.push_back(cdt.insert(K::Point_2(points[i].x, points[i].y)));
      if (h.back()->info().index != kNoIndex) return std::nullopt;  // two points at one place
      h.back()->info().index = i;
    }
    for (const auto& e : edges) cdt.insert_constraint(h[e[0]], h[e[1]]);
    // A constraint through another point, or crossing another, changed the input.
    if (cdt.number_of_vertices() != points.size()) return std::nullopt;
    for (const auto& e : edges)
      if (!cdt.is_edge(h[e[0]], h[e[1]])) return std::nullopt;
    cgal::mark_nesting(cdt);
    std::vector<Triangle> out;
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
      if (f->info().nesting % 2 != 1) continue;
      out.push_back(
          {f->vertex(0)->info().index, f->vertex(1)->info().index, f->vertex(2)->info().index});
    }
    return out;
  } catch (const std::exception&) {
    return std::nullopt;  // CGAL refuses crossing constraints
  }
}

Polygon2 normalized(const Polygon2& p, const Budget& budget) {
  if (p.rings.empty()) return p;
  Built b;
  build(p, b, budget);
  Polygon2 out = p;
  for (std::size_t r = 0; r < p.rings.size(); ++r) {
    // The face left of the ring's first edge a->b must be inside.
    const auto a = b.handles[r][0], c = b.handles[r][1];
    Cdt::Face_handle f;
    int i = 0;
    if (!b.cdt.is_edge(a, c, f, i)) fail(ErrorCode::Geometry, "polygon ring lost an edge");
    if (f->vertex(f->ccw(i)) != a) f = f->neighbor(i);  // f is now left of a->b
    if (f->info().nesting % 2 != 1) std::reverse(out.rings[r].begin(), out.rings[r].end());
  }
  return out;
}

}  // namespace versor
