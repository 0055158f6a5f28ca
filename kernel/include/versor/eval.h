// Evaluation: a shape's tree flattened to geometry in world coordinates.
#pragma once

#include <versor/mesh.h>
#include <versor/polygon.h>
#include <versor/shape.h>

namespace versor {

// The solid of a 3D shape; throws Error(InvalidArgument) for a 2D shape.
Mesh to_mesh(const Shape& s);
// The region of a 2D shape in the z = 0 plane; throws for a 3D shape.
Polygon2 to_polygon(const Shape& s);

}  // namespace versor
