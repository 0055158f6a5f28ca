// 2D booleans and offsets with Clipper 6 (Debian's libpolyclipping). The only
// translation unit that calls Clipper (csg/rings.cpp uses its point type).
//
// Every operation runs on integers (coordinates times kClipScale) and ends in
// finish(): near-collinear points are cleaned, a strictly simple union gives a
// PolyTree, and places where rings still meet (a point shared by two rings, or
// a point lying on another ring's edge) are separated (csg/rings.cpp),
// because Polygon2 and triangulate() refuse them.
#include <versor/clip.h>
#include <versor/error.h>
#include <versor/geometry.h>

#include <polyclipping/clipper.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <utility>

#include "csg/rings.h"

namespace versor {
namespace {

namespace cl = ClipperLib;
using clip_detail::crossing_free;
using clip_detail::put_vertices_into_edges;
using clip_detail::separate;

// |coordinate| < 2^33, i.e. below 2^53 once scaled: the scaled integers and
// every point Clipper computes from them convert back to double exactly, and
// stay far below Clipper's own limit (hiRange, about 2^62).
constexpr double kMaxCoordinate = 8589934592.0;  // 2^33
// Clipper's default for CleanPolygons: points closer than ~√2 grid units to
// a neighbour, or to the line through their neighbours, are dropped.
constexpr double kCleanDistance = 1.415;
// Unions run on a result until its rings neither cross nor overlap.
constexpr int kMaxPasses = 8;

std::string point_text(Vec2 v) {
  return "(" + format_number(v.x) + ", " + format_number(v.y) + ")";
}

[[noreturn]] void fail_point(const std::string& where, Vec2 v) {
  const bool finite = std::isfinite(v.x) && std::isfinite(v.y);
  fail(ErrorCode::InvalidArgument,
       where + " " + point_text(v) +
           (finite ? " is outside the range of 2D operations (|x|, |y| < 2^33 = 8589934592)"
                   : " is not finite"));
}

// The scaled ring; `where` names it in messages ("operand 2, ring 1").
cl::Path to_path(const std::vector<Vec2>& ring, const std::string& where) {
  cl::Path path;
  path.reserve(ring.size());
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Vec2 v = ring[i];
    if (!(std::fabs(v.x) < kMaxCoordinate && std::fabs(v.y) < kMaxCoordinate)) {
      fail_point(where + ", point " + std::to_string(i + 1), v);
    }
    path.emplace_back(static_cast<cl::cInt>(std::llround(v.x * kClipScale)),
                      static_cast<cl::cInt>(std::llround(v.y * kClipScale)));
  }
  return path;
}

cl::Paths to_paths(const Polygon2& p, const std::string& where) {
  cl::Paths paths;
  paths.reserve(p.rings.size());
  for (std::size_t r = 0; r < p.rings.size(); ++r) {
    paths.push_back(to_path(p.rings[r], where + "ring " + std::to_string(r + 1)));
  }
  return paths;
}

// Regions travel between steps as Clipper's output rings and are always
// read even-odd: their rings neither cross nor overlap, so even-odd needs no
// orientation, and Clipper 6.4.2 can give a ring the wrong orientation for
// degenerate input (collinear overlapping edges), which non-zero filling
// would turn into a wrong region once regions are combined.
cl::Paths run(cl::ClipType type, const cl::Paths& subject, const cl::Paths& clip) {
  cl::Clipper c;
  c.AddPaths(subject, cl::ptSubject, true);
  c.AddPaths(clip, cl::ptClip, true);
  cl::Paths out;
  c.Execute(type, out, cl::pftEvenOdd, cl::pftEvenOdd);
  return out;
}

// The region of an operand's rings (even-odd nesting).
cl::Paths region(const cl::Paths& rings) {
  return run(cl::ctUnion, rings, {});
}

// Union of regions[first, last), two at a time in a balanced tree.
cl::Paths unite(const std::vector<cl::Paths>& regions, std::size_t first, std::size_t last) {
  if (last - first == 0) return {};
  if (last - first == 1) return regions[first];
  const std::size_t mid = first + (last - first) / 2;
  return run(cl::ctUnion, unite(regions, first, mid), unite(regions, mid, last));
}

bool less_vec(Vec2 a, Vec2 b) {
  return a.x != b.x ? a.x < b.x : a.y < b.y;
}

// The rings of a strictly simple union (even-odd filling), outer rings
// counter-clockwise (positive), holes clockwise, without degenerate rings.
std::vector<cl::Path> simple_rings(const cl::Paths& paths) {
  cl::Clipper c;
  c.StrictlySimple(true);
  c.AddPaths(paths, cl::ptSubject, true);
  cl::PolyTree tree;
  c.Execute(cl::ctUnion, tree, cl::pftEvenOdd, cl::pftEvenOdd);
  std::vector<cl::Path> rings;
  for (cl::PolyNode* node = tree.GetFirst(); node != nullptr; node = node->GetNext()) {
    cl::Path ring = node->Contour;
    if (ring.size() < 3 || cl::Area(ring) == 0) continue;
    if (cl::Orientation(ring) == node->IsHole()) std::reverse(ring.begin(), ring.end());
    rings.push_back(std::move(ring));
  }
  return rings;
}

// The Polygon2 of a region's Clipper paths (read even-odd).
//
// Clipper rounds the points where edges cross to the grid, which can leave
// an edge crossing another next to a vertex, or rings meeting in ways
// separate() cannot resolve. Then the rings are snapped (vertices put into
// the edges passing within `reach` of them, reach growing from 1 grid unit)
// and united again, until they are clean; in the stress runs (thousands of
// random self-intersecting polygons on coarse grids) one extra pass always
// sufficed.
Polygon2 finish(cl::Paths paths) {
  cl::CleanPolygons(paths, kCleanDistance);
  for (int pass = 0; pass < kMaxPasses; ++pass) {
    std::vector<cl::Path> rings = simple_rings(paths);
    if (crossing_free(rings)) {
      std::vector<cl::Path> split = rings;
      put_vertices_into_edges(split, 0);
      if (auto separated = separate(split)) {
        Polygon2 out{std::move(*separated)};
        // Deterministic order: each ring starts at its lowest-leftmost point,
        // and rings are sorted by that point (so an outer ring precedes its
        // holes).
        for (auto& ring : out.rings) {
          std::rotate(ring.begin(), std::min_element(ring.begin(), ring.end(), less_vec),
                      ring.end());
        }
        std::sort(out.rings.begin(), out.rings.end(),
                  [](const auto& a, const auto& b) { return less_vec(a.front(), b.front()); });
        return out;
      }
    }
    put_vertices_into_edges(rings, cl::cInt{1} << (pass / 2));  // 1, 1, 2, 2, 4, ...
    paths = std::move(rings);
  }
  fail(ErrorCode::Geometry,
       "2D result: Clipper's rounding left crossing or overlapping edges after " +
           std::to_string(kMaxPasses) + " passes");
}

template <class F>
Polygon2 guarded(const char* what, F&& f) {
  try {
    return f();
  } catch (const cl::clipperException& e) {
    fail(ErrorCode::Geometry, std::string(what) + " failed in Clipper: " + e.what());
  }
}

}  // namespace

