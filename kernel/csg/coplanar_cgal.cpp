// Coplanar patch merging on exact meshes: corefinement cuts every face an
// intersection curve crosses into fans and slivers, and the pieces of one
// plane stay apart. Here they are grouped by exact predicates and each group
// is triangulated again, constrained Delaunay, in its own plane.
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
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
using IK = CGAL::Exact_predicates_inexact_constructions_kernel;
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

Patches find_patches(const ExactMesh& m, const Origins& from) {
  auto origin = [&](Face f) { return f.idx() < from.origin.size() ? from.origin[f] : kNone; };
  // Whether the faces on both sides of h are known to be (or not to be) in
  // one patch, without a test.
  auto known = [&](Face f, Face g, bool& same) {
    const std::uint32_t a = origin(f), b = origin(g);
    if (a == kNone || b == kNone) return false;
    same = a == b;
    return same || (a < from.split) == (b < from.split);
  };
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
        if (m.is_border(m.opposite(h))) continue;  // (an open mesh: no face across)
        const Face n = m.face(m.opposite(h));
        if (p.of[n] != kNone) continue;
        bool same = false;
        if (known(g, n, same) ? same : same_plane(m, h)) {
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
  // Both cut edges join a face of one patch to a face of the other, so u, v
  // and w lie in both planes, on the line where they meet: collinear.
  const EK::Point_3& u = m.point(m.source(cut[0]));
  const EK::Point_3& w = m.point(m.source(cut[1]));
  return CGAL::collinear_are_strictly_ordered_along_line(u, m.point(v), w);
}

struct FaceInfo {
  int nesting = -1;
};

using Rings = std::vector<std::vector<Vertex>>;

// The patch's boundary as rings of its kept vertices: each border halfedge
// (patch face on its left, another patch on its right) once, followed by
// turning around its target inside the patch. False when a ring has fewer
// than 3 kept vertices or the walk does not close. `seen` marks the
// halfedges walked (each belongs to one patch, so one vector serves all).
bool border_rings(const ExactMesh& m, const Patches& p, std::uint32_t patch,
                  const std::vector<char>& drop, std::vector<char>& seen, Rings& rings) {
  auto inside = [&](Halfedge h) { return p.of[m.face(m.opposite(h))] == patch; };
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
  return true;
}

template <class K, template <class...> class Triangulation, class... Tag>
using TriangulationOf =
    Triangulation<K,
                  CGAL::Triangulation_data_structure_2<
                      CGAL::Triangulation_vertex_base_with_info_2<Vertex, K>,
                      CGAL::Constrained_triangulation_face_base_2<
                          K, CGAL::Triangulation_face_base_with_info_2<FaceInfo, K>>>,
                  Tag...>;
// Constrained Delaunay (no slivers where there is a choice, which keeps
// rounding harmless), with the double kernel's cheap exact predicates when
// all points are doubles, else with the lazy exact kernel's.
using DoubleCdt = TriangulationOf<IK, CGAL::Constrained_Delaunay_triangulation_2,
                                  CGAL::No_constraint_intersection_tag>;
using ExactCdt = TriangulationOf<EK, CGAL::Constrained_Delaunay_triangulation_2,
                                 CGAL::No_constraint_intersection_tag>;

// The region the rings bound, triangulated in the plane with `point` giving
// each vertex's projection; the triangles wind as the patch does when
// `side` is POSITIVE. False, leaving `out` as it was, when the rings are
// not simple there.
template <class Cdt, class ToPoint>
bool triangulate_rings(const Rings& rings, ToPoint point, CGAL::Orientation side,
                       std::vector<Corners>& out) {
  Cdt cdt;
  std::vector<std::vector<typename Cdt::Vertex_handle>> handles;
  for (const auto& ring : rings) {
    auto& hs = handles.emplace_back();
    for (const Vertex v : ring) {
      const auto vh = cdt.insert(point(v));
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
  return out.size() > before;
}

// The patch triangulated again in the coordinate plane that drops `axis`,
// in which it is not seen edge-on (the exact orientation of its first face
// says so, and which way it winds there).
bool triangulate_patch(const ExactMesh& m, const Patches& p, std::uint32_t patch, int axis,
                       const Rings& rings, std::vector<Corners>& out) {
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  auto exact = [&](Vertex v) {
    const EK::Point_3& q = m.point(v);
    return EK::Point_2(q.cartesian(i), q.cartesian(j));
  };
  const Halfedge h0 = m.halfedge(p.faces[p.first[patch]]);
  const CGAL::Orientation side =
      CGAL::orientation(exact(m.source(h0)), exact(m.target(h0)), exact(m.target(m.next(h0))));
  if (side == CGAL::COLLINEAR) return false;
  // An exact point whose coordinates are all doubles (input points, and
  // intersections that land on one) has a point interval as approximation.
  const bool doubles = std::all_of(rings.begin(), rings.end(), [&](const auto& ring) {
    return std::all_of(ring.begin(), ring.end(), [&](Vertex v) {
      const auto& a = m.point(v).approx();
      return a.x().is_point() && a.y().is_point() && a.z().is_point();
    });
  });
  if (doubles) {
    return triangulate_rings<DoubleCdt>(
        rings,
        [&](Vertex v) {
          const auto& a = m.point(v).approx();
          return IK::Point_2(a.cartesian(i).inf(), a.cartesian(j).inf());
        },
        side, out);
  }
  return triangulate_rings<ExactCdt>(rings, exact, side, out);
}

// Projects along the axis the patch's normal points most along (its first
// face's, from the rounded coordinates; any axis the plane is not parallel
// to would do, and the exact orientation test rejects one it is).
bool retriangulate(const ExactMesh& m, const Patches& p, std::uint32_t patch,
                   const std::vector<char>& drop, std::vector<char>& seen,
                   std::vector<Corners>& out) {
  Rings rings;
  if (!border_rings(m, p, patch, drop, seen, rings)) return false;
  const Halfedge h = m.halfedge(p.faces[p.first[patch]]);
  auto approx = [&](Vertex v) {
    const auto& q = m.point(v).approx();
    return std::array<double, 3>{CGAL::to_double(q.x()), CGAL::to_double(q.y()),
                                 CGAL::to_double(q.z())};
  };
  const auto a = approx(m.source(h)), b = approx(m.target(h)), c = approx(m.target(m.next(h)));
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double n[3] = {std::fabs(u[1] * w[2] - u[2] * w[1]), std::fabs(u[2] * w[0] - u[0] * w[2]),
                       std::fabs(u[0] * w[1] - u[1] * w[0])};
  const int axis = n[0] >= n[1] && n[0] >= n[2] ? 0 : n[1] >= n[2] ? 1 : 2;
  return triangulate_patch(m, p, patch, axis, rings, out);
}

}  // namespace

Planes plane_patches(const ExactMesh& m) {
  return find_patches(m, {}).of;
}

Planes merge_coplanar_patches(ExactMesh& m, const Origins& from) {
  // (An open result, which corefinement can leave where operands touch at a
  // point, is reported by the checks after as it is: retriangulating its
  // patches assumes every edge has a face on both sides.)
  if (m.has_garbage() || m.is_empty() || !CGAL::is_closed(m)) return {};
  Patches p = find_patches(m, from);
  if (p.size() == m.number_of_faces()) return std::move(p.of);  // no two faces share a plane

  std::vector<char> frozen(p.size(), 0), drop, dirty, seen;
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
    seen.assign(m.number_of_halfedges(), 0);
    bool failed = false;
    for (std::uint32_t i = 0; i < p.size(); ++i) {
      made_first[i] = static_cast<std::uint32_t>(made.size());
      if (dirty[i] && !retriangulate(m, p, i, drop, seen, made)) {
        frozen[i] = 1;  // keep its faces, and every vertex it has
        failed = true;
      }
    }
    made_first[p.size()] = static_cast<std::uint32_t>(made.size());
    if (!failed) break;
  }

  ExactMesh out;
  Planes planes;
  std::vector<Vertex> index(m.number_of_vertices(), ExactMesh::null_vertex());
  auto vertex = [&](Vertex v) {
    if (index[v] == ExactMesh::null_vertex()) index[v] = out.add_vertex(m.point(v));
    return index[v];
  };
  auto add = [&](const Corners& t, std::uint32_t patch) {
    planes.push_back(patch);
    return out.add_face(vertex(t[0]), vertex(t[1]), vertex(t[2])) != ExactMesh::null_face();
  };
  // Patches in the order of their first face: nearby faces stay together.
  for (std::uint32_t i = 0; i < p.size(); ++i) {
    if (dirty[i]) {
      for (std::uint32_t k = made_first[i]; k < made_first[i + 1]; ++k)
        if (!add(made[k], i)) return std::move(p.of);
      continue;
    }
    for (std::uint32_t k = p.first[i]; k < p.first[i + 1]; ++k) {
      const Halfedge h = m.halfedge(p.faces[k]);
      if (!add({m.source(h), m.target(h), m.target(m.next(h))}, i)) return std::move(p.of);
    }
  }
  m = std::move(out);
  return planes;
}

}  // namespace versor::cgal
