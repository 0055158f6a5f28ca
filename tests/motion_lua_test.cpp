// The Lua side of issue 14: records in motion, keyframes, sweeps, helices and
// animation frames (versor --frames), driven through the command.
#include <versor/eval.h>
#include <versor/io.h>

#include <cmath>

#include "cli.h"
#include "support.h"

namespace versor {
namespace {

namespace fs = std::filesystem;
using test::versor_cmd;

test::Outcome run_script(const test::TempDir& dir, const std::string& source,
                         std::vector<std::string> args = {}) {
  test::write_file(dir / "s.lua", source);
  args.insert(args.begin(), (dir / "s.lua").string());
  return versor_cmd(args);
}

TEST(MotionLua, LerpKeyframesAndPlace) {
  test::TempDir dir;
  const auto r = run_script(dir, R"(
local a, b = cube(1), cube(1):rotate(180, {0, 0, 1}):translate(10, 0, 0):scale(4)
local m = transform.lerp(a, b, 0.5)
assert(math.abs(m.angle - 90) < 1e-12 and m.axis[3] == 1, tostring(m))
assert(math.abs(m.scale[1] - 2) < 1e-15 and m.translate[1] == 5)
assert(transform.lerp(a, b, 0) == a.transform and transform.lerp(a, b, 1) == b.transform)
assert(a.transform:interpolate(b, 0.5) == m)
local k = keyframes{{t = 0, a}, {t = 2, b}, smooth = true}
local km = k:at(1)  -- two keys: the smooth curve is the plain interpolation
assert(math.abs(km.angle - 90) < 1e-12 and math.abs(km.translate[1] - 5) < 1e-12 and
       math.abs(km.scale[3] - 2) < 1e-12, tostring(km))
assert(k:at(-1) == a.transform and k:at(5) == b.transform)
local placed = cube(2):place(m)
assert(placed.transform == m)
assert(math.abs(placed:volume() - 64) < 1e-9)
local r = transform.new{translate = {1, 2, 3}, rotate = {90, {0, 0, 1}}, scale = 2}
assert(math.abs(r.angle - 90) < 1e-12 and r.scale[2] == 2 and r.translate[3] == 3)
local ok, err = pcall(keyframes, {{t = 1, a}, {t = 0, b}})
assert(not ok and err:find("key 2 %(t = 0%) must come after key 1"), err)
ok, err = pcall(keyframes, {{t = 0, 5}})
assert(not ok and err:find("key 1 needs a shape or a transform record"), err)
print(tostring(k))
)");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("keyframes (2 keys, smooth)"), std::string::npos) << r.out;
}

TEST(MotionLua, SweepHelixAndHull2d) {
  test::TempDir dir;
  const auto r = run_script(dir, R"(
local p = helix{r = 5, pitch = 2, turns = 2, fn = 24}
assert(#p == 49 and p[49][3] == 4)
local tube = sweep{profile = circle{r = 0.5, fn = 12}, path = p}
assert(tube:is_manifold() and tube:genus() == 0)
local h = hull{circle(5), circle(3):translate(20, 0)}
assert(h:area() > 0 and h:bounds().max[3] == 0)
local ok, err = pcall(sweep, {profile = cube(1), path = p})
assert(not ok and err:find("sweep needs a 2D profile"), err)
)");
  EXPECT_EQ(r.status, 0) << r.err;
}

TEST(MotionLua, BadSweepInputNamesTheLine) {
  test::TempDir dir;
  auto error_of = [&](const std::string& body) { return run_script(dir, body).err; };
  EXPECT_NE(error_of("\nreturn sweep{profile = circle(1), path = {{0, 0, 0}}}")
                .find("s.lua:2: sweep: a path needs at least 2 points, got 1"),
            std::string::npos);
  EXPECT_NE(error_of("return sweep{profile = circle(1), path = {{0, 0, 0}, {0, 0, 0}}}")
                .find("s.lua:1: sweep: path points 1 and 2 coincide"),
            std::string::npos);
  EXPECT_NE(error_of("\n\nreturn helix{r = 1, pitch = 0, turns = 1}")
                .find("s.lua:3: helix: pitch must be positive, got 0"),
            std::string::npos);
  const std::string knot =
      "local p = {}\nfor i = 0, 31 do p[#p + 1] = {2 * math.cos(i * math.pi / 16), 2 * "
      "math.sin(i * math.pi / 16), 0} end\nreturn sweep{profile = circle(3), path = p, closed = "
      "true}";
  const auto r = run_script(dir, knot);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("s.lua:3: sweep: the tube intersects itself"), std::string::npos) << r.err;
}

double stl_volume(const fs::path& p) {
  return volume(read_mesh_file(p));
}

TEST(Frames, EachFrameMatchesASingleRunWithItsT) {
  test::TempDir dir;
  const std::string source = "local t = time()\nreturn cube(1 + t)\n";
  fs::create_directories(dir / "out");
  const auto r =
      run_script(dir, source, {"--frames", "4", "-o", (dir / "out" / "f_%02d.stl").string()});
  ASSERT_EQ(r.status, 0) << r.err;
  for (int i = 0; i < 4; ++i) {
    const fs::path frame = dir / "out" / ("f_0" + std::to_string(i) + ".stl");
    ASSERT_TRUE(fs::exists(frame)) << frame;
    const double t = i / 4.0;
    EXPECT_NEAR(stl_volume(frame), std::pow(1 + t, 3), 1e-6);
    const fs::path single = dir / ("single" + std::to_string(i) + ".stl");
    const auto s = run_script(dir, source, {"-D", "t=" + std::to_string(t), "-o", single.string()});
    ASSERT_EQ(s.status, 0) << s.err;
    EXPECT_EQ(stl_volume(single), stl_volume(frame));
  }
  EXPECT_FALSE(fs::exists(dir / "out" / "f_04.stl"));
}

TEST(Frames, AFailingFrameNamesItsTAndLineAndTheOthersAreWritten) {
  test::TempDir dir;
  const auto r = run_script(
      dir, "local t = param('t', 0)\nif t == 0.5 then error('no frame here') end\nreturn cube(1)\n",
      {"--frames", "4", "-o", (dir / "f%d.stl").string()});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("frame 2 (t = 0.5): "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("s.lua:2: no frame here"), std::string::npos) << r.err;
  for (int i : {0, 1, 3}) EXPECT_TRUE(fs::exists(dir / ("f" + std::to_string(i) + ".stl"))) << i;
  EXPECT_FALSE(fs::exists(dir / "f2.stl"));
}

TEST(Frames, BadPatternsAndCountsAreErrors) {
  test::TempDir dir;
  const std::string source = "return cube(1 + time())\n";
  auto r = run_script(dir, source, {"--frames", "3", "-o", (dir / "frame.stl").string()});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--frames needs -o with one frame number in it"), std::string::npos)
      << r.err;
  r = run_script(dir, source, {"--frames", "3", "-o", (dir / "f%d_%d.stl").string()});
  EXPECT_EQ(r.status, 1);
  r = run_script(dir, source, {"--frames", "0", "-o", (dir / "f%d.stl").string()});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--frames 0: the number of frames must be 1 to 100000"), std::string::npos)
      << r.err;
  r = run_script(dir, source, {"--frames", "2"});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(fs::is_empty(dir.path()) || !fs::exists(dir / "f0.stl"));
}

}  // namespace
}  // namespace versor
