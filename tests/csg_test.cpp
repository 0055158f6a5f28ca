// Exact booleans, planned n-ary evaluation and hulls. Reference values are
// closed forms: inclusion–exclusion on boxes, polygon areas for holes.
#include <versor/csg.h>
#include <versor/error.h>
#include <versor/eval.h>
#include <versor/export.h>
#include <versor/geometry.h>
#include <versor/shape.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <tuple>

#include "support.h"

namespace versor {
namespace {

double ngon_area(double r, int n) {
  return 0.5 * n * r * r * std::sin(2 * std::numbers::pi / n);
}

Shape box(Vec3 size, Vec3 at) {
  return Shape::cube(size).translated(at);
}

void expect_exportable(const Shape& s) {
  const Mesh m = round_for_export(to_mesh(s), Precision::Float);
  EXPECT_NO_THROW(check_printable(m, Precision::Float));
}

// The CGAL engine (the oracle), for what only it promises; the default is
// the plane engine, which snaps inputs to a grid finer than 2^-30 of the
// model's extent (csg/plane_mesh.h).
Budget cgal() {
  Budget b;
  b.engine = Budget::Engine::Cgal;
  return b;
}

// How much snapping may move a volume: each coordinate by 2^-30 of the
// model's extent, so the volume by about the area times that.
double snap_bound(const Mesh& m) {
  const Box b = bounds(m);
  double extent = 0;
  for (int k = 0; k < 3; ++k) extent = std::max(extent, b.max[k] - b.min[k]);
  return 2 * area(m) * extent * 0x1p-30;
}

TEST(Boolean, OverlappingBoxesFollowInclusionExclusion) {
  const Shape a = box({10, 10, 10}, {0, 0, 0}), b = box({10, 10, 10}, {5, 5, 5});
  EXPECT_DOUBLE_EQ(volume(to_mesh(Shape::boolean(BoolOp::Union, {a, b}))), 2000 - 125);
  EXPECT_DOUBLE_EQ(volume(to_mesh(Shape::boolean(BoolOp::Intersection, {a, b}))), 125);
  EXPECT_DOUBLE_EQ(volume(to_mesh(Shape::boolean(BoolOp::Difference, {a, b}))), 1000 - 125);
  const Mesh u = to_mesh(Shape::boolean(BoolOp::Union, {a, b}));
  EXPECT_TRUE(check_manifold(u).ok());
  EXPECT_EQ(genus(u), 0);
  expect_exportable(Shape::boolean(BoolOp::Union, {a, b}));
}

TEST(Boolean, TouchingAndIdenticalOperands) {
  const Shape a = box({1, 1, 1}, {0, 0, 0});
  // Sharing a face: one box of volume 2.
  const Mesh joined = to_mesh(Shape::boolean(BoolOp::Union, {a, box({1, 1, 1}, {1, 0, 0})}));
  EXPECT_DOUBLE_EQ(volume(joined), 2);
  EXPECT_TRUE(check_manifold(joined).ok());
  // Identical operands (the same node and record) are used once: the cube
  // comes back as it was, 12 triangles. An equal cube made separately is
  // corefined with it and gives the same solid.
  EXPECT_EQ(to_mesh(Shape::boolean(BoolOp::Union, {a, a, a})).triangles.size(), 12u);
  EXPECT_EQ(to_mesh(Shape::boolean(BoolOp::Intersection, {a, a})).triangles.size(), 12u);
  const Shape twin = box({1, 1, 1}, {0, 0, 0});
  EXPECT_DOUBLE_EQ(volume(to_mesh(Shape::boolean(BoolOp::Union, {a, twin}))), 1);
  EXPECT_DOUBLE_EQ(volume(to_mesh(Shape::boolean(BoolOp::Intersection, {a, twin}))), 1);
  EXPECT_TRUE(to_mesh(Shape::boolean(BoolOp::Difference, {a, twin})).triangles.empty());
  const Shape b = box({1, 1, 1}, {0.5, 0, 0});
  EXPECT_DOUBLE_EQ(volume(to_mesh(Shape::boolean(BoolOp::Difference, {a, b, b, b}))), 0.5);
  // An empty result is empty, not an error.
  EXPECT_TRUE(to_mesh(Shape::boolean(BoolOp::Difference, {a, a})).triangles.empty());
  EXPECT_TRUE(to_mesh(Shape::boolean(BoolOp::Intersection, {a, box({1, 1, 1}, {5, 5, 5})}))
                  .triangles.empty());
}

Mesh eval(BoolOp op, const Shape& a, const Shape& b) {
  return to_mesh(Shape::boolean(op, {a, b}));
}

// The degenerate contacts, each a valid solid or a clear error.
TEST(Boolean, DegenerateContacts) {
  const Shape a = box({1, 1, 1}, {0, 0, 0});
  // Coplanar faces: a pocket flush with the top, and the block it cuts out.
  // The top is one square ring (8 triangles), the pocket 2 + 4·2, the rest 5·2.
  const Shape big = box({2, 2, 2}, {0, 0, 0}), pocket = a.translated({0.5, 0.5, 1});
  const Mesh cut = eval(BoolOp::Difference, big, pocket);
  EXPECT_DOUBLE_EQ(volume(cut), 7);
  EXPECT_EQ(cut.triangles.size(), 28u);
  EXPECT_EQ(genus(cut), 0);
  EXPECT_DOUBLE_EQ(volume(eval(BoolOp::Intersection, big, pocket)), 1);
  EXPECT_DOUBLE_EQ(volume(eval(BoolOp::Union, big, pocket)), 8);

  // Touching faces, a shared edge only, a shared vertex only: nothing in
  // common, so the intersection is empty and the difference is `a` as it was.
  for (const Vec3 at : {Vec3{1, 0, 0}, Vec3{1, 1, 0}, Vec3{1, 1, 1}, Vec3{1, 1, 0.5}}) {
    const Shape b = a.translated(at);
    EXPECT_TRUE(eval(BoolOp::Intersection, a, b).triangles.empty()) << to_string(at);
    const Mesh d = eval(BoolOp::Difference, a, b);
    EXPECT_DOUBLE_EQ(volume(d), 1) << to_string(at);
    EXPECT_EQ(d.triangles.size(), 12u) << to_string(at);
  }
  // Along an edge (or part of one) the union is not a 2-manifold: an error
  // that says why.
  for (const Vec3 at : {Vec3{1, 1, 0}, Vec3{1, 1, 0.5}}) {
    try {
      eval(BoolOp::Union, a, a.translated(at));
      ADD_FAILURE() << "a union along an edge was accepted, at " << to_string(at);
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("the union has no valid result: it would not be a "
                                           "closed 2-manifold (operands that touch only along an "
                                           "edge or at a point"),
                std::string::npos)
          << e.what();
    }
  }
  // At a point the union is two closed cubes meeting at one corner: every
  // edge has its two faces, but the corner is pinched (two fans), which no
  // file can hold as a 2-manifold: the export contract refuses it (issue 16).
  const Shape corner = Shape::boolean(BoolOp::Union, {a, a.translated({1, 1, 1})});
  const Mesh c = round_for_export(to_mesh(corner), Precision::Float);
  EXPECT_DOUBLE_EQ(volume(c), 2);
  EXPECT_EQ(c.triangles.size(), 24u);
  EXPECT_EQ(c.vertices.size(), 15u);
  EXPECT_EQ(check_manifold(c).pinched_vertices, 1u);
  EXPECT_THROW(check_printable(c, Precision::Float), Error);
}

// `a + b + c + ...` from a script nests binary unions, which are planned as
// one n-ary union (CornersWherePartsMeet... shows it is one plan; the
// speed shows in bench/run sphere_chain): the same solid as union{...}, and
// a chain of differences is a - (b ∪ c ∪ ...).
TEST(Boolean, ChainedOperatorsArePlannedAsOne) {
  std::vector<Shape> balls;
  for (int i = 0; i < 8; ++i)
    balls.push_back(Shape::sphere(1, {.fn = 12}).translated({1.2 * (i % 4), 1.3 * (i / 4), 0}));
  Shape chain = balls[0];
  for (std::size_t i = 1; i < balls.size(); ++i)
    chain = Shape::boolean(BoolOp::Union, {chain, balls[i]});
  const Mesh u = to_mesh(Shape::boolean(BoolOp::Union, balls)), c = to_mesh(chain);
  // (CGAL breaks ties by heap addresses, so the triangulation, though not
  // the solid, may differ from run to run: compare the corners as sets.)
  auto corners = [](Mesh m) {
    std::sort(m.vertices.begin(), m.vertices.end(),
              [](Vec3 p, Vec3 q) { return std::tie(p.x, p.y, p.z) < std::tie(q.x, q.y, q.z); });
    return m.vertices;
  };
  EXPECT_EQ(corners(c), corners(u));
  EXPECT_NEAR(volume(c), volume(u), 1e-12);
  EXPECT_NEAR(area(c), area(u), 1e-12);
  Shape cut = box({10, 4, 1}, {-2, -1, -0.25});
  for (const Shape& b : balls) cut = Shape::boolean(BoolOp::Difference, {cut, b});
  std::vector<Shape> all{box({10, 4, 1}, {-2, -1, -0.25})};
  all.insert(all.end(), balls.begin(), balls.end());
  EXPECT_NEAR(volume(to_mesh(cut)), volume(to_mesh(Shape::boolean(BoolOp::Difference, all))),
              1e-12);
}

// A union of parts that meet at a corner only is a final result; used as an
// operand it is refused with the place (CGAL's corefinement can crash or
// loop on such a corner). In an n-ary union the plan joins around it: cubes
// meeting at (1, 1, 1) and a bridge overlapping each by 1/8 give 2.75.
TEST(Boolean, CornersWherePartsMeetAreJoinedAroundOrRefused) {
  const Shape a = box({1, 1, 1}, {0, 0, 0}), b = box({1, 1, 1}, {1, 1, 1});
  const Shape bridge = box({1, 1, 1}, {0.5, 0.5, 0.5});
  for (const std::vector<Shape>& order :
       {std::vector{a, b, bridge}, std::vector{bridge, a, b}, std::vector{a, bridge, b}}) {
    const Mesh m = to_mesh(Shape::boolean(BoolOp::Union, order));
    EXPECT_NEAR(volume(m), 2.75, 1e-12);
    EXPECT_TRUE(check_manifold(m).ok());
    EXPECT_EQ(genus(m), 0);
  }
  // Lua's `a + b + bridge` is (a + b) + bridge: the inner union is planned
  // with the outer one, even once evaluated (as it is pinched), and so is
  // `block - a - b`, which subtracts a and b one by one.
  const Shape corner = Shape::boolean(BoolOp::Union, {a, b});
  for (int evaluated = 0; evaluated < 2; ++evaluated) {
    if (evaluated) {
      EXPECT_DOUBLE_EQ(volume(to_mesh(corner)), 2);
    }
    const Shape chained = Shape::boolean(BoolOp::Union, {corner, bridge});
    EXPECT_NEAR(volume(to_mesh(chained)), 2.75, 1e-12);
  }
  const Shape block = box({4, 4, 4}, {-1, -1, -1});
  const Shape minus_a = Shape::boolean(BoolOp::Difference, {block, a});
  EXPECT_NEAR(volume(to_mesh(Shape::boolean(BoolOp::Difference, {minus_a, b}))), 64 - 2, 1e-12);
  // Subtrahends sharing an edge have no union: they are taken one by one,
  // and the error is the difference's (its result would share the edge).
  try {
    to_mesh(Shape::boolean(BoolOp::Difference, {block, a, box({1, 1, 1}, {1, 1, 0})}));
    ADD_FAILURE() << "a difference leaving a non-manifold edge was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("the difference has no valid result"), std::string::npos)
        << e.what();
  }
  // A placed pinched union is one operand: the plane engine takes it (the
  // bridge cuts the corner away, leaving two parts), CGAL refuses it with
  // the place.
  const Mesh apart =
      to_mesh(Shape::boolean(BoolOp::Difference, {corner.translated({0, 0, 0.25}), bridge}));
  EXPECT_DOUBLE_EQ(volume(apart), 2 - 0.1875 - 0.0625);
  EXPECT_EQ(components(apart), 2u);
  try {
    const Shape again = Shape::boolean(BoolOp::Union, {a, b});
    to_mesh(Shape::boolean(BoolOp::Difference, {again.translated({0, 0, 0.25}), bridge}), cgal());
    ADD_FAILURE() << "an operand pinched at a corner was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("has two parts meeting at (1, 1, 1.25) only"),
              std::string::npos)
        << e.what();
  }
}

