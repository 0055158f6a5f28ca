// Meshes, primitives and extrusion, against closed forms.
#include <versor/error.h>
#include <versor/eval.h>
#include <versor/geometry.h>
#include <versor/mesh.h>
#include <versor/shape.h>

#include <cmath>
#include <numbers>

#include "support.h"

namespace versor {
namespace {

using test::near;

// Area of the regular n-gon inscribed in radius r: (n/2) r² sin(2π/n).
double ngon_area(double r, int n) {
  return 0.5 * n * r * r * std::sin(2 * std::numbers::pi / n);
}

double rel(double a, double b) {
  return std::fabs(a - b) / std::fabs(b);
}

TEST(Mesh, CubeMeasures) {
  const Mesh m = cube_mesh({2, 3, 4}, false);
  EXPECT_EQ(m.triangles.size(), 12u);
  EXPECT_DOUBLE_EQ(volume(m), 24);
  EXPECT_DOUBLE_EQ(area(m), 2 * (6 + 8 + 12));
  const Box b = bounds(m);
  EXPECT_EQ(b.min, (Vec3{0, 0, 0}));
  EXPECT_EQ(b.max, (Vec3{2, 3, 4}));
  EXPECT_TRUE(check_manifold(m).ok());
  EXPECT_EQ(genus(m), 0);
  EXPECT_EQ(bounds(cube_mesh({2, 2, 2}, true)).min, (Vec3{-1, -1, -1}));
}

TEST(Mesh, ManifoldCheckFindsOpenAndFlippedMeshes) {
  Mesh open = cube_mesh({1, 1, 1}, false);
  open.triangles.pop_back();
  const ManifoldReport a = check_manifold(open);
  EXPECT_EQ(a.boundary_edges, 3u);
  EXPECT_NE(a.describe().find("3 boundary edges (the mesh is open)"), std::string::npos)
      << a.describe();

  Mesh flipped = cube_mesh({1, 1, 1}, false);
  std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
  const ManifoldReport b = check_manifold(flipped);
  EXPECT_FALSE(b.ok());
  EXPECT_GT(b.overused_edges, 0u);

  Mesh bad = cube_mesh({1, 1, 1}, false);
  bad.triangles[0] = {0, 0, 1};
  EXPECT_EQ(check_manifold(bad).bad_indices, 1u);
}

// GCC 12 at -O2 folds (double)(float)x back to x; the helper must not.
TEST(Mesh, RoundToFloatReallyRounds) {
  volatile double tiny = 1e-12;  // not a constant the compiler can fold
  EXPECT_EQ(round_to_float(0.5 + tiny), 0.5);
  EXPECT_EQ(round_to_float(Vec3{0.1, 1.0 / 3, 2}),
            (Vec3{0.100000001490116119384765625, 0.3333333432674407958984375, 2}));
}

TEST(Mesh, MirrorKeepsOutwardOrientation) {
  const Mesh m = transformed(cube_mesh({1, 2, 3}, false), Mat4::scaling({-1, 1, 1}));
  EXPECT_DOUBLE_EQ(volume(m), 6);
  EXPECT_TRUE(check_manifold(m).ok());
}

TEST(Geometry, CircleSegmentsFollowOpenScad) {
  EXPECT_EQ(circle_segments(10, {}), 30);         // min(360/12, 2π·10/2 = 31.4) = 30
  EXPECT_EQ(circle_segments(1, {}), 5);           // at least 5
  EXPECT_EQ(circle_segments(3, {0, 12, 2}), 10);  // ceil(2π·3/2 = 9.42)
  EXPECT_EQ(circle_segments(3, {64, 12, 2}), 64);
  EXPECT_THROW(circle_segments(3, {2, 12, 2}), Error);
  EXPECT_THROW(circle_segments(3, {0, 0, 2}), Error);
}

TEST(Geometry, CirclePolygonIsTheInscribedNgon) {
  const Polygon2 p = circle_polygon(5, 7);
  ASSERT_EQ(p.rings.size(), 1u);
  EXPECT_EQ(p.rings[0][0], (Vec2{5, 0}));
  EXPECT_LT(rel(area(p), ngon_area(5, 7)), 1e-14);
  EXPECT_GT(signed_area(p.rings[0]), 0);  // counter-clockwise
}

TEST(Geometry, ExtrudedCircleIsAClosedPrism) {
  for (int n : {3, 5, 64, 256}) {
    const Mesh m = linear_extrude(circle_polygon(10, n), {.height = 2.5});
    EXPECT_LT(rel(volume(m), ngon_area(10, n) * 2.5), 1e-12) << n;
    // Side area: n rectangles of side 2r sin(π/n) by h, plus two caps.
    const double side = n * 2 * 10 * std::sin(std::numbers::pi / n) * 2.5;
    EXPECT_LT(rel(area(m), side + 2 * ngon_area(10, n)), 1e-12) << n;
    EXPECT_TRUE(check_manifold(m).ok()) << n;
    EXPECT_EQ(genus(m), 0);
    EXPECT_EQ(m.triangles.size(), static_cast<std::size_t>(2 * (n - 2) + 2 * n));
  }
  const Box b = bounds(linear_extrude(circle_polygon(1, 4), {.height = 2, .center = true}));
  EXPECT_EQ(b.min.z, -1);
  EXPECT_EQ(b.max.z, 1);
}

TEST(Geometry, ExtrudedRingWithHoleHasGenusOne) {
  Polygon2 p = circle_polygon(10, 32);
  std::vector<Vec2> hole = circle_polygon(4, 16).rings[0];
  std::reverse(hole.begin(), hole.end());  // holes wind clockwise
  p.rings.push_back(hole);
  const Mesh m = linear_extrude(p, {.height = 3});
  EXPECT_LT(rel(volume(m), (ngon_area(10, 32) - ngon_area(4, 16)) * 3), 1e-12);
  EXPECT_TRUE(check_manifold(m).ok());
  EXPECT_EQ(genus(m), 1);
  Mesh open = m;
  open.triangles.pop_back();
  try {
    genus(open);
    ADD_FAILURE() << "a genus for an open mesh";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("genus needs a closed 2-manifold: 3 boundary edges", 0),
              0u)
        << e.what();
  }
}

TEST(Geometry, TriangulationIgnoresRingWindingForWalls) {
  Polygon2 cw = circle_polygon(3, 12);
  std::reverse(cw.rings[0].begin(), cw.rings[0].end());
  const Mesh m = linear_extrude(cw, {.height = 1});
  EXPECT_GT(volume(m), 0);
  EXPECT_TRUE(check_manifold(m).ok());
}

TEST(Geometry, BadPolygonsAreErrors) {
  Polygon2 crossing{{{{0, 0}, {2, 2}, {2, 0}, {0, 2}}}};  // a bow tie
  EXPECT_THROW(triangulate(crossing), Error);
  Polygon2 repeated{{{{0, 0}, {1, 0}, {2, 0}, {2, 2}, {1, 0}}}};
  try {
    triangulate(repeated);
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "polygon repeats the point (1, 0) (points 2 and 5)");
  }
  EXPECT_THROW(triangulate(Polygon2{{{{0, 0}, {1, 0}}}}), Error);
}

