// The Lua API as a contract: run_script's results, parameters, export(),
// several returned shapes, limits for hostile scripts, errors that name the
// line, and the editor annotations covering every bound name.
#include <versor/color.h>
#include <versor/io.h>

#include <lua.hpp>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "bindings.h"
#include "cli.h"
#include "script.h"
#include "support.h"

namespace versor {
namespace {

namespace fs = std::filesystem;

lua::ScriptResult run(const test::TempDir& dir, const std::string& name, const std::string& source,
                      lua::ScriptOptions o = {}) {
  test::write_file(dir / name, source);
  o.script = dir / name;
  return lua::run_script(o);
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// ---- results and parameters ------------------------------------------------------

TEST(Script, ReturnsOneShapeSeveralOrANamedTable) {
  test::TempDir dir;
  auto one = run(dir, "one.lua", "return cube(2)");
  ASSERT_TRUE(one.ok) << one.error;
  ASSERT_EQ(one.shapes.size(), 1u);
  EXPECT_EQ(one.shapes[0].name, "");

  auto several = run(dir, "several.lua", "return cube(1), sphere(1):name('ball'), cube(3)");
  ASSERT_TRUE(several.ok) << several.error;
  ASSERT_EQ(several.shapes.size(), 3u);
  EXPECT_EQ(several.shapes[0].name, "part1");
  EXPECT_EQ(several.shapes[1].name, "ball");
  EXPECT_EQ(several.shapes[2].name, "part3");

  auto table = run(dir, "table.lua", "return {lid = cube(1), base = cube(2), cube(3)}");
  ASSERT_TRUE(table.ok) << table.error;
  ASSERT_EQ(table.shapes.size(), 3u);
  EXPECT_EQ(table.shapes[0].name, "base");  // named fields sorted, then the array part
  EXPECT_EQ(table.shapes[1].name, "lid");
  EXPECT_EQ(table.shapes[2].name, "part3");

  auto names = run(dir, "names.lua", "return {['../up'] = cube(1)}");
  ASSERT_TRUE(names.ok) << names.error;
  EXPECT_EQ(names.shapes[0].name, "_.._up");  // never a path

  auto bad = run(dir, "bad.lua", "return {lid = cube(1), n = 3}");
  EXPECT_FALSE(bad.ok);
  EXPECT_TRUE(contains(bad.error, "holds a number at [n], not a shape")) << bad.error;
}

TEST(Script, ParamsTakeTheDefaultOrTheDefineConvertedToItsType) {
  test::TempDir dir;
  const std::string src = R"(
    local n = param("teeth", 20, "number of teeth")
    local w = param("width", 2.5)
    local h = param("hollow", false, "hollow inside")
    local s = param("label", "hi")
    local v = param("size", {1, 2, 3}, "box size")
    assert(math.type(n) == "integer")
    return cube(v):translate(n, w, h and 1 or 0):name(s))";
  auto plain = run(dir, "p.lua", src);
  ASSERT_TRUE(plain.ok) << plain.error;
  ASSERT_EQ(plain.params.size(), 5u);
  EXPECT_EQ(plain.params[0].name, "teeth");
  EXPECT_EQ(plain.params[0].default_text, "20");
  EXPECT_EQ(plain.params[0].help, "number of teeth");
  EXPECT_EQ(plain.params[4].default_text, "[1,2,3]");
  EXPECT_EQ(plain.shapes[0].shape.transform().translation(), (Vec3{20, 2.5, 0}));

  lua::ScriptOptions o;
  o.defines = {{"teeth", "40"},
               {"width", "-1e-1"},
               {"hollow", "true"},
               {"label", "\"lid\""},
               {"size", "[4, 5,6]"}};
  auto set = run(dir, "p.lua", src, o);
  ASSERT_TRUE(set.ok) << set.error;
  EXPECT_EQ(set.shapes[0].shape.transform().translation(), (Vec3{40, -0.1, 1}));
  EXPECT_EQ(set.shapes[0].shape.name(), "lid");
  EXPECT_EQ(set.params[4].value_text, "[4,5,6]");

  o.defines = {{"teeth", "many"}};
  auto wrong = run(dir, "p.lua", src, o);
  EXPECT_FALSE(wrong.ok);
  EXPECT_TRUE(
      contains(wrong.error, "p.lua:2: -D teeth=many: teeth is a number (its default is 20)"))
      << wrong.error;

  o.defines = {{"size", "[1,2]"}};
  auto short_vec = run(dir, "p.lua", src, o);
  EXPECT_TRUE(contains(short_vec.error, "size is a vector of 3 numbers, got 2")) << short_vec.error;

  o.defines = {{"teath", "3"}};
  auto typo = run(dir, "p.lua", src, o);
  EXPECT_FALSE(typo.ok);
  EXPECT_TRUE(contains(typo.error, "-D teath: "));
  EXPECT_TRUE(contains(typo.error, "has no parameter 'teath' (its parameters: teeth, width"))
      << typo.error;
}

TEST(Script, ExportWritesInsideTheOutputFolderOnly) {
  test::TempDir dir;
  fs::create_directories(dir / "out");
  lua::ScriptOptions o;
  o.output_dir = dir / "out";
  auto ok =
      run(dir, "e.lua", "export(cube(1), 'a.stl') export(cube(2), 'sub/b.off') return nil", o);
  ASSERT_TRUE(ok.ok) << ok.error;
  EXPECT_EQ(ok.exported.size(), 2u);
  EXPECT_TRUE(fs::exists(dir / "out" / "a.stl"));
  EXPECT_TRUE(fs::exists(dir / "out" / "sub" / "b.off"));
  EXPECT_EQ(ok.triangles_written, 24u);

  for (const std::string& target :
       {std::string("../outside.stl"), std::string("../../outside.stl"), (dir / "x.stl").string(),
        std::string("/tmp/versor-outside.stl")}) {
    auto out = run(dir, "e2.lua", "export(cube(1), '" + target + "')", o);
    EXPECT_FALSE(out.ok) << target;
    EXPECT_TRUE(
        contains(out.error, "e2.lua:1: export: '" + target + "' is outside the output folder"))
        << out.error;
  }
  EXPECT_FALSE(fs::exists(dir / "outside.stl"));

  std::ostringstream said;
  lua::ScriptOptions preview;
  preview.out = &said;
  auto nowhere = run(dir, "e3.lua", "export(cube(1), 'a.stl')", preview);
  EXPECT_TRUE(nowhere.ok) << nowhere.error;
  EXPECT_EQ(said.str(),
            "export a.stl: 12 triangles, volume 1, bounds (0, 0, 0) to (1, 1, 1) (not "
            "written: give -o FILE or -o DIR/)\n");
  EXPECT_TRUE(nowhere.exported.empty());

  o.limits.triangles = 20;
  auto many = run(dir, "e4.lua", "export(cube(1), 'c.stl') export(cube(1), 'd.stl')", o);
  EXPECT_FALSE(many.ok);
  EXPECT_TRUE(contains(many.error, "e4.lua:1: triangle limit of 20 reached"));
  EXPECT_TRUE(contains(many.error, "--max-triangles"));
  EXPECT_TRUE(fs::exists(dir / "out" / "c.stl"));
  EXPECT_FALSE(fs::exists(dir / "out" / "d.stl"));
}

// ---- limits: the hostile set, with small limits so the suite stays fast ------------

struct Hostile {
  const char* name;
  const char* source;
  const char* message;  // the part of the error that must appear
};

TEST(Limits, HostileScriptsStopWithTheLimitTheFlagAndTheLine) {
  test::TempDir dir;
  lua::ScriptOptions o;
  o.limits.instructions = 20'000'000;
  o.limits.memory = std::size_t{64} << 20;
  o.limits.depth = 500;
  o.output_dir = dir / "out";
  fs::create_directories(o.output_dir);
  const Hostile cases[] = {
      {"loop.lua", "\nwhile true do end",
       "loop.lua:2: instruction limit of 20000000 reached (raise it with --max-instructions)"},
      {"pcall.lua", "while true do pcall(function() while true do end end) end",
       "instruction limit of 20000000 reached"},
      {"bomb.lua", "local t = {}\nwhile true do t[#t + 1] = {1, 2, 3} end",
       "bomb.lua:2: memory limit of 64 MiB reached (raise it with --max-memory)"},
      {"rep.lua", "local s = string.rep('x', 1e12)", "rep.lua:1:"},
      {"rep2.lua", "local s = string.rep('x', 1e9)", "memory limit of 64 MiB reached"},
      {"deep.lua", "local function f(n) return 1 + f(n + 1) end\nreturn f(1)",
       "deep.lua:1: call depth limit of 500 reached (raise it with --max-depth)"},
      {"fn.lua", "return sphere{r = 1, fn = 1e9}", "fn.lua:1: fn asks for 1e+09 segments"},
      {"passwd.lua", "return import('../../etc/passwd')",
       "passwd.lua:1: import: '../../etc/passwd' is outside the folders a script may read"},
      {"abs.lua", "return import('/etc/passwd')",
       "abs.lua:1: import: '/etc/passwd' is an absolute"},
      {"out.lua", "export(cube(1), '../../outside.stl')",
       "out.lua:1: export: '../../outside.stl' is outside the output folder"},
      {"load.lua", "return load('return 1')", "load.lua:1: attempt to call a nil value"},
      {"os.lua", "return os.execute('true')", "os.lua:1: attempt to index a nil value"},
  };
  for (const Hostile& h : cases) {
    auto r = run(dir, h.name, h.source, o);
    EXPECT_FALSE(r.ok) << h.name;
    EXPECT_TRUE(contains(r.error, h.message)) << h.name << ": " << r.error;
  }
  // A precompiled chunk is refused before it runs.
  std::ofstream(dir / "byte.lua", std::ios::binary) << "\x1bLua\x54";
  o.script = dir / "byte.lua";
  auto b = lua::run_script(o);
  EXPECT_FALSE(b.ok);
  EXPECT_TRUE(contains(b.error, "byte.lua: attempt to load a binary chunk")) << b.error;
}

TEST(Limits, TimeLimitStopsKernelWorkToo) {
  test::TempDir dir;
  lua::ScriptOptions o;
  o.limits.seconds = 0.05;
  // Lua work: the hook sees the clock.
  auto lua_side = run(dir, "t.lua", "local x = 0\nwhile true do x = x + 1 end", o);
  EXPECT_TRUE(contains(lua_side.error,
                       "t.lua:2: time limit of 0.05 s reached (raise it with "
                       "--max-seconds)"))
      << lua_side.error;
  // Kernel work inside one call: a plan of many booleans polls the deadline.
  auto kernel_side = run(dir, "k.lua", R"(
    local parts = {}
    for i = 1, 64 do parts[#parts + 1] = sphere{r = 1, fn = 24}:translate(i * 0.5, 0, 0) end
    return union(parts):volume())",
                         o);
  EXPECT_FALSE(kernel_side.ok);
  EXPECT_TRUE(contains(kernel_side.error, "k.lua:4: time limit of 0.05 s reached"))
      << kernel_side.error;
}

// ---- errors ------------------------------------------------------------------------

TEST(Errors, GeometryFailingLaterNamesTheLineThatMadeIt) {
  test::TempDir dir;
  // Two interpenetrating tetrahedra as one polyhedron: closed and manifold,
  // so it is accepted when made, but it intersects itself, which only the
  // boolean (when evaluated) and the export contract find.
  const std::string bad = R"(local function tet(o)
  return {{o, 0, 0}, {o + 2, 0, 0}, {o, 2, 0}, {o, 0, 2}}
end
local p = {}
for _, v in ipairs(tet(0)) do p[#p + 1] = v end
for _, v in ipairs(tet(0.5)) do p[#p + 1] = v end
local faces = {{1, 3, 2}, {1, 2, 4}, {2, 3, 4}, {1, 4, 3},
               {5, 7, 6}, {5, 6, 8}, {6, 7, 8}, {5, 8, 7}}
local bad = polyhedron{points = p, faces = faces}
)";
  auto r = run(dir, "late.lua", bad + R"(local u = bad + cube(1):translate(0.2, 0.2, 0.2)
return u:volume()
)");
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(contains(r.error, "late.lua:11: polyhedron 8 points 8 faces intersects itself"))
      << r.error;  // asked here
  // Made here, in the same file: the file is named once.
  EXPECT_TRUE(contains(r.error, " (in the shape made at line 9)")) << r.error;
  EXPECT_TRUE(contains(r.error, "stack traceback:")) << r.error;

  // Found at export, after the script ended: the runner names line 9.
  test::write_file(dir / "export.lua", bad + "return bad\n");
  const std::string script = (dir / "export.lua").string(), out = (dir / "x.stl").string();
  const char* argv[] = {"versor", script.c_str(), "-o", out.c_str()};
  std::ostringstream o, e;
  EXPECT_EQ(lua::main(4, argv, o, e), 1);
  EXPECT_TRUE(contains(e.str(), "export.lua:9: ")) << e.str();
  EXPECT_TRUE(contains(e.str(), "intersect")) << e.str();
  EXPECT_FALSE(fs::exists(out));
}

TEST(Errors, WrongTypesAndUnknownNamesUseLuaWords) {
  test::TempDir dir;
  const std::pair<const char*, const char*> cases[] = {
      {"cube('big')", "bad argument #1 to 'cube' (size must be a number or a vector, got string)"},
      {"sphere('x')", "bad argument #1 to 'sphere' (number expected, got string)"},
      {"cube{sizee = 3}",
       "bad argument #1 to 'cube' (unknown argument 'sizee'; expected size, "
       "center)"},
      {"cube(1):translate('a', 2, 3)",
       "bad argument #1 to 'translate' (number expected, got "
       "string)"},
      {"cube(1):nmae('x')", "cube 1×1×1 has no field or method 'nmae'"},
      // One policy for every bound type: an unknown field is an error.
      {"return cube(1)[1]", "cube 1×1×1 has no field or method '1'"},
      {"return quat.identity().v", "a quat has no field or method 'v'"},
      {"return matrix.identity()[5]", "a matrix has no field or method '5'"},
      {"return matrix.identity().rows", "a matrix has no field or method 'rows'"},
      {"return cube(1).transform.angel", "a Transform has no field or method 'angel'"},
      {"expect(cube(1)):volumes(1)", "expect(cube 1×1×1) has no field or method 'volumes'"},
      {"cube(1).transform.angle = 3", "a Transform is read-only"},
      {"local s = cube(1); s.x = 1", "shapes are immutable"},
      {"cube(1):color('tomatoe')", "unknown colour 'tomatoe'"},
      {"cube(1):mirror{0, 0, 0}", "a mirror needs a nonzero, finite normal"},
      {"cube(1):multmatrix{{1,0,0,0},{0,1,0,0},{0,0,0,0}}", "singular"},
      {"pop()", "pop() without a matching push()"},
      {"getmetatable(cube(1)).__gc(quat.identity())", "attempt to call a nil value (field '__gc')"},
  };
  for (const auto& [src, message] : cases) {
    auto r = run(dir, "w.lua", src);
    EXPECT_FALSE(r.ok) << src;
    EXPECT_TRUE(contains(r.error, "w.lua:1: ")) << src << "\n" << r.error;
    EXPECT_TRUE(contains(r.error, message)) << src << "\n" << r.error;
  }
  auto unbalanced = run(dir, "push.lua", "local x = 1\npush()\nreturn cube(1)");
  EXPECT_FALSE(unbalanced.ok);
  EXPECT_TRUE(contains(unbalanced.error, "push.lua:2: push() without a matching pop()"))
      << unbalanced.error;
}

// ---- editor annotations --------------------------------------------------------------

std::set<std::string> table_keys(lua_State* L, int idx) {
  std::set<std::string> keys;
  idx = lua_absindex(L, idx);
  lua_pushnil(L);
  while (lua_next(L, idx)) {
    if (lua_type(L, -2) == LUA_TSTRING) keys.insert(lua_tostring(L, -2));
    lua_pop(L, 1);
  }
  return keys;
}

// The methods table behind a bound type's __index closure.
std::set<std::string> methods_of(lua_State* L, const char* type) {
  luaL_getmetatable(L, type);
  lua_getfield(L, -1, "__index");
  std::set<std::string> keys;
  if (lua_getupvalue(L, -1, 1)) {
    keys = table_keys(L, -1);
    lua_pop(L, 1);
  }
  lua_pop(L, 2);
  return keys;
}

TEST(Annotations, EveryBoundNameHasAnEntryInVersorDLua) {
  const std::string dlua = test::read_file(fs::path(VERSOR_SOURCE_DIR) / "lua" / "versor.d.lua");
  auto annotated = [&](const std::string& pattern) {
    return std::regex_search(dlua, std::regex("(^|\n)(function )?" + pattern + "[ (=]"));
  };
  lua_State* plain = luaL_newstate();
  luaL_openlibs(plain);
  lua_pushglobaltable(plain);
  const std::set<std::string> standard = table_keys(plain, -1);
  lua_close(plain);

  std::ostringstream out;
  lua_State* L = luaL_newstate();
  lua::open_versor(L, out);
  lua_pushglobaltable(L);
  int checked = 0;
  for (const std::string& name : table_keys(L, -1)) {
    if (standard.count(name)) continue;
    EXPECT_TRUE(annotated(name)) << "global " << name << " has no annotation";
    ++checked;
  }
  for (const char* lib : {"quat", "matrix"}) {
    lua_getfield(L, -1, lib);
    for (const std::string& name : table_keys(L, -1)) {
      EXPECT_TRUE(annotated(std::string(lib) + "\\." + name)) << lib << "." << name;
      ++checked;
    }
    lua_pop(L, 1);
  }
  const std::pair<const char*, const char*> types[] = {{"versor.Shape", "Shape"},
                                                       {"versor.Quat", "Quat"},
                                                       {"versor.Matrix", "Matrix"},
                                                       {"versor.Expectation", "Expectation"}};
  for (const auto& [type, cls] : types) {
    for (const std::string& name : methods_of(L, type)) {
      EXPECT_TRUE(annotated(std::string(cls) + ":" + name)) << cls << ":" << name;
      ++checked;
    }
  }
  EXPECT_TRUE(annotated("Transform:matrix"));
  lua_close(L);
  EXPECT_GT(checked, 60);  // the check really walked the bindings
}

}  // namespace
}  // namespace versor

namespace versor {
namespace {

test::Outcome cli(std::vector<std::string> args) {
  return test::versor_cmd(std::move(args));
}

TEST(CommandLine, ParamsDefinesAndWhereSeveralShapesGo) {
  test::TempDir dir;
  const std::string script = (dir / "parts.lua").string();
  test::write_file(script, R"(local n = param("n", 2, "how many")
local out = {}
for i = 1, n do out["p" .. i] = cube(i) end
return out)");
  auto listed = cli({script, "--params"});
  EXPECT_EQ(listed.status, 0) << listed.err;
  EXPECT_EQ(listed.out, "n = 2  -- how many\n");

  auto files = cli({script, "-D", "n=3", "-o", (dir / "x.stl").string()});
  ASSERT_EQ(files.status, 0) << files.err;
  for (const char* f : {"x-p1.stl", "x-p2.stl", "x-p3.stl"}) EXPECT_TRUE(fs::exists(dir / f)) << f;
  EXPECT_FALSE(fs::exists(dir / "x.stl"));

  fs::create_directories(dir / "parts");  // (-o DIR/ writes into a folder that exists)
  auto folder = cli({script, "-o", (dir / "parts").string() + "/"});
  ASSERT_EQ(folder.status, 0) << folder.err;
  EXPECT_TRUE(fs::exists(dir / "parts" / "p1.stl"));
  EXPECT_TRUE(fs::exists(dir / "parts" / "p2.stl"));

  EXPECT_EQ(cli({script, "-D", "n"}).status, 2);           // not name=value
  EXPECT_EQ(cli({script, "-D", "=3"}).status, 2);          // no name
  EXPECT_EQ(cli({script, "--max-depth", "1"}).status, 2);  // out of range
  test::write_file(dir / "spin.lua", "for i = 1, 1e6 do end");
  auto limited = cli({(dir / "spin.lua").string(), "--max-instructions", "10000"});
  EXPECT_EQ(limited.status, 1);
  EXPECT_TRUE(contains(limited.err,
                       "instruction limit of 10000 reached (raise it with "
                       "--max-instructions)"))
      << limited.err;
  auto help = cli({"--help"});
  EXPECT_EQ(help.status, 0);
  for (const char* flag : {"-D", "--params", "--max-instructions", "--max-memory", "--max-seconds",
                           "--max-triangles", "--max-depth", "--allow-import", "--ascii"})
    EXPECT_TRUE(contains(help.out, flag)) << flag;
}

TEST(CommandLine, AFailedWriteKeepsTheEarlierFile) {
  test::TempDir dir;
  const std::string out = (dir / "keep.stl").string();
  test::write_file(dir / "good.lua", "return cube(1)");
  ASSERT_EQ(cli({(dir / "good.lua").string(), "-o", out}).status, 0);
  const std::string before = test::read_file(out);
  test::write_file(dir / "big.lua", "return sphere{r = 1, fn = 64}");
  auto r = cli({(dir / "big.lua").string(), "-o", out, "--max-triangles", "100"});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.err, "triangle limit of 100 reached")) << r.err;
  EXPECT_EQ(test::read_file(out), before);
}

}  // namespace
}  // namespace versor

