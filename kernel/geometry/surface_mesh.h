// Conversions between the kernel's Mesh and CGAL Surface_mesh, for the few
// translation units that use CGAL (private; include only from .cpp files).
#pragma once

#include <CGAL/Surface_mesh.h>

#include <array>
#include <vector>

#include <versor/error.h>
#include <versor/mesh.h>

namespace versor::cgal {

// A Surface_mesh with the mesh's vertices (converted exactly) and triangles;
// returns false when a triangle cannot be added (not a 2-manifold).
template <class Point>
bool to_surface_mesh(const Mesh& m, CGAL::Surface_mesh<Point>& sm) {
  using SM = CGAL::Surface_mesh<Point>;
  sm.reserve(static_cast<typename SM::size_type>(m.vertices.size()),
             static_cast<typename SM::size_type>(3 * m.triangles.size() / 2),
             static_cast<typename SM::size_type>(m.triangles.size()));
  std::vector<typename SM::Vertex_index> v;
  v.reserve(m.vertices.size());
  for (const Vec3& p : m.vertices) v.push_back(sm.add_vertex(Point(p.x, p.y, p.z)));
  for (const Triangle& t : m.triangles) {
    if (sm.add_face(v[t[0]], v[t[1]], v[t[2]]) == SM::null_face()) return false;
  }
  return true;
}

// The triangles of a triangulated Surface_mesh, with each coordinate passed
// through `to_double`; Error(Geometry) for a face that is not a triangle.
template <class Point, class ToDouble>
Mesh from_surface_mesh(const CGAL::Surface_mesh<Point>& sm, ToDouble to_double) {
  Mesh m;
  std::vector<std::uint32_t> index(sm.number_of_vertices() + sm.number_of_removed_vertices());
  m.vertices.reserve(sm.number_of_vertices());
  for (const auto v : sm.vertices()) {
    index[v] = static_cast<std::uint32_t>(m.vertices.size());
    const Point& p = sm.point(v);
    m.vertices.push_back({to_double(p.x()), to_double(p.y()), to_double(p.z())});
  }
  m.triangles.reserve(sm.number_of_faces());
  for (const auto f : sm.faces()) {
    std::array<std::uint32_t, 3> t{};
    int i = 0;
    for (const auto v : CGAL::vertices_around_face(sm.halfedge(f), sm)) {
      if (i < 3) t[i] = index[v];
      ++i;
    }
    if (i != 3)
      fail(ErrorCode::Geometry, "a face with " + std::to_string(i) + " corners is not a triangle");
    m.triangles.push_back(t);
  }
  return m;
}

}  // namespace versor::cgal
