// Limits that hold inside long kernel loops and single C calls (issue 16):
// the box-tree self-intersection test against CGAL's, the mesh operations'
// budget, Lua's string patterns by a matcher the time limit reaches
// (against Lua's own), identical primitives sharing one mesh, the watchdog.
// No test here times anything: bench/limits.sh measures how soon limits stop.
#include <lua.hpp>

#include <versor/error.h>
#include <versor/eval.h>
#include <versor/geometry.h>
#include <versor/io.h>
#include <versor/meshops.h>
#include <versor/shape.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "bindings.h"
#include "cli.h"
#include "geometry/validate.h"
#include "support.h"
#include "watchdog.h"

namespace versor {
namespace {

using test::Outcome;
using Pairs = std::vector<std::pair<std::uint32_t, std::uint32_t>>;

using test::contains;
using test::run_source;

Pairs sorted(Pairs p) {
  std::sort(p.begin(), p.end());
  return p;
}

// ---- self-intersections: the box tree against CGAL -------------------------

Mesh joined(const Mesh& a, const Mesh& b) {
  Mesh m = a;
  const auto base = static_cast<std::uint32_t>(m.vertices.size());
  m.vertices.insert(m.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (Triangle t : b.triangles) {
    for (std::uint32_t& v : t) v += base;
    m.triangles.push_back(t);
  }
  return m;
}

Mesh moved(Mesh m, Vec3 by) {
  for (Vec3& v : m.vertices) v = v + by;
  return m;
}

TEST(SelfIntersections, TheBoxTreeFindsTheSamePairsAsCgal) {
  std::vector<std::pair<std::string, Mesh>> cases;
  const Mesh s = sphere_mesh(1, 24);
  cases.emplace_back("a sphere", s);
  cases.emplace_back("two overlapping spheres", joined(s, moved(s, {0.7, 0.2, 0.1})));
  cases.emplace_back("two spheres apart", joined(s, moved(s, {3, 0, 0})));
  cases.emplace_back("a sphere through a torus",
                     joined(s, moved(torus_mesh(1.2, 0.4, 24, 12), {0.3, 0, 0.2})));
  // Folds and crossings of every kind (neighbours across an edge, at a
  // corner, far apart): a sphere whose vertices are shaken.
  for (int seed = 1; seed <= 3; ++seed) {
    test::Random random(static_cast<std::uint64_t>(seed));
    Mesh shaken = sphere_mesh(1, 16);
    for (Vec3& v : shaken.vertices) v = v + random.point(0.12);
    cases.emplace_back("a shaken sphere " + std::to_string(seed), shaken);
  }
  // A degenerate triangle: one corner of a cube's triangle put exactly
  // between the other two (integer coordinates, so exactly collinear).
  Mesh flat = cube_mesh({2, 2, 2}, false);
  const Triangle t = flat.triangles[3];
  flat.vertices[t[2]] = (flat.vertices[t[0]] + flat.vertices[t[1]]) / 2.0;
  cases.emplace_back("a cube with a collinear triangle", flat);
  // Two apexes over a ring of seven (radii a little apart), once around
  // (a valid double pyramid) and twice (steps of 720/7 degrees): every
  // triangle at an apex still turns the same way seen from above, but then
  // the fans cover their disk twice and cross each other.
  for (const int around : {1, 2}) {
    Mesh pyramid;
    pyramid.vertices = {{0, 0, 1}, {0, 0, -1}};
    for (int i = 0; i < 7; ++i) {
      const double a = 2 * std::numbers::pi * around * i / 7, r = 1 + 0.01 * i;
      pyramid.vertices.push_back({r * std::cos(a), r * std::sin(a), 0});
    }
    for (std::uint32_t i = 0; i < 7; ++i) {
      const std::uint32_t p = 2 + i, q = 2 + (i + 1) % 7;
      pyramid.triangles.push_back({0, p, q});
      pyramid.triangles.push_back({1, q, p});
    }
    cases.emplace_back(around == 1 ? "a double pyramid" : "a double pyramid wound twice", pyramid);
  }
  bool some = false;
  for (const auto& [name, m] : cases) {
    const Pairs ours = sorted(self_intersecting_pairs(m));
    const Pairs cgal = cgal_self_intersecting_pairs(m);
    EXPECT_EQ(ours, cgal) << name << ": " << ours.size() << " pairs, CGAL " << cgal.size();
    EXPECT_EQ(find_self_intersections(m).pairs, cgal.size()) << name;
    some = some || !cgal.empty();
  }
  EXPECT_TRUE(some);  // the cases do cross
  EXPECT_TRUE(self_intersecting_pairs(cases[0].second).empty());
  EXPECT_FALSE(self_intersecting_pairs(cases[1].second).empty());
  EXPECT_TRUE(self_intersecting_pairs(cases[cases.size() - 2].second).empty());
  EXPECT_FALSE(self_intersecting_pairs(cases.back().second).empty());
}

// A closed n x n slab, [0, n] x [0, n] x [0, 1], its top and bottom faces
// grids of triangles (each square cut along alternate diagonals), its sides
// strips: all of its triangles coplanar with many others.
Mesh slab(int n) {
  Mesh m;
  auto at = [&](int i, int j, int k) {
    return static_cast<std::uint32_t>((k * (n + 1) + j) * (n + 1) + i);
  };
  for (int k = 0; k <= 1; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) m.vertices.push_back({double(i), double(j), double(k)});
  auto quad = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d, bool flip) {
    if (flip) {
      m.triangles.push_back({a, b, d});
      m.triangles.push_back({b, c, d});
    } else {
      m.triangles.push_back({a, b, c});
      m.triangles.push_back({a, c, d});
    }
  };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const bool flip = (i + j) % 2 == 1;
      quad(at(i, j, 1), at(i + 1, j, 1), at(i + 1, j + 1, 1), at(i, j + 1, 1), flip);  // top, up
      quad(at(i, j, 0), at(i, j + 1, 0), at(i + 1, j + 1, 0), at(i + 1, j, 0), flip);  // bottom
    }
  // The sides: the boundary ring of the grid, walked counterclockwise.
  std::vector<std::pair<int, int>> ring;
  for (int i = 0; i < n; ++i) ring.emplace_back(i, 0);
  for (int j = 0; j < n; ++j) ring.emplace_back(n, j);
  for (int i = n; i > 0; --i) ring.emplace_back(i, n);
  for (int j = n; j > 0; --j) ring.emplace_back(0, j);
  for (std::size_t r = 0; r < ring.size(); ++r) {
    const auto [i0, j0] = ring[r];
    const auto [i1, j1] = ring[(r + 1) % ring.size()];
    quad(at(i0, j0, 0), at(i1, j1, 0), at(i1, j1, 1), at(i0, j0, 1), false);
  }
  return m;
}

TEST(SelfIntersections, FlatFacesGetCgalsAnswersToo) {
  // The quick side tests decide coplanar pairs in a shadow: flat faces whose
  // points are moved within their plane (so that triangles overlap, fold
  // over their neighbours across edges and corners, or stay clear) must get
  // the pairs CGAL finds, exactly coplanar (axis-aligned planes, all their
  // points on one double) or nearly (the same turned).
  std::vector<std::pair<std::string, Mesh>> cases;
  const int n = 8;
  const Mesh flat = slab(n);
  ASSERT_TRUE(check_manifold(flat).two_manifold());
  cases.emplace_back("a slab", flat);
  for (int seed = 1; seed <= 4; ++seed) {
    test::Random random(static_cast<std::uint64_t>(seed));
    Mesh moved_in_plane = flat;
    for (Vec3& v : moved_in_plane.vertices) {
      const bool inner = v.x > 0 && v.x < n && v.y > 0 && v.y < n;
      if (!inner) continue;
      // Up to 0.7 of a cell on the top, a little less below: overlaps and folds.
      const double r = v.z == 1 ? 0.7 : 0.45;
      v.x += random.uniform(-r, r);
      v.y += random.uniform(-r, r);
    }
    cases.emplace_back("a slab moved in its planes " + std::to_string(seed), moved_in_plane);
    Mesh turned = moved_in_plane;
    for (Vec3& v : turned.vertices) v = test::rodrigues_point({1, 2, 3}, 31.0 * seed, v);
    cases.emplace_back("the same turned " + std::to_string(seed), turned);
  }
  // A corner of the top pushed down into the bottom face, exactly: onto the
  // inside of a triangle, onto an edge, onto a corner (it touches; the
  // triangles around it cross the bottom's neighbours too).
  const auto top_middle = static_cast<std::size_t>((n + 1) * (n + 1) + (n / 2) * (n + 1) + n / 2);
  for (const Vec3 to : {Vec3{4.3, 4.2, 0}, Vec3{4.5, 4, 0}, Vec3{5, 5, 0}}) {
    Mesh pushed = flat;
    pushed.vertices[top_middle] = to;
    cases.emplace_back("a corner pushed to " + to_string(to), pushed);
  }
  bool some = false;
  for (const auto& [name, m] : cases) {
    const Pairs ours = sorted(self_intersecting_pairs(m));
    const Pairs cgal = cgal_self_intersecting_pairs(m);
    EXPECT_EQ(ours, cgal) << name << ": " << ours.size() << " pairs, CGAL " << cgal.size();
    some = some || !cgal.empty();
  }
  EXPECT_TRUE(self_intersecting_pairs(flat).empty());
  EXPECT_TRUE(some);  // the moved slabs do fold
}

TEST(SelfIntersections, OneLargeMeshStopsOnTheBudget) {
  // One connected mesh (one CGAL call before): the tree's loops stop too.
  const Mesh m = sphere_mesh(1, 256);
  Budget b = Budget::seconds_from_now(-1, "time is up");
  try {
    find_self_intersections(m, b);
    ADD_FAILURE() << "not stopped";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Limit);
    EXPECT_STREQ(e.what(), "time is up");
  }
  std::stop_source stop;
  b = Budget{};
  b.stop = stop.get_token();
  b.stop_message = "stopped here";
  stop.request_stop();
  try {
    find_self_intersections(m, b);
    ADD_FAILURE() << "not stopped";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "stopped here");
  }
}

