// Kernel Mesh <-> OpenMesh, exactly: same coordinates, same vertex order,
// same corner order (so the same orientation).
#include <versor/error.h>

#include <algorithm>
#include <vector>

#include "meshops/openmesh_mesh.h"

namespace versor::meshops_detail {
namespace {

Vec3 point_of(const OpenMesh::Vec3d& p) {
  return {p[0], p[1], p[2]};
}

// The vertices of `mesh` in index order, skipping deleted ones; `index`
// maps an OpenMesh vertex to its position in the result.
template <class M>
std::vector<Vec3> vertices_of(const M& mesh, std::vector<std::uint32_t>& index) {
  std::vector<Vec3> out;
  out.reserve(mesh.n_vertices());
  index.assign(mesh.n_vertices(), 0);
  for (auto v : mesh.vertices()) {
    index[v.idx()] = static_cast<std::uint32_t>(out.size());
    out.push_back(point_of(mesh.point(v)));
  }
  return out;
}

}  // namespace

bool TriMesh::is_collapse_ok(HalfedgeHandle v0v1) {
  if (status(edge_handle(v0v1)).deleted()) return false;
  const HalfedgeHandle v1v0 = opposite_halfedge_handle(v0v1);
  const VertexHandle v0 = to_vertex_handle(v1v0), v1 = to_vertex_handle(v0v1);
  if (status(v0).deleted() || status(v1).deleted()) return false;
  // The vertex opposite the edge in the triangle on each side (none on a
  // boundary side); such a triangle must keep an interior edge.
  auto opposite = [&](HalfedgeHandle h, VertexHandle& apex) {
    if (is_boundary(h)) return true;
    const HalfedgeHandle a = next_halfedge_handle(h), b = next_halfedge_handle(a);
    apex = to_vertex_handle(a);
    return !(is_boundary(opposite_halfedge_handle(a)) && is_boundary(opposite_halfedge_handle(b)));
  };
  VertexHandle vl, vr;
  if (!opposite(v0v1, vl) || !opposite(v1v0, vr)) return false;
  if (vl == vr) return false;
  if (mark_.size() < n_vertices()) mark_.resize(n_vertices(), 0);
  if (++stamp_ == 0) {  // wrapped: start the marks afresh
    std::fill(mark_.begin(), mark_.end(), 0);
    stamp_ = 1;
  }
  for (VertexHandle w : vv_range(v1)) mark_[w.idx()] = stamp_;
  for (VertexHandle w : vv_range(v0)) {
    if (mark_[w.idx()] == stamp_ && w != vl && w != vr) return false;
  }
  return !(is_boundary(v0) && is_boundary(v1) && !is_boundary(v0v1) && !is_boundary(v1v0));
}

void require_closed_manifold(const Mesh& m, const std::string& what) {
  if (m.triangles.empty()) fail(ErrorCode::Geometry, what + " needs a mesh, this one is empty");
  const ManifoldReport r = check_manifold(m);
  if (!r.ok()) {
    fail(ErrorCode::Geometry,
         what + " needs a closed 2-manifold (repair() may help): " + r.describe());
  }
}

TriMesh to_trimesh(const Mesh& m, const std::string& what) {
  TriMesh t;
  t.reserve(m.vertices.size(), 3 * m.triangles.size() / 2, m.triangles.size());
  for (const Vec3& v : m.vertices) t.add_vertex({v.x, v.y, v.z});
  for (std::size_t i = 0; i < m.triangles.size(); ++i) {
    const Triangle& tri = m.triangles[i];
    const auto f = t.add_face(TriMesh::VertexHandle(static_cast<int>(tri[0])),
                              TriMesh::VertexHandle(static_cast<int>(tri[1])),
                              TriMesh::VertexHandle(static_cast<int>(tri[2])));
    if (!f.is_valid()) {
      fail(ErrorCode::Geometry, what + " needs a 2-manifold: triangle " + std::to_string(i) +
                                    " meets the others at a non-manifold vertex near " +
                                    to_string(m.vertices[tri[0]]));
    }
  }
  return t;
}

Mesh from_openmesh(const TriMesh& t) {
  Mesh m;
  std::vector<std::uint32_t> index;
  m.vertices = vertices_of(t, index);
  m.triangles.reserve(t.n_faces());
  for (auto f : t.faces()) {
    Triangle tri{};
    int k = 0;
    for (auto v : t.fv_ccw_range(f)) tri[k++] = index[v.idx()];
    m.triangles.push_back(tri);
  }
  return m;
}

Mesh from_openmesh(const PolyMesh& p) {
  Mesh m;
  std::vector<std::uint32_t> index;
  m.vertices = vertices_of(p, index);
  std::vector<std::uint32_t> face;
  for (auto f : p.faces()) {
    face.clear();
    for (auto v : p.fv_ccw_range(f)) face.push_back(index[v.idx()]);
    if (face.size() == 4) {
      // A quad (all of Catmull–Clark's output) splits along its shorter
      // diagonal, which keeps the triangles closer to the curved surface.
      const auto& x = m.vertices;
      const double d02 = norm(x[face[2]] - x[face[0]]), d13 = norm(x[face[3]] - x[face[1]]);
      if (d13 < d02) {
        m.triangles.push_back({face[1], face[2], face[3]});
        m.triangles.push_back({face[1], face[3], face[0]});
        continue;
      }
    }
    for (std::size_t k = 1; k + 1 < face.size(); ++k) {
      m.triangles.push_back({face[0], face[k], face[k + 1]});
    }
  }
  return m;
}

}  // namespace versor::meshops_detail
