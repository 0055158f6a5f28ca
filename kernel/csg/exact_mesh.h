// The exact mesh behind a Solid (private; include only from CGAL .cpp files
// of csg/): a Surface_mesh with Epeck points, and the clean-up applied to
// every corefinement result.
#pragma once

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cstddef>

namespace versor::cgal {

using EK = CGAL::Exact_predicates_exact_constructions_kernel;
using ExactMesh = CGAL::Surface_mesh<EK::Point_3>;

// Merges the faces of each set of edge-adjacent triangles lying in one exact
// plane (a patch) and retriangulates the patch with a constrained Delaunay
// triangulation in that plane. Vertices inside a patch are dropped, and so
// are vertices in the middle of a straight edge between exactly two patches
// (dropped from both, so no T-junction appears); every other vertex stays.
// Only predicates are evaluated (no new points), so the solid is unchanged
// exactly. The mesh must be a closed, triangulated 2-manifold without
// garbage (as corefinement leaves it); returns the number of faces removed.
std::size_t merge_coplanar_patches(ExactMesh& m);

}  // namespace versor::cgal