TEST(MeshOperations, StopOnTheBudget) {
  const Mesh m = sphere_mesh(1, 16);
  const Budget late = Budget::seconds_from_now(-1, "late");
  auto stopped = [](const auto& run) {
    try {
      run();
    } catch (const Error& e) {
      return e.code() == ErrorCode::Limit && std::string(e.what()) == "late";
    }
    return false;
  };
  EXPECT_TRUE(stopped([&] { subdivide(m, {Subdivision::Loop, 2}, late); }));
  EXPECT_TRUE(stopped([&] { subdivide(m, {Subdivision::CatmullClark, 1}, late); }));
  EXPECT_TRUE(stopped([&] { decimate(m, {0, 0.5}, late); }));
  EXPECT_TRUE(stopped([&] { smooth(m, {}, late); }));
  // Under no limit they run as before.
  EXPECT_EQ(subdivide(m, {Subdivision::Loop, 2}).triangles.size(), 16 * m.triangles.size());
}

// ---- string patterns: our matcher against Lua's -------------------------

// Runs `code` (which returns a string) in a plain state with Lua's string
// library, or with ours over it; errors come back as "error: message".
std::string run_lua(const std::string& code, bool ours) {
  lua_State* L = luaL_newstate();
  luaL_openlibs(L);
  if (ours) lua::open_patterns(L);
  std::string out;
  if (luaL_loadstring(L, code.c_str()) != LUA_OK || lua_pcall(L, 0, 1, 0) != LUA_OK) {
    out = std::string("error: ") + lua_tostring(L, -1);
  } else {
    out = lua_tostring(L, -1) ? lua_tostring(L, -1) : "(not a string)";
  }
  lua_close(L);
  return out;
}

