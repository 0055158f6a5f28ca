// Hostile and heavy scripts (issue 16): chains as deep as a script can make
// them, Lua code that runs after the script body (metamethods met while the
// returned values are collected, finalizers), print floods, subdivision at
// high valence.
#include <versor/error.h>
#include <versor/eval.h>
#include <versor/geometry.h>
#include <versor/io.h>
#include <versor/meshops.h>
#include <versor/shape.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include "cli.h"
#include "support.h"

namespace versor {
namespace {

namespace fs = std::filesystem;

using test::Outcome;

using test::contains;
using test::run_source;
using test::spheres;

// ---- no recursion proportional to the script's size ----------------------

TEST(DeepChains, AMillionDeepChainIsBuiltEvaluatedAndDestroyedWithoutRecursion) {
  // `s = s + c` a million times: every link a boolean node holding the
  // previous one. Destroying it used to recurse once a link (SIGSEGV).
  const Shape c = Shape::cube({1, 2, 3});
  std::optional<Shape> s = c;
  for (int i = 0; i < 1'000'000; ++i) s = Shape::boolean(BoolOp::Union, {*s, c});
  // Flattening and planning are explicit loops too: the union of one cube
  // with itself a million times is the cube.
  EXPECT_DOUBLE_EQ(volume_of(*s, {}), 6.0);
  s.reset();
  // A chain through matrix nodes (mirrors the record cannot hold) as well.
  std::optional<Shape> m = c;
  for (int i = 0; i < 200'000; ++i) m = m->mirrored({1, 0, 0});
  EXPECT_EQ(m->dim(), Dim::Three);
  EXPECT_EQ(m->kind().rfind("matrix of (199999 more matrices of (cube 1×2×3", 0), 0u)
      << m->kind().substr(0, 80);
  m.reset();
  SUCCEED();
}

TEST(DeepChains, AScriptsLongChainIsReturnedAndItsStateClosed) {
  test::TempDir dir;
  const Outcome r = run_source(dir, "chain.lua",
                               "local c = cube(1)\nlocal s = c\n"
                               "for i = 1, 200000 do s = s + c end\n"
                               "print(s:volume())\nreturn s\n");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "1.0\n")) << r.out;
  EXPECT_TRUE(contains(r.out, "12 triangles, volume 1,")) << r.out;
}

// ---- Lua after the script body -------------------------------------------

struct AfterBody {
  const char* name;
  const char* source;
  const char* message;
};

TEST(AfterTheBody, MetamethodsMetWhileCollectingRunUnderTheLimitsAndFailCleanly) {
  test::TempDir dir;
  const AfterBody cases[] = {
      {"len_loop.lua", "return setmetatable({}, {__len = function() while true do end end})",
       "instruction limit of 1000000 reached (raise it with --max-instructions)"},
      {"index_loop.lua",
       "return setmetatable({}, {__len = function() return 3 end,\n"
       "  __index = function() while true do end end})",
       "instruction limit of 1000000 reached"},
      {"len_error.lua", "return setmetatable({}, {__len = function() error('no length') end})",
       "len_error.lua:1: no length"},
      {"len_type.lua", "return setmetatable({}, {__len = function() return 'x' end})",
       "object length is not an integer"},
      {"key_tostring.lua",
       "local k = setmetatable({}, {__tostring = function() error('bad key') end})\n"
       "return {[k] = 1}",
       "key_tostring.lua:1: bad key"},
      {"not_a_shape.lua", "return {a = cube(1), b = 5}",
       "not_a_shape.lua: the returned table holds a number at [b], not a shape"},
      {"gc.lua", "setmetatable({}, {__gc = function() while true do end end})\nreturn cube(1)",
       "gc.lua:1: setmetatable: a metatable with __gc is not allowed"},
  };
  for (const AfterBody& c : cases) {
    const Outcome r = run_source(dir, c.name, c.source, {"--max-instructions", "1000000"});
    EXPECT_EQ(r.status, 1) << c.name << ": " << r.err;
    EXPECT_TRUE(contains(r.err, c.message)) << c.name << ": " << r.err;
  }
  // A huge length over a table __index runs no Lua instruction: the time
  // limit still stops the collecting loop.
  const Outcome huge =
      run_source(dir, "huge.lua",
                 "return setmetatable({}, {__len = function() return math.maxinteger end,\n"
                 "  __index = {}})",
                 {"--max-seconds", "0.2"});
  EXPECT_EQ(huge.status, 1);
  EXPECT_TRUE(contains(huge.err, "time limit of 0.2 s reached (raise it with --max-seconds)"))
      << huge.err;
}

TEST(AfterTheBody, ReturnedTablesStillNameAndOrderTheirShapes) {
  test::TempDir dir;
  const Outcome r =
      run_source(dir, "parts.lua", "return {b = cube(2), a = cube(1), cube(3), cube(4)}, cube(5)",
                 {"-o", (dir / "out.stl").string()});
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f :
       {"out-a.stl", "out-b.stl", "out-part3.stl", "out-part4.stl", "out-part5.stl"})
    EXPECT_TRUE(fs::exists(dir / f)) << f << "\n" << r.out;
  EXPECT_LT(r.out.find("out-a.stl"), r.out.find("out-b.stl")) << r.out;
  EXPECT_LT(r.out.find("out-b.stl"), r.out.find("out-part3.stl")) << r.out;
  const Mesh b = read_mesh_file(dir / "out-b.stl");
  EXPECT_NEAR(volume(b), 8.0, 1e-9);
}

