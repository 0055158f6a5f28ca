// 2D booleans and offsets (Clipper behind versor/clip.h), against closed
// forms: inclusion–exclusion on squares, areas of regular polygons, and an
// independent exact sweep for a union of many rectangles. Inputs are dyadic
// (multiples of a power of two), so scaling by 2^20 is exact, and booleans
// whose edges cross only at grid points (axis-parallel rectangles) are exact
// too, except where rings meet at a point: the separating chord there
// removes less than 2^-47 of area per cut. Elsewhere crossing points are
// rounded to the 2^-20 grid, which bounds the tolerances used.
#include <versor/clip.h>
#include <versor/error.h>
#include <versor/export.h>
#include <versor/geometry.h>
#include <versor/mesh.h>
#include <versor/polygon.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "support.h"

namespace versor {
namespace {

// The area a separating chord may remove: 2^-47 per cut, a few cuts.
constexpr double kCutArea = 1e-12;

Polygon2 rect(double x0, double y0, double x1, double y1) {
  return {{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}}};
}

Polygon2 square(double x0, double y0, double size) {
  return rect(x0, y0, x0 + size, y0 + size);
}

// The result is what Polygon2 calls valid and normalized: triangulate()
// accepts it, normalized() leaves every ring as it is, and the triangles
// cover exactly the signed area of the rings.
void expect_valid(const Polygon2& p) {
  std::vector<Triangle> triangles;
  ASSERT_NO_THROW(triangles = triangulate(p));
  Polygon2 n;
  ASSERT_NO_THROW(n = normalized(p));
  EXPECT_EQ(n.rings, p.rings) << "a ring was not wound as its nesting says";
  std::vector<Vec2> points;
  for (const auto& ring : p.rings) points.insert(points.end(), ring.begin(), ring.end());
  double covered = 0;
  for (const Triangle& t : triangles) {
    const double a = signed_area({points[t[0]], points[t[1]], points[t[2]]});
    EXPECT_GT(a, 0);
    covered += a;
  }
  EXPECT_NEAR(covered, area(p), 1e-9 * std::max(1.0, std::fabs(area(p))));
}

int holes(const Polygon2& p) {
  int n = 0;
  for (const auto& ring : p.rings) n += signed_area(ring) < 0 ? 1 : 0;
  return n;
}

void expect_invalid_argument(auto&& f) {
  try {
    f();
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidArgument) << e.what();
  }
}

TEST(Clip2d, OverlappingSquaresFollowInclusionExclusion) {
  // [0, 2]² and [1.25, 3.25] × [0.5, 2.5]: overlap 0.75 × 1.5 = 1.125.
  const Polygon2 a = square(0, 0, 2), b = square(1.25, 0.5, 2);
  const Polygon2 u = boolean2d({a, b}, BoolOp::Union);
  const Polygon2 i = boolean2d({a, b}, BoolOp::Intersection);
  const Polygon2 d = boolean2d({a, b}, BoolOp::Difference);
  EXPECT_NEAR(area(u), 4 + 4 - 1.125, 1e-12);
  EXPECT_NEAR(area(i), 1.125, 1e-12);
  EXPECT_NEAR(area(d), 4 - 1.125, 1e-12);
  for (const Polygon2* p : {&u, &i, &d}) {
    EXPECT_EQ(p->rings.size(), 1u);
    expect_valid(*p);
  }
  // The intersection is exactly the overlap rectangle, lowest-leftmost point first.
  EXPECT_EQ(i.rings, rect(1.25, 0.5, 2, 2).rings);
  // The same inputs give the same rings (deterministic output).
  EXPECT_EQ(boolean2d({a, b}, BoolOp::Union).rings, u.rings);
}

TEST(Clip2d, SeveralOperands) {
  // Union and intersection of three; difference is the first minus the union of the rest.
  const Polygon2 a = rect(0, 0, 4, 1), b = rect(1, -1, 2, 3), c = rect(1.5, 0.5, 3, 2);
  // Union: 4 + 4 + 2.25 - (a∩b = 1) - (a∩c = 0.75) - (b∩c = 0.75) + (a∩b∩c = 0.25).
  EXPECT_NEAR(area(boolean2d({a, b, c}, BoolOp::Union)), 4 + 4 + 2.25 - 1 - 0.75 - 0.75 + 0.25,
              1e-12);
  EXPECT_NEAR(area(boolean2d({a, b, c}, BoolOp::Intersection)), 0.25, 1e-12);
  // a minus (b ∪ c): 4 - (1 + 0.75 - 0.25).
  EXPECT_NEAR(area(boolean2d({a, b, c}, BoolOp::Difference)), 4 - 1.5, 1e-12);
  EXPECT_TRUE(boolean2d({}, BoolOp::Union).rings.empty());
  // One operand: its own region, normalized (a clockwise square comes back counter-clockwise).
  Polygon2 cw = square(0, 0, 1);
  std::reverse(cw.rings[0].begin(), cw.rings[0].end());
  EXPECT_EQ(boolean2d({cw}, BoolOp::Union).rings, square(0, 0, 1).rings);
}

