// require("gears") / require("lib.gears"): Lua source modules shared between
// scripts, from the script's folder, --lib DIR and VERSOR_PATH, run in the
// script's own sandbox and limits, each loaded once a run.
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "bindings.h"
#include "convert.h"

namespace versor::lua {
namespace {

namespace fs = std::filesystem;

// The registry table name -> value of the modules loaded this run.
constexpr const char* kLoadedKey = "versor.modules";
// What loaded[name] holds while its module runs (or after it failed).
const char kLoading = 0;
// A module is source text; larger than this is not one.
constexpr std::uintmax_t kMaxModuleBytes = std::uintmax_t{16} << 20;

bool inside(const fs::path& p, const fs::path& root) {
  auto r = root.begin(), q = p.begin();
  for (; r != root.end(); ++r, ++q) {
    if (q == p.end() || *r != *q) return false;
  }
  return true;
}

// "lib.gears" -> "lib/gears.lua"; empty when the name is not a module name
// (parts of letters, digits, '_' and '-', separated by '.'): so no "..", no
// '/', no absolute path can reach the file system.
fs::path module_file(const std::string& name) {
  fs::path out;
  std::string part;
  auto flush = [&] {
    if (part.empty()) return false;
    out /= part;
    part.clear();
    return true;
  };
  if (name.empty() || name.size() > 200) return {};
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-';
    if (c == '.') {
      if (!flush()) return {};
    } else if (ok) {
      part += c;
    } else {
      return {};
    }
  }
  if (!flush()) return {};
  out += ".lua";
  return out;
}

struct Found {
  fs::path file;   // canonical
  fs::path shown;  // as tracebacks name it
  std::string problem;
};

// The first root holding the module's file; a file that resolves (through
// links) outside its root is refused, not skipped.
Found find_module(const Session& s, const std::string& name) {
  Found f;
  const fs::path rel = module_file(name);
  if (rel.empty()) {
    f.problem = "'" + name +
                "' is not a module name (use names such as \"gears\" or \"lib.gears\": letters, "
                "digits, '_' and '-', folders separated by '.'; paths, '..' and absolute names "
                "are refused)";
    return f;
  }
  std::string searched;
  for (const fs::path& root : s.module_roots) {
    std::error_code ec;
    const fs::path candidate = root / rel;
    searched += (searched.empty() ? " " : ", ") + candidate.string();
    if (!fs::exists(fs::symlink_status(candidate, ec))) continue;
    const fs::path real = fs::canonical(candidate, ec);
    const fs::path base = fs::weakly_canonical(root, ec);
    if (real.empty() || !inside(real, base)) {
      f.problem = "'" + name + "': " + candidate.string() + " leads outside " + root.string() +
                  " (a module must lie inside the script's folder, a --lib folder or a "
                  "VERSOR_PATH folder)";
      return f;
    }
    if (!fs::is_regular_file(real, ec)) {
      f.problem = "'" + name + "': " + candidate.string() + " is not a file";
      return f;
    }
    f.file = real;
    f.shown =
        root == s.script_dir && !s.script_shown_dir.empty() ? s.script_shown_dir / rel : candidate;
    return f;
  }
  f.problem = "module '" + name + "' not found; searched:" + searched +
              " (add folders with --lib DIR or VERSOR_PATH=DIR1:DIR2)";
  return f;
}

// Reads the module's text, or says why not.
std::string read_source(const fs::path& file, std::string& problem) {
  std::error_code ec;
  const auto size = fs::file_size(file, ec);
  if (ec || size > kMaxModuleBytes) {
    problem = ec ? ec.message() : "larger than 16 MiB: not a Lua source module";
    return {};
  }
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in && !in.eof()) problem = "cannot read it";
  std::string out = text.str();
  if (!out.empty() && out[0] == '\x1b')
    problem = "it is precompiled bytecode; modules are loaded from Lua source text only";
  return out;
}

int require_module(lua_State* L) {
  const char* name = luaL_checkstring(L, 1);
  lua_settop(L, 1);
  lua_getfield(L, LUA_REGISTRYINDEX, kLoadedKey);  // 2
  if (lua_getfield(L, 2, name) != LUA_TNIL) {      // 3
    if (lua_touserdata(L, 3) == &kLoading) {
      return luaL_error(L,
                        "require '%s': the module is still loading (it requires itself, directly "
                        "or through another module) or it failed when first required",
                        name);
    }
    return 1;
  }
  lua_pop(L, 1);
  {
    // Everything with a destructor lives in this block: the module's code
    // below may raise, and Lua's errors do not unwind C++ frames.
    const Found f = find_module(session(L), name);
    std::string problem = f.problem;
    std::string text;
    if (problem.empty()) {
      text = read_source(f.file, problem);
      if (!problem.empty())
        problem = "'" + std::string(name) + "': " + f.shown.string() + ": " + problem;
    }
    if (!problem.empty()) {
      luaL_where(L, 1);
      lua_pushstring(L, ("require " + problem).c_str());
      lua_concat(L, 2);
    } else {
      const std::string chunk = "@" + f.shown.string();
      if (luaL_loadbufferx(L, text.data(), text.size(), chunk.c_str(), "t") == LUA_OK) {
        lua_pushstring(L, f.shown.string().c_str());  // the module's second argument
        lua_pushlightuserdata(L, const_cast<char*>(&kLoading));
        lua_setfield(L, 2, name);
        problem.clear();
      } else {
        problem = "x";  // the syntax error ("gears.lua:3: ...") is on the stack
      }
    }
    if (!problem.empty()) {
      // (a string is on the stack: raised below, once the block is left)
      lua_pushboolean(L, 0);
    } else {
      lua_pushboolean(L, 1);
    }
  }
  if (!lua_toboolean(L, -1)) {
    lua_pop(L, 1);
    return lua_error(L);
  }
  lua_pop(L, 1);
  // Stack: name, loaded, chunk, path. The chunk runs as require's callee, so
  // its errors carry its own file:line and the traceback shows both.
  lua_pushvalue(L, 1);
  lua_insert(L, 4);  // name, loaded, chunk, name, path
  lua_call(L, 2, 1);
  if (lua_isnil(L, -1)) {
    lua_pop(L, 1);
    lua_pushboolean(L, 1);
  }
  lua_pushvalue(L, -1);
  lua_setfield(L, 2, name);
  return 1;
}

}  // namespace

void open_require(lua_State* L) {
  lua_newtable(L);
  lua_setfield(L, LUA_REGISTRYINDEX, kLoadedKey);
  // Not guarded<>: it calls the module's Lua code, whose errors must pass through.
  lua_register(L, "require", require_module);
}

void set_module_roots(Session& s, const fs::path& script, const std::vector<fs::path>& libs) {
  s.module_roots.clear();
  s.module_roots.push_back(s.script_dir);
  s.script_shown_dir = script.parent_path();
  for (const fs::path& dir : libs) s.module_roots.push_back(fs::absolute(dir));
  if (const char* env = std::getenv("VERSOR_PATH")) {
    std::string list = env, part;
    std::stringstream in(list);
    while (std::getline(in, part, ':'))
      if (!part.empty()) s.module_roots.push_back(fs::absolute(part));
  }
}

}  // namespace versor::lua
