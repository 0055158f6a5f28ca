// What an OpenSCAD user reaches for first (issue 15): nested shape lists,
// extrusion to a point or an edge, "did you mean" hints, --help, require(),
// resize, text, projection, 2D files. Each checked against closed forms.
#include <versor/eval.h>
#include <versor/io.h>

#include <lua.hpp>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "cli.h"
#include "script.h"
#include "support.h"

namespace versor {
namespace {

namespace fs = std::filesystem;

lua::ScriptResult run(const fs::path& dir, const std::string& name, const std::string& source,
                      lua::ScriptOptions o = {}) {
  test::write_file(dir / name, source);
  o.script = dir / name;
  return lua::run_script(o);
}
lua::ScriptResult run(const test::TempDir& dir, const std::string& name, const std::string& source,
                      lua::ScriptOptions o = {}) {
  return run(dir.path(), name, source, std::move(o));
}

// A Lua string literal holding `s`.
std::string lua_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '\\' || c == '"') out += '\\';
    out += c;
  }
  return out + "\"";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// The script asserts its own figures; the test only needs it to succeed.
void expect_ok(const std::string& source) {
  test::TempDir dir;
  const auto r = run(dir, "s.lua", source);
  EXPECT_TRUE(r.ok) << r.error;
}

// The shared helpers of the Lua checks below.
const std::string kNear = R"x(
local function near(got, want, tol, what)
  assert(math.abs(got - want) <= (tol or 1e-9) * math.max(1, math.abs(want)),
         string.format("%s: got %.17g, expected %.17g", what, got, want))
end
)x";

// ---- small gaps ------------------------------------------------------------------

TEST(OpenScad, BooleansFlattenNestedListsOfShapes) {
  expect_ok(kNear + R"x(
local plate = cube{10, 10, 1}
local holes = {}
for i = 1, 3 do holes[i] = cube{1, 1, 3}:translate(2 * i, 4, -1) end
near(difference{plate, holes}:volume(), 100 - 3, 1e-9, "difference{plate, holes}")
near(difference(plate, holes):volume(), 97, 1e-9, "difference, positional list")
local a, b, c = cube(1), cube(1):translate(3, 0, 0), cube(1):translate(6, 0, 0)
near(union{a, {b, {c}}}:volume(), 3, 1e-9, "union{a, {b, {c}}}")
near(intersection{cube(2), {cube(2):translate(1, 0, 0)}}:volume(), 4, 1e-9, "intersection")
-- hull keeps {x, y, z} as a point, and a list of points as a list
near(hull{{0, 0, 0}, {{1, 0, 0}, {0, 1, 0}}, {0, 0, 1}}:volume(), 1 / 6, 1e-9, "hull")
local ok, err = pcall(union, {a, {}, "x"})
assert(not ok and err:find("shape expected, got string"), err)
local loop = {a}
loop[2] = loop
ok, err = pcall(union, loop)
assert(not ok and err:find("nested deeper than 64"), err)
)x");
}

TEST(OpenScad, ExtrudeToAPointIsAClosedPyramid) {
  expect_ok(kNear + R"x(
for _, s in ipairs{square{2, center = true}, circle{r = 3, fn = 32},
                   polygon{{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 4}, {0, 4}}} do
  local cone = s:linear_extrude{height = 6, scale = 0}
  assert(cone:is_manifold(), "closed")
  assert(cone:genus() == 0, "genus 0")
  near(cone:volume(), s:area() * 6 / 3, 1e-9, "area * h / 3")
  local b = cone:bounds()
  near(b.max[3], 6, 0, "apex height")
end
-- twisted in several slices: still closed, the same volume (each slice scales about the axis)
local twisted = square{4, 2, center = true}:linear_extrude{height = 5, scale = 0, twist = 90,
                                                            slices = 8}
assert(twisted:is_manifold() and twisted:genus() == 0)
-- (its walls are triangles between turned layers: near the straight pyramid, not equal)
near(twisted:volume(), 8 * 5 / 3, 0.1, "twisted pyramid")
)x");
}

TEST(OpenScad, ExtrudeToAnEdgeIsAClosedWedge) {
  expect_ok(kNear + R"x(
local sq = square{4, 2, center = true}
for _, k in ipairs{{0, 1}, {1, 0}} do
  local wedge = sq:linear_extrude{height = 3, scale = k}
  assert(wedge:is_manifold() and wedge:genus() == 0)
  near(wedge:volume(), 8 * 3 / 2, 1e-9, "area * h / 2")
end
-- a U open to +y collapses onto the x axis cleanly (its walls meet edge to edge)
local u = polygon{{-3, -3}, {3, -3}, {3, 3}, {1, 3}, {1, -1}, {-1, -1}, {-1, 3}, {-3, 3}}
local w = u:linear_extrude{height = 2, scale = {1, 0}}
assert(w:is_manifold() and w:genus() == 0)
near(w:volume(), u:area() * 2 / 2, 1e-9, "U wedge")
near(circle{r = 2, fn = 24}:linear_extrude{height = 4, scale = {0, 1}}:volume(),
     circle{r = 2, fn = 24}:area() * 2, 1e-9, "circle wedge")
-- onto the y axis its two arms would share the top edge: refused, not a broken mesh
local ok, err = pcall(function() return u:linear_extrude{height = 2, scale = {0, 1}}:volume() end)
assert(not ok and err:find("does not close into a solid"), err)
ok, err = pcall(function() return sq:linear_extrude{height = 2, scale = -1}:volume() end)
assert(not ok and err:find("scale must be positive or 0"), err)
)x");
}

