// Planar polygons with holes, in the z = 0 plane.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <vector>

#include <versor/budget.h>
#include <versor/mesh.h>
#include <versor/vec.h>

namespace versor {

struct Box2 {
  Vec2 min{}, max{};
  bool empty = true;
};

// Rings are closed implicitly (the last point joins the first). Outer rings
// wind counter-clockwise, holes clockwise (normalized() makes it so).
struct Polygon2 {
  std::vector<std::vector<Vec2>> rings;
};

double signed_area(const std::vector<Vec2>& ring);
double area(const Polygon2& p);  // outer rings count positive, holes negative
std::size_t point_count(const Polygon2& p);
Box2 bounds(const Polygon2& p);

// The polygon under an affine map that keeps the z = 0 plane (only the x and
// y rows are used); rings are reversed when the map mirrors, so outer rings
// stay counter-clockwise.
Polygon2 transformed(const Polygon2& p, const Mat4& map);

// The region is the even-odd nesting of the rings: a ring inside an odd
// number of others is a hole. Throws Error(Geometry) when rings cross, touch
// (a point on another edge, or a point repeated) or have fewer than 3 points,
// with a message giving the place.
//
// Both check the budget every few thousand points, constraints and faces
// (a polygon of a million points takes seconds): Error(Limit) past it.
//
// normalized(): the same rings, each wound the way its nesting says (outer
// counter-clockwise, holes clockwise).
Polygon2 normalized(const Polygon2& p, const Budget& budget = {});
// triangulate(): triangles of the region, by index into the rings' points
// taken in order, counter-clockwise, using only the polygon's own points.
// Robust with holes (CGAL constrained Delaunay).
std::vector<Triangle> triangulate(const Polygon2& p, const Budget& budget = {});

// Triangles of the region bounded by `edges` (pairs of indices into
// `points`, closed curves that may meet at points, as the boundary of a
// planar region with holes and pinches), counter-clockwise: the faces of the
// constrained Delaunay triangulation inside an odd number of curves. None
// when the edges cross, an edge passes through a point, or two points
// coincide.
std::optional<std::vector<Triangle>> triangulate_edges(
    const std::vector<Vec2>& points, const std::vector<std::array<std::uint32_t, 2>>& edges);

// Triangles of one planar (or nearly planar) polygon face of a 3D mesh, given
// as indices into `points`, projected on the plane of its Newell normal;
// returned with the face's own indices and its winding. Throws
// Error(Geometry) for a face with a zero normal (collinear points) or that
// crosses itself; checks the budget as triangulate() does.
std::vector<Triangle> triangulate_face(const std::vector<Vec3>& points,
                                       std::span<const std::uint32_t> face,
                                       const Budget& budget = {});

}  // namespace versor
