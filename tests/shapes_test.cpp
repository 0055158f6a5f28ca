// Primitives and extrusions against closed forms for their tessellations.
// Reference formulas (not the code under test):
//  - regular n-gon of circumradius ρ: area (n/2) ρ² sin(2π/n), side 2ρ sin(π/n),
//    apothem ρ cos(π/n);
//  - a band between two coaxial n-gons at heights z1 > z2 with aligned
//    vertices is a prismatoid with planar trapezoid sides:
//    V = h/6 (A1 + 4 Am + A2), Am the n-gon of the mean radius;
//  - a polygon swept in n straight steps of Δθ about an axis it does not
//    cross: V = n sin(Δθ) x̄ A (Pappus for the polygonal sweep; the Jacobian
//    of (x, z, t) -> wedge is x sin Δθ).
#include <versor/error.h>
#include <versor/eval.h>
#include <versor/export.h>
#include <versor/geometry.h>
#include <versor/shape.h>

#include <cmath>
#include <numbers>

#include "support.h"

namespace versor {
namespace {

using test::near;
constexpr double kPi = std::numbers::pi;

double ngon_area(double rho, int n) {
  return 0.5 * n * rho * rho * std::sin(2 * kPi / n);
}
double side(double rho, int n) {
  return 2 * rho * std::sin(kPi / n);
}
double apothem(double rho, int n) {
  return rho * std::cos(kPi / n);
}
double rel(double a, double b) {
  return std::fabs(a - b) / std::fabs(b);
}

// Volume and area of the solid between coaxial n-gons (rho_i at z_i),
// capped at both ends.
struct Measures {
  double volume = 0, area = 0;
};
Measures stacked_ngons(const std::vector<double>& rho, const std::vector<double>& z, int n) {
  Measures m;
  for (std::size_t i = 0; i + 1 < rho.size(); ++i) {
    const double h = std::fabs(z[i] - z[i + 1]);
    m.volume += h / 6 *
                (ngon_area(rho[i], n) + 4 * ngon_area((rho[i] + rho[i + 1]) / 2, n) +
                 ngon_area(rho[i + 1], n));
    const double slant = std::hypot(h, apothem(rho[i], n) - apothem(rho[i + 1], n));
    m.area += n * (side(rho[i], n) + side(rho[i + 1], n)) / 2 * slant;
  }
  m.area += ngon_area(rho.front(), n) + ngon_area(rho.back(), n);
  return m;
}

void expect_solid(const Mesh& m, int genus_expected) {
  EXPECT_TRUE(check_manifold(m).ok()) << check_manifold(m).describe();
  EXPECT_EQ(genus(m), genus_expected);
  EXPECT_NO_THROW(check_printable(m, Precision::Float));
}

TEST(Sphere, MatchesOpenScadTessellationAndClosedForms) {
  for (int n : {3, 4, 5, 12, 32, 101}) {
    const double r = 7;
    const int rings = (n + 1) / 2;
    std::vector<double> rho, z;
    for (int i = 0; i < rings; ++i) {
      const double phi = kPi * (i + 0.5) / rings;  // OpenSCAD's ring latitudes
      rho.push_back(r * std::sin(phi));
      z.push_back(r * std::cos(phi));
    }
    const Mesh m = sphere_mesh(r, n);
    const Measures ref = stacked_ngons(rho, z, n);
    EXPECT_LT(rel(volume(m), ref.volume), 1e-12) << n;
    EXPECT_LT(rel(area(m), ref.area), 1e-12) << n;
    EXPECT_EQ(m.vertices.size(), static_cast<std::size_t>(n * rings));
    EXPECT_TRUE(near(m.vertices[0], {rho[0], 0, z[0]}, 1e-15));
    expect_solid(m, 0);
  }
  // OpenSCAD's default resolution for r = 10: 30 segments, 15 rings.
  EXPECT_EQ(to_mesh(Shape::sphere(10)).vertices.size(), 30u * 15u);
}

TEST(Cylinder, FrustumConeAndApexBelow) {
  const int n = 24;
  const Mesh c = cylinder_mesh(10, 3, 3, n, false);
  EXPECT_LT(rel(volume(c), ngon_area(3, n) * 10), 1e-12);
  EXPECT_LT(rel(area(c), 2 * ngon_area(3, n) + n * side(3, n) * 10), 1e-12);
  expect_solid(c, 0);

  const Mesh f = cylinder_mesh(4, 5, 2, n, true);
  const Measures ref = stacked_ngons({2, 5}, {2, -2}, n);
  EXPECT_LT(rel(volume(f), ref.volume), 1e-12);
  EXPECT_LT(rel(area(f), ref.area), 1e-12);
  EXPECT_EQ(bounds(f).min.z, -2);
  expect_solid(f, 0);

  for (const Mesh& cone : {cylinder_mesh(6, 3, 0, n, false), cylinder_mesh(6, 0, 3, n, false)}) {
    EXPECT_LT(rel(volume(cone), ngon_area(3, n) * 6 / 3), 1e-12);
    const double slant = std::hypot(6.0, apothem(3, n));
    EXPECT_LT(rel(area(cone), ngon_area(3, n) + n * side(3, n) / 2 * slant), 1e-12);
    EXPECT_EQ(bounds(cone).min.z, 0);
    EXPECT_EQ(bounds(cone).max.z, 6);
    expect_solid(cone, 0);
  }
  EXPECT_THROW(cylinder_mesh(1, 0, 0, n, false), Error);
  EXPECT_THROW(cylinder_mesh(-1, 1, 1, n, false), Error);
}

TEST(Torus, VolumeByPappusForPolygons) {
  const Mesh t = torus_mesh(20, 5, 48, 16);
  EXPECT_LT(rel(volume(t), 48 * std::sin(2 * kPi / 48) * 20 * ngon_area(5, 16)), 1e-12);
  expect_solid(t, 1);
  EXPECT_EQ(t.triangles.size(), 2u * 48u * 16u);
  EXPECT_THROW(torus_mesh(5, 5, 8, 8), Error);
}

TEST(RotateExtrude, IssueFigureForCircleAtTwenty) {
  Polygon2 p = circle_polygon(5, 64);
  for (Vec2& v : p.rings[0]) v.x += 20;
  RotateExtrude o;
  o.resolution.fn = 128;
  const Mesh m = rotate_extrude(p, o);
  EXPECT_NEAR(volume(m), 9849.80, 0.01);
  EXPECT_LT(rel(volume(m), 128 * std::sin(2 * kPi / 128) * 20 * ngon_area(5, 64)), 1e-12);
  expect_solid(m, 1);
}

TEST(RotateExtrude, PartialSweepHasCaps) {
  const Polygon2 sq{{{{1, 0}, {3, 0}, {3, 2}, {1, 2}}}};  // x̄ = 2, A = 4
  for (double angle : {90.0, -90.0, 270.0}) {
    RotateExtrude o;
    o.angle = angle;
    o.resolution.fn = 36;
    const Mesh m = rotate_extrude(sq, o);
    const int steps = static_cast<int>(std::ceil(36 * std::fabs(angle) / 360));
    const double dtheta = std::fabs(angle) / steps * kPi / 180;
    EXPECT_LT(rel(volume(m), steps * std::sin(dtheta) * 2 * 4), 1e-12) << angle;
    expect_solid(m, 0);
  }
}

TEST(RotateExtrude, PointsOnTheAxisAreShared) {
  const Polygon2 sq{{{{0, 0}, {2, 0}, {2, 1}, {0, 1}}}};
  RotateExtrude o;
  o.resolution.fn = 20;
  const Mesh m = rotate_extrude(sq, o);
  EXPECT_LT(rel(volume(m), ngon_area(2, 20)), 1e-12);  // a 20-gon prism of height 1
  expect_solid(m, 0);
  EXPECT_EQ(m.vertices.size(), 2u + 2u * 20u);
  o.angle = 180;
  expect_solid(rotate_extrude(sq, o), 0);
  const Polygon2 across{{{{-1, 0}, {2, 0}, {2, 1}}}};
  EXPECT_THROW(rotate_extrude(across, o), Error);
}

TEST(LinearExtrude, TwistStaysClosedAndTurnsClockwise) {
  const Polygon2 sq = square_polygon({10, 2}, true);
  LinearExtrude o{.height = 20, .twist = 90, .slices = 30};
  const Mesh m = linear_extrude(sq, o);
  expect_solid(m, 0);
  EXPECT_EQ(m.vertices.size(), 4u * 31u);
  // The top corner that started at (5, -1) turned 90° clockwise seen from +z:
  // (x, y) -> (y, -x).
  EXPECT_TRUE(near(m.vertices[30 * 4 + 1], {-1, -5, 20}, 1e-12)) << to_string(m.vertices[121]);
  // The default slice count follows the resolution: 360 twist, fn = 16 -> 16.
  LinearExtrude d{.height = 5, .twist = 360};
  d.resolution.fn = 16;
  EXPECT_EQ(extrude_slices(sq, d), 16);
  expect_solid(linear_extrude(sq, d), 0);
  // Given slices are 1 to kMaxSegments (the range lives here, not in the binding).
  for (const int bad : {0, -3, kMaxSegments + 1}) {
    d.slices = bad;
    EXPECT_THROW(extrude_slices(sq, d), Error) << bad;
  }
}

TEST(LinearExtrude, ScaleMakesAFrustum) {
  const int n = 20;
  const Polygon2 c = circle_polygon(4, n);
  const Mesh m = linear_extrude(c, {.height = 6, .scale = {0.5, 0.5}});
  EXPECT_LT(rel(volume(m), stacked_ngons({4, 2}, {0, 6}, n).volume), 1e-12);
  expect_solid(m, 0);
  expect_solid(linear_extrude(c, {.height = 6, .twist = -45, .scale = {2, 0.5}}), 0);
  EXPECT_THROW(linear_extrude(c, {.height = 6, .scale = {-1, 1}}), Error);
  expect_solid(linear_extrude(c, {.height = 6, .scale = {0, 1}}), 0);  // to an edge (issue 15)
}

TEST(LinearExtrude, HoleKeepsAreaTimesHeight) {
  Polygon2 p = square_polygon({10, 10}, true);
  p.rings.push_back(circle_polygon(3, 32).rings[0]);  // wound the wrong way on purpose
  const Polygon2 n = normalized(p);
  EXPECT_LT(signed_area(n.rings[1]), 0);  // the hole now winds clockwise
  const Mesh m = linear_extrude(n, {.height = 4, .twist = 30, .slices = 5});
  expect_solid(m, 1);
  EXPECT_LT(rel(volume(linear_extrude(n, {.height = 4})), (100 - ngon_area(3, 32)) * 4), 1e-12);
}

TEST(Circle, ToleranceAndCircumscribedFit) {
  for (double tol : {0.1, 0.01, 0.001}) {
    const int n = circle_segments(10, {.tol = tol});
    EXPECT_LE(10 * (1 - std::cos(kPi / n)), tol * (1 + 1e-12)) << tol;  // sagitta within tol
    EXPECT_GT(10 * (1 - std::cos(kPi / (n - 1))), tol) << tol;          // and n is the fewest
  }
  const Polygon2 outer = circle_polygon(3, 6, Fit::Outer);
  const Vec2 a = outer.rings[0][0], b = outer.rings[0][1];
  EXPECT_NEAR(std::hypot((a.x + b.x) / 2, (a.y + b.y) / 2), 3, 1e-14);  // edges touch the circle
  EXPECT_NEAR(area(outer), 6 * 3 * 3 * std::tan(kPi / 6), 1e-12);
  EXPECT_THROW(circle_segments(1, {.fn = 2e6}), Error);
}

TEST(Polygon, NormalisesNestedRingsAndRejectsTouching) {
  // outer, hole, island: the island is solid again.
  Polygon2 p{{{{0, 0}, {0, 10}, {10, 10}, {10, 0}},  // clockwise: will be reversed
              {{2, 2}, {8, 2}, {8, 8}, {2, 8}},      // counter-clockwise hole: reversed
              {{4, 4}, {6, 4}, {6, 6}, {4, 6}}}};
  const Polygon2 n = normalized(p);
  EXPECT_GT(signed_area(n.rings[0]), 0);
  EXPECT_LT(signed_area(n.rings[1]), 0);
  EXPECT_GT(signed_area(n.rings[2]), 0);
  EXPECT_DOUBLE_EQ(area(n), 100 - 36 + 4);
  expect_solid(linear_extrude(n, {.height = 1}), 1);

  auto message = [](const Polygon2& q) {
    try {
      normalized(q);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  // A hole whose corner touches the outer ring's edge.
  EXPECT_EQ(message({{{{0, 0}, {10, 0}, {10, 10}, {0, 10}}, {{5, 0}, {7, 3}, {3, 3}}}}),
            "polygon touches itself: an edge from (0, 0) to (10, 0) passes through another point");
  EXPECT_EQ(message({{{{0, 0}, {10, 0}, {10, 10}, {0, 10}}, {{0, 0}, {3, 1}, {1, 3}}}}),
            "polygon repeats the point (0, 0) (points 1 and 5)");
  EXPECT_EQ(message({{{{0, 0}, {4, 4}, {4, 0}, {0, 6}}}}), "polygon edges cross near (2.4, 2.4)");
  EXPECT_EQ(message({{{{0, 0}, {4, 4}, {4, 0}, {0, 4}}}}), "polygon edges cross near (2, 2)");
  EXPECT_EQ(message({{{{0, 0}, {1, 1}, {2, 2}}}}),
            "polygon ring 1 is flat (all its points on one line)");
}

// A boolean can leave an empty region; extruding it gives an empty solid,
// not a crash (exporting that is refused as "nothing to write").
TEST(Polygon, EmptyRegionsExtrudeToNothing) {
  EXPECT_TRUE(triangulate(Polygon2{}).empty());
  EXPECT_TRUE(normalized(Polygon2{}).rings.empty());
  EXPECT_TRUE(linear_extrude(Polygon2{}, {.height = 1}).triangles.empty());
  EXPECT_TRUE(rotate_extrude(Polygon2{}, {}).triangles.empty());
  const Shape nothing =
      Shape::boolean(BoolOp::Difference, {Shape::square({1, 1}), Shape::square({2, 2})});
  EXPECT_TRUE(to_mesh(nothing.linear_extrude({.height = 1})).triangles.empty());
  EXPECT_THROW(check_printable(to_mesh(nothing.linear_extrude({.height = 1})), Precision::Float),
               Error);
}

TEST(Polyhedron, CubeFromQuadsAndFirstBadFace) {
  const std::vector<Vec3> pts{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                              {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  std::vector<std::vector<std::uint32_t>> faces{{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                                {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  const Mesh m = polyhedron_mesh(pts, faces);
  EXPECT_DOUBLE_EQ(volume(m), 1);
  EXPECT_EQ(m.triangles.size(), 12u);
  expect_solid(m, 0);

  auto message = [&](std::vector<std::vector<std::uint32_t>> f) {
    try {
      polyhedron_mesh(pts, f);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  auto with = [&](std::size_t k, std::vector<std::uint32_t> face) {
    auto f = faces;
    f[k] = std::move(face);
    return f;
  };
  EXPECT_EQ(message(with(2, {0, 1, 9, 4})),
            "polyhedron face 3: index 10 is out of range (8 points)");
  EXPECT_EQ(message(with(2, {0, 1, 1, 4})), "polyhedron face 3: repeats point 2");
  EXPECT_EQ(message(with(2, {0, 1})), "polyhedron face 3: has 2 points, needs at least 3");
  EXPECT_EQ(message(with(1, {7, 6, 5, 4})),
            "polyhedron face 3: edge 6->5 runs the same way in face 2 (faces wound "
            "inconsistently, or an edge shared by more than 2 faces)");
  auto open = faces;
  open.pop_back();
  EXPECT_EQ(message(open),
            "polyhedron face 1: edge 1->4 has no face on its other side (the polyhedron is open)");
  auto inward = faces;
  for (auto& f : inward) std::reverse(f.begin(), f.end());
  EXPECT_EQ(
      message(inward),
      "polyhedron faces wind inward (clockwise seen from outside): reverse each face's points");
}

TEST(Sphere, HugeTessellationsAreRefusedBeforeAllocating) {
  try {
    Shape::sphere(1, {.fn = 1e5});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Limit);
    EXPECT_NE(std::string(e.what()).find("this sphere would have 1e+10 triangles"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(Shape::sphere(1, {.fn = 1e9}), Error);
}

TEST(ShapeKinds, DescribeParameters) {
  EXPECT_EQ(Shape::sphere(5, {.fn = 32}).kind(), "sphere r=5 fn=32");
  EXPECT_EQ(Shape::cylinder(10, 3, 1, {.fn = 16}, true).kind(),
            "cylinder h=10 r1=3 r2=1 fn=16 centered");
  EXPECT_EQ(Shape::torus(20, 5, {.fn = 64}).kind(), "torus R=20 r=5 fn=64×64");
  EXPECT_EQ(Shape::square({20, 10}).kind(), "square 20×10");
}

}  // namespace
}  // namespace versor