TEST(Clip2d, SquareWithCentredHoleExtrudesToGenusOne) {
  const Polygon2 frame = boolean2d({square(0, 0, 10), square(3, 3, 4)}, BoolOp::Difference);
  ASSERT_EQ(frame.rings.size(), 2u);
  EXPECT_DOUBLE_EQ(signed_area(frame.rings[0]), 100);  // outer first, counter-clockwise
  EXPECT_DOUBLE_EQ(signed_area(frame.rings[1]), -16);  // then the hole, clockwise
  EXPECT_DOUBLE_EQ(area(frame), 84);
  expect_valid(frame);
  const Mesh m = linear_extrude(frame, {.height = 2});
  EXPECT_TRUE(check_manifold(m).ok()) << check_manifold(m).describe();
  EXPECT_EQ(genus(m), 1);
  EXPECT_DOUBLE_EQ(volume(m), 168);
  // Even-odd input: the same rings given as one operand are the same region.
  const Polygon2 nested{{square(0, 0, 10).rings[0], square(3, 3, 4).rings[0]}};
  EXPECT_EQ(boolean2d({nested}, BoolOp::Union).rings, frame.rings);
}

TEST(Clip2d, SquaresSharingOnlyACornerAreSeparated) {
  // [0, 1]² and [1, 2]² meet at (1, 1) only: Clipper gives two rings through
  // that point, which triangulate() would refuse as a repeated point.
  const Polygon2 a = square(0, 0, 1), b = square(1, 1, 1);
  const Polygon2 u = boolean2d({a, b}, BoolOp::Union);
  EXPECT_EQ(u.rings.size(), 2u);
  expect_valid(u);
  EXPECT_NEAR(area(u), 2, kCutArea);
  const Mesh m = linear_extrude(u, {.height = 1});
  EXPECT_TRUE(check_manifold(m).ok()) << check_manifold(m).describe();
  EXPECT_EQ(components(m), 2u);
  // Only one of the two rings still has the point (1, 1).
  int through = 0;
  for (const auto& ring : u.rings) {
    through += static_cast<int>(std::count(ring.begin(), ring.end(), Vec2{1, 1}));
  }
  EXPECT_EQ(through, 1);
  // Four squares round one point (a checkerboard): every sector but one is cut.
  const Polygon2 board = boolean2d(
      {square(0, 0, 1), square(1, 1, 1), square(-1, 1, 1), square(1, -1, 1), square(-1, -1, 1)},
      BoolOp::Union);
  expect_valid(board);
  EXPECT_NEAR(area(board), 5, kCutArea);
  // The intersection is a single point: nothing.
  EXPECT_TRUE(boolean2d({a, b}, BoolOp::Intersection).rings.empty());
}

TEST(Clip2d, HoleTouchingTheOuterRing) {
  // A triangular hole whose corner lies inside an edge of the outer ring
  // (at (0, 2) on x = 0), one whose corner is a corner of it ((0, 0)), and a
  // given polygon whose hole already touches its outer ring.
  const Polygon2 outer = square(0, 0, 4);
  const Polygon2 on_edge{{{{0, 2}, {1, 1}, {1, 3}}}};
  const Polygon2 at_corner{{{{0, 0}, {2, 1}, {1, 2}}}};
  const Polygon2 a = boolean2d({outer, on_edge}, BoolOp::Difference);
  const Polygon2 b = boolean2d({outer, at_corner}, BoolOp::Difference);
  const Polygon2 given{{outer.rings[0], {{2, 0}, {3, 2}, {1, 2}}}};
  const Polygon2 c = boolean2d({given}, BoolOp::Union);
  EXPECT_THROW(triangulate(given), Error);  // the input itself is refused
  EXPECT_NEAR(area(a), 16 - 1, kCutArea);
  EXPECT_NEAR(area(b), 16 - 1.5, kCutArea);
  EXPECT_NEAR(area(c), 16 - 2, kCutArea);
  for (const Polygon2* p : {&a, &b, &c}) {
    expect_valid(*p);
    const Mesh m = linear_extrude(*p, {.height = 1});
    EXPECT_TRUE(check_manifold(m).ok()) << check_manifold(m).describe();
    // The hole opened into a bay through the cut: one simply connected ring.
    EXPECT_EQ(p->rings.size(), 1u);
    EXPECT_EQ(genus(m), 0);
  }
}