TEST(OpenScad, UnknownGlobalSuggestsTheNearestName) {
  test::TempDir dir;
  auto r = run(dir, "typo.lua", "local c = cube(1)\nreturn cirle(3)");
  ASSERT_FALSE(r.ok);
  EXPECT_TRUE(contains(r.error,
                       "typo.lua:2: attempt to call a nil value (global 'cirle') (did "
                       "you mean 'circle'?)"))
      << r.error;
  r = run(dir, "swap.lua", "return cyilnder{h = 1}");
  EXPECT_TRUE(contains(r.error, "did you mean 'cylinder'?")) << r.error;
  // Far from every name: no hint.
  r = run(dir, "far.lua", "return zzzzzzzz(1)");
  EXPECT_TRUE(contains(r.error, "(global 'zzzzzzzz')")) << r.error;
  EXPECT_FALSE(contains(r.error, "did you mean")) << r.error;
}

TEST(OpenScad, UnknownMethodSuggestsTheNearestMethod) {
  test::TempDir dir;
  auto r = run(dir, "m.lua", "return cube(1):tranlate(1, 0, 0)");
  ASSERT_FALSE(r.ok);
  EXPECT_TRUE(contains(r.error,
                       "m.lua:1: cube 1×1×1 has no field or method 'tranlate' (did you mean "
                       "'translate'?)"))
      << r.error;
  r = run(dir, "q.lua", "return quat.identity():conjugat()");
  EXPECT_TRUE(contains(r.error, "did you mean 'conjugate'?")) << r.error;
  r = run(dir, "v.lua", "return cube(1):volum()");
  EXPECT_TRUE(contains(r.error, "did you mean 'volume'?")) << r.error;
}

TEST(OpenScad, HelpEndsWithANewline) {
  const auto help = test::versor_cmd({"--help"});
  EXPECT_EQ(help.status, 0);
  ASSERT_FALSE(help.out.empty());
  EXPECT_EQ(help.out.back(), '\n');
  EXPECT_NE(help.out.substr(help.out.size() - 2), "\n\n");
  const auto test_help = test::versor_cmd({"test", "--help"});
  ASSERT_FALSE(test_help.out.empty());
  EXPECT_EQ(test_help.out.back(), '\n');
}

// ---- require ---------------------------------------------------------------------

const std::string kGears = R"x(-- a module: a table of functions, loaded once a run
loads = (loads or 0) + 1
local M = {}
function M.plate(n) return cube{n, n, 1} end
return M
)x";

TEST(Require, LoadsASourceModuleFromTheScriptsFolderOnce) {
  test::TempDir dir;
  fs::create_directories(dir / "lib");
  test::write_file(dir / "lib/gears.lua", kGears);
  test::write_file(dir / "flat.lua", "return {k = 3}");
  const auto r = run(dir, "main.lua", R"x(
local g = require("lib.gears")
local again = require "lib.gears"
assert(g == again, "cached: the same table")
assert(loads == 1, "run once, got " .. tostring(loads))
assert(require("flat").k == 3)
return g.plate(4))x");
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.shapes.size(), 1u);
  EXPECT_DOUBLE_EQ(volume_of(r.shapes[0].shape, {}), 16);
  // A new run loads it again (the cache is per run).
  const auto second =
      run(dir, "main2.lua", "require('lib.gears') assert(loads == 1) return cube(1)");
  EXPECT_TRUE(second.ok) << second.error;
}

TEST(Require, SearchesLibFoldersAndVersorPathInOrder) {
  test::TempDir top;
  const fs::path dir = top / "main", lib = top / "lib", env = top / "env";
  for (const fs::path& d : {dir, lib, env}) fs::create_directories(d);
  test::write_file(lib / "shared.lua", "return {from = 'lib'}");
  test::write_file(env / "shared.lua", "return {from = 'env'}");
  test::write_file(env / "only_env.lua", "return {from = 'env'}");
  ::setenv("VERSOR_PATH", ("/nonexistent:" + env.string()).c_str(), 1);
  lua::ScriptOptions o;
  o.module_roots = {lib};
  auto r = run(dir, "a.lua",
               "assert(require('shared').from == 'lib') assert(require('only_env').from == 'env') "
               "return cube(1)",
               o);
  EXPECT_TRUE(r.ok) << r.error;
  r = run(dir, "b.lua", "assert(require('shared').from == 'env') return cube(1)");
  EXPECT_TRUE(r.ok) << r.error;
  ::unsetenv("VERSOR_PATH");
  r = run(dir, "c.lua", "return require('shared')");
  ASSERT_FALSE(r.ok);
  EXPECT_TRUE(contains(r.error, "c.lua:1: require module 'shared' not found; searched:"))
      << r.error;
  EXPECT_TRUE(contains(r.error, "--lib DIR or VERSOR_PATH")) << r.error;
}