namespace versor {
namespace {

TEST(CommandLine, NamedColouredPartsGoToOne3mfAndComeBack) {
  test::TempDir dir;
  test::write_file(dir / "box.lua", R"(
local lid = cube{20, 20, 2}:color("tomato"):name("lid")
local base = (cube{20, 20, 10} - cube{18, 18, 9}:translate(1, 1, 1))
    :translate(30, 0, 0):color{0.2, 0.4, 0.8}:name("base")
return {lid = lid, base = base})");
  const fs::path out = dir / "box.3mf";
  auto r = test::versor_cmd({(dir / "box.lua").string(), "-o", out.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "2 parts, 40 triangles, volume 1884")) << r.out;
  const std::vector<Part> parts = read_3mf(out);
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0].name, "base");
  EXPECT_EQ(parts[1].name, "lid");
  ASSERT_TRUE(parts[1].color.has_value());
  EXPECT_EQ(to_hex(*parts[1].color), "#ff6347");
  EXPECT_DOUBLE_EQ(volume(parts[0].mesh), 20 * 20 * 10 - 18 * 18 * 9);

  // import() gives the parts back as named, coloured shapes in file order.
  test::write_file(dir / "again.lua", R"(local parts = import("box.3mf")
assert(#parts == 2 and parts[1]:name() == "base" and parts[2]:name() == "lid")
assert(parts[2]:color()[1] == 1 and math.abs(parts[2]:volume() - 800) < 1e-9)
return parts[1])");
  auto again = test::versor_cmd({(dir / "again.lua").string(), "-o", (dir / "base.off").string()});
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(test::read_file(dir / "base.off").substr(0, 4), "COFF");  // the colour came along

  auto obj = test::versor_cmd({(dir / "box.lua").string(), "-o", (dir / "box.obj").string()});
  ASSERT_EQ(obj.status, 0) << obj.err;
  EXPECT_TRUE(contains(test::read_file(dir / "box-lid.mtl"), "Kd 1 0.38823529411764707 "))
      << test::read_file(dir / "box-lid.mtl");
}

}  // namespace
}  // namespace versor