// A circle touching an edge from inside (its lowest corner at (5, 0) on
// y = 0): the hole opens into a bay at that point, and the cut there is wide
// enough (four float units) that an STL of the extrusion keeps both corners
// apart instead of welding them into a non-manifold edge.
TEST(Clip2d, TangentHoleSurvivesFloatRounding) {
  std::vector<Vec2> circle;
  for (int i = 0; i < 32; ++i) {
    const double t = 2 * std::numbers::pi * i / 32 - std::numbers::pi / 2;
    circle.push_back({5 + 2 * std::cos(t), 2 + 2 * std::sin(t)});
  }
  circle[0] = {5, 0};  // exactly on the edge
  const Polygon2 hole{{circle}};
  const Polygon2 d = boolean2d({square(0, 0, 10), hole}, BoolOp::Difference);
  expect_valid(d);
  EXPECT_NEAR(area(d), 100 - area(hole), 1e-5);  // corners on the 2^-20 grid
  EXPECT_EQ(d.rings.size(), 1u);
  const Mesh m = linear_extrude(d, {.height = 3});
  EXPECT_TRUE(check_manifold(m).ok()) << check_manifold(m).describe();
  const Mesh f = round_for_export(m, Precision::Float);
  EXPECT_NO_THROW(check_printable(f, Precision::Float));
  EXPECT_EQ(f.vertices.size(), m.vertices.size());  // nothing welded
}

TEST(Clip2d, DifferenceLeavingNothingIsEmpty) {
  EXPECT_TRUE(boolean2d({square(1, 1, 1), square(0, 0, 3)}, BoolOp::Difference).rings.empty());
  EXPECT_TRUE(boolean2d({square(0, 0, 1), square(0, 0, 1)}, BoolOp::Difference).rings.empty());
  EXPECT_TRUE(boolean2d({square(0, 0, 1), square(5, 0, 1)}, BoolOp::Intersection).rings.empty());
  // Rings with no area (a line, two points) are no region at all.
  EXPECT_TRUE(boolean2d({Polygon2{{{{0, 0}, {1, 1}, {2, 2}}, {{0, 0}, {1, 0}}}}}, BoolOp::Union)
                  .rings.empty());
}

TEST(Clip2d, DegenerateInputGivesConsistentRegions) {
  // Self-intersecting rings with collinear overlapping edges (found by a
  // random search). Clipper 6.4.2 orients one output ring of A's even-odd
  // region wrongly; read non-zero, that ring cancelled part of B and the
  // union lost 0.77 of area. Regions are read even-odd between steps, so
  // inclusion–exclusion holds (up to the rounding of crossing points).
  const Polygon2 a{{{{8, 8}, {4, 9}, {7, 6}, {8, 6}, {2, 6}, {6, 0}, {10, 0}},
                    {{9, 7}, {9, 8}, {6, 8}, {3, 9}},
                    {{10, 10}, {0, 8}, {10, 8}, {4, 2}, {5, 2}, {6, 8}, {9, 1}}}};
  const Polygon2 b{{{{8, 9}, {5, 9}, {2, 9}, {4, 4}, {8, 5}, {3, 7}, {2, 7}},
                    {{10, 0}, {10, 10}, {1, 8}, {7, 0}, {5, 6}, {6, 10}}}};
  const double ra = area(boolean2d({a}, BoolOp::Union)), rb = area(boolean2d({b}, BoolOp::Union));
  const double both = area(boolean2d({a, b}, BoolOp::Intersection));
  EXPECT_NEAR(area(boolean2d({a, b}, BoolOp::Union)), ra + rb - both, 1e-5);
  EXPECT_NEAR(area(boolean2d({a, b}, BoolOp::Difference)), ra - both, 1e-5);
  EXPECT_NEAR(area(boolean2d({b, a}, BoolOp::Difference)), rb - both, 1e-5);
  for (BoolOp op : {BoolOp::Union, BoolOp::Intersection, BoolOp::Difference}) {
    expect_valid(boolean2d({a, b}, op));
  }
}