// Inclusion–exclusion on spheres (fn = 32, so the facets meet at odd
// angles): |A ∪ B| = |A| + |B| - |A ∩ B|, and for three spheres with the
// pairwise and triple intersections. Each side is computed exactly and
// rounded once, so with CGAL they agree to rounding; the plane engine snaps
// each evaluation to its own grid, so they agree to the snap bound.
TEST(Boolean, SphereUnionsFollowInclusionExclusion) {
  for (const Budget& engine : {cgal(), Budget{}}) {
    const bool exact = engine.engine == Budget::Engine::Cgal;
    SCOPED_TRACE(exact ? "cgal" : "plane");
    const Shape s = Shape::sphere(10, {.fn = 32});
    const Shape a = s, b = s.translated({7, 3, 1}), c = s.translated({2, 8, -3});
    auto vol = [&](const Shape& x) { return volume(to_mesh(x, engine)); };
    auto both = [](const Shape& x, const Shape& y) {
      return Shape::boolean(BoolOp::Intersection, {x, y});
    };
    const double va = vol(a);
    const double ab = vol(both(a, b)), ac = vol(both(a, c)), bc = vol(both(b, c));
    const double abc = vol(Shape::boolean(BoolOp::Intersection, {a, b, c}));
    EXPECT_GT(ab, 0);
    EXPECT_GT(abc, 0);
    const Shape ab_union = Shape::boolean(BoolOp::Union, {a, b});
    const double two = vol(ab_union);
    const double tol2 = exact ? 1e-9 * two : 4 * snap_bound(to_mesh(ab_union, engine));
    EXPECT_NEAR(two, 2 * va - ab, tol2);
    const Shape three = Shape::boolean(BoolOp::Union, {a, b, c});
    const double v3 = vol(three);
    const double tol3 = exact ? 1e-9 * v3 : 8 * snap_bound(to_mesh(three, engine));
    EXPECT_NEAR(v3, 3 * va - ab - ac - bc + abc, tol3);
    EXPECT_TRUE(check_manifold(to_mesh(three, engine)).ok());
    EXPECT_EQ(genus(to_mesh(three, engine)), 0);
    expect_exportable(three);
  }
}

