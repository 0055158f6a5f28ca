// Private to meshops/: the OpenMesh mesh types the operations run on, and
// exact conversions between them and the kernel's Mesh. Included only by
// meshops/*.cpp; OpenMesh types never reach a public header.
#pragma once

#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <cstdint>
#include <string>
#include <vector>

#include <versor/mesh.h>

#include "meshops/require.h"

namespace versor::meshops_detail {

// Double-precision points (the kernel's coordinates pass through unchanged),
// and the status flags decimation needs.
struct Traits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
  VertexAttributes(OpenMesh::Attributes::Status);
  EdgeAttributes(OpenMesh::Attributes::Status);
  HalfedgeAttributes(OpenMesh::Attributes::PrevHalfedge);
  FaceAttributes(OpenMesh::Attributes::Status | OpenMesh::Attributes::Normal);
};
// OpenMesh's triangle mesh with its own collapse check. The Decimater calls
// mesh.is_collapse_ok() on its mesh type, so this one is found first:
// OpenMesh 9's TriConnectivity::is_collapse_ok allocates and compares
// property names on every call, which made decimation spend most of its
// time there (measured with perf on a 1M-triangle sphere). This checks the
// same conditions with a stamped mark per vertex.
class TriMesh : public OpenMesh::TriMesh_ArrayKernelT<Traits> {
 public:
  // May the edge v0 -> v1 collapse into v1 without breaking the manifold?
  // Not when either end or the edge is deleted, when a triangle beside the
  // edge would be left with two boundary edges, when the two vertices
  // opposite the edge coincide, when the one-rings of v0 and v1 share a
  // vertex other than those opposite the edge (the link condition), or
  // when both ends are on a boundary the edge is not part of.
  bool is_collapse_ok(HalfedgeHandle v0v1);

 private:
  std::vector<std::uint32_t> mark_;  // mark_[v] == stamp_: in v1's one-ring
  std::uint32_t stamp_ = 0;
};
using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<Traits>;

// Vertex i becomes OpenMesh vertex i and triangle j face j, corners in the
// same (counter-clockwise) order. Throws Error(Geometry) when OpenMesh
// refuses a face (a vertex whose faces form two fans, which the edge check
// of check_manifold does not see).
TriMesh to_trimesh(const Mesh& m, const std::string& what);
// Vertices and faces in OpenMesh's index order (deleted ones skipped);
// polygons of a PolyMesh are split into triangles.
Mesh from_openmesh(const TriMesh& t);
Mesh from_openmesh(const PolyMesh& p);

}  // namespace versor::meshops_detail