TEST(Clip2d, RandomSelfIntersectingPolygonsGiveValidResults) {
  // Rings of 3 to 7 points on the 1/2 grid in [0, 4]²: crossings, repeated
  // points, collinear overlaps and touching everywhere. Every result must be
  // accepted by triangulate(), be normalized, and satisfy inclusion–exclusion
  // (to the rounding of crossing points to the 2^-20 grid); so must offsets.
  test::Random random(2001);
  auto polygon = [&] {
    Polygon2 p;
    for (int r = random.integer(1, 3); r > 0; --r) {
      auto& ring = p.rings.emplace_back();
      for (int k = random.integer(3, 7); k > 0; --k) {
        ring.push_back({random.integer(0, 8) / 2.0, random.integer(0, 8) / 2.0});
      }
    }
    return p;
  };
  for (int i = 0; i < 200; ++i) {
    const Polygon2 a = polygon(), b = polygon();
    const Polygon2 u = boolean2d({a, b}, BoolOp::Union);
    const Polygon2 n = boolean2d({a, b}, BoolOp::Intersection);
    const Polygon2 d = boolean2d({a, b}, BoolOp::Difference);
    const double ra = area(boolean2d({a}, BoolOp::Union));
    const double rb = area(boolean2d({b}, BoolOp::Union));
    EXPECT_NEAR(area(u), ra + rb - area(n), 1e-5) << "case " << i;
    EXPECT_NEAR(area(d), ra - area(n), 1e-5) << "case " << i;
    for (const Polygon2* p : {&u, &n, &d}) {
      if (p->rings.empty()) continue;
      expect_valid(*p);
      const Polygon2 grown = offset2d(*p, {.delta = 0.25, .join = Join::Round, .segments = 16});
      const Polygon2 shrunk = offset2d(*p, {.delta = -0.25, .join = Join::Miter});
      expect_valid(grown);
      EXPECT_GT(area(grown), area(*p));
      if (!shrunk.rings.empty()) expect_valid(shrunk);
      EXPECT_LT(area(shrunk), area(*p));
    }
  }
}

TEST(Clip2d, OffsetWithMiterJoinsIsExact) {
  const Polygon2 grown = offset2d(square(0, 0, 10), {.delta = 1, .join = Join::Miter});
  EXPECT_EQ(grown.rings, square(-1, -1, 12).rings);
  EXPECT_DOUBLE_EQ(area(grown), 144);
  // With a hole: the outer ring grows, the hole shrinks, 144 - 2².
  const Polygon2 frame = boolean2d({square(0, 0, 10), square(3, 3, 4)}, BoolOp::Difference);
  const Polygon2 f = offset2d(frame, {.delta = 1, .join = Join::Miter});
  EXPECT_DOUBLE_EQ(area(f), 140);
  EXPECT_EQ(holes(f), 1);
  expect_valid(f);
}

TEST(Clip2d, OffsetWithSquareJoins) {
  // Clipper 6.4.2's DoSquare cuts each convex corner by the line at distance
  // |delta| from the corner, perpendicular to its bisector. At a right angle
  // of the 12 × 12 miter square that removes an isosceles right triangle of
  // height (√2 - 1)·delta, area (√2 - 1)² = 3 - 2√2, so the closed form is
  // 144 - 4(3 - 2√2) = 132 + 8√2. The chord ends sit at 10 + (√2 - 1) rounded
  // to the 2^-20 grid: each of the 8 moves changes the area by at most
  // ½ · 2^-21 · (2 - √2) < 2e-7.
  const Polygon2 p = offset2d(square(0, 0, 10), {.delta = 1, .join = Join::Square});
  EXPECT_NEAR(area(p), 132 + 8 * std::numbers::sqrt2, 2e-6);
  EXPECT_EQ(point_count(p), 8u);
  expect_valid(p);
}