TEST(Require, RefusesPathsThatLeaveTheAllowedFolders) {
  test::TempDir top;
  const fs::path outside = top / "outside", dir = top / "script";
  fs::create_directories(outside);
  test::write_file(outside / "secret.lua", "return {leaked = true}");
  fs::create_directories(dir / "sub");
  fs::create_symlink(outside / "secret.lua", dir / "link.lua");
  fs::create_directory_symlink(outside, dir / "out");
  for (const std::string name :
       {"../secret", "/etc/passwd", "sub/../x", "a..b", ".hidden", "x.", "", "a b", "x\\y"}) {
    const auto r = run(dir, "h.lua", "return require(" + lua_string(name) + ")");
    ASSERT_FALSE(r.ok) << name;
    EXPECT_TRUE(contains(r.error, "h.lua:1: require '" + name + "' is not a module name"))
        << name << ": " << r.error;
  }
  for (const std::string name : {"link", "out.secret"}) {
    const auto r = run(dir, "h.lua", "return require('" + name + "')");
    ASSERT_FALSE(r.ok) << name;
    EXPECT_TRUE(contains(r.error, "leads outside")) << name << ": " << r.error;
    EXPECT_FALSE(contains(r.error, "leaked")) << r.error;
  }
  // Bytecode is never loaded, whatever its extension says.
  test::write_file(dir / "compiled.lua", std::string("\x1bLua\x54\x00", 6) + "junk");
  auto r = run(dir, "h.lua", "return require('compiled')");
  ASSERT_FALSE(r.ok);
  EXPECT_TRUE(contains(r.error, "compiled.lua: it is precompiled bytecode")) << r.error;
  // A folder where the file should be.
  fs::create_directories(dir / "folder.lua");
  r = run(dir, "h.lua", "return require('folder')");
  EXPECT_TRUE(contains(r.error, "is not a file")) << r.error;
}

TEST(Require, AModulesErrorNamesItsFileAndLineAndTheCaller) {
  test::TempDir dir;
  fs::create_directories(dir / "lib");
  test::write_file(dir / "lib/bad.lua", "local M = {}\nerror('gear module broke')\nreturn M\n");
  test::write_file(dir / "lib/syntax.lua", "local M = {\nreturn M\n");
  test::write_file(dir / "lib/sandboxed.lua", "return {io = io, os = os, load = load}");
  test::write_file(dir / "lib/a.lua", "return require('lib.b')");
  test::write_file(dir / "lib/b.lua", "return require('lib.a')");
  test::write_file(dir / "lib/spin.lua", "while true do end");
  auto r = run(dir, "main.lua", "local x = 1\nlocal m = require('lib.bad')\nreturn cube(1)");
  ASSERT_FALSE(r.ok);
  EXPECT_TRUE(contains(r.error, "lib/bad.lua:2: gear module broke")) << r.error;
  EXPECT_TRUE(contains(r.error, "main.lua:2:")) << r.error;  // the traceback reaches the caller
  r = run(dir, "main.lua", "return require('lib.syntax')");
  EXPECT_TRUE(contains(r.error, "lib/syntax.lua:2:")) << r.error;
  r = run(dir, "main.lua",
          "local m = require('lib.sandboxed') assert(m.io == nil and m.os == nil and m.load == nil)"
          " return cube(1)");
  EXPECT_TRUE(r.ok) << r.error;
  r = run(dir, "main.lua", "return require('lib.a')");
  EXPECT_TRUE(contains(r.error, "require 'lib.a': the module is still loading")) << r.error;
  lua::ScriptOptions o;
  o.limits.instructions = 100000;
  r = run(dir, "main.lua", "return require('lib.spin')", o);
  EXPECT_TRUE(contains(r.error, "lib/spin.lua:1: instruction limit")) << r.error;
}

TEST(Require, VersorTestResolvesModulesBesideEachScript) {
  test::TempDir dir;
  const fs::path saved = fs::current_path();
  fs::create_directories(dir / "scripts/regression/parts/lib");
  test::write_file(dir / "scripts/regression/parts/lib/gears.lua", kGears);
  test::write_file(dir / "scripts/regression/parts/plate.lua",
                   "return require('lib.gears').plate(3)");
  fs::current_path(dir.path());
  const auto created = test::versor_cmd({"test", "--update"});
  const auto again = test::versor_cmd({"test"});
  fs::current_path(saved);
  EXPECT_EQ(created.status, 0) << created.out << created.err;
  EXPECT_TRUE(contains(created.out, "volume 9")) << created.out;
  // The module folder is not a test of its own.
  EXPECT_EQ(again.out,
            "PASS  scripts/regression/parts/plate.lua\n"
            "1 passed, 0 failed, 0 errors (0 expectations held)\n");
}

// ---- resize ----------------------------------------------------------------------

TEST(Resize, OpenScadSemanticsOnBounds) {
  expect_ok(kNear + R"x(
local function size(s)
  local b = s:bounds()
  return {b.max[1] - b.min[1], b.max[2] - b.min[2], b.max[3] - b.min[3]}, b
end
local ball = resize{sphere{r = 5, fn = 24}, {10, 20, 30}}
local d, b = size(ball)
near(d[1], 10, 1e-12, "x") near(d[2], 20, 1e-12, "y") near(d[3], 30, 1e-12, "z")
near(b.min[3], -15, 1e-12, "scaled about the origin")
local box = cube{2, 4, 8}
d = size(box:resize{4, 0, 0})
near(d[1], 4, 0, "x") near(d[2], 4, 0, "0 keeps y") near(d[3], 8, 0, "0 keeps z")
d = size(box:resize({4, 0, 0}, true))
near(d[2], 8, 0, "auto y") near(d[3], 16, 0, "auto z")
d = size(resize{box, newsize = {0, 8, 0}, auto = {true, false, false}})
near(d[1], 4, 0, "auto x only") near(d[2], 8, 0, "y") near(d[3], 8, 0, "z kept")
-- the proportional factor is that of the largest size given
d = size(box:resize{newsize = {1, 16, 0}, auto = true})
near(d[3], 32, 0, "z by the factor of y, as 16 > 1")
near(box:resize{4, 8, 16}:volume(), 4 * 8 * 16, 1e-9, "volume")
local moved = cube(2):translate(10, 0, 0):resize{4, 0, 0}
near(moved:bounds().min[1], 20, 0, "a moved shape's position scales too, as OpenSCAD")
-- 2D: x and y
local sq = square{2, 1}:resize({6, 0}, true)
near(sq:area(), 18, 1e-12, "2D auto")
assert(not pcall(function() return box:resize{-1, 0, 0} end))
local ok, err = pcall(function() return box:resize{0, 0, 0, 1} end)
assert(not ok, "four sizes")
ok, err = pcall(function() return cube(1):resize({1, 1, 1}, "yes") end)
assert(not ok and err:find("auto must be"), err)
ok, err = pcall(function() return cube(1):resize{-2, 0, 0} end)
assert(not ok and err:find("x size must be a number >= 0"), err)
)x");
}

