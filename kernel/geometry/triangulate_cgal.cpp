// Polygon triangulation with CGAL's constrained Delaunay triangulation. The
// only translation unit of geometry/ that includes CGAL.
#include <versor/error.h>
#include <versor/polygon.h>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

namespace versor {
namespace {

constexpr std::uint32_t kNoIndex = std::numeric_limits<std::uint32_t>::max();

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

// Flood-fill nesting levels from the infinite face, crossing one ring (a
// constrained edge) per level.
void mark_nesting(Cdt& cdt) {
  std::deque<Cdt::Edge> border;
  auto fill = [&](Cdt::Face_handle start, int level) {
    if (start->info().nesting != -1) return;
    std::deque<Cdt::Face_handle> queue{start};
    start->info().nesting = level;
    while (!queue.empty()) {
      const Cdt::Face_handle f = queue.front();
      queue.pop_front();
      for (int i = 0; i < 3; ++i) {
        const Cdt::Face_handle g = f->neighbor(i);
        if (g->info().nesting != -1) continue;
        if (cdt.is_constrained(Cdt::Edge(f, i))) {
          border.emplace_back(f, i);
        } else {
          g->info().nesting = level;
          queue.push_back(g);
        }
      }
    }
  };
  fill(cdt.infinite_face(), 0);
  while (!border.empty()) {
    const Cdt::Edge e = border.front();
    border.pop_front();
    const Cdt::Face_handle g = e.first->neighbor(e.second);
    if (g->info().nesting == -1) fill(g, e.first->info().nesting + 1);
  }
}

}  // namespace

std::vector<Triangle> triangulate(const Polygon2& p) {
  Cdt cdt;
  std::uint32_t index = 0;
  for (std::size_t r = 0; r < p.rings.size(); ++r) {
    const auto& ring = p.rings[r];
    if (ring.size() < 3) {
      fail(ErrorCode::Geometry,
           "polygon ring " + std::to_string(r + 1) + " has fewer than 3 points");
    }
    std::vector<Cdt::Vertex_handle> handles;
    handles.reserve(ring.size());
    for (Vec2 v : ring) {
      if (!std::isfinite(v.x) || !std::isfinite(v.y)) {
        fail(ErrorCode::Geometry, "polygon point " + std::to_string(index + 1) + " is not finite");
      }
      const Cdt::Vertex_handle h = cdt.insert(K::Point_2(v.x, v.y));
      if (h->info().index != kNoIndex) {
        fail(ErrorCode::Geometry, "polygon repeats the point (" + format_number(v.x) + ", " +
                                      format_number(v.y) + ") (points " +
                                      std::to_string(h->info().index + 1) + " and " +
                                      std::to_string(index + 1) + ")");
      }
      h->info().index = index++;
      handles.push_back(h);
    }
    for (std::size_t i = 0; i < handles.size(); ++i) {
      cdt.insert_constraint(handles[i], handles[(i + 1) % handles.size()]);
    }
  }
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) {
    if (v->info().index == kNoIndex) {
      fail(ErrorCode::Geometry, "polygon edges cross near (" + format_number(v->point().x()) +
                                    ", " + format_number(v->point().y()) + ")");
    }
  }
  mark_nesting(cdt);
  std::vector<Triangle> out;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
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

}  // namespace versor
