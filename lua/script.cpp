#include "script.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <mutex>
#include <new>
#include <ostream>
#include <set>
#include <string>

#include <versor/vec.h>

#include "bindings.h"
#include "convert.h"

namespace versor::lua {
namespace {

using Clock = std::chrono::steady_clock;

// The count hook runs every kHookEvery instructions.
constexpr int kHookEvery = 1000;

// What one state's allocator and hook share (the allocator's `ud`).
struct Guard {
  Limits limits;
  Clock::time_point deadline;
  lua_State* L = nullptr;
  std::size_t used = 0;
  std::uint64_t instructions = 0;
  std::string hit;  // the first limit reached, with its place: it outlives pcall
};

// "file.lua:12: " of the innermost Lua function running, or "".
std::string lua_where(lua_State* L) {
  std::string site = call_site(L);
  return site.empty() ? site : site + ": ";
}

std::string limit_text(const char* what, const std::string& amount, const char* flag) {
  return std::string(what) + " limit of " + amount + " reached (raise it with " + flag + ")";
}

void* allocate(void* ud, void* ptr, std::size_t old_size, std::size_t new_size) {
  auto& g = *static_cast<Guard*>(ud);
  if (ptr == nullptr) old_size = 0;  // then old_size encodes the object type
  if (new_size == 0) {
    std::free(ptr);
    g.used -= old_size;
    return nullptr;
  }
  if (new_size > old_size &&
      (new_size - old_size > g.limits.memory - std::min(g.used, g.limits.memory))) {
    if (g.hit.empty()) {
      g.hit = (g.L ? lua_where(g.L) : std::string()) +
              limit_text("memory", std::to_string(g.limits.memory >> 20) + " MiB", "--max-memory");
    }
    return nullptr;  // Lua raises its memory error; run_script reports g.hit
  }
  void* p = std::realloc(ptr, new_size);
  if (p) g.used = g.used - old_size + new_size;
  return p;
}

[[noreturn]] void raise_limit(lua_State* L, Guard& g, std::string text) {
  if (g.hit.empty()) g.hit = lua_where(L) + text;
  // From now on every instruction re-raises, so a pcall in the script cannot
  // swallow the limit and go on.
  lua_sethook(L, lua_gethook(L), LUA_MASKCOUNT, 1);
  lua_pushstring(L, g.hit.c_str());
  lua_error(L);
  std::abort();  // not reached: lua_error does not return
}

void hook(lua_State* L, lua_Debug*) {
  void* ud = nullptr;
  lua_getallocf(L, &ud);
  Guard& g = *static_cast<Guard*>(ud);
  if (!g.hit.empty()) {
    lua_pushstring(L, g.hit.c_str());
    lua_error(L);
  }
  g.instructions += kHookEvery;
  if (g.instructions > g.limits.instructions) {
    raise_limit(
        L, g,
        limit_text("instruction", std::to_string(g.limits.instructions), "--max-instructions"));
  }
  if (Clock::now() > g.deadline)
    raise_limit(L, g, limit_text("time", format_number(g.limits.seconds) + " s", "--max-seconds"));
  lua_Debug ar;
  if (lua_getstack(L, g.limits.depth, &ar))
    raise_limit(L, g, limit_text("call depth", std::to_string(g.limits.depth), "--max-depth"));
}

// Lua's print, writing to the session's stream.
int print(lua_State* L) {
  std::ostream& out = *session(L).out;
  const int n = lua_gettop(L);
  for (int i = 1; i <= n; ++i) {
    std::size_t len;
    const char* s = luaL_tolstring(L, i, &len);
    if (i > 1) out << '\t';
    out.write(s, static_cast<std::streamsize>(len));
    lua_pop(L, 1);
  }
  out << '\n';
  return 0;
}

// As lua.c's msghandler: a message plus a traceback.
int message_handler(lua_State* L) {
  const char* msg = lua_tostring(L, 1);
  if (msg == nullptr) {
    if (luaL_callmeta(L, 1, "__tostring") && lua_type(L, -1) == LUA_TSTRING) return 1;
    msg = lua_pushfstring(L, "(error object is a %s value)", luaL_typename(L, 1));
  }
  luaL_traceback(L, L, msg, 1);
  return 1;
}

struct StateCloser {
  void operator()(lua_State* L) const { lua_close(L); }
};

// Keeps names usable as file names: letters, digits, '-', '_', '.'.
std::string file_safe(std::string name) {
  for (char& c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '-' || c == '_' || c == '.';
    if (!ok) c = '_';
  }
  if (name.empty() || name.front() == '.') name.insert(name.begin(), '_');
  return name;
}

// The values the chunk returned, at first..top, as named shapes.
std::string collect(lua_State* L, int first, std::vector<NamedShape>& out) {
  const int top = lua_gettop(L);
  auto add = [&](const Shape& s, std::string name) {
    if (name.empty()) name = s.name();
    out.push_back({name.empty() ? name : file_safe(std::move(name)), s});
  };
  for (int i = first; i <= top; ++i) {
    if (lua_isnil(L, i) && top == first) return {};
    if (const Shape* s = test<Shape>(L, i)) {
      add(*s, {});
      continue;
    }
    if (!lua_istable(L, i)) {
      return std::string("the script returned a ") + luaL_typename(L, i) +
             " where a shape or a table of shapes was expected";
    }
    // A table: named fields sorted by name, then the array part in order.
    std::vector<std::pair<std::string, Shape>> named;
    lua_pushnil(L);
    while (lua_next(L, i) != 0) {
      const Shape* s = test<Shape>(L, -1);
      const bool key_is_name = lua_type(L, -2) == LUA_TSTRING;
      const bool key_is_index = lua_isinteger(L, -2);
      if (!s || (!key_is_name && !key_is_index)) {
        lua_pushvalue(L, -2);
        std::string key = luaL_tolstring(L, -1, nullptr);
        std::string type = luaL_typename(L, -3);
        lua_pop(L, 4);
        return "the returned table holds a " + type + " at [" + key + "], not a shape";
      }
      if (key_is_name) named.emplace_back(lua_tostring(L, -2), *s);
      lua_pop(L, 1);
    }
    std::sort(named.begin(), named.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    for (auto& [name, s] : named) add(s, name);
    const lua_Integer n = luaL_len(L, i);
    for (lua_Integer k = 1; k <= n; ++k) {
      lua_geti(L, i, k);
      if (const Shape* s = test<Shape>(L, -1)) add(*s, {});
      lua_pop(L, 1);
    }
  }
  // Unnamed shapes among several: "part1", "part2", ... by position.
  if (out.size() > 1) {
    for (std::size_t k = 0; k < out.size(); ++k) {
      if (out[k].name.empty()) out[k].name = "part" + std::to_string(k + 1);
    }
  }
  return {};
}

int session_gc(lua_State* L) {
  static_cast<Session*>(lua_touserdata(L, 1))->~Session();
  return 0;
}

constexpr const char* kSessionKey = "versor.session";

}  // namespace

Session& session(lua_State* L) {
  lua_getfield(L, LUA_REGISTRYINDEX, kSessionKey);
  auto* s = static_cast<Session*>(lua_touserdata(L, -1));
  lua_pop(L, 1);
  if (!s) luaL_error(L, "versor session missing");
  return *s;
}

void open_session(lua_State* L, std::ostream& out) {
  // The session lives in the registry and dies with the state.
  void* mem = lua_newuserdatauv(L, sizeof(Session), 0);
  new (mem) Session();
  lua_createtable(L, 0, 1);
  lua_pushcfunction(L, session_gc);
  lua_setfield(L, -2, "__gc");
  lua_setmetatable(L, -2);
  lua_setfield(L, LUA_REGISTRYINDEX, kSessionKey);
  session(L).out = &out;
}

void open_versor(lua_State* L, std::ostream& out) {
  // 1. Lua's whitelisted libraries only: no io, os, package, debug,
  //    coroutine; then the base functions that reach files or compile code
  //    at run time are removed, and print writes to `out`.
  const luaL_Reg libs[] = {{LUA_GNAME, luaopen_base},       {LUA_STRLIBNAME, luaopen_string},
                           {LUA_TABLIBNAME, luaopen_table}, {LUA_MATHLIBNAME, luaopen_math},
                           {LUA_UTF8LIBNAME, luaopen_utf8}, {nullptr, nullptr}};
  for (const luaL_Reg* lib = libs; lib->func; ++lib) {
    luaL_requiref(L, lib->name, lib->func, 1);
    lua_pop(L, 1);
  }
  for (const char* name : {"dofile", "loadfile", "load", "require"}) {
    lua_pushnil(L);
    lua_setglobal(L, name);
  }
  // 2. The session: every binding below reads it (the matrix stack,
  //    defaults{}, the budget, where print writes).
  open_session(L, out);
  lua_register(L, "print", guarded<print>);
  // 3. The API, one part each; every part makes its own metatables once.
  open_math(L);
  open_shapes(L);
  open_script(L);
  open_testing(L);
}

namespace {

// Notes already written this run, so a fallback repeated in a loop is said once.
class NoteLog {
 public:
  explicit NoteLog(std::ostream* to) : to_(to ? *to : std::cerr) {}
  void write(const std::string& line) {
    const std::lock_guard lock(mutex_);
    if (seen_.insert(line).second) to_ << line << '\n';
  }