// ---- text --------------------------------------------------------------------------

TEST(Text, LettersHaveTheFontsShapeSizeAndHoles) {
  expect_ok(kNear + R"x(
-- "I" of Liberation Sans is a bare rectangle: its area is its box's
local I = text{"I", size = 10, font = "Liberation Sans"}
local b = I:bounds()
local w, h = b.max[1] - b.min[1], b.max[2] - b.min[2]
near(I:area(), w * h, 1e-9, "I fills its box")
near(b.min[2], 0, 0, "standing on the baseline")
near(h, 10, 0.05, "capitals about size tall, em = size / 0.72")
-- holes come out as holes: o and 8 extruded have genus 1 and 2
assert(text{"o"}:linear_extrude(1):genus() == 1, "o has one hole")
assert(text{"8"}:linear_extrude(1):genus() == 2, "8 has two")
assert(text{"Hi"}:linear_extrude(1):genus() == 0)
local o = text{"o", size = 10}
assert(o:area() < 0.8 * (o:bounds().max[1] - o:bounds().min[1]) * (o:bounds().max[2] - o:bounds().min[2]))
-- a monospaced font: each glyph advances 1229/2048 em (Liberation Mono)
local em = 7.2 / 0.72
local one = text{"i", size = 7.2, font = "Liberation Mono"}:bounds()
local three = text{"iii", size = 7.2, font = "Liberation Mono"}:bounds()
near(three.max[1] - one.max[1], 2 * 1229 / 2048 * em, 1e-9, "two advances")
local spaced = text{"iii", size = 7.2, font = "Liberation Mono", spacing = 1.5}:bounds()
near(spaced.max[1] - one.max[1], 1.5 * 2 * 1229 / 2048 * em, 1e-9, "spacing multiplies the advance")
-- halign by the advance: left - center = center - right = half of it
local l = text{"Hello"}:bounds()
local c = text{"Hello", halign = "center"}:bounds()
local r = text{"Hello", halign = "right"}:bounds()
near(l.min[1] - c.min[1], c.min[1] - r.min[1], 1e-9, "center is half way")
assert(l.min[1] - c.min[1] > 10, "Hello is over 20 wide at size 10")
near(text{"Hello", valign = "top"}:bounds().max[2], 0, 1e-12, "valign top")
near(text{"Hello", valign = "bottom"}:bounds().min[2], 0, 1e-12, "valign bottom")
local vc = text{"Hello", valign = "center"}:bounds()
near(vc.min[2], -vc.max[2], 1e-12, "valign center")
-- Hebrew goes right to left by itself (HarfBuzz takes the direction from the script):
-- its first letter, shin, is then the rightmost
local shalom = text{"\u{5E9}\u{5DC}\u{5D5}\u{5DD}", font = "DejaVu Sans"}:bounds()
local shin = text{"\u{5E9}", font = "DejaVu Sans"}:bounds()
local forced = text{"\u{5E9}\u{5DC}\u{5D5}\u{5DD}", font = "DejaVu Sans", direction = "ltr"}:bounds()
near(shalom.max[1] - shin.max[1], shalom.max[1] - shalom.min[1] - (shin.max[1] - shin.min[1]), 0.2,
     "shin at the right end")
assert(math.abs(forced.min[1] - shin.min[1]) < 1e-9, "forced ltr: shin first, at the left")
-- vertical: downwards from the origin
local ttb = text{"AB", direction = "ttb"}:bounds()
assert(ttb.max[2] <= 0 and ttb.min[2] < -2 * 7, "ttb goes down")
-- right to left: the glyphs in the other order
local rtl = text{"ab", direction = "rtl"}
near(rtl:area(), text{"ba"}:area(), 1e-9, "rtl area")
near(rtl:bounds().max[1], text{"ba"}:bounds().max[1], 1e-9, "rtl is ba")
-- flattening: like circles, fn per full turn (an eighth per curve) or tol
local fine = text{"o", fn = 256}:area()
local coarse = text{"o", fn = 8}:area()
local by_tol = text{"o", tol = 0.001}:area()
assert(math.abs(by_tol - fine) < math.abs(coarse - fine), "tol is finer than fn = 8")
assert(text{"o", fn = 8}:linear_extrude(1):triangles() < text{"o", fn = 64}:linear_extrude(1):triangles())
near(text{""}:area(), 0, 0, "no text, no area")
local s = text("Hi") assert(s:area() > 0)
)x");
}

