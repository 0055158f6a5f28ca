// The `versor` runner and the Lua bindings, driven in-process through the
// same entry point main() uses.
#include <versor/eval.h>
#include <versor/io.h>

#include <lua.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "cli.h"
#include "support.h"

namespace versor {
namespace {

namespace fs = std::filesystem;

using test::Outcome;
using test::versor_cmd;

// Writes `source` as NAME in the test's folder and runs it with `args`.
class Script {
 public:
  Script(const test::TempDir& dir, const std::string& name, const std::string& source)
      : name_(name), path_(dir / name) {
    test::write_file(path_, source);
  }
  Outcome run(std::vector<std::string> args = {}) const {
    args.insert(args.begin(), path_.string());
    return versor_cmd(args);
  }
  // Lua shortens long chunk names from the left ("...dir/name.lua:3:"), so
  // match the tail.
  std::string where(int line) const { return "/" + name_ + ":" + std::to_string(line) + ":"; }

 private:
  std::string name_;
  fs::path path_;
};

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(Runner, OriginExampleWritesTheMergedRecordAndAnStl) {
  test::TempDir dir;
  const fs::path out = dir / "origin.stl";
  const Outcome r =
      versor_cmd({VERSOR_SOURCE_DIR "/scripts/examples/origin_circle.lua", "-o", out.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "rotate 120° about (0.57735, -0.57735, 0.57735)")) << r.out;
  EXPECT_TRUE(contains(r.out, "wrote " + out.string() + ": ")) << r.out;
  EXPECT_TRUE(contains(r.out, " triangles, volume ")) << r.out;
  EXPECT_TRUE(fs::exists(out));
  // Deterministic: the same script writes the same bytes.
  const std::string first = test::read_file(out);
  ASSERT_EQ(
      versor_cmd({VERSOR_SOURCE_DIR "/scripts/examples/origin_circle.lua", "-o", out.string()})
          .status,
      0);
  EXPECT_EQ(test::read_file(out), first);
}

TEST(Runner, SyntaxErrorNamesFileAndLine) {
  test::TempDir dir;
  const Script s(dir, "bad.lua", "local a = 1\nlocal b = = 2\n");
  const Outcome r = s.run();
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.err, s.where(2))) << r.err;
}

TEST(Runner, KernelErrorInsideABoundFunctionNamesTheLine) {
  test::TempDir dir;
  const Script s(dir, "neg.lua", "local x = 1\n\nlocal c = cube(-1)\nreturn c\n");
  const Outcome r = s.run();
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.err, s.where(3) + " cube size must be positive, got (-1, -1, -1)"))
      << r.err;
  EXPECT_TRUE(contains(r.err, "stack traceback:")) << r.err;
}

TEST(Runner, WrongArgumentTypeUsesLuasWords) {
  test::TempDir dir;
  const Script s(dir, "type.lua", "return circle('ten')\n");
  const Outcome r = s.run();
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(
      contains(r.err, s.where(1) + " bad argument #1 to 'circle' (number expected, got string)"))
      << r.err;
  const Script t(dir, "type2.lua", "local c = cube(1)\nreturn c:translate('x', 1)\n");
  EXPECT_TRUE(contains(
      t.run().err, t.where(2) + " bad argument #1 to 'translate' (number expected, got string)"))
      << t.run().err;
}

TEST(Runner, UnknownNamedArgumentIsAnError) {
  test::TempDir dir;
  const Script s(dir, "typo.lua", "return cube{sizee = 3}\n");
  const Outcome r = s.run();
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(
      r.err,
      s.where(1) + " bad argument #1 to 'cube' (unknown argument 'sizee'; expected size, center)"))
      << r.err;
}

TEST(Runner, SandboxHasNoFileOrProcessAccess) {
  test::TempDir dir;
  const Script s(dir, "sandbox.lua", R"(
for _, name in ipairs{"os", "io", "load", "loadfile", "dofile", "debug", "package"} do
  assert(_G[name] == nil, name .. " is reachable")
end
-- require is Versor's own: source modules from the allowed folders only
assert(type(require) == "function" and not pcall(require, "/etc/passwd"))
assert(string and table and math and utf8, "whitelisted libraries are present")
print("sandbox ok")
)");
  const Outcome r = s.run();
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "sandbox ok\n");
}