Polygon2 boolean2d(const std::vector<Polygon2>& operands, BoolOp op) {
  std::vector<cl::Paths> regions;
  regions.reserve(operands.size());
  for (std::size_t i = 0; i < operands.size(); ++i) {
    regions.push_back(to_paths(operands[i], "2D boolean: operand " + std::to_string(i + 1) + ", "));
  }
  return guarded("2D boolean", [&] {
    for (auto& r : regions) r = region(r);
    if (regions.empty()) return Polygon2{};
    cl::Paths result;
    switch (op) {
      case BoolOp::Union:
        result = unite(regions, 0, regions.size());
        break;
      case BoolOp::Intersection:
        result = regions[0];
        for (std::size_t i = 1; i < regions.size() && !result.empty(); ++i) {
          result = run(cl::ctIntersection, result, regions[i]);
        }
        break;
      case BoolOp::Difference:
        result = run(cl::ctDifference, regions[0], unite(regions, 1, regions.size()));
        break;
    }
    return finish(std::move(result));
  });
}

// A ⊕ B = ⋃ (a_j + B) ∪ ⋃ (A + b_k) ∪ (∂A ⊕ ∂B), with a corner a_j of each
// ring of A and b_k of each ring of B (the argument is the one for solids,
// beside sum_with_convex in csg/minkowski.cpp). Clipper's MinkowskiSum of a
// ring of B along the rings of A is the parallelograms of every pair of
// their edges, united with A moved by the ring's first corner.
Polygon2 minkowski2d(const Polygon2& a, const Polygon2& b) {
  cl::Paths ra = to_paths(a, "minkowski: first shape, ");
  cl::Paths rb = to_paths(b, "minkowski: second shape, ");
  return guarded("2D minkowski", [&] {
    ra = region(ra);
    rb = region(rb);
    if (ra.empty() || rb.empty()) return Polygon2{};
    std::vector<cl::Paths> pieces;
    for (const cl::Path& ring : rb) {
      cl::Paths swept;
      cl::MinkowskiSum(ring, ra, swept, true);
      pieces.push_back(region(swept));
    }
    for (const cl::Path& ring : ra) {
      cl::Paths moved = rb;
      for (cl::Path& m : moved)
        for (cl::IntPoint& q : m) q = {q.X + ring[0].X, q.Y + ring[0].Y};
      pieces.push_back(std::move(moved));
    }
    return finish(unite(pieces, 0, pieces.size()));
  });
}

