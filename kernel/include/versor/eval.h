// Evaluation: a shape's tree flattened to geometry in world coordinates,
// under a budget (versor/budget.h; the default limits nothing). An error
// found here that has no site yet gets the site of the shape whose node
// failed (Shape::site()).
#pragma once

#include <versor/budget.h>
#include <versor/csg.h>
#include <versor/mesh.h>
#include <versor/polygon.h>
#include <versor/shape.h>

namespace versor {

// The solid of a 3D shape; throws Error(InvalidArgument) for a 2D shape.
Mesh to_mesh(const Shape& s, const Budget& budget = {});
// The exact solid of a 3D shape (booleans stay exact up to here).
Solid to_solid(const Shape& s, const Budget& budget = {});
// volume(to_mesh(s)), without making the mesh where the solid is a boolean's
// exact result (summed over its faces).
double volume_of(const Shape& s, const Budget& budget = {});
// The region of a 2D shape in the z = 0 plane; throws for a 3D shape.
Polygon2 to_polygon(const Shape& s, const Budget& budget = {});

}  // namespace versor