TEST(Text, FontListAndMissingFontsAreClear) {
  expect_ok(R"x(
local fonts = font_list()
local seen = {}
for i, f in ipairs(fonts) do
  seen[f] = true
  if i > 1 then assert(fonts[i - 1] < f, "sorted, once each") end
end
assert(seen["Liberation Sans"] and seen["Liberation Mono"], "the default fonts are there")
local ok, err = pcall(text, {"x", font = "No Such Font 42"})
assert(not ok and err:find("font 'No Such Font 42' not found %(fontconfig would fall back to '"), err)
ok, err = pcall(text, {"x", halign = "middle"})
assert(not ok and err:find('halign must be "left", "center" or "right", got "middle"'), err)
ok, err = pcall(text, {"x", size = -1})
assert(not ok and err:find("size must be positive"), err)
ok, err = pcall(text, {"x", direction = "up"})
assert(not ok and err:find("direction must be"), err)
ok, err = pcall(text, {size = 3})
assert(not ok and err:find("text needs its string"), err)
-- bold is another face of the family: more ink
assert(text{"l", font = "Liberation Sans:style=Bold"}:area() > text{"l"}:area())
-- invalid UTF-8 is shaped as replacement glyphs, not a crash
assert(text{"a\xff\xfeb"}:area() > 0)
)x");
}

// ---- projection ----------------------------------------------------------------------

TEST(Projection, ShadowAndSectionAgainstClosedForms) {
  expect_ok(kNear + R"x(
local function ngon(n, r) return 0.5 * n * r * r * math.sin(2 * math.pi / n) end
-- a sphere's shadow is its widest ring (OpenSCAD rings at (i + 1/2)·180°/rings)
local fn, r = 32, 5
local rings = (fn + 1) // 2
local widest = 0
for i = 0, rings - 1 do widest = math.max(widest, r * math.sin(math.pi * (i + 0.5) / rings)) end
local disc = projection{sphere{r = r, fn = fn}}
near(disc:area(), ngon(fn, widest), 1e-5, "sphere shadow")
assert(disc:area() < math.pi * r * r and disc:area() > ngon(fn, r) * 0.99)
near(sphere{r = r, fn = fn}:translate(0, 0, 20):projection():area(), ngon(fn, widest), 1e-5,
     "the shadow does not depend on height")
-- a cube of side s centred and turned 45° about z, cut at z = 0: that square, turned
local s = 4
local cut = projection{cube{s, s, s, center = true}:rotate(45, {0, 0, 1}), cut = true}
near(cut:area(), s * s, 1e-6, "section area")
local b = cut:bounds()
near(b.max[1], s / math.sqrt(2), 1e-6, "corner at s over root 2")
near(b.min[2], -s / math.sqrt(2), 1e-6, "corner at s over root 2")
-- a section through vertices and faces lying in the plane: a cube from z = 0
near(cube(3):projection(true):area(), 9, 1e-9, "standing on z = 0: cut at its foot")
near(cube(3):translate(0, 0, -3):projection{cut = true}:area(), 0, 0, "below, touching: nothing")
near(cube(3):rotate(45, {1, 0, 0}):rotate(30, {0, 1, 0}):projection(true):area(),
     cube(3):rotate(45, {1, 0, 0}):rotate(30, {0, 1, 0}):translate(0, 0, 1e-9):projection(true):area(),
     1e-6, "through an edge and vertices: continuous")
near(cube(3):translate(0, 0, 1):projection(true):area(), 0, 0, "above the plane: nothing")
-- a hole stays a hole: a tube's section is a ring
local tube = cylinder{h = 4, r = 3, fn = 24, center = true} - cylinder{h = 6, r = 1, fn = 24, center = true}
near(tube:projection{cut = true}:area(), ngon(24, 3) - ngon(24, 1), 1e-6, "ring section")
near(tube:projection():area(), ngon(24, 3) - ngon(24, 1), 1e-6, "ring shadow")
-- an L's shadow seen from above, united from many faces
local L = cube{4, 1, 1} + cube{1, 4, 2}
near(L:projection():area(), 7, 1e-9, "L shadow")
-- usable in every 2D operation
near(projection{cube{2, 2, 2}}:linear_extrude(3):volume(), 12, 1e-9, "extruded")
near((projection{cube{2, 2, 2}} - square(1)):area(), 3, 1e-9, "2D boolean")
local ok, err = pcall(projection, {square(1)})
assert(not ok and err:find("projection needs a 3D shape"), err)
)x");
}

// ---- 2D files: SVG and DXF ----------------------------------------------------------

// Writes `files` beside the script, runs it, and expects success.
void expect_ok_with(const std::vector<std::pair<std::string, std::string>>& files,
                    const std::string& source) {
  test::TempDir dir;
  for (const auto& [name, text] : files) test::write_file(dir / name, text);
  const auto r = run(dir, "s.lua", source);
  EXPECT_TRUE(r.ok) << r.error;
}

std::string svg(const std::string& head, const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" " + head + ">\n" +
         body + "\n</svg>\n";
}