Polygon2 offset2d(const Polygon2& p, const Offset& o) {
  if (!std::isfinite(o.delta)) {
    fail(ErrorCode::InvalidArgument, "offset: delta " + format_number(o.delta) + " is not finite");
  }
  cl::JoinType join = cl::jtRound;
  double spread = 1;  // how far from the polygon a point of the result can be, in |delta|
  switch (o.join) {
    case Join::Round:
      if (o.segments < 3 || o.segments > kMaxSegments) {
        fail(ErrorCode::InvalidArgument, "offset: round joins need 3 to " +
                                             std::to_string(kMaxSegments) + " segments, got " +
                                             std::to_string(o.segments));
      }
      break;
    case Join::Miter:
      if (!(o.miter_limit >= 2) || !std::isfinite(o.miter_limit)) {
        fail(ErrorCode::InvalidArgument,
             "offset: miter_limit must be a number of at least 2 (Clipper's minimum), got " +
                 format_number(o.miter_limit));
      }
      join = cl::jtMiter;
      spread = o.miter_limit;
      break;
    case Join::Square:
      join = cl::jtSquare;
      spread = std::numbers::sqrt2;
      break;
  }
  const cl::Paths rings = to_paths(p, "offset: ");
  double extent = 0;
  for (const auto& ring : p.rings) {
    for (Vec2 v : ring) extent = std::max({extent, std::fabs(v.x), std::fabs(v.y)});
  }
  if (!(extent + std::fabs(o.delta) * spread < kMaxCoordinate)) {
    fail(ErrorCode::InvalidArgument, "offset: delta " + format_number(o.delta) +
                                         " would take the polygon outside the range of 2D "
                                         "operations (|x|, |y| < 2^33 = 8589934592)");
  }
  return guarded("offset", [&] {
    const cl::Paths area = region(rings);
    if (area.empty() || o.delta == 0) return finish(area);
    // ClipperOffset needs outer rings positive and holes negative; take the
    // orientation from the nesting (see run()).
    const std::vector<cl::Path> oriented = simple_rings(area);
    const double delta = o.delta * kClipScale;
    // Clipper's round joins step by 2π/steps with steps = π / acos(1 - tol/|delta|);
    // this tolerance makes steps = segments. 1 - cos(x) = 2 sin²(x/2), without
    // cancellation. Clipper caps tol at |delta|/4, so fewer than 5 segments act
    // as about 4.4.
    double tolerance = 0.25;  // Clipper's default; unused by miter and square joins
    if (o.join == Join::Round) {
      const double half_step = std::sin(std::numbers::pi / (2 * o.segments));
      tolerance = 2 * half_step * half_step * std::fabs(delta);
    }
    cl::ClipperOffset offset(o.join == Join::Miter ? o.miter_limit : 2, tolerance);
    offset.AddPaths(oriented, join, cl::etClosedPolygon);
    cl::Paths out;
    offset.Execute(out, delta);
    return finish(std::move(out));
  });
}

}  // namespace versor
