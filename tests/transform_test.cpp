// The transform record. Every rule is checked against the 4×4 product it
// stands for, built here from translation, Rodrigues and scale matrices.
#include <versor/error.h>
#include <versor/transform.h>

#include <cmath>

#include "support.h"

namespace versor {
namespace {

using test::near;
using test::rodrigues;
using test::scaling;
using test::translation;

// M = T(t) T(c) R S T(-c), from independent pieces.
constexpr auto& reference = test::record_matrix;

struct Sample {
  Vec3 t, s, axis, c;
  double degrees;
  Transform record() const { return {t, s, Quat::from_axis_angle(axis, degrees), c}; }
  Mat4 matrix() const { return reference(t, s, axis, degrees, c); }
};

Sample random_sample(test::Random& rnd) {
  return {rnd.point(),
          {rnd.uniform(0.2, 3), rnd.uniform(0.2, 3), rnd.uniform(0.2, 3)},
          rnd.unit(),
          rnd.point(),
          rnd.angle()};
}

TEST(Transform, MatrixIsTranslateCenterRotateScaleUncenter) {
  test::Random rnd(20);
  for (int i = 0; i < 1000; ++i) {
    const Sample s = random_sample(rnd);
    EXPECT_TRUE(near(s.record().matrix(), s.matrix(), 1e-12));
  }
}

TEST(Transform, CenterSitsAtTranslationPlusCenter) {
  const Transform r({1, 2, 3}, {2, 3, 4}, Quat::from_axis_angle({1, 1, 0}, 77), {5, -1, 2});
  EXPECT_TRUE(near(r.apply({5, -1, 2}), {6, 1, 5}, 1e-14));
}

TEST(Transform, TranslationAdds) {
  const Transform r = Transform().translated({1, 2, 3}).translated({-4, 5, 0.5});
  EXPECT_EQ(r.translation(), (Vec3{-3, 7, 3.5}));
  EXPECT_TRUE(near(r.matrix(), translation({-3, 7, 3.5}), 0));
}

TEST(Transform, RotateSpinsAboutTheCenterAsPlaced) {
  test::Random rnd(21);
  for (int i = 0; i < 1000; ++i) {
    const Sample s = random_sample(rnd);
    const Vec3 axis = rnd.unit();
    const double a = rnd.angle();
    const Vec3 w = s.t + s.c;  // the center in the world
    const Mat4 expected = translation(w) * rodrigues(axis, a) * translation(-w) * s.matrix();
    const Transform r = s.record().rotated(Quat::from_axis_angle(axis, a));
    EXPECT_TRUE(near(r.matrix(), expected, 1e-11));
    EXPECT_EQ(r.translation(), s.t);  // only q changes
  }
}

TEST(Transform, RotateAboutAnyPivotEqualsMatrixProduct) {
  test::Random rnd(22);
  for (int i = 0; i < 1000; ++i) {
    const Sample s = random_sample(rnd);
    const Vec3 axis = rnd.unit(), pivot = rnd.point();
    const double a = rnd.angle();
    const Mat4 expected =
        translation(pivot) * rodrigues(axis, a) * translation(-pivot) * s.matrix();
    EXPECT_TRUE(near(s.record().rotated_about(Quat::from_axis_angle(axis, a), pivot).matrix(),
                     expected, 1e-11));
  }
}

TEST(Transform, LocalScaleActsInTheOwnFrameAboutTheCenter) {
  test::Random rnd(23);
  for (int i = 0; i < 1000; ++i) {
    const Sample s = random_sample(rnd);
    const Vec3 k{rnd.uniform(0.1, 4), rnd.uniform(0.1, 4), rnd.uniform(0.1, 4)};
    const Mat4 expected = s.matrix() * translation(s.c) * scaling(k) * translation(-s.c);
    EXPECT_TRUE(near(s.record().scaled(k).matrix(), expected, 1e-11));
  }
}

TEST(Transform, UniformWorldScaleEqualsMatrixProduct) {
  test::Random rnd(24);
  for (int i = 0; i < 1000; ++i) {
    const Sample s = random_sample(rnd);
    const double k = rnd.uniform(0.1, 4);
    const Vec3 pivot = rnd.point();
    const Mat4 expected =
        translation(pivot) * scaling({k, k, k}) * translation(-pivot) * s.matrix();
    EXPECT_TRUE(near(s.record().scaled_world(k, pivot).matrix(), expected, 1e-10));
  }
}

TEST(Transform, NonUniformWorldScaleIsARecordOnlyWithoutShear) {
  const Vec3 k{2, 3, 5};
  // Unrotated: a plain scale.
  const Transform plain = Transform({1, 2, 3}, {1, 1, 2}, {}, {1, 0, 0});
  const auto a = plain.scaled_world(k, {0, 0, 0});
  ASSERT_TRUE(a.has_value());
  EXPECT_TRUE(near(a->matrix(), scaling(k) * plain.matrix(), 1e-13));
  // A quarter turn about z permutes the axes: still a record, factors swapped.
  const Transform turned = plain.rotated(Quat::from_axis_angle({0, 0, 1}, 90));
  const auto b = turned.scaled_world(k, {1, 1, 1});
  ASSERT_TRUE(b.has_value());
  EXPECT_TRUE(near(
      b->matrix(),
      translation({1, 1, 1}) * scaling(k) * translation({-1, -1, -1}) * turned.matrix(), 1e-13));
  EXPECT_EQ(b->scale(), (Vec3{3, 2, 10}));
  // 30° about z: a world-frame non-uniform scale would shear. Not representable.
  EXPECT_FALSE(plain.rotated(Quat::from_axis_angle({0, 0, 1}, 30)).scaled_world(k, {}).has_value());
  // A negative factor is a mirror. Not representable either.
  EXPECT_FALSE(plain.scaled_world(Vec3{-1, 1, 1}, {}).has_value());
}

TEST(Transform, SetCenterDoesNotMoveTheShape) {
  test::Random rnd(25);
  for (int i = 0; i < 1000; ++i) {
    const Sample s = random_sample(rnd);
    const Vec3 c = rnd.point();
    const Transform r = s.record().with_center(c);
    EXPECT_TRUE(near(r.matrix(), s.matrix(), 1e-11));
    EXPECT_EQ(r.center(), c);
    // ... and the next rotation spins about the new center, where it now sits.
    const Vec3 axis = rnd.unit();
    const double a = rnd.angle();
    const Vec3 w = r.translation() + c;
    EXPECT_TRUE(near(r.rotated(Quat::from_axis_angle(axis, a)).matrix(),
                     translation(w) * rodrigues(axis, a) * translation(-w) * s.matrix(), 1e-10));
  }
}

TEST(Transform, GeneralMatrixIsAbsorbedOnlyWhenItIsARecord) {
  test::Random rnd(26);
  for (int i = 0; i < 200; ++i) {
    const Sample s = random_sample(rnd);
    // A rigid motion with a uniform scale keeps a record.
    const Mat4 w =
        translation(rnd.point()) * rodrigues(rnd.unit(), rnd.angle()) * scaling({1.5, 1.5, 1.5});
    const auto r = s.record().transformed(w);
    ASSERT_TRUE(r.has_value());
    EXPECT_TRUE(near(r->matrix(), w * s.matrix(), 1e-11));
    EXPECT_EQ(r->center(), s.c);
  }
  Mat4 shear;
  shear.m[0][1] = 0.5;
  EXPECT_FALSE(Transform().transformed(shear).has_value());
  EXPECT_FALSE(Transform().transformed(scaling({1, -1, 1})).has_value());
}

TEST(Transform, ThenDispatchesEachStepKind) {
  const Transform r({1, 0, 0}, {1, 2, 1}, Quat::from_axis_angle({1, 0, 0}, 40), {0, 1, 0});
  for (const Step& step :
       {Step::translate({1, 2, 3}), Step::rotate(Quat::from_axis_angle({0, 1, 0}, 25), {3, 3, 3}),
        Step::scale({2, 2, 2}, {1, 1, 1}), Step::matrix(translation({4, 4, 4}))}) {
    const auto next = r.then(step);
    ASSERT_TRUE(next.has_value());
    EXPECT_TRUE(near(next->matrix(), step.to_matrix() * r.matrix(), 1e-13));
  }
}

TEST(Transform, BadValuesAreErrors) {
  auto message = [](auto f) {
    try {
      f();
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message([] {
              Transform().translated({NAN, 0, 0});
            }),
            "translation is not finite: (nan, 0, 0)");
  EXPECT_EQ(message([] {
              Transform().scaled({1, 0, 1});
            }),
            "scale has a zero factor, which flattens the shape: (1, 0, 1)");
  EXPECT_EQ(message([] {
              Transform().scaled({1, -1, 1});
            }),
            "scale must be positive here (use mirror for reflections): (1, -1, 1)");
  EXPECT_EQ(message([] {
              Transform().with_center({0, INFINITY, 0});
            }),
            "center is not finite: (0, inf, 0)");
  EXPECT_EQ(message([] {
              Step::matrix(scaling({1, 1, 0}));
            }),
            "matrix is singular (determinant 0)");
  Mat4 projective;
  projective.m[3][0] = 1;
  EXPECT_EQ(message([] {
              Step::rotate(Quat{0, 0, 0, 0});
            }),
            "quaternion cannot be normalised: quat(0, 0, 0, 0)");
  EXPECT_EQ(message([&] { Transform().transformed(projective); }),
            "matrix is not affine (last row must be 0, 0, 0, 1)");
}

// The paper's problem through the record itself: for 10,000 random pairs and
// points, a shape turned (θ1, R1) then (θ2, R2) about its center keeps one
// angle and axis, and its record moves each point where the two rotations
// applied in sequence (Rodrigues, about the world center) move it.
TEST(Transform, MergedRecordMovesPointsLikeTheTwoRotations) {
  test::Random rnd(28);
  double worst = 0;
  for (int i = 0; i < 10000; ++i) {
    const Vec3 t = rnd.point(), c = rnd.point(), r1 = rnd.unit(), r2 = rnd.unit(), p = rnd.point();
    const double a1 = rnd.angle(), a2 = rnd.angle();
    const Transform start = Transform(t, {1, 1, 1}, {}, c);
    const Transform merged =
        start.rotated(Quat::from_axis_angle(r1, a1)).rotated(Quat::from_axis_angle(r2, a2));
    const Vec3 w = t + c;  // the center in the world
    const Vec3 expected =
        w + test::rodrigues_point(r2, a2, test::rodrigues_point(r1, a1, start.apply(p) - w));
    worst = std::max(worst, norm(merged.apply(p) - expected) / std::max(1.0, norm(expected)));
  }
  EXPECT_LT(worst, 1e-12);
}

// 10^6 successive random merges: the quaternion stays unit and the record
// follows the accumulated matrix product.
TEST(Transform, MillionMergesStayUnitAndFollowTheMatrixProduct) {
  test::Random rnd(27);
  Transform r;
  Mat4 product;
  double worst_norm = 0;
  for (int i = 0; i < 1000000; ++i) {
    const Vec3 axis = rnd.unit();
    const double a = rnd.angle();
    r = r.rotated(Quat::from_axis_angle(axis, a));
    product = rodrigues(axis, a) * product;
    worst_norm = std::max(worst_norm, std::fabs(r.rotation().norm() - 1));
  }
  EXPECT_LT(worst_norm, 1e-12);
  EXPECT_TRUE(near(r.matrix(), product, 1e-9));
}

TEST(Transform, TextShowsOneAngleAndAxis) {
  const Transform r = Transform()
                          .rotated(Quat::from_axis_angle({0, 0, 1}, 90))
                          .rotated(Quat::from_axis_angle({1, 0, 0}, 90));
  EXPECT_EQ(to_string(r),
            "translate (0, 0, 0) scale (1, 1, 1) rotate 120° about (0.57735, -0.57735, 0.57735) "
            "center (0, 0, 0)");
}

}  // namespace
}  // namespace versor