TEST(Mesh, ValidateSolidSaysWhatIsWrongWithWhat) {
  auto message = [](const Mesh& m) {
    try {
      validate_solid(m, "part.off");
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::Geometry);
      return std::string(e.what());
    }
    return std::string("a solid");
  };
  Mesh m = cube_mesh({1, 1, 1}, false);
  EXPECT_EQ(message(m), "a solid");
  Mesh inside_out = m;
  for (Triangle& t : inside_out.triangles) std::swap(t[1], t[2]);
  EXPECT_EQ(message(inside_out), "part.off is inside out (its faces wind inward)");
  Mesh flat = m;
  for (Vec3& v : flat.vertices) v.z = 0;
  EXPECT_EQ(message(flat), "part.off is flat (zero volume)");
  m.triangles.pop_back();
  EXPECT_EQ(message(m).rfind("part.off is not a closed solid: 3 boundary edges", 0), 0u);
}

TEST(Mesh, DropUnusedVerticesKeepsTheOthersInOrder) {
  Mesh m{{{0, 0, 0}, {9, 9, 9}, {1, 0, 0}, {9, 9, 9}, {0, 1, 0}}, {{0, 2, 4}}};
  const std::vector<std::uint32_t> index = drop_unused_vertices(m);
  EXPECT_EQ(index, (std::vector<std::uint32_t>{0, kDropped, 1, kDropped, 2}));
  EXPECT_EQ(m.vertices, (std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}));
  EXPECT_EQ(m.triangles, (std::vector<Triangle>{{0, 1, 2}}));
}

