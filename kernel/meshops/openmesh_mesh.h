// Private to meshops/: the OpenMesh mesh types the operations run on, and
// exact conversions between them and the kernel's Mesh. Included only by
// meshops/*.cpp; OpenMesh types never reach a public header.
#pragma once

#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <string>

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
using TriMesh = OpenMesh::TriMesh_ArrayKernelT<Traits>;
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