TEST(Boolean, PlateWithHundredHolesIsExact) {
  std::vector<Shape> parts{Shape::cube({100, 100, 5})};
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      parts.push_back(
          Shape::cylinder(20, 3, 3, {.fn = 32}).translated({10.0 * i + 5, 10.0 * j + 5, -5}));
  const Shape plate = Shape::boolean(BoolOp::Difference, parts);
  const double expected = 50000 - 100 * 5 * ngon_area(3, 32);
  const Mesh m = to_mesh(plate);
  // Exact on the snapped cylinders (their corners are not on any grid).
  EXPECT_LT(std::fabs(volume(m) - expected), snap_bound(m));
  // (A boolean keeps the result of its first evaluation: a new one for CGAL.)
  const Mesh exact = to_mesh(Shape::boolean(BoolOp::Difference, parts), cgal());
  EXPECT_LT(std::fabs(volume(exact) - expected) / expected, 1e-9);
  EXPECT_TRUE(check_manifold(m).ok());
  EXPECT_EQ(genus(m), 100);
  // Coplanar pieces merged: each cap is one polygon with 4 + 100·32 corners
  // and 100 holes, V + 2H - 2 = 3402 triangles; 100 walls of 64 and 4 sides of 2.
  EXPECT_EQ(m.triangles.size(), 2u * 3402u + 100u * 64u + 4u * 2u);
  expect_exportable(plate);
}

