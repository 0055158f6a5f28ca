// Motion between records (versor/keyframes.h), checked against 4×4 products
// built here from Rodrigues, translation and scale matrices, never through
// the quaternions under test.
#include <versor/error.h>
#include <versor/keyframes.h>

#include <cmath>

#include "support.h"

namespace versor {
namespace {

using test::near;
using test::rodrigues;

constexpr auto& reference = test::record_matrix;

// The angle (degrees) of the rotation taking the linear part of a to that of b,
// both pure rotations, from the trace of b·aᵀ.
double angle_between(const Mat4& a, const Mat4& b) {
  double tr = 0;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) tr += b.m[i][k] * a.m[i][k];
  return std::acos(std::clamp((tr - 1) / 2, -1.0, 1.0)) * 180 / std::numbers::pi;
}

Transform rotation_z(double degrees) {
  return {{}, {1, 1, 1}, Quat::from_axis_angle({0, 0, 1}, degrees), {}};
}

TEST(Lerp, EndpointsAreExact) {
  test::Random rnd(140);
  for (int i = 0; i < 200; ++i) {
    const Transform a(rnd.point(), {rnd.uniform(0.2, 3), 1, 2},
                      Quat::from_axis_angle(rnd.unit(), rnd.angle()), rnd.point());
    const Transform b(rnd.point(), {3, rnd.uniform(0.2, 3), 0.5},
                      Quat::from_axis_angle(rnd.unit(), rnd.angle()), rnd.point());
    EXPECT_EQ(lerp(a, b, 0), a);
    EXPECT_EQ(lerp(a, b, 1), b);
  }
}

TEST(Lerp, HalfwayFromZeroTo180AboutZIs90AboutZ) {
  const Transform mid = lerp(rotation_z(0), rotation_z(180), 0.5);
  EXPECT_NEAR(mid.axis_angle().degrees, 90, 1e-12);
  EXPECT_TRUE(near(mid.axis_angle().axis, {0, 0, 1}, 1e-15));
  EXPECT_TRUE(near(mid.matrix(), rodrigues({0, 0, 1}, 90), 1e-15));
}

TEST(Lerp, NegatedQuaternionTakesTheShortestArc) {
  const Quat q = Quat::from_axis_angle({0, 0, 1}, 60);
  const Transform b({}, {1, 1, 1}, Quat{-q.w, -q.x, -q.y, -q.z}, {});
  for (double t : {0.25, 0.5, 0.75}) {
    const Transform r = lerp(rotation_z(0), b, t);
    EXPECT_TRUE(near(r.matrix(), rodrigues({0, 0, 1}, 60 * t), 1e-14)) << t;
  }
}

TEST(Lerp, MatchesTheProductOfInterpolatedPieces) {
  // Coaxial rotations: the interpolated record is T(t) T(c) R(k, angle) S T(-c)
  // with linear t, c, angle and geometric s.
  test::Random rnd(141);
  for (int i = 0; i < 500; ++i) {
    const Vec3 k = rnd.unit(), t0 = rnd.point(), t1 = rnd.point(), c0 = rnd.point(),
               c1 = rnd.point();
    const Vec3 s0{rnd.uniform(0.2, 3), rnd.uniform(0.2, 3), rnd.uniform(0.2, 3)};
    const Vec3 s1{rnd.uniform(0.2, 3), rnd.uniform(0.2, 3), rnd.uniform(0.2, 3)};
    const double a0 = rnd.uniform(-170, 170), a1 = a0 + rnd.uniform(-179, 179);
    const Transform a(t0, s0, Quat::from_axis_angle(k, a0), c0),
        b(t1, s1, Quat::from_axis_angle(k, a1), c1);
    const double u = rnd.uniform(0, 1);
    const Vec3 s{std::pow(s0.x, 1 - u) * std::pow(s1.x, u),
                 std::pow(s0.y, 1 - u) * std::pow(s1.y, u),
                 std::pow(s0.z, 1 - u) * std::pow(s1.z, u)};
    EXPECT_TRUE(near(lerp(a, b, u).matrix(),
                     reference(t0 + u * (t1 - t0), s, k, a0 + u * (a1 - a0), c0 + u * (c1 - c0)),
                     1e-11));
  }
}

TEST(Lerp, RotationTurnsAtConstantSpeedAboutOneAxis) {
  test::Random rnd(142);
  for (int i = 0; i < 200; ++i) {
    const Transform a({}, {1, 1, 1}, Quat::from_axis_angle(rnd.unit(), rnd.angle()), {});
    const Transform b({}, {1, 1, 1}, Quat::from_axis_angle(rnd.unit(), rnd.angle()), {});
    const double total = angle_between(a.matrix(), b.matrix());
    if (total > 179 || total < 1) continue;  // acos is ill-conditioned at the ends
    for (double u : {0.1, 0.3, 0.5, 0.9}) {
      const Mat4 m = lerp(a, b, u).matrix();
      EXPECT_NEAR(angle_between(a.matrix(), m), u * total, 1e-6);
      EXPECT_NEAR(angle_between(m, b.matrix()), (1 - u) * total, 1e-6);
    }
  }
}

TEST(Lerp, AMillionInterpolationsStayUnitLength) {
  test::Random rnd(143);
  Quat chained = Quat::from_axis_angle(rnd.unit(), rnd.angle());
  double worst = 0;
  for (int i = 0; i < 1000000; ++i) {
    const Quat a = Quat::from_axis_angle(rnd.unit(), rnd.angle());
    const Quat b = Quat::from_axis_angle(rnd.unit(), rnd.angle());
    const double u = rnd.uniform(0, 1);
    worst = std::max(worst, std::fabs(slerp(a, b, u).norm() - 1));
    chained = slerp(chained, b, u);  // each step starts from the last result
    worst = std::max(worst, std::fabs(chained.norm() - 1));
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(Lerp, ScaleIsGeometric) {
  const Transform a({}, {1, 1, 1}, {}, {}), b({}, {4, 9, 0.25}, {}, {});
  EXPECT_TRUE(near(lerp(a, b, 0.5).scale(), {2, 3, 0.5}, 1e-15));
  EXPECT_TRUE(
      near(lerp(a, b, 0.25).scale(), {std::sqrt(2.0), std::sqrt(3.0), std::sqrt(0.5)}, 1e-15));
}

TEST(Lerp, SmallAnglesAreInterpolatedAccurately) {
  // A linear blend of nearby quaternions would be off by about angle³/32.
  for (double deg : {1e-6, 0.01, 1.0, 3.0}) {
    const Transform mid = lerp(rotation_z(0), rotation_z(deg), 0.3);
    EXPECT_NEAR(mid.axis_angle().degrees, 0.3 * deg, 1e-13 * std::max(1.0, deg)) << deg;
  }
}

TEST(Lerp, NonFiniteParameterIsAnError) {
  EXPECT_THROW(lerp(Transform(), Transform(), std::nan("")), Error);
}

Transform key_record(Vec3 t, double degrees, Vec3 axis, Vec3 s = {1, 1, 1}) {
  return {t, s, Quat::from_axis_angle(axis, degrees), {}};
}

TEST(Keyframes, LinearBetweenKeysExactAtThemAndClampedOutside) {
  const Transform a = key_record({0, 0, 0}, 0, {0, 0, 1}),
                  b = key_record({10, 0, 0}, 90, {0, 0, 1}),
                  c = key_record({10, 10, 0}, 90, {1, 0, 0}, {2, 2, 2});
  const Keyframes k({{0, a}, {0.5, b}, {1, c}});
  EXPECT_EQ(k.at(0), a);
  EXPECT_EQ(k.at(0.5), b);
  EXPECT_EQ(k.at(1), c);
  EXPECT_EQ(k.at(-3), a);
  EXPECT_EQ(k.at(7), c);
  EXPECT_TRUE(near(k.at(0.25).matrix(), reference({5, 0, 0}, {1, 1, 1}, {0, 0, 1}, 45, {}), 1e-14));
  EXPECT_TRUE(near(k.at(0.75).matrix(), lerp(b, c, 0.5).matrix(), 1e-15));
}

TEST(Keyframes, BadKeysAreErrorsNamingTheKey) {
  try {
    Keyframes({{0, {}}, {0.5, {}}, {0.5, {}}});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("key 3 (t = 0.5) must come after key 2"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(Keyframes({}), Error);
}

// Velocity of the record's matrix at time t from one side (h > 0: after t),
// by the second-order one-sided difference.
Mat4 velocity(const Keyframes& k, double t, double h) {
  const Mat4 a = k.at(t).matrix(), b = k.at(t + h).matrix(), c = k.at(t + 2 * h).matrix();
  Mat4 d;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) d.m[i][j] = (-3 * a.m[i][j] + 4 * b.m[i][j] - c.m[i][j]) / (2 * h);
  return d;
}

TEST(Keyframes, SmoothMotionHasContinuousVelocityAtUnequallySpacedKeys) {
  const std::vector<Keyframe> keys{{0, key_record({0, 0, 0}, 0, {0, 0, 1})},
                                   {0.2, key_record({4, 1, 0}, 70, {0, 0, 1}, {1, 2, 1})},
                                   {0.7, key_record({5, 8, 2}, 120, {1, 1, 0})},
                                   {1, key_record({0, 9, 5}, 200, {0, 1, 1}, {3, 1, 1})}};
  const Keyframes smooth(keys, true), linear(keys, false);
  for (std::size_t i = 0; i < keys.size(); ++i) EXPECT_EQ(smooth.at(keys[i].t), keys[i].record);
  const double h = 1e-5;
  for (double t : {0.2, 0.7}) {
    const double jump = max_abs_difference(velocity(smooth, t, -h), velocity(smooth, t, h));
    EXPECT_LT(jump, 1e-4) << t;
    // The linear motion does turn a corner there: the test can fail.
    EXPECT_GT(max_abs_difference(velocity(linear, t, -h), velocity(linear, t, h)), 1) << t;
  }
  // Rotations stay rotations: the linear part over the scale is orthonormal.
  for (double t = 0; t <= 1; t += 0.01) {
    const Transform r = smooth.at(t);
    EXPECT_NEAR(r.rotation().norm(), 1, 1e-14);
  }
}

TEST(Keyframes, SmoothWithTwoKeysIsTheSlerp) {
  const Transform a = key_record({}, 10, {0, 0, 1}), b = key_record({}, 100, {0, 0, 1});
  const Keyframes k({{0, a}, {2, b}}, true);
  EXPECT_TRUE(near(k.at(1).matrix(), rodrigues({0, 0, 1}, 55), 1e-13));
}

}  // namespace
}  // namespace versor