TEST(Clip2d, OffsetWithRoundJoinsIsAnInscribedPolygon) {
  // Clipper's DoRound puts the points of a corner arc on the circle of radius
  // delta, stepping 2π/64 from one edge normal to the next: a right angle gets
  // 16 chords, and the four corners together make the regular 64-gon
  // inscribed in the unit circle, area 32 sin(2π/64). So the closed form is
  // 100 + 4·10 + 32 sin(π/32) (not 140 + π). Grid rounding moves each of the
  // 68 points by at most 2^-20.5, changing the area by at most ½·|move|·0.2
  // per point (< 5e-6 in all).
  const Polygon2 p = offset2d(square(0, 0, 10), {.delta = 1, .join = Join::Round, .segments = 64});
  const double inscribed = 140 + 32 * std::sin(2 * std::numbers::pi / 64);
  EXPECT_NEAR(area(p), inscribed, 5e-6);
  EXPECT_LT(area(p), 140 + std::numbers::pi);  // below the true rounded square
  EXPECT_EQ(point_count(p), 4u * 17u);
  expect_valid(p);
  // Eight segments a circle: two chords a corner, the inscribed octagon's area.
  const Polygon2 q = offset2d(square(0, 0, 10), {.delta = 1, .join = Join::Round, .segments = 8});
  EXPECT_NEAR(area(q), 140 + 4 * std::sin(2 * std::numbers::pi / 8), 1e-6);
  EXPECT_EQ(point_count(q), 4u * 3u);
  // All points of an arc lie on the circle (within the grid).
  for (Vec2 v : p.rings[0]) {
    const Vec2 corner{std::clamp(v.x, 0.0, 10.0), std::clamp(v.y, 0.0, 10.0)};
    EXPECT_NEAR(std::hypot(v.x - corner.x, v.y - corner.y), 1, 1e-6);
  }
}

TEST(Clip2d, NegativeOffsetShrinks) {
  for (Join join : {Join::Round, Join::Miter, Join::Square}) {
    const Offset two{.delta = -2, .join = join, .segments = 32};
    const Polygon2 p = offset2d(square(0, 0, 10), two);
    EXPECT_EQ(p.rings, square(2, 2, 6).rings);
    EXPECT_DOUBLE_EQ(area(p), 36);
    Offset six = two;
    six.delta = -6;
    EXPECT_TRUE(offset2d(square(0, 0, 10), six).rings.empty());
    six.delta = -5;  // exactly to a point
    EXPECT_TRUE(offset2d(square(0, 0, 10), six).rings.empty());
  }
  // A zero offset is the normalized region.
  EXPECT_EQ(offset2d(square(0, 0, 10), {.delta = 0, .join = Join::Miter}).rings,
            square(0, 0, 10).rings);
}

TEST(Clip2d, UnionOfManyRectanglesMatchesAnExactSweep) {
  // 1000 rectangles with corners on the 1/4 grid in [0, 100]²; the reference
  // area comes from the grid of their distinct x and y coordinates: a cell
  // is covered when some rectangle spans it, and covered cells are summed
  // (all exact in double: multiples of 1/16 far below 2^53).
  test::Random random(7);
  std::vector<Polygon2> rects;
  std::vector<double> xs, ys;
  struct R {
    double x0, y0, x1, y1;
  };
  std::vector<R> boxes;
  for (int i = 0; i < 1000; ++i) {
    const double x0 = random.integer(0, 360) / 4.0, y0 = random.integer(0, 360) / 4.0;
    const double x1 = x0 + random.integer(1, 40) / 4.0, y1 = y0 + random.integer(1, 40) / 4.0;
    boxes.push_back({x0, y0, x1, y1});
    rects.push_back(rect(x0, y0, x1, y1));
    xs.insert(xs.end(), {x0, x1});
    ys.insert(ys.end(), {y0, y1});
  }
  for (auto* v : {&xs, &ys}) {
    std::sort(v->begin(), v->end());
    v->erase(std::unique(v->begin(), v->end()), v->end());
  }
  auto index = [](const std::vector<double>& v, double x) {
    return static_cast<std::size_t>(std::lower_bound(v.begin(), v.end(), x) - v.begin());
  };
  std::vector<char> covered((xs.size() - 1) * (ys.size() - 1), 0);
  for (const R& b : boxes) {
    for (std::size_t i = index(xs, b.x0); i < index(xs, b.x1); ++i) {
      for (std::size_t j = index(ys, b.y0); j < index(ys, b.y1); ++j) {
        covered[i * (ys.size() - 1) + j] = 1;
      }
    }
  }
  double reference = 0;
  for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
    for (std::size_t j = 0; j + 1 < ys.size(); ++j) {
      if (covered[i * (ys.size() - 1) + j]) reference += (xs[i + 1] - xs[i]) * (ys[j + 1] - ys[j]);
    }
  }
  // Exact but for the chords cutting corners where rectangles touch only at a
  // point (< 2^-47 each).
  const Polygon2 u = boolean2d(rects, BoolOp::Union);
  EXPECT_NEAR(area(u), reference, 1e-9);
  EXPECT_GT(holes(u), 0);  // the sample is sparse enough to leave holes
  expect_valid(u);
  const Mesh m = linear_extrude(u, {.height = 1});
  EXPECT_TRUE(check_manifold(m).ok()) << check_manifold(m).describe();
  EXPECT_NEAR(volume(m), reference, 1e-9);
}

