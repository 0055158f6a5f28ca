// The one wording of errors for people (located, versor/error.h): the file
// is named once, and a site is only spelled out where it adds something.
#include <gtest/gtest.h>

#include <versor/error.h>

namespace versor {
namespace {

TEST(Error, LocatedNamesTheFileOnce) {
  const Error plain(ErrorCode::Geometry, "it broke");
  EXPECT_EQ(located(plain, ""), "it broke");
  EXPECT_EQ(located(plain, "gear.lua:3"), "gear.lua:3: it broke");
  const Error made(ErrorCode::Geometry, "it broke", "gear.lua:9");
  EXPECT_EQ(located(made, ""), "gear.lua:9: it broke");
  EXPECT_EQ(located(made, "gear.lua"), "gear.lua:9: it broke");
  EXPECT_EQ(located(made, "gear.lua:11"), "gear.lua:11: it broke (in the shape made at line 9)");
  EXPECT_EQ(located(made, "lid.lua:11"), "lid.lua:11: it broke (in the shape made at gear.lua:9)");
  EXPECT_EQ(located(made, "lid.lua"), "lid.lua: it broke (in the shape made at gear.lua:9)");
  // Lua shortens long chunk names to "...tail": still the same file, named
  // in full.
  const Error shortened(ErrorCode::Geometry, "it broke", ".../parts/gear.lua:9");
  EXPECT_EQ(located(shortened, "/home/me/parts/gear.lua"), "/home/me/parts/gear.lua:9: it broke");
  EXPECT_EQ(located(shortened, ".../parts/gear.lua:12"),
            ".../parts/gear.lua:12: it broke (in the shape made at line 9)");
}

}  // namespace
}  // namespace versor