TEST(Patterns, OurMatcherAgreesWithLuas) {
  // Each call's results, joined with '|'.
  const std::string show =
      "local function show(...) local t = table.pack(...) for i = 1, t.n do t[i] = "
      "tostring(t[i]) end return table.concat(t, '|') end\n";
  const std::vector<std::string> calls = {
      "string.find('hello world', 'o w')",
      "string.find('hello world', 'l+')",
      "string.find('hello world', 'l+', 5)",
      "string.find('hello world', 'l+', -3)",
      "string.find('hello', '', 10)",
      "string.find('hello', '', 6)",
      "string.find('a.b', '.', 1, true)",
      "string.find(string.rep('ab', 3000), 'bab', 2000, true)",
      "string.find(string.rep('ab', 3000), 'abc', 1, true)",
      "string.find('abc', 'abcd', 1, true)",
      "string.find('abc', '', 4, true)",
      "string.find('abc', '^b')",
      "string.find('abc', 'c$')",
      "string.find('a$c', '$c')",
      "string.match('key = value', '(%w+)%s*=%s*(%w+)')",
      "string.match('  trim  ', '^%s*(.-)%s*$')",
      "string.match('2024-12-18', '(%d+)-(%d+)-(%d+)')",
      "string.match('hello', '()ll()')",
      "string.match('THE (quick) fox', '%((%a+)%)')",
      "string.match('f(a(b)c)d', '%b()')",
      "string.match('THE quick', '%f[%a]%a+', 4)",
      "string.match('abcabc', '(abc)%1')",
      "string.match('x = [[a]]', '[%[%]]+')",
      "string.match('a-b_c', '[a-c_%-]+')",
      "string.match(']x', '[]]')",
      "string.match('^x', '[%^x]+')",
      "string.match('abc', '[^a]+')",
      "string.match('12ab', '%x+')",
      "string.match('a\\0b', 'a%zb')",
      "string.match('aaa', 'a-')",
      "string.match('aaa', 'a-$')",
      "string.match('aaab', 'a*b')",
      "string.match('b', 'a?b')",
      "string.match(12345, '3(4)')",
      "string.match('PUNCT!?', '%p+')",
      "string.match('a b\\tc', '%S+%s+%S+')",
      "string.match('CamelCase', '%u%l+', 2)",
      "string.gsub('hello world', 'o', '0')",
      "string.gsub('hello world', 'o', '0', 1)",
      "string.gsub('hello', '', '-')",
      "string.gsub('abc', '%w', '%0%0')",
      "string.gsub('hello world', '(%w+)', '<%1>')",
      "string.gsub('hello world', '(%w+) (%w+)', '%2 %1')",
      "string.gsub('abc', '()', '%1')",
      "string.gsub('$name is $age', '%$(%w+)', {name = 'Ann', age = 7})",
      "string.gsub('$x $y', '%$(%w+)', {x = false})",
      "string.gsub('a b c', '%a', function(c) if c == 'b' then return nil end return c:upper() "
      "end)",
      "string.gsub('abc', '^a', 'X')",
      "string.gsub('aaa', '^a', 'X')",
      "string.gsub('one two', '%s*', '_')",
      "string.gsub('x', 'x', 5)",
      "string.gsub('100%', '%%', ' percent')",
      "(function() local t = {} for w in string.gmatch('one two  three', '%a+') do t[#t+1] = w end "
      "return table.concat(t, ',') end)()",
      "(function() local t = {} for k, v in string.gmatch('a=1, b=2', '(%w+)=(%w+)') do t[#t+1] = "
      "k .. v end return table.concat(t, ',') end)()",
      "(function() local t = {} for p in string.gmatch('abc', '()') do t[#t+1] = p end return "
      "table.concat(t, ',') end)()",
      "(function() local t = {} for w in string.gmatch('abc abd', 'ab.', 3) do t[#t+1] = w end "
      "return table.concat(t, ',') end)()",
      "(function() local t = {} for w in string.gmatch('^a^a', '^a') do t[#t+1] = w end return "
      "table.concat(t, ',') end)()",
      "(function() local t = {} for w in ('x,y,,z'):gmatch('([^,]*)') do t[#t+1] = '<'..w..'>' "
      "end return table.concat(t) end)()",
      "('abc'):find('b')",
      "('abc'):gsub('b', '%%')",
      // errors, with Lua's messages
      "string.find('a', '%')",
      "string.find('a', '[a')",
      "string.find('a', '(a')",
      "string.find('a', 'a)')",
      "string.find('a', '%1')",
      "string.find('a', '%f')",
      "string.find('a', '%b')",
      "string.gsub('a', 'a', '%2')",
      "string.gsub('a', 'a', '%x')",
      "string.gsub('a', 'a', true)",
      "string.gsub('a', '(a)', function() return {} end)",
      "string.find('a', string.rep('(', 40))",
      "string.match(string.rep('a', 300), string.rep('a?', 300))",
  };
  for (const std::string& call : calls) {
    const std::string code = show + "return show(" + call + ")";
    EXPECT_EQ(run_lua(code, true), run_lua(code, false)) << call;
  }
}