TEST(Runner, BinaryChunksAreRefused) {
  test::TempDir dir;
  lua_State* L = luaL_newstate();
  ASSERT_EQ(luaL_loadstring(L, "return 1"), LUA_OK);
  std::string bytes;
  lua_dump(
      L,
      [](lua_State*, const void* p, size_t n, void* ud) {
        static_cast<std::string*>(ud)->append(static_cast<const char*>(p), n);
        return 0;
      },
      &bytes, 1);
  lua_close(L);
  test::write_file(dir / "chunk.lua", bytes);
  const Outcome r = versor_cmd({(dir / "chunk.lua").string()});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.err, "attempt to load a binary chunk")) << r.err;
}

TEST(Runner, UnbalancedPushIsReportedWithItsLine) {
  test::TempDir dir;
  const Script s(dir, "push.lua", "push()\n  push()\n  pop()\nreturn cube(1)\n");
  const Outcome r = s.run();
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(r.err.ends_with(s.where(1) + " push() without a matching pop()\n")) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
  const Script p(dir, "pop.lua", "pop()\n");
  EXPECT_TRUE(contains(p.run().err, p.where(1) + " pop() without a matching push()"));
}

TEST(Runner, FailedRunKeepsTheEarlierOutput) {
  test::TempDir dir;
  const fs::path out = dir / "part.stl";
  const Script good(dir, "good.lua", "return cube(2)\n");
  ASSERT_EQ(good.run({"-o", out.string()}).status, 0);
  const std::string before = test::read_file(out);
  const Script bad(dir, "bad.lua", "local c = cube(2)\nerror('boom')\nreturn c\n");
  EXPECT_EQ(bad.run({"-o", out.string()}).status, 1);
  const Script none(dir, "none.lua", "local c = cube(2)\n");
  const Outcome r = none.run({"-o", out.string()});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.err, "the script returned nothing, so there is nothing to write"))
      << r.err;
  const Script flat(dir, "flat.lua", "return circle(2)\n");
  const Outcome f = flat.run({"-o", out.string()});
  EXPECT_EQ(f.status, 1);
  EXPECT_TRUE(contains(f.err, "is 2D; extrude it to get a solid")) << f.err;
  EXPECT_EQ(test::read_file(out), before);
}

TEST(Runner, CommandLineMistakesExitTwo) {
  test::TempDir dir;
  const Script s(dir, "ok.lua", "return cube(1)\n");
  EXPECT_EQ(versor_cmd({}).status, 2);
  EXPECT_EQ(versor_cmd({(dir / "missing.lua").string()}).status, 2);
  EXPECT_EQ(s.run({"--frobnicate"}).status, 2);
  const Outcome r = s.run({"-o", (dir / "x.step").string()});
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(r.err, "unsupported format '.step'")) << r.err;
  EXPECT_EQ(s.run({"-o", (dir / "x.off").string(), "--ascii"}).status, 2);
  EXPECT_EQ(s.run({"--allow-import", (dir / "nope").string()}).status, 2);
  const Outcome v = versor_cmd({"--version"});
  EXPECT_EQ(v.status, 0);
  EXPECT_TRUE(contains(v.out, "versor ")) << v.out;
}

TEST(Runner, WriteFailureIsAModelErrorNamingTheFile) {
  test::TempDir dir;
  const Script s(dir, "ok.lua", "return cube(1)\n");
  const Outcome r = s.run({"-o", (dir / "no" / "such" / "x.stl").string()});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.err, "cannot write " + (dir / "no" / "such" / "x.stl").string())) << r.err;
}

TEST(Runner, AsciiStl) {
  test::TempDir dir;
  const Script s(dir, "ok.lua", "return cube{1, 2, 3}\n");
  ASSERT_EQ(s.run({"-o", (dir / "a.stl").string(), "--ascii"}).status, 0);
  EXPECT_EQ(test::read_file(dir / "a.stl").rfind("solid versor\n", 0), 0u);
}

