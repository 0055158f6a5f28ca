// Coplanar patch merging on exact meshes: corefinement cuts every face an
// intersection curve crosses into fans and slivers, and the pieces of one
// plane stay apart. Here they are grouped by exact predicates and each group
// is triangulated again, constrained Delaunay, in its own plane.
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Projection_traits_xy_3.h>
#include <CGAL/Projection_traits_xz_3.h>
#include <CGAL/Projection_traits_yz_3.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "csg/exact_mesh.h"
#include "geometry/cdt_nesting.h"

namespace versor::cgal {
namespace {

using Vertex = ExactMesh::Vertex_index;
using Face = ExactMesh::Face_index;
using Halfedge = ExactMesh::Halfedge_index;
using Corners = std::array<Vertex, 3>;
constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

// Whether the faces on both sides of h lie in one plane and wind the same
// way (the far corners lie on opposite sides of the shared edge).
bool same_plane(const ExactMesh& m, Halfedge h) {
  const EK::Point_3& p = m.point(m.source(h));
  const EK::Point_3& q = m.point(m.target(h));
  const EK::Point_3& r = m.point(m.target(m.next(h)));
  const EK::Point_3& s = m.point(m.target(m.next(m.opposite(h))));
  return CGAL::orientation(p, q, r, s) == CGAL::COPLANAR &&
         CGAL::coplanar_orientation(p, q, r, s) == CGAL::NEGATIVE;
}

// The faces of a mesh grouped into patches, as compressed rows.
struct Patches {
  std::vector<std::uint32_t> of;     // face -> patch
  std::vector<std::uint32_t> first;  // patch -> its first row in `faces` (size patches + 1)
  std::vector<Face> faces;           // faces, patch by patch, in face order
  std::size_t size() const { return first.size() - 1; }
};

Patches find_patches(const ExactMesh& m) {
  Patches p;
  p.of.assign(m.number_of_faces(), kNone);
  std::vector<std::uint32_t> count;
  std::vector<Face> stack;
  for (const Face f : m.faces()) {
    if (p.of[f] != kNone) continue;
    const auto id = static_cast<std::uint32_t>(count.size());
    count.push_back(0);
    p.of[f] = id;
    stack.push_back(f);
    while (!stack.empty()) {
      const Face g = stack.back();
      stack.pop_back();
      ++count[id];
      for (const Halfedge h : CGAL::halfedges_around_face(m.halfedge(g), m)) {
        const Face n = m.face(m.opposite(h));
        if (p.of[n] == kNone && same_plane(m, h)) {
          p.of[n] = id;
          stack.push_back(n);
        }
      }
    }
  }
  p.first.assign(count.size() + 1, 0);
  for (std::size_t i = 0; i < count.size(); ++i) p.first[i + 1] = p.first[i] + count[i];
  p.faces.resize(m.number_of_faces());
  std::vector<std::uint32_t> at(p.first.begin(), p.first.end() - 1);
  for (const Face f : m.faces()) p.faces[at[p.of[f]]++] = f;
  return p;
}

// Whether the vertex can go: it lies inside one patch, or in the middle of a
// straight edge chain between exactly two patches. A vertex of a frozen
// patch (one that could not be retriangulated) stays.
bool droppable(const ExactMesh& m, const Patches& p, const std::vector<char>& frozen, Vertex v) {
  std::array<Halfedge, 2> cut{};
  int cuts = 0;
  for (const Halfedge h : CGAL::halfedges_around_target(m.halfedge(v), m)) {
    const std::uint32_t a = p.of[m.face(h)], b = p.of[m.face(m.opposite(h))];
    if (frozen[a]) return false;
    if (a != b) {
      if (cuts == 2) return false;
      cut[cuts++] = h;
    }
  }
  if (cuts == 0) return true;
  if (cuts != 2) return false;
  const EK::Point_3& u = m.point(m.source(cut[0]));
  const EK::Point_3& w = m.point(m.source(cut[1]));
  const EK::Point_3& x = m.point(v);
  return CGAL::collinear(u, x, w) && CGAL::collinear_are_strictly_ordered_along_line(u, x, w);
}

struct FaceInfo {
  int nesting = -1;
};

// The patch's region triangulated again in the projection `Traits` (one of
// the coordinate planes, in which the patch is not seen edge-on), through its
// kept boundary vertices only. False, leaving `out` as it was, when the
// boundary is not a set of simple rings there.
template <class Traits>
bool triangulate_patch(const ExactMesh& m, const Patches& p, std::uint32_t patch,
                       const std::vector<char>& drop, std::vector<Corners>& out) {
  using Vb = CGAL::Triangulation_vertex_base_with_info_2<Vertex, Traits>;
  using Fbb = CGAL::Triangulation_face_base_with_info_2<FaceInfo, Traits>;
  using Fb = CGAL::Constrained_triangulation_face_base_2<Traits, Fbb>;
  using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
  using Cdt =
      CGAL::Constrained_Delaunay_triangulation_2<Traits, Tds, CGAL::No_constraint_intersection_tag>;

  const Face f0 = p.faces[p.first[patch]];
  const Halfedge h0 = m.halfedge(f0);
  const CGAL::Orientation side = Traits().orientation_2_object()(
      m.point(m.source(h0)), m.point(m.target(h0)), m.point(m.target(m.next(h0))));
  if (side == CGAL::COLLINEAR) return false;

  // Each border halfedge (patch face on its left, another patch on its
  // right) once; rings are followed by turning around their target inside
  // the patch.
  auto inside = [&](Halfedge h) { return p.of[m.face(m.opposite(h))] == patch; };
  std::vector<char> seen(m.number_of_halfedges(), 0);
  std::vector<std::vector<Vertex>> rings;
  for (std::uint32_t i = p.first[patch]; i < p.first[patch + 1]; ++i) {
    for (const Halfedge start : CGAL::halfedges_around_face(m.halfedge(p.faces[i]), m)) {
      if (inside(start) || seen[start]) continue;
      auto& ring = rings.emplace_back();
      Halfedge h = start;
      std::size_t steps = 0;
      do {
        seen[h] = 1;
        if (!drop[m.target(h)]) ring.push_back(m.target(h));
        Halfedge n = m.next(h);
        while (inside(n)) {
          n = m.next(m.opposite(n));
          if (++steps > m.number_of_halfedges()) return false;
        }
        h = n;
      } while (h != start);
      if (ring.size() < 3) return false;
    }
  }

  Cdt cdt;
  std::vector<std::vector<typename Cdt::Vertex_handle>> handles;
  for (const auto& ring : rings) {
    auto& hs = handles.emplace_back();
    for (const Vertex v : ring) {
      const auto vh = cdt.insert(m.point(v));
      if (vh->info() != Vertex() && vh->info() != v) return false;  // two vertices, one point
      vh->info() = v;
      hs.push_back(vh);
    }
  }
  try {
    for (const auto& hs : handles)
      for (std::size_t i = 0; i < hs.size(); ++i)
        cdt.insert_constraint(hs[i], hs[(i + 1) % hs.size()]);
  } catch (const typename Cdt::Intersection_of_constraints_exception&) {
    return false;
  }
  // Every constraint must be one edge: a kept vertex on it would split it.
  for (const auto& hs : handles)
    for (std::size_t i = 0; i < hs.size(); ++i)
      if (!cdt.is_edge(hs[i], hs[(i + 1) % hs.size()])) return false;
  mark_nesting(cdt);
  const std::size_t before = out.size();
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (f->info().nesting % 2 != 1) continue;
    const Vertex a = f->vertex(0)->info(), b = f->vertex(1)->info(), c = f->vertex(2)->info();
    out.push_back(side == CGAL::POSITIVE ? Corners{a, b, c} : Corners{a, c, b});
  }
  if (out.size() == before) return false;
  return true;
}

// Projects along the axis the patch's normal points most along (its first
// face's, from the rounded coordinates; any axis the plane is not parallel
// to would do, and the exact orientation test rejects one it is).
bool retriangulate(const ExactMesh& m, const Patches& p, std::uint32_t patch,
                   const std::vector<char>& drop, std::vector<Corners>& out) {
  const Halfedge h = m.halfedge(p.faces[p.first[patch]]);
  auto approx = [&](Vertex v) {
    const EK::Point_3& q = m.point(v);
    return std::array<double, 3>{CGAL::to_double(q.x()), CGAL::to_double(q.y()),
                                 CGAL::to_double(q.z())};
  };
  const auto a = approx(m.source(h)), b = approx(m.target(h)), c = approx(m.target(m.next(h)));
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double n[3] = {std::fabs(u[1] * w[2] - u[2] * w[1]), std::fabs(u[2] * w[0] - u[0] * w[2]),
                       std::fabs(u[0] * w[1] - u[1] * w[0])};
  const int axis = n[0] >= n[1] && n[0] >= n[2] ? 0 : n[1] >= n[2] ? 1 : 2;
  switch (axis) {
    case 0:
      return triangulate_patch<CGAL::Projection_traits_yz_3<EK>>(m, p, patch, drop, out);
    case 1:
      return triangulate_patch<CGAL::Projection_traits_xz_3<EK>>(m, p, patch, drop, out);
    default:
      return triangulate_patch<CGAL::Projection_traits_xy_3<EK>>(m, p, patch, drop, out);
  }
}

}  // namespace

