// The plane engine as a user meets it through the command: the fallback to
// CGAL for a model whose detail its grid cannot hold (one note, the right
// answer), a cube turned by a hair minus another (a valid result), and
// --timings (one line; a boolean counted each time it is evaluated).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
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

// A nested chain of integer boxes (soak seed 140009904) whose difference
// touches itself: CGAL's corefinement leaves an open result there, and its
// coplanar-patch merge read past its arrays at the border (a segfault). Both
// engines now refuse the model with its file and line, and write nothing.
TEST(EngineCli, AModelThatTouchesItselfIsAnErrorInBothEngines) {
  test::TempDir dir;
  const std::string source =
      "return difference{difference{union{difference{difference{union{difference{difference{"
      "difference{difference{cube{1, 3, 4}:translate(1, 4, 2), cube{1, 4, 1}:translate(4, 2, "
      "1)}, cube{4, 2, 1}:translate(3, 4, 0)}, cube{1, 4, 2}:translate(2, 2, 3)}, cube{4, 1, "
      "3}:translate(3, 2, 4)}, cube{1, 3, 1}:translate(0, 3, 4)}, cube{4, 4, 2}:translate(0, 4, "
      "3)}, cube{4, 3, 1}:translate(3, 3, 1)}, cube{4, 2, 1}:translate(1, 1, 0)}, cube{3, 1, "
      "1}:translate(3, 3, 2)}, cube{2, 1, 3}:translate(3, 3, 2)}\n";
  for (const char* engine : {"plane", "cgal"}) {
    const std::string out = (dir / (std::string(engine) + ".stl")).string();
    const Outcome r = run_script(dir, source, {"--engine", engine, "-o", out});
    EXPECT_EQ(r.status, 1) << engine << ": " << r.err;
    EXPECT_NE(r.err.find("model.lua:1:"), std::string::npos) << engine << ": " << r.err;
    EXPECT_NE(r.err.find("not a closed solid"), std::string::npos) << engine << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << engine;
  }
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

// scripts/examples/wall_hook.lua, cut down: a cone whose bottom ring lies on
// a cylinder's side, turned a quarter, cut from a block. The cone's side
// touches the cylinder's flat faces along whole edges; a corner computed a
// hair off the plane in doubles once dropped such a pair from the candidates,
// the windings came out wrong and the engine fell back to CGAL. Both engines
// must agree and the plane engine must not need the fallback.
TEST(EngineCli, ConeRingOnACylinderSideNeedsNoFallback) {
  test::TempDir dir;
  const std::string source = R"(
local pin = cylinder{h = 7, d = 4, fn = 24} + cylinder{h = 2.01, r1 = 2, r2 = 4, fn = 24}:translate(0, 0, 4)
local s = difference{cube{5, 70, 16}, pin:rotate_about(90, {0, 1, 0}, {0, 0, 0}):translate(-1, 61, 8)}
print(s:is_manifold(), s:genus(), string.format("%.9f", s:volume()))
)";
  const Outcome plane = run_script(dir, source);
  ASSERT_EQ(plane.status, 0) << plane.err;
  EXPECT_TRUE(plane.err.empty()) << plane.err;  // no fallback note
  const Outcome cgal = run_script(dir, source, {"--engine", "cgal"});
  ASSERT_EQ(cgal.status, 0) << cgal.err;
  ASSERT_EQ(plane.out.substr(0, 7), "true\t1\t") << plane.out;  // one hole through
  ASSERT_EQ(cgal.out.substr(0, 7), "true\t1\t") << cgal.out;
  // The inputs are off the grid (a 24-gon): equal within the snap bound.
  EXPECT_NEAR(std::stod(plane.out.substr(7)), std::stod(cgal.out.substr(7)), 1e-6) << plane.out;
}

// A cylinder minus a cone that starts on its side with the same ring and
// narrows upwards: what is left above the ring is a wedge whose edge lies on
// the ring, touching the rest along that line. No valid solid; CGAL says so,
// and the plane engine must too (it had linked every edge, so the result
// passed as a manifold of genus 8).
TEST(EngineCli, ASolidTouchingItselfAlongALineIsRefused) {
  test::TempDir dir;
  const std::string source = R"(
local s = difference{
  cylinder{h = 1.677, r = 2.6, fn = 17}:translate(0, 0, -2.956),
  cylinder{h = 2.913, r1 = 2.6, r2 = 2.362, fn = 17}:translate(0, 0, -1.994)}
print(s:volume())
)";
  const Outcome plane = run_script(dir, source);
  EXPECT_EQ(plane.status, 1) << plane.out;
  EXPECT_NE(plane.err.find("model.lua:5: the difference has no valid result"), std::string::npos)
      << plane.err;
  EXPECT_NE(plane.err.find("touch itself along a line"), std::string::npos) << plane.err;
  const Outcome cgal = run_script(dir, source, {"--engine", "cgal"});
  EXPECT_EQ(cgal.status, 1) << cgal.out;
  EXPECT_NE(cgal.err.find("has no valid result"), std::string::npos) << cgal.err;
}