 private:
  std::ostream& to_;
  std::mutex mutex_;
  std::set<std::string> seen_;
};

}  // namespace

ExportOptions export_options(const ScriptOptions& o, const ScriptResult& r) {
  ExportOptions e = o.export_options;
  e.ascii_stl = o.ascii_stl;
  e.triangle_limit = o.limits.triangles;
  e.triangles_before = r.triangles_written;
  e.limit_hint = "raise it with --max-triangles";
  e.budget = r.budget;
  return e;
}

ScriptResult run_script(const ScriptOptions& o) {
  ScriptResult result;
  // One budget for the run: the hook stops Lua at its deadline, kernel calls
  // stop there too, and the runner evaluates the returned shapes under it.
  result.budget = Budget::seconds_from_now(
      o.limits.seconds,
      limit_text("time", format_number(o.limits.seconds) + " s", "--max-seconds"));
  if (o.limits.triangles) result.budget.max_triangles = o.limits.triangles;
  result.budget.triangles_hint = "raise it with --max-triangles";
  result.budget.engine = o.limits.engine;
  result.budget.progress = o.progress;
  // Notes (an engine's fallback) go to standard error, each once a run.
  result.budget.notes = [seen = std::make_shared<NoteLog>(o.err)](const std::string& line) {
    seen->write(line);
  };
  Guard guard;
  guard.limits = o.limits;
  guard.deadline = result.budget.deadline;

  std::unique_ptr<lua_State, StateCloser> state(lua_newstate(allocate, &guard));
  lua_State* L = state.get();
  if (!L) {
    result.error = "cannot create a Lua state (out of memory)";
    return result;
  }
  guard.L = L;
  lua_sethook(L, hook, LUA_MASKCOUNT, kHookEvery);

  static std::ostream null_stream(nullptr);
  open_versor(L, o.out ? *o.out : null_stream);
  Session& s = session(L);
  s.budget = result.budget;
  namespace fs = std::filesystem;
  s.options = &o;
  s.result = &result;
  s.define_used.assign(o.defines.size(), false);
  s.script_dir = fs::absolute(o.script).parent_path();
  s.import_roots.push_back(fs::weakly_canonical(s.script_dir));
  for (const fs::path& dir : o.import_roots) s.import_roots.push_back(fs::weakly_canonical(dir));
  s.allow_absolute_imports = !o.import_roots.empty();

  lua_pushcfunction(L, message_handler);
  const int handler = lua_gettop(L);
  const std::string chunk = o.script.string();
  const int status = luaL_loadfilex(L, chunk.c_str(), "t");
  if (status == LUA_OK && lua_pcall(L, 0, LUA_MULTRET, handler) == LUA_OK && guard.hit.empty()) {
    result.ok = true;
  } else {
    result.error = !guard.hit.empty()    ? guard.hit
                   : lua_tostring(L, -1) ? lua_tostring(L, -1)
                                         : "the script failed";
    // Load errors other than syntax errors ("attempt to load a binary
    // chunk") do not name the file.
    if (status != LUA_OK && result.error.rfind(chunk, 0) != 0)
      result.error = chunk + ": " + result.error;
    return result;
  }
  // The script is done: lift the instruction and depth limits for the
  // runner's own calls (the time limit still holds for evaluation).
  lua_sethook(L, nullptr, 0, 0);

  for (const std::string& where : s.push_sites) {
    result.error += (result.error.empty() ? "" : "\n") + where + " push() without a matching pop()";
  }
  for (std::size_t i = 0; i < o.defines.size(); ++i) {
    if (s.define_used[i]) continue;
    std::string known;
    for (const Param& p : result.params) known += (known.empty() ? "" : ", ") + p.name;
    result.error +=
        (result.error.empty() ? "" : "\n") + std::string("-D ") + o.defines[i].name + ": " + chunk +
        " has no parameter '" + o.defines[i].name + "' (" +
        (known.empty() ? std::string("it calls no param()") : "its parameters: " + known) + ")";
  }
  if (const std::string bad = collect(L, handler + 1, result.shapes); !bad.empty())
    result.error += (result.error.empty() ? "" : "\n") + chunk + ": " + bad;
  result.ok = result.error.empty();
  return result;
}

}  // namespace versor::lua