TEST(Patterns, ABacktrackingPatternStopsAtTheTimeLimit) {
  // 2^30 tries with Lua's matcher: one C call that no hook reaches.
  test::TempDir dir;
  const std::string source =
      "local s = string.rep('a', 30)\n"
      "local found = s:find(string.rep('a?', 30) .. string.rep('a', 30) .. 'b')\n"
      "return cube(1)\n";
  const Outcome r = run_source(dir, "pattern.lua", source, {"--max-seconds", "0.2"});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.err,
                       "pattern.lua:2: time limit of 0.2 s reached (raise it with "
                       "--max-seconds)"))
      << r.err;
  // A plain find is |s|·|p| comparisons at worst: 10^12 here.
  const Outcome plain = run_source(dir, "plain.lua",
                                   "local s = string.rep('a', 1e7)\n"
                                   "local at = s:find(string.rep('a', 1e5) .. 'b', 1, true)\n"
                                   "return cube(1)\n",
                                   {"--max-seconds", "0.2"});
  EXPECT_EQ(plain.status, 1);
  EXPECT_TRUE(contains(plain.err, "plain.lua:2: time limit of 0.2 s reached")) << plain.err;
  // pcall cannot catch it.
  const Outcome caught =
      run_source(dir, "caught.lua",
                 "local ok = pcall(string.gsub, string.rep('a', 30), string.rep('a?', 30) .. "
                 "string.rep('a', 30) .. 'b', '')\nreturn cube(1)\n",
                 {"--max-seconds", "0.2"});
  EXPECT_EQ(caught.status, 1);
  EXPECT_TRUE(contains(caught.err, "time limit of 0.2 s reached")) << caught.err;
  // versor test runs scripts in its own process: the script is an ERROR
  // and the others go on.
  std::filesystem::create_directories(dir / "suite");
  test::write_file(dir / "suite" / "good.lua", "return cube(2)\n");
  test::write_file(dir / "suite" / "slow.lua", source);
  const Outcome t = test::versor_cmd({"test", "--max-seconds", "0.2", "--update", "--root",
                                      (dir / "suite").string(), (dir / "suite").string()});
  EXPECT_EQ(t.status, 1) << t.out << t.err;
  EXPECT_TRUE(contains(t.out, "time limit of 0.2 s reached")) << t.out;
  EXPECT_TRUE(contains(t.out, "1 passed, 0 failed, 1 errors")) << t.out;
}