TEST(Runner, OutputFormatFollowsTheExtension) {
  test::TempDir dir;
  const Script s(dir, "ok.lua", "return cube{1, 2, 3}:translate(0.1, 1/3, 0)\n");
  ASSERT_EQ(s.run({"-o", (dir / "a.off").string()}).status, 0);
  ASSERT_EQ(s.run({"-o", (dir / "a.obj").string()}).status, 0);
  ASSERT_EQ(s.run({"-o", (dir / "a.stl").string()}).status, 0);
  EXPECT_EQ(test::read_file(dir / "a.off").rfind("OFF", 0), 0u);
  std::ifstream off(dir / "a.off"), obj(dir / "a.obj"), stl(dir / "a.stl", std::ios::binary);
  const Mesh a = read_off(off, "a.off"), b = read_obj(obj, "a.obj"), c = read_stl(stl, "a.stl");
  EXPECT_EQ(a.vertices, b.vertices);  // both exact (%.17g)
  EXPECT_DOUBLE_EQ(volume(a), 6);
  EXPECT_NEAR(volume(c), 6, 1e-5);  // float corners
  EXPECT_EQ(a.vertices[1], (Vec3{1.1, 1.0 / 3, 0}));
}

TEST(Runner, ImportIsConfinedToTheScriptsFolder) {
  test::TempDir dir;
  fs::create_directories(dir / "project" / "parts");
  fs::create_directories(dir / "elsewhere");
  ASSERT_EQ(Script(dir, "make.lua", "return cube(2)\n")
                .run({"-o", (dir / "project" / "parts" / "box.stl").string()})
                .status,
            0);
  fs::copy_file(dir / "project" / "parts" / "box.stl", dir / "elsewhere" / "box.stl");
  fs::create_symlink(dir / "elsewhere" / "box.stl", dir / "project" / "link.stl");

  const Script ok(dir, "project/ok.lua",
                  "local b = import('parts/box.stl')\nassert(b:volume() == 8)\nreturn b\n");
  const Outcome r = ok.run();
  EXPECT_EQ(r.status, 0) << r.err;

  const std::string outside = (dir / "elsewhere" / "box.stl").string();
  const Script up(dir, "project/up.lua", "return import('../elsewhere/box.stl')\n");
  const Outcome u = up.run();
  EXPECT_EQ(u.status, 1);
  EXPECT_TRUE(contains(
      u.err,
      up.where(1) + " import: '../elsewhere/box.stl' is outside the folders a script may read"))
      << u.err;
  const Script abs(dir, "project/abs.lua", "return import('" + outside + "')\n");
  EXPECT_TRUE(contains(abs.run().err, "is an absolute path")) << abs.run().err;
  const Script link(dir, "project/link.lua", "return import('link.stl')\n");
  EXPECT_TRUE(contains(link.run().err, "is outside the folders")) << link.run().err;
  const Script passwd(dir, "project/passwd.lua", "return import('../../../../../../etc/passwd')\n");
  EXPECT_EQ(passwd.run().status, 1);
  // The command line can open another folder.
  EXPECT_EQ(abs.run({"--allow-import", (dir / "elsewhere").string()}).status, 0);
  EXPECT_EQ(up.run({"--allow-import", (dir / "elsewhere").string()}).status, 0);
  const Script missing(dir, "project/missing.lua", "return import('nothing.stl')\n");
  EXPECT_TRUE(contains(missing.run().err, missing.where(1) + " import: cannot open 'nothing.stl'"))
      << missing.run().err;
}

TEST(Runner, ImportRefusesOpenMeshesNamingTheFile) {
  test::TempDir dir;
  test::write_file(dir / "open.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n");
  const Script s(dir, "s.lua", "local a = 1\nreturn import('open.off')\n");
  const Outcome r = s.run();
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.err, s.where(2) + " open.off is not a closed solid: 4 boundary edges"))
      << r.err;
}