TEST(Outline, SvgShapesUnitsAndCurves) {
  expect_ok_with(
      {{"rect.svg", svg(R"x(width="100mm" height="100mm" viewBox="0 0 100 100")x",
                        R"x(<rect x="10" y="20" width="10" height="10"/>)x")},
       {"px.svg", svg("", R"x(<rect width="96" height="96"/>)x")},
       {"half.svg", svg(R"x(width="50mm" height="50mm" viewBox="0 0 100 100")x",
                        R"x(<rect x="0" y="0" width="10" height="10"/>)x")},
       {"hole.svg", svg(R"x(width="20mm" height="20mm" viewBox="0 0 20 20")x",
                        R"x(<path fill-rule="evenodd" d="M0 0 H10 V10 H0 Z m2 2 h6 v6 h-6 z"/>)x")},
       {"round.svg",
        svg(R"x(width="20mm" height="20mm" viewBox="0 0 20 20")x",
            R"x(<circle cx="10" cy="10" r="5"/><ellipse cx="0" cy="0" rx="4" ry="2" transform="translate(30 5)"/>)x")},
       {"arc.svg", svg(R"x(width="20mm" height="20mm" viewBox="0 0 20 20")x",
                       R"x(<path d="M0,10 A5,5 0 0,1 10,10 Z"/>)x")},
       {"bezier.svg",
        svg(R"x(width="20mm" height="20mm" viewBox="0 0 20 20")x",
            R"x(<path d="M0 10 Q5 0 10 10 Z"/><path d="M20 10 C20 4 30 4 30 10 Z"/>)x")},
       {"groups.svg",
        svg(R"x(width="40mm" height="40mm" viewBox="0 0 40 40")x",
            R"x(<g transform="translate(10,0) scale(2)"><rect width="1" height="1"/></g>
                             <rect x="0" y="30" width="4" height="4"/><rect x="2" y="30" width="4" height="4"/>
                             <defs><rect width="40" height="40"/></defs>
                             <polygon points="20,20 24,20 24,24"/>)x")}},
      kNear + R"x(
local function ngon(n, r) return 0.5 * n * r * r * math.sin(2 * math.pi / n) end
local r = import("rect.svg")
near(r:area(), 100, 1e-12, "a 10 x 10 rect in mm")
local b = r:bounds()
near(b.min[1], 10, 1e-12, "x") near(b.max[1], 20, 1e-12, "x")
near(b.min[2], 70, 1e-12, "y up from the page's bottom") near(b.max[2], 80, 1e-12, "y")
-- (coordinates off the 2^-20 grid Clipper unites on are rounded to it)
near(import("px.svg"):area(), 25.4 * 25.4, 1e-6, "96 px to the inch")
near(import("half.svg"):area(), 25, 1e-12, "viewBox scaling")
near(import("hole.svg"):area(), 64, 1e-12, "even-odd hole")
assert(import("hole.svg"):linear_extrude(1):genus() == 1)
local round = import{"round.svg", fn = 32}
near(round:area(), ngon(32, 5) + ngon(32, 1) * 8, 1e-6, "circle and ellipse")
local semi = import{"arc.svg", fn = 64}:area()
near(semi, ngon(64, 5) / 2, 1e-6, "half circle by A")
assert(import{"arc.svg", fn = 8}:area() < semi)
-- a parabola's segment is 2/3 of its box (10 wide, 5 tall); the cubic's 3/5 of
-- its control box (10 by 6): approached as fn grows
local q = import{"bezier.svg", fn = 512}
near(q:area(), 2 / 3 * 10 * 5 + 3 / 5 * 10 * 6, 1e-4, "quadratic and cubic")
near(import("groups.svg"):area(), 4 + 24 + 8, 1e-6, "groups, transforms, union, defs skipped")
)x");
}

TEST(Outline, DxfEntitiesLayersAndRoundTrips) {
  const std::string lines =
      "0\nSECTION\n2\nENTITIES\n"
      "0\nLINE\n8\na\n10\n0\n20\n0\n11\n10\n21\n0\n"
      "0\nLINE\n8\na\n10\n10\n20\n10\n11\n10\n21\n0\n"  // drawn backwards: still chained
      "0\nLINE\n8\na\n10\n10\n20\n10\n11\n0\n21\n10\n"
      "0\nLINE\n8\na\n10\n0\n20\n10\n11\n0\n21\n0\n"
      "0\nCIRCLE\n8\nb\n10\n30\n20\n0\n40\n2\n"
      "0\nARC\n8\nc\n10\n50\n20\n0\n40\n5\n50\n0\n51\n180\n"
      "0\nLINE\n8\nc\n10\n45\n20\n0\n11\n55\n21\n0\n"
      "0\nLWPOLYLINE\n8\nd\n90\n2\n70\n1\n10\n70\n20\n0\n42\n1\n10\n80\n20\n0\n42\n1\n"
      "0\nPOLYLINE\n8\ne\n66\n1\n70\n1\n0\nVERTEX\n8\ne\n10\n0\n20\n20\n0\nVERTEX\n8\ne\n10\n4\n20"
      "\n20\n"
      "0\nVERTEX\n8\ne\n10\n4\n20\n23\n0\nSEQEND\n"
      "0\nENDSEC\n0\nEOF\n";
  expect_ok_with({{"part.dxf", lines}}, kNear + R"x(
local function ngon(n, r) return 0.5 * n * r * r * math.sin(2 * math.pi / n) end
local function layer(l) return import("part.dxf", {layer = l, fn = 64}) end
near(layer("a"):area(), 100, 1e-12, "four LINEs chained")
near(layer("b"):area(), ngon(64, 2), 1e-6, "CIRCLE")
near(layer("c"):area(), ngon(64, 5) / 2, 1e-6, "ARC closed by a LINE")
near(layer("d"):area(), ngon(64, 5), 1e-6, "LWPOLYLINE of two half-circle bulges")
near(layer("e"):area(), 6, 1e-12, "POLYLINE with VERTEX entities")
near(import{"part.dxf", fn = 64}:area(), 100 + ngon(64, 2) + ngon(64, 5) * 1.5 + 6, 1e-6, "all layers")
local ok, err = pcall(import, "part.dxf", {layer = "zz"})
assert(not ok and err:find("no outline on layer 'zz' (layers: a, b, c, d, e", 1, true), err)
)x");
}

TEST(Outline, WrittenAndReadBackKeepTheirArea) {
  test::TempDir dir;
  test::write_file(dir / "plate.lua",
                   "return difference{square{30, 20}, circle{r = 4, center = {10, 10}, fn = 24}, "
                   "square{4, 4}:translate(20, 8, 0)}:translate(-5, 3, 0)");
  // Without -o a 2D result is measured as an outline.
  const auto measured = test::versor_cmd({(dir / "plate.lua").string()});
  EXPECT_EQ(measured.status, 0) << measured.err;
  EXPECT_TRUE(contains(measured.out, "result: 3 rings, area 534.307 ")) << measured.out;
  EXPECT_TRUE(contains(measured.out, "give -o FILE.svg or FILE.dxf")) << measured.out;
  for (const std::string ext : {"svg", "dxf"}) {
    const fs::path out = dir / ("plate." + ext);
    const auto w = test::versor_cmd({(dir / "plate.lua").string(), "-o", out.string()});
    ASSERT_EQ(w.status, 0) << w.err;
    EXPECT_TRUE(contains(w.out, "3 rings")) << w.out;
    const auto r = run(dir, "back_" + ext + ".lua", kNear + R"x(
local back = import("plate.)x" + ext + R"x(")
local made = difference{square{30, 20}, circle{r = 4, center = {10, 10}, fn = 24},
                        square{4, 4}:translate(20, 8, 0)}
near(made:area(), 600 - 0.5 * 24 * 16 * math.sin(2 * math.pi / 24) - 16, 1e-6, "closed form")
near(back:area(), made:area(), 1e-12, "area kept exactly")
local b = back:bounds()
-- DXF keeps the place; an SVG page is the bounding box, its lower left corner the origin
local dxf = ")x" + ext + R"x(" == "dxf"
local x0, y0 = dxf and -5 or 0, dxf and 3 or 0
near(b.min[1], x0, 1e-12, "x") near(b.max[2], y0 + 20, 1e-12, "y up")
assert(back:linear_extrude(1):genus() == 2, "two holes")
return back)x");
    EXPECT_TRUE(r.ok) << ext << ": " << r.error;
  }
  // export() writes outlines too, inside the output folder.
  test::write_file(dir / "parts.lua",
                   "export(square(3), 'flat/sq.dxf')\nexport(circle{r = 1, fn = 4}, 'c.svg')\n"
                   "return cube(1)");
  fs::create_directories(dir / "out");
  const auto ex = test::versor_cmd({(dir / "parts.lua").string(), "-o", (dir / "out/").string()});
  ASSERT_EQ(ex.status, 0) << ex.err;
  EXPECT_TRUE(fs::exists(dir / "out/flat/sq.dxf") && fs::exists(dir / "out/c.svg")) << ex.out;
  const auto back = run(dir / "out", "back2.lua",
                        kNear +
                            "near((import('flat/sq.dxf') + import('c.svg'):translate(10, 0, 0))"
                            ":area(), 9 + 2, 1e-9, 'export()ed outlines') return cube(1)");
  EXPECT_TRUE(back.ok) << back.error;
  // A 3D shape to an outline file is refused, naming the line that made it.
  test::write_file(dir / "solid.lua", "local x = 1\nreturn cube(1)");
  const auto bad = test::versor_cmd({(dir / "solid.lua").string(), "-o", (dir / "s.svg").string()});
  EXPECT_EQ(bad.status, 1);
  EXPECT_TRUE(contains(bad.err, "solid.lua:2:")) << bad.err;
  EXPECT_TRUE(contains(bad.err, "takes a 2D shape")) << bad.err;
  EXPECT_FALSE(fs::exists(dir / "s.svg"));
}

std::string nested_groups(int n) {
  std::string s;
  for (int i = 0; i < n; ++i) s += "<g>";
  for (int i = 0; i < n; ++i) s += "</g>";
  return s;
}

TEST(Outline, HostileFilesGiveOneLineErrors) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"bad.svg", "<svg><rect width='1'"},
      {"noroot.svg", "<html/>"},
      {"path.svg", svg("", "<path d='M 0 0 L 1'/>")},
      {"cmd.svg", svg("", "<path d='X 0 0'/>")},
      {"flags.svg", svg("", "<path d='M0 0 A 1 1 0 2 1 3 3'/>")},
      {"unit.svg", svg("width='3furlong'", "<rect width='1' height='1'/>")},
      {"vb.svg", svg("viewBox='0 0 -1 1'", "<rect width='1' height='1'/>")},
      {"xform.svg", svg("", "<rect width='1' height='1' transform='rotate(1 2)'/>")},
      {"huge.svg", svg("", "<rect width='1e300' height='1'/>")},
      {"deep.svg", svg("", nested_groups(300))},
      {"empty.svg", svg("", "")},
      {"code.dxf", "0\nSECTION\n2\nENTITIES\nx\nLINE\n"},
      {"odd.dxf", "0\nSECTION\n2\nENTITIES\n0\n"},
      {"open.dxf", "0\nSECTION\n2\nENTITIES\n0\nLINE\n10\n0\n20\n0\n11\n1\n21\n0\n0\nENDSEC\n"},
      {"num.dxf", "0\nSECTION\n2\nENTITIES\n0\nCIRCLE\n10\nnan\n20\n0\n40\n1\n0\nENDSEC\n"},
      {"rad.dxf", "0\nSECTION\n2\nENTITIES\n0\nCIRCLE\n10\n0\n20\n0\n40\n-1\n0\nENDSEC\n"},
      {"none.dxf", "999\njust a comment\n"},
      {"binary.dxf", std::string("AutoCAD Binary DXF\r\n\x1a\x00", 22) + std::string(64, '\xff')},
  };
  const std::vector<std::string> expected = {
      "bad.svg: line 1: not well-formed XML",
      "noroot.svg: no <svg> root element",
      "path.svg: line 3: <path>: bad path data",
      "cmd.svg: line 3: <path>: unknown path command 'X'",
      "flags.svg: line 3: <path>: bad arc flags",
      "unit.svg: line 2: <svg>: width has an unknown unit",
      "vb.svg: line 2: <svg>: viewBox must be four numbers",
      "xform.svg: line 3: <rect>: bad transform",
      "huge.svg: line 3: <rect>: width is not a number",
      "deep.svg: line 3: not well-formed XML (XML_ELEMENT_DEPTH_EXCEEDED)",
      "empty.svg: no closed outline in the drawing",
      "code.dxf: line 5: expected a DXF group code",
      "odd.dxf: line 5: a group code without a value",
      "open.dxf: line 6: an outline that does not close",
      "num.dxf: line 6: CIRCLE has a bad number",
      "rad.dxf: line 6: CIRCLE needs a positive radius",
      "none.dxf: line 2: no ENTITIES section",
      "binary.dxf: line 1: expected a DXF group code",
  };
  test::TempDir dir;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    test::write_file(dir / cases[i].first, cases[i].second);
    const auto r = run(dir, "h.lua", "local x = 1\nreturn import('" + cases[i].first + "')");
    ASSERT_FALSE(r.ok) << cases[i].first;
    EXPECT_TRUE(contains(r.error, "h.lua:2: ")) << r.error;
    EXPECT_TRUE(contains(r.error, expected[i])) << cases[i].first << ": " << r.error;
    EXPECT_EQ(r.error.find('\n'), r.error.find("\nstack traceback")) << r.error;  // one line
  }
}