TEST(Boolean, CoplanarPiecesAreMergedAndRetriangulated) {
  // Two 2×2×1 boxes overlapping by 1×1: an 8-cornered prism. Each cap is one
  // polygon (6 triangles), each of the 8 sides a rectangle (2): corefinement's
  // extra vertices on the caps and the split side edges are all gone.
  const Mesh m = to_mesh(
      Shape::boolean(BoolOp::Union, {box({2, 2, 1}, {0, 0, 0}), box({2, 2, 1}, {1, 1, 0})}));
  EXPECT_EQ(m.triangles.size(), 2u * 6u + 8u * 2u);
  EXPECT_EQ(m.vertices.size(), 16u);
  EXPECT_DOUBLE_EQ(volume(m), 7);
  EXPECT_TRUE(check_manifold(m).ok());
  EXPECT_EQ(genus(m), 0);
}

// Menger sponge level 3 of side 27 as a cube minus 273 bars (bench/models/
// menger3.lua). OpenSCAD 2021.01 writes 21,456 triangles of genus 1409 for it.
TEST(Boolean, MengerSpongeIsExactAndCompact) {
  std::vector<Shape> parts{Shape::cube({27, 27, 27})};
  for (int level = 1; level <= 3; ++level) {
    const double s = 27 / std::pow(3, level);
    const int n = static_cast<int>(std::pow(3, level - 1));
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const double a = (3 * i + 1) * s, b = (3 * j + 1) * s;
        parts.push_back(box({s, s, 29}, {a, b, -1}));
        parts.push_back(box({s, 29, s}, {a, -1, b}));
        parts.push_back(box({29, s, s}, {-1, a, b}));
      }
  }
  const Shape sponge = Shape::boolean(BoolOp::Difference, parts);
  const Mesh m = to_mesh(sponge);
  EXPECT_LT(std::fabs(volume(m) - 8000) / 8000, 1e-9);
  EXPECT_TRUE(check_manifold(m).ok());
  EXPECT_EQ(genus(m), 1409);
  EXPECT_LE(m.triangles.size(), 21456u * 3 / 2);  // within 1.5× of OpenSCAD's count
  EXPECT_EQ(m.triangles.size(), 21456u);
  expect_exportable(sponge);
}

