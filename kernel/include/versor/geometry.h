// Primitive shapes as meshes and polygons, in their own frames.
#pragma once

#include <versor/mesh.h>
#include <versor/polygon.h>
#include <versor/vec.h>

namespace versor {

// How finely curves are cut, as OpenSCAD's $fn, $fa, $fs: fn > 0 fixes the
// segment count of a full circle; otherwise ceil(max(min(360/fa, 2πr/fs), 5)).
struct Resolution {
  double fn = 0;
  double fa = 12;  // degrees
  double fs = 2;   // length
};

// Segments of a full circle of radius r; throws Error(InvalidArgument) for
// fn in (0, 3), fa or fs not positive, or non-finite values.
int circle_segments(double r, const Resolution& res);

// Box with a corner at the origin, or centered on it. size > 0.
Mesh cube_mesh(Vec3 size, bool center);
// Regular polygon inscribed in the circle of radius r about the origin,
// first vertex at (r, 0), counter-clockwise.
Polygon2 circle_polygon(double r, int segments);

struct LinearExtrude {
  double height = 1;
  bool center = false;  // z from -h/2 to h/2 instead of 0 to h
};
// Straight prism over the polygon: closed, outward, caps triangulated exactly.
Mesh linear_extrude(const Polygon2& p, const LinearExtrude& options);

}  // namespace versor