// ---- surface -----------------------------------------------------------------------

TEST(Surface, HeightmapsAreClosedSolidsOfKnownVolume) {
  const fs::path data = fs::path(VERSOR_TEST_DATA) / "heightmap";
  test::TempDir dir;
  for (const char* f : {"white2x2.png", "ramp.png", "truncated.png"})
    fs::copy_file(data / f, dir / f);
  test::write_file(dir / "flat.dat", "# a 2 x 2 constant map\n5 5\n5 5\n");
  test::write_file(dir / "plane.dat", "0 1 2\n0, 1, 2   # z = x\n");
  test::write_file(dir / "ragged.dat", "1 2 3\n4 5\n");
  test::write_file(dir / "one.dat", "7\n");
  test::write_file(dir / "word.dat", "1 2\n3 x\n");
  fs::create_symlink("/etc/passwd", dir / "link.dat");  // a link out of the folder
  const auto r = run(dir, "s.lua", kNear + R"x(
local box = surface{file = "flat.dat"}
near(box:volume(), 5, 1e-12, "a 1 x 1 cell 5 high (the bottom at min(0, 5 - 1) = 0)")
local b = box:bounds()
near(b.max[1], 1, 0, "x") near(b.max[2], 1, 0, "y") near(b.max[3], 5, 0, "z") near(b.min[3], 0, 0, "z0")
assert(box:is_manifold() and box:genus() == 0)
-- z = x over 2 x 1, bottom at min(0, 0 - 1) = -1: volume of (x + 1)
near(surface{file = "plane.dat"}:volume(), 4, 1e-12, "plane")
near(surface{file = "plane.dat", invert = true}:volume(), 2 * 1 * 3 - 2, 1e-12,
     "inverted: z = -x over a bottom at -3")
local c = surface{file = "plane.dat", center = true}:bounds()
near(c.min[1], -1, 0, "centred x") near(c.max[2], 0.5, 0, "centred y")
near(surface{file = "plane.dat", scale = {2, 3, 10}}:volume(), 4 * 2 * 3 * 10, 1e-12, "scaled")
-- PNG: 100 x luminance, the image's top row at the largest y
near(surface{file = "white2x2.png"}:volume(), 100, 1e-12, "white: 100 high")
near(surface{file = "white2x2.png", invert = true}:volume(), 1, 1e-12, "inverted: 0 high, base 1")
local ramp = surface{file = "ramp.png"}
near(ramp:volume(), 2 * (50 + 1), 1e-12, "z = 100 y over 2 x 1, base 1")
near(ramp:bounds().max[3], 100, 0, "top row white")
for _, bad in ipairs{{"truncated.png", "PNG"}, {"ragged.dat", "ragged.dat: line 2: a row of 2 heights"},
                     {"one.dat", "at least 2 x 2"}, {"word.dat", "word.dat: line 2"},
                     {"link.dat", "outside the folders"}} do
  local ok, err = pcall(surface, {file = bad[1]})
  assert(not ok and err:find(bad[2], 1, true), tostring(err))
end
return box)x");
  EXPECT_TRUE(r.ok) << r.error;
}

}  // namespace
}  // namespace versor
