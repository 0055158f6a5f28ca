// The mesh-operation shape methods (lua/bind_meshops.cpp), on a state made
// the runner's way (open_versor).
#include <lua.hpp>

#include <filesystem>
#include <sstream>
#include <string>

#include "bindings.h"
#include "support.h"

namespace versor {
namespace {

// Runs `source` and returns "" or the error message; print() goes to `out`.
std::string run(const std::string& source, std::string* printed = nullptr) {
  lua_State* L = luaL_newstate();
  std::ostringstream out;
  lua::open_versor(L, out);
  // import() and repair_import() read from the repair corpus.
  const std::filesystem::path corpus = std::filesystem::path(VERSOR_TEST_DATA) / "repair";
  lua::session(L).script_dir = corpus;
  lua::session(L).import_roots = {std::filesystem::weakly_canonical(corpus)};
  std::string error;
  if (luaL_loadbufferx(L, source.data(), source.size(), "=test", "t") != LUA_OK ||
      lua_pcall(L, 0, 0, 0) != LUA_OK) {
    error = lua_tostring(L, -1);
  }
  lua_close(L);
  if (printed) *printed = out.str();
  return error;
}

TEST(MeshopsLua, MethodsReturnNewShapes) {
  std::string out;
  EXPECT_EQ(run(R"(
    local c = cube{10, 10, 10, center = true}
    local l = c:subdivide{method = "loop", iterations = 2}
    print(l:triangles(), l:is_manifold())
    print(c:subdivide{method = "sqrt3"}:triangles(), c:triangles())
    print(c:subdivide{method = "catmull_clark"}:triangles())
    local s = sphere{r = 10, fn = 64}
    local d = s:decimate{faces = 500}
    print(d:triangles() <= 500, d:is_manifold())
    local m = s:smooth{iterations = 5}
    print(math.abs(m:volume() - s:volume()) < 1e-9 * s:volume())
    local fixed, report = c:repair()
    print(fixed:triangles(), report.changed, report.description, report.flipped_faces)
  )",
                &out),
            "");
  EXPECT_EQ(out, "192\ttrue\n36\t12\n48\ntrue\ttrue\ntrue\n12\tfalse\tno changes\t0\n");
}

TEST(MeshopsLua, ResultsKeepColourAndName) {
  std::string out;
  EXPECT_EQ(run(R"(
    local s = sphere{r = 5, fn = 24}:color("tomato"):name("ball")
    for _, t in ipairs{s:subdivide{}, s:decimate{ratio = 0.5}, s:smooth{}, (s:repair())} do
      print(t:name(), t:color()[1])
    end
    print(cube(1):smooth{}:name() == "")
  )",
                &out),
            "");
  EXPECT_EQ(out, "ball\t1.0\nball\t1.0\nball\t1.0\nball\t1.0\ntrue\n");
}

TEST(MeshopsLua, RepairImportTakesWhatImportRefuses) {
  std::string out;
  EXPECT_EQ(run(R"(
    local ok = pcall(import, "hole_square.obj")
    local fixed, report = repair_import("hole_square.obj")
    print(ok, fixed:volume(), report.holes_filled, report.fill_triangles, report.description)
    local soup, r = repair_import("unwelded_soup.obj", {weld_tolerance = 0})
    print(soup:triangles(), r.welded_vertices, r.changed)
  )",
                &out),
            "");
  EXPECT_EQ(out,
            "false\t1000.0\t1\t2\t1 hole filled with 2 triangles\n"
            "12\t28\ttrue\n");
  const std::string e = run("repair_import('beyond/nonmanifold_edge.off')");
  EXPECT_NE(e.find("beyond repair"), std::string::npos) << e;
  EXPECT_NE(run("repair_import('../good/cube.off')").find("test:1:"), std::string::npos);
}

TEST(MeshopsLua, CallerMistakesRaise) {
  auto fails_with = [](const std::string& source, const std::string& part) {
    const std::string e = run(source);
    EXPECT_FALSE(e.empty()) << source << " raised nothing";
    EXPECT_NE(e.find(part), std::string::npos) << source << "\n-> " << e;
  };
  fails_with("cube(1):subdivide{method = 'butterfly'}", "method must be");
  fails_with("cube(1):subdivide{iterations = 1.5}", "iterations must be a whole number");
  fails_with("cube(1):subdivide{depth = 2}", "unknown argument 'depth'");
  fails_with("cube(1):decimate{}", "exactly one of faces and ratio");
  fails_with("cube(1):smooth{keep_volume = 1}", "keep_volume");
  fails_with("circle(1):smooth{}", "test:1:");  // 2D: the kernel refuses, with the place
  fails_with("cube(1):repair{max_hole_edges = 2}", "max_hole_edges");
}

}  // namespace
}  // namespace versor