// Two hexagonal prisms of one radius on one axis, turned alike (so their
// planes are snapped, not their corners), the shorter cut from the longer:
// two prisms are left. Snapped one by one, their side planes differed in the
// last bits and a tube 1e-9 thick joined the two (one part of genus 1).
// A box touching two others at the two ends of one of its edges touches
// them at points only (as CGAL says): two pinched points joined by an edge
// are not a line of contact unless the edge runs inside a face of the other
// sheet. (A union of 22 boxes of the soak was refused that way.)
TEST(EngineCli, PointContactsAtBothEndsOfAnEdgeAreNoLineOfContact) {
  test::TempDir dir;
  const std::string source = R"(
local s = union{cube{2, 1, 1}, cube(1):translate(-1, -1, -1), cube(1):translate(2, -1, -1)}
print(s:is_manifold(), s:volume())
)";
  const Outcome plane = run_script(dir, source);
  ASSERT_EQ(plane.status, 0) << plane.err;
  EXPECT_EQ(plane.out, "false\t4.0\n");
  const Outcome cgal = run_script(dir, source, {"--engine", "cgal"});
  ASSERT_EQ(cgal.status, 0) << cgal.err;
  EXPECT_EQ(cgal.out, plane.out);
}

TEST(EngineCli, FacesOnOnePlaneGetOnePlane) {
  test::TempDir dir;
  const Outcome r = run_script(dir, R"(
local turn = function(s) return s:rotate(-179.46, {0, 0, 1}):translate(0.55, -1.89, 0.24) end
local long = turn(cylinder{h = 3.2, r = 2.8, fn = 6}:translate(0, 0, -0.1))
local short = turn(cylinder{h = 1.9, r = 2.8, fn = 6}:translate(0, 0, 0.8))
local s = long - short
print(s:genus(), s:triangles(), string.format("%.12f", s:volume()))
)");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  // Two closed prisms of 6 sides: 2 * (12 + 8) triangles, genus 0.
  ASSERT_EQ(r.out.substr(0, 5), "0\t40\t") << r.out;
  const double hexagon = 1.5 * std::sqrt(3.0) * 2.8 * 2.8;
  EXPECT_NEAR(std::stod(r.out.substr(5)), hexagon * (3.2 - 1.9), 1e-6) << r.out;
}

// A frustum's top ring lies on a turned prism's side edges (the same turn,
// the same radius) and a second frustum takes the rest: snapping left the
// ring's corners a hair outside the prism and the difference kept a needle
// 1e-14 wide along the ring, as a part of its own 0.6 above the result
// (CGAL has none). Specks thinner than 2^-36 of the seam's largest grid coordinate are dropped.
TEST(EngineCli, ASpeckLeftBySnappingIsDropped) {
  test::TempDir dir;
  const std::string script = R"(
local turn = function(s) return s:rotate(56.755747692088192, {0, 0, 1}):translate(1.2323395524963461, 0.28646816869417124, 1.778846552702789) end
local a = turn(cylinder{h = 3.9515013938237753, r1 = 2.8972886419355994, r2 = 3.8845665560843066, fn = 5}:translate(0, 0, -0.13387198948522006))
local b = turn(cylinder{h = 1.6782514647690987, r = 3.8845665560843066, fn = 5}:translate(0, 0, 2.786567707447392)) - cube{3, 3, 1}:translate(3, 2, 4)
local c = turn(cylinder{h = 2.2288843975126582, r1 = 3.8845665560843066, r2 = 2.7862478921007643, fn = 5}:translate(0, 0, 3.7726252964550984))
local s = difference{a, b, c}
print(s:genus(), string.format("%.9f %.9f", s:bounds().max[3], s:volume()))
)";
  const Outcome plane = run_script(dir, script);
  ASSERT_EQ(plane.status, 0) << plane.err;
  const Outcome cgal = run_script(dir, script, {"--engine", "cgal"});
  ASSERT_EQ(cgal.status, 0) << cgal.err;
  // One part: the cube's corner of the frustum is the top, at z = 5.
  EXPECT_EQ(plane.out.substr(0, 14), "0\t5.000000000 ") << plane.out;
  EXPECT_EQ(plane.out, cgal.out);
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
