// Evaluation: a shape's tree flattened to geometry in world coordinates.
#pragma once

#include <versor/csg.h>
#include <versor/mesh.h>
#include <versor/polygon.h>
#include <versor/shape.h>

namespace versor {

// The solid of a 3D shape; throws Error(InvalidArgument) for a 2D shape.
Mesh to_mesh(const Shape& s);
// The exact solid of a 3D shape (booleans stay exact up to here).
Solid to_solid(const Shape& s);
// The region of a 2D shape in the z = 0 plane; throws for a 3D shape.
Polygon2 to_polygon(const Shape& s);

}  // namespace versor
