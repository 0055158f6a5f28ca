#include "script.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <mutex>
#include <new>
#include <ostream>
#include <set>
#include <string>
#include <string_view>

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
  std::size_t printed = 0;             // bytes print() wrote
  std::string hit;                     // the first limit reached, with its place: it outlives pcall
  GeometryMemory* geometry = nullptr;  // the run's shapes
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

// Bytes as the MiB a flag took: "0.01 MiB", "16 MiB".
std::string mib_text(std::size_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g MiB", static_cast<double>(bytes) / (1 << 20));
  return text;
}

// The state's Guard, or null for a state run_script did not make.
Guard* guard_of(lua_State* L) {
  void* ud = nullptr;
  return lua_getallocf(L, &ud) == allocate ? static_cast<Guard*>(ud) : nullptr;
}

}  // namespace

void pace_collector(lua_State* L) {
  const Guard* g = guard_of(L);
  if (!g || !g->geometry) return;
  std::atomic<std::size_t>& made = g->geometry->made;
  if (made.load(std::memory_order_relaxed) < (std::size_t{1} << 16)) return;
  const std::size_t kib = std::min<std::size_t>(made.exchange(0) >> 10, std::size_t{1} << 20);
  lua_gc(L, LUA_GCSTEP, static_cast<int>(kib));
}

namespace {

// Lua's print, writing to the session's stream, at most limits.printed
// bytes a run: a line that would pass the limit is not written.
int print(lua_State* L) {
  std::ostream& out = *session(L).out;
  Guard* g = guard_of(L);
  const int n = lua_gettop(L);
  std::size_t total = n > 0 ? static_cast<std::size_t>(n) : 1;  // tabs and the newline
  luaL_checkstack(L, n, "too many arguments to print");
  for (int i = 1; i <= n; ++i) {
    std::size_t len;
    luaL_tolstring(L, i, &len);  // left on the stack, above the arguments
    total += len;
  }
  if (g && total > g->limits.printed - std::min(g->printed, g->limits.printed)) {
    raise_limit(L, *g, limit_text("print output", mib_text(g->limits.printed), "--max-print"));
  }
  if (g) g->printed += total;
  for (int i = 1; i <= n; ++i) {
    std::size_t len;
    const char* s = lua_tolstring(L, n + i, &len);
    if (i > 1) out << '\t';
    out.write(s, static_cast<std::streamsize>(len));
  }
  out << '\n';
  return 0;
}

}  // namespace

void poll_time_limit(lua_State* L) {
  Guard* g = guard_of(L);
  if (g && Clock::now() > g->deadline)
    raise_limit(L, *g,
                limit_text("time", format_number(g->limits.seconds) + " s", "--max-seconds"));
}

namespace {

// setmetatable, refusing a __gc field: Lua runs finalizers with hooks off
// (and at lua_close, after the script), where no limit could stop one that
// loops.
int safe_setmetatable(lua_State* L) {
  if (lua_type(L, 2) == LUA_TTABLE) {
    lua_pushliteral(L, "__gc");
    const bool has_gc = lua_rawget(L, 2) != LUA_TNIL;
    lua_pop(L, 1);
    if (has_gc) {
      luaL_where(L, 1);
      lua_pushliteral(L,
                      "setmetatable: a metatable with __gc is not allowed (finalizers run "
                      "outside the script's limits)");
      lua_concat(L, 2);
      return lua_error(L);
    }
  }
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, lua_gettop(L) - 1, LUA_MULTRET);
  return lua_gettop(L);
}