TEST(Boolean, DisjointOperandsAreJoinedWithoutCorefinement) {
  std::vector<Solid> parts;
  for (int i = 0; i < 8; ++i)
    parts.push_back(Solid::from_mesh(cube_mesh({1, 1, 1}, false))
                        .transformed(Mat4::translation({3.0 * i, 0, 0})));
  const Solid u = unite_all(parts);
  // Concatenation keeps every cube's 12 triangles exactly; corefinement would not.
  EXPECT_EQ(u.triangles(), 8u * 12u);
  EXPECT_DOUBLE_EQ(volume(u.to_mesh()), 8);
  EXPECT_EQ(components(u.to_mesh()), 8u);
}

// A chain of 10 unions of boxes each rotated 1e-7 rad further: exact
// arithmetic keeps every intermediate valid, and the corners stick out by
// ~1e-6, under a float's resolution at 5 (4.8e-7 is one unit in the last
// place). Rounding to float then leaves flat triangles and folds slivers
// through each other; round_for_export removes them (the needles and caps
// are a few units in the last place) and the mesh passes the export contract.
TEST(Boolean, ChainedTinyRotationsRoundToAValidMesh) {
  std::vector<Shape> parts;
  for (int i = 0; i < 10; ++i) {
    parts.push_back(Shape::cube({10, 10, 10}, true)
                        .rotated(Quat::from_axis_angle_radians({1, 2, 3}, 1e-7 * i)));
  }
  Shape chain = parts[0];
  for (std::size_t i = 1; i < parts.size(); ++i)
    chain = Shape::boolean(BoolOp::Union, {chain, parts[i]});
  for (const Shape& s : {chain, Shape::boolean(BoolOp::Union, parts)}) {
    const Mesh m = to_mesh(s);
    EXPECT_TRUE(check_manifold(m).ok());
    EXPECT_GT(volume(m), 1000);
    EXPECT_LT(volume(m), 1000.001);
    EXPECT_NO_THROW(check_printable(round_for_export(m, Precision::Double), Precision::Double));
    RoundingRepair repair;
    const Mesh f = round_for_export(m, Precision::Float, &repair);
    EXPECT_GT(repair.cleaned, 0u);  // rounding to float did damage, and it was repaired
    EXPECT_NO_THROW(check_printable(f, Precision::Float));
    EXPECT_TRUE(check_manifold(f).ok());
    EXPECT_NEAR(volume(f), 1000, 1e-3);
    EXPECT_EQ(genus(f), 0);
  }
}

