// Sweeps and helices (versor/sweep.h) against closed forms:
//  - a polygon swept in m straight steps of Δθ round an axis it does not
//    cross has V = m sin(Δθ) x̄ A (Pappus for the polygonal sweep), and
//    tends to the torus's 2π² R r² for a circle;
//  - along a straight path, area × length;
//  - on a helix of radius a and rise c per radian, a rotation-minimising
//    frame turns against the Frenet frame at the torsion τ = c / (a² + c²).
#include <versor/error.h>
#include <versor/eval.h>
#include <versor/shape.h>
#include <versor/sweep.h>

#include <cmath>
#include <numbers>

#include "support.h"

namespace versor {
namespace {

using test::near;
constexpr double kPi = std::numbers::pi;

// Columns of a frame's rotation: N, B, T.
struct Axes {
  Vec3 n, b, t;
};
Axes axes(const Transform& f) {
  const Mat4 m = Mat4::rotation(f.rotation());
  return {{m.m[0][0], m.m[1][0], m.m[2][0]},
          {m.m[0][1], m.m[1][1], m.m[2][1]},
          {m.m[0][2], m.m[1][2], m.m[2][2]}};
}

std::vector<Vec3> circle_path(double R, int m) {
  std::vector<Vec3> p;
  for (int i = 0; i < m; ++i)
    p.push_back({R * std::cos(2 * kPi * i / m), R * std::sin(2 * kPi * i / m), 0});
  return p;
}

std::string message(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(Sweep, StraightPathIsLinearExtrude) {
  const Shape profile = Shape::polygon({{{{0, 0}, {4, 0}, {3, 2}, {1, 3}}}});
  const Shape swept = profile.sweep({{0, 0, 0}, {0, 0, 10}}, {});
  LinearExtrude e;
  e.height = 10;
  const Shape extruded = profile.linear_extrude(e);
  EXPECT_NEAR(volume_of(swept), area(to_polygon(profile)) * 10, 1e-12);
  const Box a = bounds(to_mesh(swept)), b = bounds(to_mesh(extruded));
  EXPECT_TRUE(near(a.min, b.min, 1e-14));
  EXPECT_TRUE(near(a.max, b.max, 1e-14));
  // With a twist and intermediate points it is the twisted extrusion, vertex for vertex.
  std::vector<Vec3> path;
  for (int k = 0; k <= 20; ++k) path.push_back({0, 0, 10.0 * k / 20});
  Sweep o;
  o.twist = 90;
  o.scale = {0.5, 2};
  e.twist = 90;
  e.slices = 20;
  e.scale = {0.5, 2};
  const Mesh sm = to_mesh(profile.sweep(path, o)), em = to_mesh(profile.linear_extrude(e));
  ASSERT_EQ(sm.vertices.size(), em.vertices.size());
  for (std::size_t i = 0; i < sm.vertices.size(); ++i)
    EXPECT_TRUE(near(sm.vertices[i], em.vertices[i], 1e-13));
  EXPECT_NEAR(volume(sm), volume(em), 1e-10);
}

TEST(Sweep, CircleRoundACircleIsTheTorusOfPappus) {
  const double R = 10, r = 2;
  const int m = 96, n = 48;
  Resolution res;
  res.fn = n;
  const Shape profile = Shape::circle(r, res);
  Sweep o;
  o.closed = true;
  const Shape tube = profile.sweep(circle_path(R, m), o);
  const Mesh mesh = to_mesh(tube);
  EXPECT_TRUE(check_manifold(mesh).ok());
  EXPECT_EQ(genus(mesh), 1);
  const double polygon_area = 0.5 * n * r * r * std::sin(2 * kPi / n);
  EXPECT_NEAR(volume(mesh), m * std::sin(2 * kPi / m) * R * polygon_area, 1e-9);
  const double torus = 2 * kPi * kPi * R * r * r;
  const double bound =
      (1 - polygon_area / (kPi * r * r)) + (1 - m * std::sin(2 * kPi / m) / (2 * kPi));
  EXPECT_LT(volume(mesh), torus);
  EXPECT_GT(volume(mesh), torus * (1 - 1.01 * bound));
  // rotate_extrude of the same circle at distance R with m steps is the same solid.
  RotateExtrude re;
  re.resolution.fn = m;
  const Shape ring = Shape::circle(r, res, {R, 0}).rotate_extrude(re);
  EXPECT_NEAR(volume(mesh), volume_of(ring), 1e-9 * torus);
  const Box a = bounds(mesh), b = bounds(to_mesh(ring));
  EXPECT_TRUE(near(a.min, b.min, 1e-12));
  EXPECT_TRUE(near(a.max, b.max, 1e-12));
}

TEST(Sweep, ProfileWithAHoleMakesATube) {
  const Shape ring = Shape::polygon(
      {{{{-2, -2}, {2, -2}, {2, 2}, {-2, 2}}, {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}}});
  const Mesh m = to_mesh(ring.sweep({{0, 0, 0}, {3, 0, 4}, {3, 5, 16}}, {}));
  EXPECT_TRUE(check_manifold(m).ok());
  EXPECT_EQ(genus(m), 1);
  EXPECT_GT(volume(m), 0);
}

TEST(Frames, RmfOnAPlanarPathHasNoTwist) {
  std::vector<Vec3> path;
  for (int i = 0; i <= 200; ++i) {
    const double x = i * 0.1;
    path.push_back({x, 3 * std::sin(x) + 0.2 * x * x, 0});
  }
  for (const Transform& f : sweep_frames(path, FrameKind::Rmf, false)) {
    const Axes a = axes(f);
    EXPECT_NEAR(std::fabs(a.b.z), 1, 1e-12);  // binormal stays the plane's normal
    EXPECT_NEAR(a.n.z, 0, 1e-12);
    EXPECT_NEAR(f.rotation().norm(), 1, 1e-15);
  }
}

TEST(Frames, AreOrthonormalAndFollowTheTangent) {
  const auto path = helix_points({.r = 4, .pitch = 3, .turns = 2, .resolution = {.fn = 40}});
  for (FrameKind k : {FrameKind::Rmf, FrameKind::Frenet, FrameKind::Fixed}) {
    const auto frames = sweep_frames(path, k, false);
    ASSERT_EQ(frames.size(), path.size());
    for (std::size_t i = 0; i < frames.size(); ++i) {
      const Axes a = axes(frames[i]);
      EXPECT_NEAR(dot(a.n, a.b), 0, 1e-14);
      EXPECT_NEAR(dot(a.n, a.t), 0, 1e-14);
      EXPECT_TRUE(near(cross(a.n, a.b), a.t, 1e-14));
      EXPECT_EQ(frames[i].translation(), path[i]);
      if (i > 0 && i + 1 < path.size()) {
        const Vec3 chord = path[i + 1] - path[i - 1];
        EXPECT_NEAR(dot(a.t, chord / norm(chord)), 1, 1e-12);  // the bisector, by symmetry
      }
    }
  }
}

TEST(Frames, RmfOnAHelixTurnsAgainstFrenetAtTheTorsion) {
  const double a = 5, pitch = 2, c = pitch / (2 * kPi), tau = c / (a * a + c * c);
  const int per_turn = 256;
  const auto path =
      helix_points({.r = a, .pitch = pitch, .turns = 3, .resolution = {.fn = per_turn}});
  const auto frames = sweep_frames(path, FrameKind::Rmf, false);
  double worst_step = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const double phi = 2 * kPi * static_cast<double>(i) / per_turn;
    const Vec3 t = Vec3{-a * std::sin(phi), a * std::cos(phi), c} / std::hypot(a, c);
    const Vec3 frenet{-std::cos(phi), -std::sin(phi), 0};
    const Axes f = axes(frames[i]);
    const double angle = std::atan2(dot(cross(frenet, f.n), t), dot(frenet, f.n));
    const double expected = std::remainder(kPi - tau * std::hypot(a, c) * phi, 2 * kPi);
    EXPECT_NEAR(std::remainder(angle - expected, 2 * kPi), 0, 1e-4) << i;  // of 1.1 rad
    if (i > 0) {
      const Quat rel = compose(frames[i - 1].rotation().conjugate(), frames[i].rotation());
      worst_step = std::max(worst_step, rel.axis_angle().degrees);
    }
  }
  // No flips: consecutive frames differ by about the tangent's own turn.
  EXPECT_LT(worst_step, 1.5 * 360.0 / per_turn);
}

TEST(Frames, ClosedRmfClosesWithoutASeam) {
  // A non-planar closed curve: the frames' closing angle is spread along it.
  std::vector<Vec3> path;
  const int m = 200;
  for (int i = 0; i < m; ++i) {
    const double u = 2 * kPi * i / m;
    path.push_back({(10 + 3 * std::cos(3 * u)) * std::cos(2 * u),
                    (10 + 3 * std::cos(3 * u)) * std::sin(2 * u), 3 * std::sin(3 * u)});
  }
  const auto frames = sweep_frames(path, FrameKind::Rmf, true);
  double worst = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const Quat rel =
        compose(frames[i].rotation().conjugate(), frames[(i + 1) % frames.size()].rotation());
    worst = std::max(worst, rel.axis_angle().degrees);
  }
  EXPECT_LT(worst, 10);  // the step from the last frame back to the first is as small as the rest
  Resolution res;
  res.fn = 16;
  Sweep o;
  o.closed = true;
  const Mesh tube = to_mesh(Shape::circle(1, res).sweep(path, o));
  EXPECT_TRUE(check_manifold(tube).ok());
  EXPECT_EQ(genus(tube), 1);
}

TEST(Sweep, BadInputIsAClearError) {
  const Shape c = Shape::circle(1);
  EXPECT_EQ(message([&] {
              c.sweep({{0, 0, 0}}, {});
            }),
            "sweep: a path needs at least 2 points, got 1");
  EXPECT_EQ(message([&] {
              c.sweep({{0, 0, 0}, {0, 0, 1}, {0, 0, 1}}, {});
            }),
            "sweep: path points 2 and 3 coincide (a zero-length segment)");
  EXPECT_EQ(message([&] {
              c.sweep({{0, 0, 0}, {0, 0, 5}, {0, 0, 1}}, {});
            }),
            "sweep: the path turns straight back on itself at point 2");
  Sweep closed;
  closed.closed = true;
  EXPECT_EQ(message([&] {
              c.sweep({{0, 0, 0}, {0, 0, 1}}, closed);
            }),
            "sweep: a closed path needs at least 3 points, got 2");
  EXPECT_EQ(message([&] {
              Shape::cube({1, 1, 1}).sweep({{0, 0, 0}, {0, 0, 1}}, {});
            }),
            "sweep needs a 2D profile, got cube 1×1×1");
  EXPECT_NE(message([&] {
              Shape::circle(3).sweep(circle_path(2, 32), closed);
            }).find("intersects itself"),
            std::string::npos);
  EXPECT_EQ(message([&] { helix_points({.r = 1, .pitch = 0}); }),
            "helix: pitch must be positive, got 0");
  EXPECT_EQ(message([&] { helix_points({.r = 1, .pitch = -2}); }),
            "helix: pitch must be positive, got -2");
}

TEST(Helix, PointsRiseAndTurnTheRightWay) {
  const auto p = helix_points({.r = 3, .pitch = 2, .turns = 1.5, .resolution = {.fn = 12}});
  ASSERT_EQ(p.size(), 19u);
  EXPECT_TRUE(near(p.front(), {3, 0, 0}, 0));
  EXPECT_TRUE(near(p.back(), {-3, 0, 3}, 1e-14));
  EXPECT_GT(p[1].y, 0);  // counter-clockwise seen from +z: right-handed
  const auto q =
      helix_points({.r = 3, .pitch = 2, .turns = 1.5, .left = true, .resolution = {.fn = 12}});
  EXPECT_LT(q[1].y, 0);
  for (Vec3 v : p) EXPECT_NEAR(std::hypot(v.x, v.y), 3, 1e-14);
}

TEST(Hull2d, IsA2DShapeWithTheHullsArea) {
  // The hexagon (0,0) (10,0) (30,5) (30,15) (20,15) (0,10), by the shoelace formula.
  const Shape h =
      Shape::hull({Shape::square({10, 10}), Shape::square({10, 10}).translated({20, 5, 0})});
  ASSERT_EQ(h.dim(), Dim::Two);
  EXPECT_NEAR(area(to_polygon(h)), 350, 1e-12);
  // Two discs: r1²(π/2 + α) + r2²(π/2 - α) + (r1 + r2) L with sin α = (r1 - r2)/d,
  // L = √(d² - (r1 - r2)²). Inscribed n-gons lie between the discs of radius
  // r cos(π/n) and r.
  auto discs = [](double r1, double r2, double d) {
    const double al = std::asin((r1 - r2) / d), L = std::sqrt(d * d - (r1 - r2) * (r1 - r2));
    return r1 * r1 * (kPi / 2 + al) + r2 * r2 * (kPi / 2 - al) + (r1 + r2) * L;
  };
  Resolution res;
  res.fn = 90;
  const Shape two =
      Shape::hull({Shape::circle(5, res), Shape::circle(3, res).translated({20, 0, 0})});
  const double a = area(to_polygon(two)), k = std::cos(kPi / 90);
  EXPECT_LE(a, discs(5, 3, 20));
  EXPECT_GE(a, discs(5 * k, 3 * k, 20));
  EXPECT_NEAR(a, discs(5, 3, 20), 0.5);
  // A point off the plane makes it a solid again: the unit square's pyramid.
  const Shape pyramid = Shape::hull({Shape::square({1, 1})}, {{0, 0, 6}});
  ASSERT_EQ(pyramid.dim(), Dim::Three);
  EXPECT_NEAR(volume_of(pyramid), 2, 1e-12);
  EXPECT_EQ(message([] {
              convex_hull_2d({{0, 0}, {1, 1}, {3, 3}});
            }),
            "hull of 2D shapes whose points lie on one line has no area");
}

}  // namespace
}  // namespace versor