std::size_t merge_coplanar_patches(ExactMesh& m) {
  if (m.has_garbage() || m.is_empty()) return 0;
  const Patches p = find_patches(m);
  if (p.size() == m.number_of_faces()) return 0;  // no two faces share a plane

  std::vector<char> frozen(p.size(), 0), drop, dirty;
  std::vector<Corners> made;
  std::vector<std::uint32_t> made_first;  // patch -> first row in `made`, for dirty patches
  for (;;) {
    drop.assign(m.number_of_vertices(), 0);
    dirty.assign(p.size(), 0);
    for (const Vertex v : m.vertices()) {
      if (!droppable(m, p, frozen, v)) continue;
      drop[v] = 1;
      for (const Face f : CGAL::faces_around_target(m.halfedge(v), m)) dirty[p.of[f]] = 1;
    }
    made.clear();
    made_first.assign(p.size() + 1, 0);
    bool failed = false;
    for (std::uint32_t i = 0; i < p.size(); ++i) {
      made_first[i] = static_cast<std::uint32_t>(made.size());
      if (dirty[i] && !retriangulate(m, p, i, drop, made)) {
        frozen[i] = 1;  // keep its faces, and every vertex it has
        failed = true;
      }
    }
    made_first[p.size()] = static_cast<std::uint32_t>(made.size());
    if (!failed) break;
  }

  ExactMesh out;
  std::vector<Vertex> index(m.number_of_vertices(), ExactMesh::null_vertex());
  auto vertex = [&](Vertex v) {
    if (index[v] == ExactMesh::null_vertex()) index[v] = out.add_vertex(m.point(v));
    return index[v];
  };
  auto add = [&](const Corners& t) {
    return out.add_face(vertex(t[0]), vertex(t[1]), vertex(t[2])) != ExactMesh::null_face();
  };
  // Patches in the order of their first face: nearby faces stay together.
  for (std::uint32_t i = 0; i < p.size(); ++i) {
    if (dirty[i]) {
      for (std::uint32_t k = made_first[i]; k < made_first[i + 1]; ++k)
        if (!add(made[k])) return 0;
      continue;
    }
    for (std::uint32_t k = p.first[i]; k < p.first[i + 1]; ++k) {
      const Halfedge h = m.halfedge(p.faces[k]);
      if (!add({m.source(h), m.target(h), m.target(m.next(h))})) return 0;
    }
  }
  const std::size_t removed = m.number_of_faces() - out.number_of_faces();
  m = std::move(out);
  return removed;
}

}  // namespace versor::cgal