TEST(AfterTheBody, ATestRunSurvivesAHostileScript) {
  test::TempDir dir;
  test::write_file(dir / "good.lua", "return cube(2)\n");
  test::write_file(dir / "hostile.lua",
                   "return setmetatable({}, {__len = function() error('no length') end})\n");
  test::write_file(dir / "spin.lua",
                   "return setmetatable({}, {__len = function() while true do end end})\n");
  const Outcome r =
      test::versor_cmd({"test", "-j", "2", "--max-instructions", "1000000", "--update", "--root",
                        dir.path().string(), dir.path().string()});
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "no length")) << r.out;
  EXPECT_TRUE(contains(r.out, "instruction limit of 1000000 reached")) << r.out;
  EXPECT_TRUE(contains(r.out, "1 passed, 0 failed, 2 errors")) << r.out;
}

TEST(Print, OutputIsCappedWithAClearMessage) {
  test::TempDir dir;
  const Outcome r = run_source(dir, "flood.lua",
                               "for i = 1, 1e7 do print(string.rep('x', 99)) end\nreturn cube(1)",
                               {"--max-print", "0.01"});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.err,
                       "flood.lua:1: print output limit of 0.01 MiB reached (raise it with "
                       "--max-print)"))
      << r.err;
  EXPECT_LE(r.out.size(), std::size_t(0.01 * (1 << 20)));
  EXPECT_GT(r.out.size(), std::size_t(0.009 * (1 << 20)));
  // Under the default limit a few lines print as before.
  const Outcome few = run_source(dir, "few.lua", "print('a', 1, true)\nprint()\nreturn cube(1)");
  EXPECT_EQ(few.status, 0) << few.err;
  EXPECT_EQ(few.out.substr(0, 10), "a\t1\ttrue\n\n");
}

// ---- bounded memory --------------------------------------------------------

TEST(Memory, ShapesCountAgainstTheGeometryLimitAsTheyAreMade) {
  test::TempDir dir;
  // The 200,000-sphere union, small: the spheres share one mesh of about
  // 100 KB, the boolean holds 200,000 operands.
  const Outcome r =
      run_source(dir, "spheres.lua", spheres(200000, "return union(t)\n"), {"--max-geometry", "2"});
  EXPECT_EQ(r.status, 1);
  // (The spheres share one mesh: the union of 200,000 is what cannot be held.)
  EXPECT_TRUE(
      contains(r.err, "spheres.lua:5: geometry memory limit of 2 MiB reached: this boolean"))
      << r.err;
  EXPECT_TRUE(contains(r.err, "(raise it with --max-geometry)")) << r.err;
  // Shapes the script dropped count no more (the limit collects Lua's
  // garbage before it refuses): spheres made and let go one by one stay
  // under it.
  const Outcome churn = run_source(dir, "churn.lua",
                                   "local v = 0\nfor i = 1, 100 do\n"
                                   "  v = sphere{r = 1 + i / 1000, fn = 64}:volume()\nend\n"
                                   "return cube(v)\n",
                                   {"--max-geometry", "2"});
  EXPECT_EQ(churn.status, 0) << churn.err;
  // A long chain of booleans holds memory too.
  const Outcome chain = run_source(dir, "chain.lua",
                                   "local c = cube(1)\nlocal s = c\n"
                                   "for i = 1, 1e7 do s = s + c end\nreturn s\n",
                                   {"--max-geometry", "8"});
  EXPECT_EQ(chain.status, 1);
  EXPECT_TRUE(
      contains(chain.err, "chain.lua:3: geometry memory limit of 8 MiB reached: this boolean"))
      << chain.err;
}