// As lua.c's msghandler: a message plus a traceback.
int message_handler(lua_State* L) {
  const char* msg = lua_tostring(L, 1);
  if (msg == nullptr) {
    if (luaL_callmeta(L, 1, "__tostring") && lua_type(L, -1) == LUA_TSTRING) return 1;
    msg = lua_pushfstring(L, "(error object is a %s value)", luaL_typename(L, 1));
  }
  {
    // "attempt to call a nil value (global 'cirle')": name the globals that exist nearby.
    const std::string_view text(msg);
    const std::string_view mark = "(global '";
    const auto at = text.find(mark);
    const auto close = at == std::string_view::npos ? at : text.find('\'', at + mark.size());
    if (close != std::string_view::npos && text.find("nil value") != std::string_view::npos) {
      const std::string name(text.substr(at + mark.size(), close - at - mark.size()));
      lua_pushglobaltable(L);
      const std::string hint = did_you_mean(name, string_keys(L, -1));
      lua_pop(L, 1);
      if (!hint.empty()) {
        const std::size_t end = std::min(close + 2, text.size());
        const std::string with =
            std::string(text.substr(0, end)) + hint + std::string(text.substr(end));
        msg = lua_pushlstring(L, with.data(), with.size());
      }
    }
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

// Protected, under the hook: the values the chunk returned (the whole
// stack) as a list of {name or false, shape, which value, 0 for a named
// field and 1 for the array part}. Only Lua values live here, as a
// metamethod (__len, __index, a key's __tostring) may raise an error or run
// into a limit; the first upvalue is the chunk's name, for messages.
int gather(lua_State* L) {
  const int top = lua_gettop(L);
  const char* chunk = lua_tostring(L, lua_upvalueindex(1));
  lua_createtable(L, top, 0);
  const int out = top + 1;
  lua_Integer count = 0;
  // Appends {name at name_index (0: false), the shape at shape_index, i,
  // part}; both indices absolute.
  auto add = [&](int name_index, int shape_index, int i, int part) {
    lua_createtable(L, 4, 0);
    if (name_index) {
      lua_pushvalue(L, name_index);
    } else {
      lua_pushboolean(L, 0);
    }
    lua_rawseti(L, -2, 1);
    lua_pushvalue(L, shape_index);
    lua_rawseti(L, -2, 2);
    lua_pushinteger(L, i);
    lua_rawseti(L, -2, 3);
    lua_pushinteger(L, part);
    lua_rawseti(L, -2, 4);
    lua_rawseti(L, out, ++count);
  };
  for (int i = 1; i <= top; ++i) {
    if (lua_isnil(L, i) && top == 1) break;
    if (test<Shape>(L, i)) {
      add(0, i, i, 1);
      continue;
    }
    if (!lua_istable(L, i)) {
      return luaL_error(
          L, "%s: the script returned a %s where a shape or a table of shapes was expected", chunk,
          luaL_typename(L, i));
    }
    // Named fields (sorted by name later), then the array part in order.
    lua_pushnil(L);
    while (lua_next(L, i) != 0) {
      const bool shape = test<Shape>(L, -1) != nullptr;
      const bool key_is_name = lua_type(L, -2) == LUA_TSTRING;
      if (!shape || (!key_is_name && !lua_isinteger(L, -2))) {
        const char* type = luaL_typename(L, -1);
        lua_pushvalue(L, -2);
        const char* key = luaL_tolstring(L, -1, nullptr);
        return luaL_error(L, "%s: the returned table holds a %s at [%s], not a shape", chunk, type,
                          key);
      }
      if (key_is_name) add(lua_gettop(L) - 1, lua_gettop(L), i, 0);
      lua_pop(L, 1);
    }
    const lua_Integer n = luaL_len(L, i);
    const Guard& g = *guard_of(L);  // gather runs in run_script's state only
    for (lua_Integer k = 1; k <= n; ++k) {
      // A huge length with a table __index runs no instruction the hook sees.
      if ((k & 4095) == 0 && Clock::now() > g.deadline) {
        {  // the string is gone before lua_error unwinds
          const std::string text =
              std::string(chunk) + ": " +
              limit_text("time", format_number(g.limits.seconds) + " s", "--max-seconds");
          lua_pushlstring(L, text.data(), text.size());
        }
        return lua_error(L);
      }
      lua_geti(L, i, k);
      if (test<Shape>(L, -1)) add(0, lua_gettop(L), i, 1);
      lua_pop(L, 1);
    }
  }
  return 1;
}

// The list gather() left at the top of the stack, as named shapes.
void named_shapes(lua_State* L, std::vector<NamedShape>& out) {
  struct Item {
    lua_Integer value, part;
    std::string name;
    Shape shape;
  };
  std::vector<Item> items;
  const int list = lua_gettop(L);
  for (lua_Integer k = 1; lua_rawgeti(L, list, k) == LUA_TTABLE; ++k) {
    const int item = lua_gettop(L);
    lua_rawgeti(L, item, 1);
    lua_rawgeti(L, item, 2);
    lua_rawgeti(L, item, 3);
    lua_rawgeti(L, item, 4);
    const char* name = lua_type(L, item + 1) == LUA_TSTRING ? lua_tostring(L, item + 1) : "";
    items.push_back(
        {lua_tointeger(L, item + 3), lua_tointeger(L, item + 4), name, *test<Shape>(L, item + 2)});
    lua_settop(L, item - 1);
  }
  lua_settop(L, list - 1);
  std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) {
    if (a.value != b.value) return a.value < b.value;
    if (a.part != b.part) return a.part < b.part;
    return a.part == 0 && a.name < b.name;
  });
  for (Item& it : items) {
    std::string name = it.name.empty() ? it.shape.name() : std::move(it.name);
    out.push_back({name.empty() ? name : file_safe(std::move(name)), std::move(it.shape)});
  }
  // Unnamed shapes among several: "part1", "part2", ... by position.
  if (out.size() > 1) {
    for (std::size_t k = 0; k < out.size(); ++k) {
      if (out[k].name.empty()) out[k].name = "part" + std::to_string(k + 1);
    }
  }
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
  open_patterns(L);
  lua_register(L, "print", guarded<print>);
  lua_getglobal(L, "setmetatable");
  lua_pushcclosure(L, safe_setmetatable, 1);
  lua_setglobal(L, "setmetatable");
  // 3. The API, one part each; every part makes its own metatables once.
  open_math(L);
  open_shapes(L);
  open_script(L);
  open_testing(L);
  open_require(L);
  open_text(L);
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
  result.budget.max_geometry = o.limits.geometry;  // what a boolean places, too
  result.budget.geometry_hint = "raise it with --max-geometry";
  result.budget.engine = o.limits.engine;
  result.budget.progress = o.progress;
  // Notes (an engine's fallback) go to standard error, each once a run.
  result.budget.notes = [seen = std::make_shared<NoteLog>(o.err)](const std::string& line) {
    seen->write(line);
  };
  // The script's shapes count against --max-geometry while it runs.
  auto geometry = std::make_shared<GeometryMemory>();
  geometry->limit = o.limits.geometry;
  geometry->hint = "raise it with --max-geometry";
  const GeometryScope counting(geometry);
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
  guard.geometry = geometry.get();
  lua_sethook(L, hook, LUA_MASKCOUNT, kHookEvery);
  // Shapes the script let go of are freed before the geometry limit refuses
  // a new one; never after the state is closed.
  geometry->reclaim = [L] { lua_gc(L, LUA_GCCOLLECT); };
  struct Unhook {
    GeometryMemory& g;
    ~Unhook() { g.reclaim = nullptr; }
  } unhook{*geometry};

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
  set_module_roots(s, o.script, o.module_roots);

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
  // The script is done; collecting what it returned may still run its Lua
  // code (metamethods), under the same hook and budget, protected.
  const int returned = lua_gettop(L) - handler;
  lua_pushstring(L, chunk.c_str());
  lua_pushcclosure(L, gather, 1);
  lua_insert(L, handler + 1);
  if (lua_pcall(L, returned, 1, handler) != LUA_OK || !guard.hit.empty()) {
    result.ok = false;
    result.error = !guard.hit.empty()    ? guard.hit
                   : lua_tostring(L, -1) ? lua_tostring(L, -1)
                                         : "collecting the returned shapes failed";
    return result;
  }
  named_shapes(L, result.shapes);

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
  result.ok = result.error.empty();
  return result;
}

}  // namespace versor::lua