// ---- memory: shared primitives -------------------------------------------

TEST(Memory, IdenticalPrimitivesShareOneMesh) {
  const Shape a = Shape::sphere(1, Resolution{64});
  const Shape b = Shape::sphere(1, Resolution{64}).translated({3, 0, 0});
  EXPECT_EQ(&a.node(), &b.node());
  // Any other parameter, however close, is another primitive.
  const Shape c = Shape::sphere(1 + 1e-15, Resolution{64});
  EXPECT_NE(&a.node(), &c.node());
  EXPECT_NE(&Shape::cube({1, 2, 3}).node(), &Shape::cube({1, 2, 3}, true).node());
  EXPECT_EQ(&Shape::cylinder(2, 1, 0.5, {}).node(), &Shape::cylinder(2, 1, 0.5, {}).node());
  // A union of the two placed copies is still two spheres.
  EXPECT_NEAR(volume_of(Shape::boolean(BoolOp::Union, {a, b})), 2 * volume(sphere_mesh(1, 64)),
              1e-7);
}

// ---- the watchdog -------------------------------------------------------

TEST(Watchdog, EndsAStuckRunCleanly) {
  // A run stuck in one call (here: inside a write, to show the temporary
  // file goes too) is ended at its deadline plus the grace, with its
  // message and status 1; the earlier output stays as it was. In a child
  // process (the watchdog ends the process it is in), started afresh
  // ("threadsafe"), which runs this test again up to the EXPECT_EXIT: it
  // finds the folder through the environment.
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  constexpr const char* kDirVariable = "VERSOR_TEST_WATCHDOG_DIR";
  std::optional<test::TempDir> own;
  std::filesystem::path folder;
  if (const char* given = std::getenv(kDirVariable)) {
    folder = given;
  } else {
    own.emplace();
    folder = own->path();
    ::setenv(kDirVariable, folder.c_str(), 1);
    test::write_file(folder / "out.stl", "earlier");
  }
  const std::filesystem::path out = folder / "out.stl";
  EXPECT_EXIT(
      {
        lua::enable_watchdog();
        const lua::Watchdog watchdog(std::chrono::steady_clock::now(),
                                     "stuck.lua: time limit of 0 s reached");
        write_file_atomically(out, [](std::ostream& o) {
          o << "partial" << std::flush;
          for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
        });
      },
      testing::ExitedWithCode(1), "stuck.lua: time limit of 0 s reached");
  std::vector<std::string> left;
  for (const auto& e : std::filesystem::directory_iterator(folder))
    left.push_back(e.path().filename().string());
  EXPECT_EQ(left, std::vector<std::string>{"out.stl"});
  EXPECT_EQ(test::read_file(out), "earlier");
  // Disarmed before its time, it does nothing.
  EXPECT_EXIT(
      {
        lua::enable_watchdog();
        {
          const lua::Watchdog early(std::chrono::steady_clock::now() + std::chrono::hours(1),
                                    "never");
        }
        std::this_thread::sleep_for(2 * lua::Watchdog::kGrace);
        std::exit(0);
      },
      testing::ExitedWithCode(0), "");
  ::unsetenv(kDirVariable);
}

}  // namespace
}  // namespace versor