// The bench's grid of rotated cubes (bench/models/rotated_cubes.lua), 4×4×4:
// the planned union and a union of the four layers' unions are the same
// exact solid. (Eight cubes around a cell corner can leave a void there, so
// the mesh has inner shells.)
TEST(Boolean, RotatedCubeGridIsValidAndExportable) {
  std::vector<Shape> parts, layers;
  for (int i = 0; i < 4; ++i) {
    std::vector<Shape> layer;
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k)
        layer.push_back(Shape::cube({10, 10, 10}, true)
                            .rotated(Quat::from_axis_angle({1, 2, 3}, 7 * i + 3 * j + k))
                            .translated({9.0 * i, 9.0 * j, 9.0 * k}));
    parts.insert(parts.end(), layer.begin(), layer.end());
    layers.push_back(Shape::boolean(BoolOp::Union, layer));
  }
  const Shape grid = Shape::boolean(BoolOp::Union, parts);
  const Mesh m = to_mesh(grid);
  EXPECT_TRUE(check_manifold(m).ok());
  EXPECT_GT(volume(m), 27.0 * 27 * 27);  // the cubes overlap, so the centers' box is inside
  EXPECT_LT(volume(m), 64.0 * 1000);
  EXPECT_NEAR(volume(to_mesh(Shape::boolean(BoolOp::Union, layers))), volume(m), 1e-9 * volume(m));
  expect_exportable(grid);
}

// With CGAL, a moved primitive enters a boolean at the coordinates it would
// be exported with on its own (the nearest doubles), so the corners a union
// keeps are those very points; a turned one keeps its exact image and its
// flat faces. The plane engine snaps both to its grid: the corners are
// within the snap bound of those points.
TEST(Boolean, MovedPrimitivesArePlacedAtTheirExportedPoints) {
  for (const Budget& engine : {cgal(), Budget{}}) {
    const bool exact = engine.engine == Budget::Engine::Cgal;
    SCOPED_TRACE(exact ? "cgal" : "plane");
    const Shape post = Shape::cylinder(4, 1.1, 1.1, {.fn = 24}).translated({0.1, 0.2, 0.3});
    const Shape slab = box({3, 3, 1}, {-1.4, -1.3, 4});  // overlaps the post's top
    const Mesh alone = to_mesh(post);
    const Mesh both = to_mesh(Shape::boolean(BoolOp::Union, {post, slab}), engine);
    std::size_t kept = 0;
    for (const Vec3& v : alone.vertices) {
      if (v.z > 4) continue;  // the top ring is inside the slab
      ++kept;
      double nearest = 1e300;
      for (const Vec3& w : both.vertices) nearest = std::min(nearest, norm(w - v));
      EXPECT_LE(nearest, exact ? 0 : 5 * 0x1p-30) << to_string(v);  // the extent is 5.3
    }
    EXPECT_EQ(kept, 24u);
    // A box turned 30° and one moved along its turned x axis (by exactly the
    // rotation matrix's first column) by less than its size: they share four
    // exactly coplanar faces, each merged into one polygon by CGAL, which
    // rounded images would have bent apart (and snapped ones do, by less
    // than the snap bound).
    const Quat q = Quat::from_axis_angle({1, 2, 3}, 30);
    const Shape a = Shape::cube({2, 2, 2}).rotated(q);
    const Shape b = Shape::cube({2, 2, 2}).rotated(q).translated(q.rotate({1, 0, 0}));
    const Mesh u = to_mesh(Shape::boolean(BoolOp::Union, {a, b}), engine);
    EXPECT_NEAR(volume(u), 12, exact ? 1e-12 : snap_bound(u));
    if (exact) {
      EXPECT_EQ(u.triangles.size(), 12u);
    }
    EXPECT_TRUE(check_manifold(u).ok());
  }
}

TEST(Boolean, RecordsOnBooleanResultsAreExact) {
  const Shape u =
      Shape::boolean(BoolOp::Union, {box({2, 2, 2}, {0, 0, 0}), box({2, 2, 2}, {1, 1, 1})});
  const Shape turned = u.rotated(Quat::from_axis_angle({1, 1, 1}, 33)).translated({5, 0, 0});
  EXPECT_NEAR(volume(to_mesh(turned)), 16 - 1, 1e-12);
  const Shape again =
      Shape::boolean(BoolOp::Difference, {turned, box({100, 100, 100}, {-50, -50, 3})});
  EXPECT_TRUE(check_manifold(to_mesh(again)).ok());
}