TEST(Mesh, FaceComponentsFloodAcrossSharedEdges) {
  Mesh two = cube_mesh({1, 1, 1}, false);
  append(two, transformed(cube_mesh({1, 1, 1}, false), Mat4::translation({3, 0, 0})));
  auto always = [](std::size_t, std::size_t, std::size_t) { return true; };
  const std::vector<std::uint32_t> parts = face_components(two.triangles, always);
  for (std::size_t f = 0; f < 12; ++f) EXPECT_EQ(parts[f], 0u);
  for (std::size_t f = 12; f < 24; ++f) EXPECT_EQ(parts[f], 1u);
  // Joined only while coplanar with the seed: the six faces of each cube.
  auto normal = [&](std::size_t f) {
    const Triangle& t = two.triangles[f];
    const Vec3 a = two.vertices[t[0]];
    return cross(two.vertices[t[1]] - a, two.vertices[t[2]] - a);
  };
  const std::vector<std::uint32_t> faces =
      face_components(two.triangles, [&](std::size_t seed, std::size_t, std::size_t g) {
        return cross(normal(seed), normal(g)) == Vec3{} && dot(normal(seed), normal(g)) > 0;
      });
  EXPECT_EQ(*std::max_element(faces.begin(), faces.end()), 11u);
}

TEST(Shape, RecordIsAppliedOnEvaluation) {
  const Shape s =
      Shape::cube({2, 2, 2}).with_center({1, 1, 1}).rotated(Quat::from_axis_angle({0, 0, 1}, 45));
  const Box b = bounds(to_mesh(s));
  EXPECT_TRUE(near(b.min, {1 - std::sqrt(2.0), 1 - std::sqrt(2.0), 0}, 1e-14));
  EXPECT_TRUE(near(b.max, {1 + std::sqrt(2.0), 1 + std::sqrt(2.0), 2}, 1e-14));
  EXPECT_NEAR(volume(to_mesh(s)), 8, 1e-12);
}

TEST(Shape, CircleRecordStartsAtItsCenter) {
  const Shape c = Shape::circle(2, {8, 12, 2}, {5, 6});
  EXPECT_EQ(c.transform().translation(), (Vec3{5, 6, 0}));
  // Spinning about its own center leaves it in place.
  const Shape spun = c.rotated(Quat::from_axis_angle({0, 0, 1}, 45));
  const Box b = bounds(to_mesh(spun.linear_extrude({.height = 1})));
  EXPECT_TRUE(near(b.min, {3, 4, 0}, 1e-14));
  EXPECT_TRUE(near(b.max, {7, 8, 1}, 1e-14));
}

TEST(Shape, TwoDimensionalShapesStayInTheirPlane) {
  const Shape c = Shape::circle(1);
  EXPECT_NO_THROW(c.rotated(Quat::from_axis_angle({0, 0, 1}, 30)));
  try {
    c.rotated(Quat::from_axis_angle({1, 0, 0}, 30));
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("would leave the z = 0 plane"), std::string::npos);
  }
  EXPECT_THROW(c.translated({0, 0, 1}), Error);
  EXPECT_THROW(to_mesh(c), Error);
  EXPECT_THROW(Shape::cube({1, 1, 1}).linear_extrude({.height = 1}), Error);
  // A half turn about x flips the plane onto itself: allowed, still outward.
  const Mesh m =
      to_mesh(c.rotated(Quat::from_axis_angle({1, 0, 0}, 180)).linear_extrude({.height = 1}));
  EXPECT_GT(volume(m), 0);
}

TEST(Shape, DescribeShowsKindAndRecord) {
  const Shape s = Shape::cube({10, 10, 10})
                      .translated({1, 2, 3})
                      .rotated(Quat::from_axis_angle({0, 0, 1}, 90))
                      .rotated(Quat::from_axis_angle({1, 0, 0}, 90));
  EXPECT_EQ(s.describe(),
            "cube 10×10×10 @ t=(1, 2, 3) rot 120° about (0.57735, -0.57735, 0.57735)");
}

TEST(Shape, SiteIsKeptByStepsAndAttributesNotByNewShapes) {
  const Shape c = Shape::cube({1, 1, 1}).with_site("part.lua:3");
  EXPECT_EQ(Shape::cube({1, 1, 1}).site(), "");
  EXPECT_EQ(c.translated({1, 0, 0}).scaled({2, 2, 2}).with_color({1, 0, 0, 1}).site(),
            "part.lua:3");
  EXPECT_EQ(c.with_name("lid").rotated(Quat::from_axis_angle({0, 0, 1}, 30)).site(), "part.lua:3");
  // Operations that make a new node leave its site to the front end.
  EXPECT_EQ(Shape::boolean(BoolOp::Union, {c, c.translated({2, 0, 0})}).site(), "");
  EXPECT_EQ(c.mirrored({1, 0, 0}).site(), "");
  EXPECT_EQ(c.with_site("other.lua:1"), c);  // not part of equality
}

}  // namespace
}  // namespace versor
