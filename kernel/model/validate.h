// Geometric validity checks that need CGAL (private to the kernel; the
// implementation is the only CGAL translation unit of model/).
#pragma once

#include <cstddef>

#include <versor/mesh.h>

namespace versor {

struct SelfIntersections {
  std::size_t pairs =
      0;          // pairs of triangles that intersect other than along shared edges/vertices
  Vec3 sample{};  // the centroid of one triangle of the first pair
};

// The mesh must be a closed 2-manifold by index (check_manifold().ok()).
SelfIntersections find_self_intersections(const Mesh& m);

}  // namespace versor
