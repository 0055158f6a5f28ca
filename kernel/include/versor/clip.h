// 2D booleans and offsets of polygons with holes (Clipper, Debian's
// libpolyclipping, behind this interface: no Clipper type appears here).
//
// Coordinates are scaled by a power of two (kClipScale) to Clipper's
// integers and back, so results are multiples of 1/kClipScale (points where
// edges cross are rounded to that grid) and round trips of integer or dyadic
// input are exact. Coordinates must satisfy |x|, |y| < 2^33 (8589934592), so
// the scaled integers stay exact in a double (Clipper itself takes ~2^62).
//
// Two exceptions keep results acceptable to triangulate():
// - Where rings of a result would meet at a point (two squares sharing a
//   corner, a hole touching its outer ring), every filled sector there but
//   the widest is cut off by a chord four float units in the last place
//   (2^-21 of the point's magnitude) from the point, so that a file's float
//   rounding keeps the two new corners apart; less where edges are short
//   or another edge is near, never under 1/8 of a grid unit (2^-23). The
//   area cut is below d²/2. A hole touching its outer ring thus opens into
//   a bay.
// - Where Clipper's rounding leaves edges crossing next to a vertex
//   (degenerate input: many collinear or nearly touching edges), the edges
//   near the vertex are snapped through it, moving them by a few grid units
//   at most.
#pragma once

#include <vector>

#include <versor/csg.h>
#include <versor/polygon.h>

namespace versor {

inline constexpr double kClipScale = 1 << 20;  // 2^20: ~1e-6 resolution, |x| < 2^33 range

// Union / intersection of all operands, or the first minus the rest (even-odd
// nesting inside each operand, as Polygon2 defines it). The result is
// normalized (outer rings counter-clockwise, holes clockwise), may be empty,
// and never has repeated points or touching rings that triangulate() would
// refuse. Throws Error(InvalidArgument) for coordinates that are not finite or
// beyond the range above. No operands give an empty result; one operand gives
// its own region, cleaned and normalized (so boolean2d({p}, Union) repairs a
// polygon whose rings touch).
Polygon2 boolean2d(const std::vector<Polygon2>& operands, BoolOp op);

enum class Join { Round, Miter, Square };

struct Offset {
  double delta = 0;  // outward distance (negative shrinks)
  Join join = Join::Round;
  double miter_limit = 2;  // for Join::Miter, as Clipper's MiterLimit (>= 2 required)
  int segments = 0;        // for Join::Round: segments a full circle would get (3..kMaxSegments)
};
// The polygon (its even-odd region) grown or shrunk by delta; a shrink that
// removes everything gives an empty polygon. Round joins follow `segments`
// (the caller computes it from fn/fa/fs for radius |delta|). Convex corners
// of the grown boundary become:
// - Round: arcs whose points lie on the circle of radius |delta|, stepping
//   2π/segments from one edge normal (a 90° corner gets round(segments/4)
//   chords). Hazards: Clipper caps the step at about 2π/4.4, so 3 and 4
//   segments act alike, and the result is cleaned of points within ~1.4 grid
//   units of the line through their neighbours, so arcs finer than that
//   get fewer points.
// - Miter: sharp while the tip is within miter_limit·|delta| of the corner,
//   squared off beyond.
// - Square: cut by the line at distance |delta| from the corner,
//   perpendicular to its bisector.
// Throws Error(InvalidArgument) for a non-finite delta, bad segments or
// miter_limit, or a result that would leave the coordinate range.
Polygon2 offset2d(const Polygon2& p, const Offset& o);

// The Minkowski sum of two regions (either may be non-convex or have
// holes), on the same grid and with the same clean-up as boolean2d.
Polygon2 minkowski2d(const Polygon2& a, const Polygon2& b);

}  // namespace versor
