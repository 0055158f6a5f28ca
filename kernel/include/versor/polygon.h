// Planar polygons with holes, in the z = 0 plane.
#pragma once

#include <vector>

#include <versor/mesh.h>
#include <versor/vec.h>

namespace versor {

// Rings are closed implicitly (the last point joins the first). Outer rings
// wind counter-clockwise, holes clockwise.
struct Polygon2 {
  std::vector<std::vector<Vec2>> rings;
};

double signed_area(const std::vector<Vec2>& ring);
double area(const Polygon2& p);  // outer rings count positive, holes negative
std::size_t point_count(const Polygon2& p);

// The polygon under an affine map that keeps the z = 0 plane (only the x and
// y rows are used); rings are reversed when the map mirrors, so outer rings
// stay counter-clockwise.
Polygon2 transformed(const Polygon2& p, const Mat4& map);

// Triangles of the polygon's interior (even-odd nesting of the rings), by
// index into the rings' points taken in order, counter-clockwise, using only
// the polygon's own points. Robust with holes (CGAL constrained Delaunay).
// Throws Error(Geometry) when rings cross or repeat a point.
std::vector<Triangle> triangulate(const Polygon2& p);

}  // namespace versor