// A mirror is no record: it wraps the shape in a matrix node, whose solid is
// the child's exact solid under the exact map. Mirrored twice, a boolean of
// turned cubes (vertices no double holds) is itself again, to the last bit:
// the difference is empty. Rounded to doubles in between, it would leave
// slivers.
TEST(Boolean, MirroredBooleanResultsStayExact) {
  const Shape turned = Shape::cube({2, 2, 2}, true).rotated(Quat::from_axis_angle({1, 2, 3}, 31));
  const Shape u = Shape::boolean(BoolOp::Union, {box({2, 2, 2}, {0, 0, 0}), turned});
  const Shape twice = u.mirrored({1, 0, 0}).mirrored({1, 0, 0});
  EXPECT_TRUE(boolean(to_solid(twice), to_solid(u), BoolOp::Difference).empty());
  EXPECT_TRUE(boolean(to_solid(u), to_solid(twice), BoolOp::Difference).empty());
  const Mesh once = to_mesh(u.mirrored({1, 0, 0}));
  EXPECT_NEAR(volume(once), volume(to_mesh(u)), 1e-12);
  EXPECT_TRUE(check_manifold(once).ok());
}

TEST(Boolean, TwoDimensionalOperandsUseClipperAndMixingIsRefused) {
  const Shape u = Shape::boolean(
      BoolOp::Union, {Shape::square({2, 2}), Shape::square({2, 2}).translated({1, 1, 0})});
  EXPECT_EQ(u.dim(), Dim::Two);
  EXPECT_DOUBLE_EQ(area(to_polygon(u)), 7);
  const Mesh plate =
      to_mesh(Shape::boolean(BoolOp::Difference,
                             {Shape::square({10, 10}), Shape::square({2, 2}).translated({4, 4, 0})})
                  .linear_extrude({.height = 1}));
  EXPECT_DOUBLE_EQ(volume(plate), 96);
  EXPECT_EQ(genus(plate), 1);
  try {
    Shape::boolean(BoolOp::Union, {Shape::circle(1), Shape::cube({1, 1, 1})});
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot mix 2D and 3D shapes"), std::string::npos)
        << e.what();
  }
}

TEST(Hull, OfPointsAndShapes) {
  const Mesh tetra = convex_hull({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.1, 0.1, 0.1}});
  EXPECT_NEAR(volume(tetra), 1.0 / 6, 1e-15);
  EXPECT_EQ(tetra.vertices.size(), 4u);
  // Two unit cubes 3 apart along x: a 4×1×1 box.
  const Shape h = Shape::hull({box({1, 1, 1}, {0, 0, 0}), box({1, 1, 1}, {3, 0, 0})});
  EXPECT_NEAR(volume(to_mesh(h)), 4, 1e-12);
  expect_exportable(h);
  EXPECT_THROW(convex_hull({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}), Error);
}

// A hull comes in one canonical order (vertices by coordinates, each
// triangle from its lowest vertex, triangles sorted), not in CGAL's, which
// can follow where its handles lie in memory (tests/determinism_check.cmake
// runs a minkowski sum with and without huge pages). Sums of a cube's and a
// sphere's points, many of them coplanar.
TEST(Hull, ComesInCanonicalOrder) {
  const Mesh c = to_mesh(Shape::cube({10, 6, 2})), s = to_mesh(Shape::sphere(1, {.fn = 12}));
  std::vector<Vec3> sums;
  for (const Vec3& p : c.vertices)
    for (const Vec3& q : s.vertices) sums.push_back(p + q);
  const Mesh h = convex_hull(sums);
  EXPECT_TRUE(
      std::is_sorted(h.vertices.begin(), h.vertices.end(), [](const Vec3& p, const Vec3& q) {
        return std::tie(p.x, p.y, p.z) < std::tie(q.x, q.y, q.z);
      }));
  EXPECT_TRUE(std::is_sorted(h.triangles.begin(), h.triangles.end()));
  for (const Triangle& t : h.triangles) EXPECT_LT(t[0], std::min(t[1], t[2]));
  EXPECT_TRUE(check_manifold(h).ok());
  EXPECT_NEAR(
      volume(h),
      volume(to_mesh(Shape::minkowski({Shape::cube({10, 6, 2}), Shape::sphere(1, {.fn = 12})}))),
      1e-9);
}

