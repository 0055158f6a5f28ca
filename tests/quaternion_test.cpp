// Quaternion algebra. Reference values come from Rodrigues' rotation formula
// (tests/support.h), which uses no quaternions, and from hand calculation.
#include <versor/error.h>
#include <versor/quaternion.h>

#include <cmath>

#include "support.h"

namespace versor {
namespace {

using test::near;

const double kRoot3 = std::sqrt(3.0);

TEST(Quaternion, QuarterTurnsAreExact) {
  const Quat z = Quat::from_axis_angle({0, 0, 1}, 90);
  EXPECT_EQ(z.w, std::sqrt(0.5));
  EXPECT_EQ(z.z, std::sqrt(0.5));
  EXPECT_EQ(z.x, 0);
  EXPECT_EQ(Quat::from_axis_angle({2, 0, 0}, 180), (Quat{0, 1, 0, 0}));  // axis of any length
  EXPECT_EQ(Quat::from_axis_angle({0, 1, 0}, -180), (Quat{0, 0, -1, 0}));
}

// The origin paper's problem, its answer pinned on a non-coaxial pair: 90°
// about z, then 90° about x, is one rotation of 120° about (1, -1, 1)/√3, and
// it takes (1, 0, 0) to (0, 0, 1).
TEST(Quaternion, NonCoaxialPairComposesSecondTimesFirst) {
  const Quat first = Quat::from_axis_angle({0, 0, 1}, 90);
  const Quat second = Quat::from_axis_angle({1, 0, 0}, 90);
  const Quat merged = second * first;
  const AxisAngle aa = merged.axis_angle();
  EXPECT_NEAR(aa.degrees, 120, 1e-12);
  EXPECT_TRUE(near(aa.axis, Vec3{1, -1, 1} / kRoot3, 1e-15));
  EXPECT_TRUE(near(merged.rotate({1, 0, 0}), {0, 0, 1}, 1e-15));
  // Cross-check with the two rotations applied one after the other.
  EXPECT_TRUE(near(second.rotate(first.rotate({1, 0, 0})), {0, 0, 1}, 1e-15));

  // The paper's order (first * second) applies x first: (1, 0, 0) stays on
  // the x axis, then z takes it to (0, 1, 0) — a different rotation,
  // 120° about (1, 1, 1)/√3.
  const Quat paper = first * second;
  EXPECT_TRUE(near(paper.rotate({1, 0, 0}), {0, 1, 0}, 1e-15));
  EXPECT_TRUE(near(paper.axis_angle().axis, Vec3{1, 1, 1} / kRoot3, 1e-15));
  EXPECT_GT(norm(paper.rotate({1, 0, 0}) - merged.rotate({1, 0, 0})), 1);
}

// The paper's listing also subtracts the cross product's y component. Its
// product then leaves the unit sphere; ours does not.
TEST(Quaternion, PaperSignTypoBreaksUnitLength) {
  auto paper_product = [](const Quat& a, const Quat& b) {
    const Vec3 va = a.vector(), vb = b.vector(), c = cross(va, vb);
    const Vec3 v = a.w * vb + b.w * va + Vec3{c.x, -c.y, c.z};
    return Quat{a.w * b.w - dot(va, vb), v.x, v.y, v.z};
  };
  test::Random rnd;
  double worst_paper = 0, worst_ours = 0;
  for (int i = 0; i < 1000; ++i) {
    const Quat a = Quat::from_axis_angle(rnd.unit(), rnd.angle());
    const Quat b = Quat::from_axis_angle(rnd.unit(), rnd.angle());
    worst_paper = std::max(worst_paper, std::fabs(paper_product(a, b).norm() - 1));
    worst_ours = std::max(worst_ours, std::fabs((a * b).norm() - 1));
  }
  EXPECT_GT(worst_paper, 0.04);  // the summary measured |q| from 0.956 to 1.13
  EXPECT_LT(worst_ours, 1e-15);
}

// ≥ 10,000 random pairs (θ1, R1), (θ2, R2) and random points: the merged
// rotation moves each point where the two rotations in sequence move it.
TEST(Quaternion, MergedRotationMatchesSequenceOnRandomPairs) {
  test::Random rnd(1);
  double worst = 0;
  for (int i = 0; i < 10000; ++i) {
    const Vec3 r1 = rnd.unit(), r2 = rnd.unit(), p = rnd.point();
    const double t1 = rnd.angle(), t2 = rnd.angle();
    const Quat merged = Quat::from_axis_angle(r2, t2) * Quat::from_axis_angle(r1, t1);
    const AxisAngle aa = merged.axis_angle();
    // One axis and angle, read back and applied by Rodrigues, against the
    // two steps applied by Rodrigues.
    const Vec3 once = test::rodrigues_point(aa.axis, aa.degrees, p);
    const Vec3 twice = test::rodrigues_point(r2, t2, test::rodrigues_point(r1, t1, p));
    worst = std::max(worst, norm(once - twice) / std::max(1.0, norm(p)));
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(Quaternion, IdentityReadsBackWithDefinedAxis) {
  for (double deg : {0.0, 360.0, -360.0, 720.0}) {
    const AxisAngle aa = Quat::from_axis_angle({1, 2, 3}, deg).axis_angle();
    EXPECT_EQ(aa.degrees, 0) << deg;
    EXPECT_EQ(aa.axis, (Vec3{0, 0, 1})) << deg;
  }
  EXPECT_EQ(Quat::identity().axis_angle().axis, (Vec3{0, 0, 1}));
}

TEST(Quaternion, TinyAngleKeepsItsPrecision) {
  const Quat q = Quat::from_axis_angle_radians({0.3, -0.4, 0.5}, 1e-8);
  const AxisAngle aa = q.axis_angle();
  EXPECT_LT(std::fabs(aa.radians - 1e-8) / 1e-8, 1e-6);
  EXPECT_TRUE(near(aa.axis, Vec3{0.3, -0.4, 0.5} / norm({0.3, -0.4, 0.5}), 1e-8));
  // 2·acos(w) would give 0 here: cos(5e-9) rounds to exactly 1.
  EXPECT_EQ(2 * std::acos(q.w), 0);
}

TEST(Quaternion, HalfTurnsAboutEachAxis) {
  const Vec3 axes[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (const Vec3& a : axes) {
    for (double deg : {180.0, -180.0, 540.0}) {
      const AxisAngle aa = Quat::from_axis_angle(a, deg).axis_angle();
      EXPECT_NEAR(aa.degrees, 180, 1e-12);
      EXPECT_EQ(aa.axis, a) << to_string(a) << " " << deg;  // canonical sign
      // A half turn takes a perpendicular vector to its opposite.
      const Vec3 perp = cross(a, {1, 1, 1});
      EXPECT_TRUE(near(Quat::from_axis_angle(a, deg).rotate(perp), -perp, 1e-15));
    }
  }
}

TEST(Quaternion, RotationThenInverseIsIdentity) {
  test::Random rnd(2);
  for (int i = 0; i < 1000; ++i) {
    const Quat q = Quat::from_axis_angle(rnd.unit(), rnd.angle());
    const Quat back = Quat::from_axis_angle(q.axis_angle().axis, -q.axis_angle().degrees) * q;
    EXPECT_LT(back.axis_angle().radians, 1e-12);
    EXPECT_LT((q.conjugate() * q).axis_angle().radians, 1e-15);
  }
}

TEST(Quaternion, AxisAngleFlipsAxisForNegativeW) {
  const Quat q = Quat::from_axis_angle({0, 0, 1}, 90);
  const Quat neg{-q.w, -q.x, -q.y, -q.z};  // the same rotation
  EXPECT_NEAR(neg.axis_angle().degrees, 90, 1e-12);
  EXPECT_EQ(neg.axis_angle().axis, (Vec3{0, 0, 1}));
  // 270° about z is 90° about -z.
  const AxisAngle aa = Quat::from_axis_angle({0, 0, 1}, 270).axis_angle();
  EXPECT_NEAR(aa.degrees, 90, 1e-12);
  EXPECT_TRUE(near(aa.axis, {0, 0, -1}, 1e-15));
}

TEST(Quaternion, RotatePointMatchesRodrigues) {
  test::Random rnd(3);
  for (int i = 0; i < 1000; ++i) {
    const Vec3 k = rnd.unit(), p = rnd.point();
    const double a = rnd.angle();
    EXPECT_TRUE(near(Quat::from_axis_angle(k, a).rotate(p), test::rodrigues_point(k, a, p), 1e-13));
  }
}

TEST(Quaternion, RotationMatrixRoundTrip) {
  test::Random rnd(4);
  for (int i = 0; i < 1000; ++i) {
    const Vec3 k = rnd.unit();
    const double a = rnd.angle();
    const Mat4 r = test::rodrigues(k, a);
    double m[3][3];
    for (int row = 0; row < 3; ++row)
      for (int col = 0; col < 3; ++col) m[row][col] = r.m[row][col];
    const Quat q = Quat::from_rotation_matrix(m);
    EXPECT_TRUE(near(Mat4::rotation(q), r, 1e-14));
  }
}

TEST(Quaternion, SlerpHalfwayAndEnds) {
  const Quat a = Quat::identity(), b = Quat::from_axis_angle({0, 0, 1}, 90);
  const AxisAngle mid = slerp(a, b, 0.5).axis_angle();
  EXPECT_NEAR(mid.degrees, 45, 1e-12);
  EXPECT_TRUE(near(mid.axis, {0, 0, 1}, 1e-15));
  EXPECT_NEAR(slerp(a, b, 0).axis_angle().degrees, 0, 1e-12);
  EXPECT_NEAR(slerp(a, b, 1).axis_angle().degrees, 90, 1e-12);
  // The short way round: from 170° to -170° about z passes through 180°.
  const Quat c = Quat::from_axis_angle({0, 0, 1}, 170), d = Quat::from_axis_angle({0, 0, 1}, -170);
  EXPECT_NEAR(slerp(c, d, 0.5).axis_angle().degrees, 180, 1e-9);
}

TEST(Quaternion, BadInputIsAnError) {
  auto message = [](auto f) {
    try {
      f();
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::InvalidArgument);
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message([] {
              Quat::from_axis_angle({0, 0, 0}, 30);
            }),
            "rotation axis is zero: (0, 0, 0)");
  EXPECT_EQ(message([] {
              Quat::from_axis_angle({NAN, 0, 1}, 30);
            }),
            "rotation axis is not finite: (nan, 0, 1)");
  EXPECT_EQ(message([] {
              Quat::from_axis_angle({0, 0, 1}, INFINITY);
            }),
            "rotation angle is not finite: inf");
  EXPECT_EQ(message([] {
              Quat::from_axis_angle({0, 0, 1}, NAN);
            }),
            "rotation angle is not finite: nan");
  EXPECT_EQ(message([] {
              Quat{0, 0, 0, 0}.normalized();
            }),
            "quaternion cannot be normalised: quat(0, 0, 0, 0)");
}

// compose(a, b) is the product of the unit factors, itself of unit length
// (the plain product drifts by ulps; Transform and the Lua q1 * q2 use it).
TEST(Quaternion, ComposeIsTheUnitProduct) {
  test::Random rng;
  for (int i = 0; i < 100; ++i) {
    const Quat a = Quat::from_axis_angle(rng.unit(), rng.angle());
    const Quat b = Quat::from_axis_angle(rng.unit(), rng.angle());
    const Quat c = compose(a, b), p = a * b;
    EXPECT_NEAR(c.norm(), 1, 1e-15);
    for (const Vec3 v : {Vec3{1, 0, 0}, Vec3{0.3, -2, 5}})
      EXPECT_TRUE(test::near(c.rotate(v), a.rotate(b.rotate(v)), 1e-13));
    EXPECT_NEAR(c.w, p.w, 1e-15);
  }
  const Quat twice = compose(Quat{2, 0, 0, 0}, Quat::from_axis_angle({0, 0, 1}, 90));
  EXPECT_NEAR(twice.norm(), 1, 1e-15);
}

}  // namespace
}  // namespace versor
