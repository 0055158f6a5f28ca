// Geometric validity checks that need CGAL (private to the kernel;
// geometry/validate_cgal.cpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <versor/budget.h>
#include <versor/mesh.h>

namespace versor {

struct SelfIntersections {
  std::size_t pairs =
      0;          // pairs of triangles that intersect other than along shared edges/vertices
  Vec3 sample{};  // the centroid of one triangle of the first pair
};

// The mesh must be a closed 2-manifold by index (check_manifold().ok()).
// Parts whose boxes are apart (each connected part of the mesh, grown by the
// parts whose boxes touch it) are tested on their own, in parallel, and the
// budget is checked between them: a thousand disjoint spheres are a thousand
// small tests, and a deadline stops them.
SelfIntersections find_self_intersections(const Mesh& m, const Budget& budget = {});

// Collapses needles (an edge shorter than `tolerance` and 4 times shorter
// than the longest) onto an endpoint and flips caps (an angle over 160°,
// height under `tolerance`) with CGAL's experimental
// remove_almost_degenerate_faces; no point is made or moved. The mesh must
// be a closed 2-manifold; false when some could not be removed.
bool remove_almost_degenerate_faces(Mesh& m, double tolerance);
// The same for the listed triangles only.
bool remove_almost_degenerate_faces(Mesh& m, double tolerance,
                                    const std::vector<std::uint32_t>& triangles);

}  // namespace versor