// Minkowski sums of regions against box decompositions (the sum of unions
// is the union of the pairwise sums of rectangles) and a convex closed form:
// for a convex P, [0, s]² ⊕ P has area s² + s·(width + height of P) + |P|.
TEST(Clip2d, MinkowskiSumsOfRegions) {
  EXPECT_NEAR(area(minkowski2d(square(0, 0, 2), square(5, 5, 1))), 9, kCutArea);
  const Polygon2 l = boolean2d({rect(0, 0, 2, 1), rect(0, 0, 1, 2)}, BoolOp::Union);
  const Polygon2 ll = minkowski2d(l, l);
  expect_valid(ll);
  EXPECT_NEAR(area(ll), 13, kCutArea);  // the staircase 4, 3, 2 wide
  const Polygon2 frame = boolean2d({square(0, 0, 6), square(1, 1, 4)}, BoolOp::Difference);
  const Polygon2 fl = minkowski2d(frame, l);
  expect_valid(fl);
  EXPECT_NEAR(area(fl), 59, kCutArea);  // 8×8 minus [3, 5]² and the corner cell (7, 7)
  EXPECT_EQ(holes(fl), 1);
  std::vector<Vec2> gon;
  for (int i = 0; i < 32; ++i) {
    const double t = 2 * std::numbers::pi * i / 32;
    gon.push_back({std::cos(t), std::sin(t)});
  }
  const Polygon2 disk{{gon}};
  const Polygon2 rounded = minkowski2d(square(0, 0, 2), disk);
  expect_valid(rounded);
  // The 32-gon's corners lie off the 2^-20 grid by up to half a unit.
  EXPECT_NEAR(area(rounded), 4 + 2 * (2 + 2) + area(disk), 1e-5);
  EXPECT_TRUE(minkowski2d(square(0, 0, 1), Polygon2{}).rings.empty());
}

TEST(Clip2d, BadInputIsAnInvalidArgument) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const Polygon2 good = square(0, 0, 1);
  expect_invalid_argument([&] { boolean2d({good, rect(0, 0, nan, 1)}, BoolOp::Union); });
  expect_invalid_argument([&] { boolean2d({rect(0, 0, 1e300, 1)}, BoolOp::Difference); });
  expect_invalid_argument([&] { boolean2d({rect(0, -inf, 1, 1)}, BoolOp::Intersection); });
  expect_invalid_argument([&] { boolean2d({square(0, 0, 8589934592.0)}, BoolOp::Union); });
  expect_invalid_argument([&] { offset2d(rect(0, 0, nan, 1), {.delta = 1, .join = Join::Miter}); });
  expect_invalid_argument([&] { offset2d(good, {.delta = nan, .join = Join::Miter}); });
  expect_invalid_argument([&] { offset2d(good, {.delta = 1e300, .join = Join::Miter}); });
  expect_invalid_argument(
      [&] { offset2d(good, {.delta = 1, .join = Join::Round}); });  // no segments
  expect_invalid_argument(
      [&] { offset2d(good, {.delta = 1, .join = Join::Round, .segments = 2}); });
  expect_invalid_argument(
      [&] { offset2d(good, {.delta = 1, .join = Join::Miter, .miter_limit = 1}); });
  try {
    boolean2d({good, rect(0, 0, 1e300, 1)}, BoolOp::Union);
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "2D boolean: operand 2, ring 1, point 2 (1e+300, 0) is outside the range of 2D "
                 "operations (|x|, |y| < 2^33 = 8589934592)");
  }
  // Large but in range: exact.
  const double big = 1 << 30;
  EXPECT_DOUBLE_EQ(area(boolean2d({square(-big, -big, 2 * big)}, BoolOp::Union)), 4 * big * big);
}

}  // namespace
}  // namespace versor
