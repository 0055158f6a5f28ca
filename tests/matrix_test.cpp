// 4×4 affine matrices. Reference values by hand and from Rodrigues' formula.
#include <versor/error.h>
#include <versor/matrix.h>

#include "support.h"

namespace versor {
namespace {

using test::near;

TEST(Matrix, ProductAppliesRightFactorFirst) {
  const Mat4 t = Mat4::translation({1, 2, 3}), s = Mat4::scaling({2, 2, 2});
  EXPECT_EQ((t * s).apply_point({1, 1, 1}), (Vec3{3, 4, 5}));  // scale, then translate
  EXPECT_EQ((s * t).apply_point({1, 1, 1}), (Vec3{4, 6, 8}));  // translate, then scale
}

TEST(Matrix, DirectionsIgnoreTranslation) {
  const Mat4 m = Mat4::translation({5, 6, 7}) * Mat4::scaling({1, 2, 3});
  EXPECT_EQ(m.apply_direction({1, 1, 1}), (Vec3{1, 2, 3}));
  EXPECT_EQ(m.apply_point({1, 1, 1}), (Vec3{6, 8, 10}));
}

TEST(Matrix, RotationMatchesRodrigues) {
  test::Random rnd(10);
  for (int i = 0; i < 1000; ++i) {
    const Vec3 k = rnd.unit();
    const double a = rnd.angle();
    EXPECT_TRUE(near(Mat4::rotation(Quat::from_axis_angle(k, a)), test::rodrigues(k, a), 1e-14));
  }
}

TEST(Matrix, InverseUndoesRandomAffineMaps) {
  test::Random rnd(11);
  for (int i = 0; i < 1000; ++i) {
    Mat4 m;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) m.m[r][c] = rnd.uniform(-3, 3);
    if (std::fabs(m.determinant3()) < 0.1) continue;
    EXPECT_TRUE(near(m.inverse() * m, Mat4::identity(), 1e-11));
    EXPECT_TRUE(near(m * m.inverse(), Mat4::identity(), 1e-11));
  }
}

TEST(Matrix, DeterminantOfMirrorIsNegative) {
  EXPECT_EQ(Mat4::scaling({-1, 1, 1}).determinant3(), -1);
  EXPECT_EQ(Mat4::scaling({2, 3, 4}).determinant3(), 24);
}

TEST(Matrix, SingularInverseIsAnError) {
  try {
    Mat4::scaling({1, 0, 1}).inverse();
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidArgument);
    EXPECT_STREQ(e.what(), "matrix is singular (determinant 0)");
  }
}

}  // namespace
}  // namespace versor
