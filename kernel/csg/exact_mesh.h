// The exact mesh behind a Solid (private; include only from CGAL .cpp files
// of csg/): a Surface_mesh with Epeck points, and the clean-up applied to
// every corefinement result.
#pragma once

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace versor::cgal {

using EK = CGAL::Exact_predicates_exact_constructions_kernel;
using ExactMesh = CGAL::Surface_mesh<EK::Point_3>;

// Plane patches: `plane[f]` names the patch of face f, a maximal set of
// edge-adjacent faces lying in one exact plane and winding the same way (two
// adjacent faces with different ids are known not to be coplanar). Kept with
// every Solid, so later operations need not test those edges again.
using Planes = std::vector<std::uint32_t>;

// The patches of a mesh, by exact predicates on every edge.
Planes plane_patches(const ExactMesh& m);

// Where each face of a corefinement result was cut from: `origin[f]` is the
// plane id of its input face, offset by the first operand's patch count
// (`split`) for the second operand's. Faces of one origin share a plane;
// adjacent faces of one operand with different origins do not, so only the
// edges where the operands meet are tested.
struct Origins {
  std::vector<std::uint32_t> origin;
  std::uint32_t split = 0;
};

// Merges the faces of each patch and retriangulates it with a constrained
// triangulation in that plane (Delaunay when its points are all doubles).
// Vertices inside a patch are dropped, and so are vertices in the middle of
// a straight edge between exactly two patches (dropped from both, so no
// T-junction appears); every other vertex stays. Only predicates are
// evaluated (no new points), so the solid is unchanged exactly. The mesh
// must be a closed, triangulated 2-manifold without garbage (as corefinement
// leaves it); returns the plane patches of the result.
Planes merge_coplanar_patches(ExactMesh& m, const Origins& from);

}  // namespace versor::cgal
