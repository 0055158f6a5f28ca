// Geometric validity checks that need CGAL (private to the kernel;
// geometry/validate_cgal.cpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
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
// The pairs (f, g), f <= g, of triangles that meet other than along what they
// share, by CGAL's exact predicates and its rules (a degenerate triangle is
// the pair (f, f)): a tree of the triangles' boxes finds the candidates,
// in parallel, and the budget is checked every few hundred of them, so one
// large mesh stops at a deadline too. Sorted, degenerate triangles first.
std::vector<std::pair<std::uint32_t, std::uint32_t>> self_intersecting_pairs(
    const Mesh& m, const Budget& budget = {});
// Their count, and the centroid of the first pair's first triangle.
SelfIntersections find_self_intersections(const Mesh& m, const Budget& budget = {});

// The same pairs found by CGAL's own self_intersections (for tests: the
// oracle the above is compared with; one call no budget can stop).
std::vector<std::pair<std::uint32_t, std::uint32_t>> cgal_self_intersecting_pairs(const Mesh& m);

// Collapses needles (an edge shorter than `tolerance` and 4 times shorter
// than the longest) onto an endpoint and flips caps (an angle over 160°,
// height under `tolerance`) with CGAL's experimental
// remove_almost_degenerate_faces; no point is made or moved. The mesh must
// be a closed 2-manifold; false when some could not be removed. The budget
// is checked before every change, and the changes are bounded (64 triangles
// made per triangle given, and 1,024 more), so it ends even where changes
// undo each other.
bool remove_almost_degenerate_faces(Mesh& m, double tolerance, const Budget& budget = {});
// The same for the listed triangles only.
bool remove_almost_degenerate_faces(Mesh& m, double tolerance,
                                    const std::vector<std::uint32_t>& triangles,
                                    const Budget& budget = {});

}  // namespace versor