TEST(Memory, AUnionTooBigToPlaceFailsBeforeItStarts) {
  // The 200,000 spheres: they share one mesh now, and the union is
  // refused before it places the copies (18,000 MiB of them).
  test::TempDir dir;
  const Outcome r = run_source(dir, "spheres.lua", spheres(200000, "return union(t)\n"));
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.err,
                       "spheres.lua:5: geometry memory limit of 3072 MiB reached: placing "
                       "the 200000 solids of the union of 200000 needs"))
      << r.err;
  EXPECT_TRUE(contains(r.err, "(raise it with --max-geometry)")) << r.err;
  // Under a raised limit the same kind of union runs.
  const std::string forty = spheres(40, "print(union(t):volume())\nreturn cube(1)\n");
  const Outcome few = run_source(dir, "few.lua", forty, {"--max-geometry", "5"});
  EXPECT_EQ(few.status, 0) << few.err;
  const Outcome small = run_source(dir, "small.lua", forty, {"--max-geometry", "2"});
  EXPECT_EQ(small.status, 1);
  EXPECT_TRUE(contains(small.err,
                       "small.lua:5: geometry memory limit of 2 MiB reached: placing "
                       "the 40 solids of the union of 40 needs"))
      << small.err;
}

TEST(Memory, NestedComponentsOfA3mfAreCountedAgainstALimit) {
  // data/3mf/make_3mf_corpus.py: 1,295 bytes, 31 objects each placing the
  // next twice: 2^31 tetrahedra.
  const fs::path laughs = fs::path(VERSOR_TEST_DATA) / "3mf" / "laughs.3mf";
  try {
    read_mesh_file(laughs);
    ADD_FAILURE() << "read";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Limit);
    EXPECT_TRUE(contains(e.what(),
                         "laughs.3mf: its components place more than the limit of "
                         "1000000 objects"))
        << e.what();
  }
  ReadLimits small;
  small.max_objects = 100;
  try {
    read_3mf(laughs, small);
    ADD_FAILURE() << "read";
  } catch (const Error& e) {
    EXPECT_TRUE(contains(e.what(), "more than the limit of 100 objects")) << e.what();
  }
}

// ---- Loop subdivision at high valence ------------------------------------

TEST(Subdivision, LoopIsRightAtValenceOverFifty) {
  // An fn = 64 sphere's caps have a vertex of valence over 64: OpenMesh's
  // table stops at 50.
  const Mesh m = sphere_mesh(1, 64);
  std::vector<std::set<std::uint32_t>> ring(m.vertices.size());
  for (const Triangle& t : m.triangles)
    for (int k = 0; k < 3; ++k) ring[t[k]].insert(t[(k + 1) % 3]);
  const auto top = static_cast<std::uint32_t>(
      std::max_element(ring.begin(), ring.end(),
                       [](const auto& a, const auto& b) { return a.size() < b.size(); }) -
      ring.begin());
  const double n = static_cast<double>(ring[top].size());
  ASSERT_GT(n, 50);
  // Loop's rule for an old vertex: (1 - α) p + α/n Σ q, with
  // α = (40 - (3 + 2 cos(2π/n))²) / 64.
  const double t = 3 + 2 * std::cos(2 * std::numbers::pi / n);
  const double alpha = (40 - t * t) / 64;
  Vec3 sum{};
  for (std::uint32_t q : ring[top]) sum = sum + m.vertices[q];
  const Vec3 expected = m.vertices[top] * (1 - alpha) + sum * (alpha / n);

  const Mesh s = subdivide(m, {.method = Subdivision::Loop, .iterations = 1});
  EXPECT_EQ(s.triangles.size(), 4 * m.triangles.size());
  // The old vertex's new place is a vertex of the result.
  double nearest = 1e300;
  for (const Vec3& v : s.vertices) nearest = std::min(nearest, norm(v - expected));
  EXPECT_LT(nearest, 1e-12);
  // A smoothed sphere stays inside the unit ball and keeps most of it.
  const double v = volume(s);
  EXPECT_GT(v, 0.9 * volume(m));
  EXPECT_LT(v, 4.0 / 3 * std::numbers::pi);
  // √3 reads the same kind of table.
  const Mesh r = subdivide(m, {.method = Subdivision::Sqrt3, .iterations = 1});
  EXPECT_GT(volume(r), 0.9 * volume(m));
  EXPECT_LT(volume(r), 4.0 / 3 * std::numbers::pi);
}

}  // namespace
}  // namespace versor