// The hostile corpus through the whole program: a script imports each broken
// file; the run fails with exit 1 and a first line naming the script line,
// the file and the place in it.
TEST(Runner, BrokenMeshFilesFailCleanlyThroughImport) {
  test::TempDir dir;
  int checked = 0;
  for (const char* folder : {"broken", "parses_but_open"}) {
    const fs::path data = fs::path(VERSOR_TEST_DATA) / folder;
    for (const auto& entry : fs::directory_iterator(data)) {
      const std::string name = entry.path().filename().string();
      const Script s(dir, "imp.lua",
                     "local x = 1\nreturn import('" + entry.path().string() + "')\n");
      const Outcome r = s.run({"--allow-import", data.string()});
      EXPECT_EQ(r.status, 1) << name;
      const std::string first = r.err.substr(0, r.err.find('\n'));
      EXPECT_TRUE(contains(first, s.where(2))) << name << ": " << first;
      if (std::string(folder) == "broken") {
        EXPECT_TRUE(contains(first, name + ": line ") || contains(first, name + ": byte "))
            << name << ": " << first;
      } else {
        EXPECT_TRUE(contains(first, "is not a closed solid")) << name << ": " << first;
      }
      ++checked;
    }
  }
  EXPECT_GE(checked, 33);
}

// Each binding, with asserted results. The script fails (exit 1) on the
// first wrong value, naming its line.
TEST(Runner, BindingsOfShapesRecordsQuaternionsAndMatrices) {
  test::TempDir dir;
  const Script s(dir, "api.lua", R"LUA(
local function near(a, b, tol) return math.abs(a - b) <= (tol or 1e-12) end
local function vnear(a, b, tol)
  return near(a[1], b[1], tol) and near(a[2], b[2], tol) and near(a[3], b[3], tol)
end
local r3 = 1 / math.sqrt(3)

-- constructors
assert(cube(2):volume() == 8)
assert(cube{1, 2, 3}:volume() == 6)
assert(cube{size = {1, 2, 3}, center = true}:bounds().min[3] == -1.5)
assert(cube({2, 2, 2}, true):bounds().max[1] == 1)
local disc = circle{r = 10, fn = 64}:linear_extrude{height = 2}
assert(near(disc:volume(), 0.5 * 64 * 100 * math.sin(2 * math.pi / 64) * 2, 1e-9))
assert(disc:triangles() == 2 * 62 + 2 * 64 and disc:is_manifold() and disc:genus() == 0)
assert(near(circle{d = 4, fn = 4}:area(), 8))
assert(circle(10):linear_extrude(1):triangles() == 2 * 28 + 2 * 30)  -- fa/fs default: 30 segments

-- the object style: records, merged rotations
local c = disc:rotate(90, {0, 0, 1}):rotate(90, {1, 0, 0})
local t = c.transform
assert(near(t.angle, 120), t.angle)
assert(vnear(t.axis, {r3, -r3, r3}))
assert(vnear(t.translate, {0, 0, 0}) and vnear(t.scale, {1, 1, 1}) and vnear(t.center, {0, 0, 0}))
assert(near(t.quaternion[1], 0.5) and near(t.quaternion[2], 0.5))
assert(vnear(t:matrix():apply{1, 0, 0}, {0, 0, 1}))
assert(disc.transform.angle == 0, "the old shape is unchanged")
assert(not pcall(function() t.angle = 3 end), "records are read-only")
assert(not pcall(function() c.transform = 3 end), "shapes are immutable")

local moved = cube(2):translate(1, 2, 3):translate{1, 1, 1}
assert(vnear(moved.transform.translate, {2, 3, 4}))
assert(vnear(moved:bounds().min, {2, 3, 4}))
local spun = cube(2):with_center(1, 1, 1):rotate(90, {0, 0, 1})
assert(vnear(spun:bounds().min, {0, 0, 0}) and vnear(spun:bounds().max, {2, 2, 2}))
assert(vnear(spun.transform.center, {1, 1, 1}))
local about = cube(1):rotate_about(180, {0, 0, 1}, {1, 0, 0})
assert(vnear(about:bounds().min, {1, -1, 0}) and vnear(about:bounds().max, {2, 0, 1}))
local big = cube(1):scale(2, 3, 4)
assert(big:volume() == 24 and vnear(big.transform.scale, {2, 3, 4}))
assert(cube(1):scale(3):volume() == 27)
assert(tostring(cube(10)) == "cube 10×10×10 @ t=(0, 0, 0) rot 0° about (0, 0, 1)", tostring(cube(10)))

-- quaternions
local qz, qx = quat.axis_angle(90, {0, 0, 1}), quat.axis_angle(90, {1, 0, 0})
local angle, axis = (qx * qz):axis_angle()
assert(near(angle, 120) and vnear(axis, {r3, -r3, r3}))
assert(vnear((qx * qz):rotate{1, 0, 0}, {0, 0, 1}))
assert(near(select(1, quat.slerp(quat.identity(), qz, 0.5):axis_angle()), 45))
assert(tostring(quat.identity()) == "quat(1, 0, 0, 0)")
assert(near(c.transform.angle, cube(1):rotate(qz):rotate(qx).transform.angle))

-- explicit matrices and the matrix stack give the object style's records
local m = matrix.translate(1, 2, 3) * matrix.rotate(90, {1, 0, 0}) * matrix.rotate(90, {0, 0, 1})
assert(vnear(m:apply{1, 0, 0}, {1, 2, 4}))
assert(m[1][4] == 1 and m[4][4] == 1)
local by_object = cube(1):rotate_about(90, {0, 0, 1}, {0, 0, 0}):rotate_about(90, {1, 0, 0}, {0, 0, 0}):translate(1, 2, 3)
push()
  translate(1, 2, 3)
  rotate(90, {1, 0, 0})
  rotate(90, {0, 0, 1})
  local by_stack = place(cube(1))
pop()
assert(place(cube(1)).transform == cube(1).transform, "pop restored the identity")
assert(by_stack.transform == by_object.transform)
assert(rotate(90, {1, 0, 0}, rotate(90, {0, 0, 1}, cube(1))).transform ==
       cube(1):rotate_about(90, {0, 0, 1}, {0, 0, 0}):rotate_about(90, {1, 0, 0}, {0, 0, 0}).transform)
assert(vnear(translate({5, 0, 0}, cube(1)):bounds().min, {5, 0, 0}))
assert(scale({2, 1, 1}, cube(1)):volume() == 2)
local sheared = scale({2, 1, 1}, cube(1):rotate(45, {0, 0, 1}))
assert(near(sheared:volume(), 2) and sheared.transform.angle == 0)
assert(tostring(sheared):find("^matrix of %(cube 1×1×1"), tostring(sheared))

-- __close frees the kernel value at once; a later use is an error, not a crash
local kept
do
  local c <close> = cube(1)
  kept = c
end
local ok, err = pcall(function() return kept:volume() end)
assert(not ok and err:find("value was closed"), err)
print("bindings ok")
)LUA");
  const Outcome r = s.run();
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "bindings ok\n");
}

