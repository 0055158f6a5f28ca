// Plain vectors: indexing and the fixed text of numbers. Reference text from
// printf's %.6g (C locale), which format_number matches without using it.
#include <gtest/gtest.h>

#include <cstdio>
#include <limits>
#include <string>

#include <versor/error.h>
#include <versor/vec.h>

#include "support.h"

namespace versor {
namespace {

TEST(Vec, IndexIsXYZAndNothingElse) {
  Vec3 v{1, 2, 3};
  EXPECT_EQ(v[0], 1);
  EXPECT_EQ(v[1], 2);
  EXPECT_EQ(v[2], 3);
  v[2] = 7;
  EXPECT_EQ(v.z, 7);
  for (const int bad : {-1, 3, 5}) {
    try {
      (void)v[bad];
      ADD_FAILURE() << bad << " read a component";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::InvalidArgument);
      EXPECT_EQ(std::string(e.what()),
                "a Vec3 has components 0, 1 and 2, not " + std::to_string(bad));
    }
  }
  static_assert(Vec3{4, 5, 6}[1] == 5);
}

TEST(Vec, FormatNumberIsPrintfsSixDigits) {
  test::Random rng;
  auto printf_g = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return std::string(buf);
  };
  for (const double v : {0.0, 1.0, -2.5, 0.1, 1e-300, 123456.0, 1234567.0, 1e21,
                         0.57735026918962573, std::numeric_limits<double>::infinity()}) {
    EXPECT_EQ(format_number(v), printf_g(v)) << v;
  }
  for (int i = 0; i < 1000; ++i) {
    const double v = rng.uniform(-1e6, 1e6) * std::pow(10.0, rng.integer(-12, 12));
    EXPECT_EQ(format_number(v), printf_g(v)) << v;
  }
  EXPECT_EQ(format_number(-0.0), "0");
  EXPECT_EQ(to_string(Vec3{1, -0.0, 2.5}), "(1, 0, 2.5)");
}

}  // namespace
}  // namespace versor
