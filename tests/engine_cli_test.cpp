// The plane engine as a user meets it through the command: the fallback to
// CGAL for a model whose detail its grid cannot hold (one note, the right
// answer), a cube turned by a hair minus another (a valid result), and
// --timings (one line; a boolean counted each time it is evaluated).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "cli.h"
#include "support.h"

namespace versor {
namespace {

using test::Outcome;
using test::versor_cmd;

std::size_t count_of(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

Outcome run_script(const test::TempDir& dir, const std::string& source,
                   std::vector<std::string> args = {}) {
  const std::string path = (dir / "model.lua").string();
  test::write_file(path, source);
  args.insert(args.begin(), path);
  return versor_cmd(args);
}

// A slab 1e-7 thick in a model 1500 across: under the grid's 2^-31 of the
// extent, snapping would fold it. CGAL takes the union, with one note.
TEST(EngineCli, DetailFinerThanTheGridFallsBackToCgalWithOneNote) {
  test::TempDir dir;
  const Outcome r = run_script(dir, R"(
local big = cube(1000)
local thin = cube{100, 100, 1e-7}:translate(0, 0, 1500)
local s = big + thin
print(string.format("%.6f", s:volume() - 1e9))
)");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(count_of(r.err, "note: the plane engine cannot take the union of 2 exactly"), 1u)
      << r.err;
  EXPECT_NE(r.err.find("smaller than the grid"), std::string::npos) << r.err;
  EXPECT_EQ(count_of(r.err, "\n"), 1u) << r.err;  // one line
  // 1e9 + 100 * 100 * 1e-7, to the doubles' precision near 1e9.
  const double extra = std::stod(r.out);
  EXPECT_NEAR(extra, 1e-3, 1e-6) << r.out;
}

// The issue-4 case: a cube turned by 1e-9 degrees against the unturned one.
// The difference is two wedges 1.7e-10 thick: 1000 * theta in closed form
// (to first order), exact in the plane engine's planes.
TEST(EngineCli, CubeTurnedByAHairMinusTheCubeIsValid) {
  test::TempDir dir;
  const Outcome r = run_script(dir, R"(
local a = cube(10):rotate(1e-9, {0, 0, 1})
local d = a - cube(10)
print(string.format("%.17g", d:volume()), (a - a):triangles())
)");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;  // no fallback
  const double theta = 1e-9 * std::acos(-1.0) / 180;
  // Whether its double mesh is manifold once coincident vertices are welded
  // (is_manifold()) and exportable: Slivers.AWedgeThinnerThanAFloatIsNothingToWrite.
  const double v = std::stod(r.out);
  EXPECT_NEAR(v, 1000 * theta, 1e-3 * 1000 * theta) << r.out;
  EXPECT_EQ(r.out.substr(r.out.rfind('\t') + 1), "0\n") << r.out;  // minus itself: empty
}

TEST(EngineCli, TimingsCountEveryBooleanEvaluation) {
  test::TempDir dir;
  const Outcome r = run_script(dir, R"(
local s = cube{60, 20, 10}
for n = 0, 24 do
  s = s - cylinder{r = 1, h = 30, fn = 12, center = true}:translate(2 + 2.2 * n, 10, 5)
  s:volume()
end
return s
)",
                               {"-o", (dir / "out.stl").string(), "--timings"});
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_EQ(count_of(r.err, "timings: "), 1u) << r.err;
  EXPECT_NE(r.err.find(" ms in all: booleans "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(" ms (25; first 10 "), std::string::npos) << r.err;  // one per step
  EXPECT_NE(r.err.find("checks "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("writing "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(" (1)"), std::string::npos) << r.err;  // one file written
  // Without the flag, nothing.
  const Outcome quiet = run_script(dir, "return cube(1)", {"-o", (dir / "c.stl").string()});
  ASSERT_EQ(quiet.status, 0) << quiet.err;
  EXPECT_EQ(quiet.err.find("timings"), std::string::npos) << quiet.err;
}

}  // namespace
}  // namespace versor
