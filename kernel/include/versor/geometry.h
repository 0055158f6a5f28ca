// Primitive shapes as meshes and polygons, in their own frames, and the
// extrusions that turn polygons into solids. Every mesh returned here is
// closed, 2-manifold and wound counter-clockwise seen from outside.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <versor/budget.h>
#include <versor/mesh.h>
#include <versor/polygon.h>
#include <versor/vec.h>

namespace versor {

// How finely curves are cut, as OpenSCAD's $fn, $fa, $fs: fn > 0 fixes the
// segment count of a full circle (truncated to an integer); otherwise
// tol > 0 asks for the fewest segments whose chord stays within tol of the
// true circle; otherwise ceil(max(min(360/fa, 2πr/fs), 5)).
struct Resolution {
  double fn = 0;
  double fa = 12;  // degrees
  double fs = 2;   // length
  double tol = 0;  // maximum chord error (sagitta), length
};

// The most segments any curve may get, and the most triangles one primitive
// or extrusion may make; more is an error, not a hang or a memory bomb.
inline constexpr int kMaxSegments = 100000;
inline constexpr std::size_t kMaxPrimitiveTriangles = 20'000'000;

// Segments of a full circle of radius r (at least 3); throws
// Error(InvalidArgument) for fn in (0, 3) or above kMaxSegments, fa, fs or
// tol not positive where used, or non-finite values.
int circle_segments(double r, const Resolution& res);

// Which regular polygon stands for a circle: inscribed (vertices on the
// circle, OpenSCAD's choice) or circumscribed (edges touch it: use it for
// holes that a pin of radius r must fit through).
enum class Fit { Inner, Outer };

// @name 2D, about the origin, counter-clockwise
// Regular polygon for the circle of radius r, first vertex on +x.
Polygon2 circle_polygon(double r, int segments, Fit fit = Fit::Inner);
Polygon2 square_polygon(Vec2 size, bool center);

// @name 3D
// Box with a corner at the origin, or centered on it. size > 0.
Mesh cube_mesh(Vec3 size, bool center);
// OpenSCAD's sphere: `segments` around, (segments + 1) / 2 rings at polar
// angles 180°·(i + ½)/rings, flat polygon caps top and bottom.
Mesh sphere_mesh(double r, int segments);
// Cone frustum from z = 0 (radius r1) to z = h (radius r2); one radius may
// be 0 for an apex. center puts it from -h/2 to h/2.
Mesh cylinder_mesh(double h, double r1, double r2, int segments, bool center);
// The faces of cube_mesh and of cylinder_mesh with two caps as convex planar
// polygons (indices into the mesh's vertices, counter-clockwise seen from
// outside), each corner joining exactly three of them. The boolean engine
// keeps such faces exactly planar wherever the solid is placed (it snaps
// their planes, not their corners); the triangles alone could not say that
// a frustum's side quads are flat.
using PlanarFaces = std::vector<std::vector<std::uint32_t>>;
PlanarFaces cube_faces();
PlanarFaces cylinder_faces(int segments);  // both radii positive

// The circle of radius r (minor_segments) at distance R from the z axis,
// swept round it in major_segments steps. Requires R > r > 0.
Mesh torus_mesh(double R, double r, int major_segments, int minor_segments);
// A polyhedron from points and faces (0-based indices, each face a polygon
// wound counter-clockwise seen from outside). Validated: throws
// Error(Geometry) naming the first bad face (1-based, as scripts count) for
// an index out of range, a repeated index, a face with fewer than 3 points,
// an open or non-manifold edge, inconsistent or inward orientation. Checks
// the budget every few thousand faces and inside a large face's
// triangulation (Error(Limit)).
Mesh polyhedron_mesh(const std::vector<Vec3>& points,
                     const std::vector<std::vector<std::uint32_t>>& faces,
                     const Budget& budget = {});

// @name Extrusions (the budget is checked while the polygon is triangulated
// and the layers are stacked: Error(Limit))
struct LinearExtrude {
  double height = 1;
  bool center = false;  // z from -h/2 to h/2 instead of 0 to h
  double twist = 0;     // degrees over the height; positive turns clockwise seen from +z
  // 1..kMaxSegments; none: 1 without twist, else from the twist and the resolution.
  std::optional<int> slices;
  Vec2 scale{1, 1};       // top size relative to the bottom, > 0
  Resolution resolution;  // for the default slice count of a twist
};
// Slices actually used for a polygon (OpenSCAD's rule for twists: enough
// that no slice turns its outermost point further than a segment would).
int extrude_slices(const Polygon2& p, const LinearExtrude& options);
Mesh linear_extrude(const Polygon2& p, const LinearExtrude& options, const Budget& budget = {});

struct RotateExtrude {
  double angle = 360;  // degrees, in (0, 360]; negative sweeps the other way
  Resolution resolution;
};
// The polygon's x is the distance from the z axis and its y becomes z. The
// polygon must lie in x >= 0; points on the axis are shared, not repeated.
// A full turn has no caps; a partial one has the polygon at both ends.
Mesh rotate_extrude(const Polygon2& p, const RotateExtrude& options, const Budget& budget = {});

}  // namespace versor