TEST(Runner, BindingsOfPrimitivesExtrusionsAndDefaults) {
  test::TempDir dir;
  const Script s(dir, "shapes.lua", R"LUA(
local function near(a, b, tol) return math.abs(a - b) <= (tol or 1e-9) * math.max(1, math.abs(b)) end
local function ngon(r, n) return 0.5 * n * r * r * math.sin(2 * math.pi / n) end
assert(near(sphere(5):volume(), sphere{r = 5}:volume()) and sphere{d = 10}:triangles() == sphere(5):triangles())
assert(near(cylinder{h = 10, r = 2, fn = 12}:volume(), ngon(2, 12) * 10))
assert(near(cylinder{h = 10, d = 4, fn = 12}:volume(), ngon(2, 12) * 10))
assert(near(cylinder(10, 2, 2):volume(), cylinder{h = 10, r = 2}:volume()))
assert(near(cylinder{h = 3, d1 = 4, d2 = 0, fn = 12}:volume(), ngon(2, 12)))
assert(cylinder{h = 10, r = 2, center = true}:bounds().min[3] == -5)
assert(torus{R = 10, r = 2, fn = 16}:genus() == 1)
assert(square(3):area() == 9 and square{3, 4}:area() == 12 and square{size = {3, 4}, center = true}:bounds().min[1] == -1.5)
assert(near(polygon{{0, 0}, {4, 0}, {0, 3}}:area(), 6))
assert(near(polygon{points = {{0, 0}, {0, 3}, {4, 0}}}:area(), 6), "clockwise input is normalised")
assert(near(circle{r = 3, fn = 6, fit = "outer"}:area(), 6 * 9 * math.tan(math.pi / 6)))
assert(circle{r = 10, tol = 0.01}:linear_extrude(1):triangles() > circle{r = 10, tol = 0.1}:linear_extrude(1):triangles())
local p = polyhedron{points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, faces = {{1, 3, 2}, {1, 2, 4}, {2, 3, 4}, {1, 4, 3}}}
assert(near(p:volume(), 1 / 6))
local twisted = square{10, 10, center = nil}:translate(-5, -5):linear_extrude{height = 10, twist = 90, slices = 8, scale = {0.5, 0.8}}
assert(twisted:is_manifold())
assert(near(circle{r = 1, fn = 16}:translate(3, 0):rotate_extrude{angle = 360, fn = 32}:volume(),
            32 * math.sin(2 * math.pi / 32) * 3 * ngon(1, 16)))
defaults{fn = 8}
assert(sphere(3):triangles() == 2 * 8 * 3 + 2 * 6, sphere(3):triangles())
assert(tostring(circle(2)) == "circle r=2 fn=8 @ t=(0, 0, 0) rot 0° about (0, 0, 1)", tostring(circle(2)))

local function fails(f, pattern)
  local ok, err = pcall(f)
  assert(not ok, "no error")
  assert(err:find(pattern, 1, true), err)
end
fails(function() return cylinder{h = 1, r = 1, d = 2} end, "give r or d, not both")
fails(function() return circle{r = 1, fit = "snug"} end, 'fit must be "inner" or "outer", got "snug"')
fails(function() return polygon{points = {{0, 0}, {1, 0}, {0, 1}}, paths = {{1, 2, 4}}} end, "paths use point 4, but there are 3 points")
fails(function() return polyhedron{points = {{0, 0, 0}}, faces = {{1, 0, 1}}} end, "faces[1][2] must be an index from 1, got 0")
fails(function() return sphere{r = 1, fn = 1e9} end, "more than the limit")
fails(function() return square(2):linear_extrude{height = 1, twist = 10, slices = 0.5} end, "slices must be a whole number")
fails(function() return cube(1):rotate_extrude() end, "rotate_extrude needs a 2D shape")
fails(function() return square(2):translate(-1, 0):rotate_extrude() end, "needs the 2D shape in x >= 0")
fails(function() return defaults{fn = 2} end, "fn must be at least 3")

-- booleans and hulls
local a, b = cube(10), cube(10):translate(5, 5, 5)
assert((a + b):volume() == 1875 and (a - b):volume() == 875 and (a * b):volume() == 125)
assert(union{a, b}:volume() == 1875 and union(a, b):volume() == 1875)
assert(difference{a, b, cube(10):translate(-5, -5, -5)}:volume() == 750)
assert(intersection{a, b}:volume() == 125)
assert(tostring(a + b):find("^union of 2"), tostring(a + b))
assert(hull{cube(1), {5, 0, 0}}:volume() > 1)
fails(function() return union{cube(1), circle(1)} end, "cannot mix 2D and 3D shapes")
assert((square(2) + square(2):translate(1, 1)):area() == 7)
assert(math.abs(offset{square(10), delta = 1}:area() - 144) < 1e-9)
assert(math.abs(square(10):offset{delta = -2}:area() - 36) < 1e-9)
local rounded = offset{square(10), r = 1, fn = 64}:area()
assert(rounded > 143 and rounded < 144, rounded)
fails(function() return offset{square(1), r = 1, delta = 1} end, "give exactly one of r and delta")
fails(function() return union{} end, "no shapes given")
assert(math.abs(minkowski{cube(1), cube(2)}:volume() - 27) < 1e-12)
fails(function() return union{cube(1), 3} end, "shape expected, got number")
print("shapes ok")
)LUA");
  const Outcome r = s.run();
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "shapes ok\n");
}

}  // namespace
}  // namespace versor