// Minkowski of convex shapes: box ⊕ box is the box of the summed sizes; a
// rounded plate (box ⊕ sphere) spans the box plus the sphere's widest ring.
TEST(Minkowski, ConvexSums) {
  const Shape a = Shape::cube({1, 2, 3}), b = Shape::cube({2, 2, 2}, true);
  const Mesh m = to_mesh(Shape::minkowski({a, b}));
  EXPECT_NEAR(volume(m), 3 * 4 * 5, 1e-12);
  EXPECT_TRUE(test::near(bounds(m).min, {-1, -1, -1}, 1e-15));
  const Mesh rounded =
      to_mesh(Shape::minkowski({Shape::cube({10, 10, 2}), Shape::sphere(1, {.fn = 16})}));
  const Box box = bounds(rounded);
  // The sphere's widest ring (OpenSCAD latitudes: 8 rings, the 4th at 78.75°).
  EXPECT_NEAR(box.max.x - box.min.x, 10 + 2 * std::sin(3.5 / 8 * std::numbers::pi), 1e-12);
  EXPECT_TRUE(check_manifold(rounded).ok());
  expect_exportable(Shape::minkowski({Shape::cube({10, 10, 2}), Shape::sphere(1, {.fn = 16})}));
}

// One non-convex operand: (A + c) ∪ ⋃ hull(f ⊕ C) over A's triangles. An L
// plate (10×10×2 minus a 5×5 corner) grown by the unit cube is the L of
// (11·11 − 5·5)·3; a ring keeps its hole (genus 1); the result is exportable.
TEST(Minkowski, OneNonConvexOperandIsSummedFaceByFace) {
  const Shape l = Shape::boolean(
      BoolOp::Difference, {Shape::cube({10, 10, 2}), Shape::cube({5, 5, 2}).translated({5, 5, 0})});
  const Shape grown = Shape::minkowski({l, Shape::cube({1, 1, 1})});
  const Mesh m = to_mesh(grown);
  EXPECT_NEAR(volume(m), (11 * 11 - 5 * 5) * 3, 1e-9);
  EXPECT_TRUE(test::near(bounds(m).max, {11, 11, 3}, 1e-12));
  EXPECT_EQ(genus(m), 0);
  expect_exportable(grown);
  // Order does not matter, and a lone operand is itself.
  EXPECT_NEAR(volume(to_mesh(Shape::minkowski({Shape::cube({1, 1, 1}), l}))), 288, 1e-9);
  EXPECT_NEAR(volume(to_mesh(Shape::minkowski({l}))), 75 * 2, 1e-9);

  const Shape ring = Shape::boolean(BoolOp::Difference, {Shape::cylinder(2, 10, 10, {.fn = 24}),
                                                         Shape::cylinder(2, 6, 6, {.fn = 24})});
  const Mesh r = to_mesh(Shape::minkowski({ring, Shape::cube({1, 1, 1}, true)}));
  EXPECT_TRUE(check_manifold(r).ok());
  EXPECT_EQ(genus(r), 1);
  EXPECT_NEAR(bounds(r).max.z - bounds(r).min.z, 3, 1e-12);
}

// Two non-convex operands are refused, naming them (their sum would unite
// pieces that touch along edges and at points, where CGAL's corefinement
// can loop forever).
TEST(Minkowski, TwoNonConvexOperandsAreRefused) {
  const Shape l = Shape::boolean(BoolOp::Union, {Shape::cube({2, 1, 1}), Shape::cube({1, 2, 1})});
  try {
    Shape::minkowski({l, Shape::cube({1, 1, 1}), l});
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("(operand 3) are both non-convex"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace versor

namespace versor {
namespace {

// A quarter turn is an exact permutation (no 2.2e-16 residues), so a cube
// turned 90° about a pivot meets its neighbour face to face exactly and the
// union merges to one 10×20×10 box of 12 triangles.
TEST(Boolean, QuarterTurnsMeetExactly) {
  for (const Vec3 axis : {Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}}) {
    for (int k = -4; k <= 4; ++k) {
      const Mat4 r = Mat4::rotation(Quat::from_axis_angle(axis, 90.0 * k));
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) EXPECT_EQ(r.m[i][j], std::round(r.m[i][j])) << k;
    }
  }
  const Shape a = Shape::cube({10, 10, 10});
  const Shape b = a.rotated_about(Quat::from_axis_angle({0, 0, 1}, 90), {10, 0, 0});
  const Mesh u = to_mesh(Shape::boolean(BoolOp::Union, {a, b}));
  EXPECT_EQ(volume(u), 2000);
  EXPECT_EQ(u.triangles.size(), 12u);
  EXPECT_TRUE(test::near(bounds(u).min, {0, -10, 0}, 0));
  expect_exportable(Shape::boolean(BoolOp::Union, {a, b}));
}

}  // namespace
}  // namespace versor
