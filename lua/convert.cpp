#include "convert.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace versor::lua {

bool is_vector(lua_State* L, int idx) {
  if (!lua_istable(L, idx)) return false;
  const lua_Integer n = luaL_len(L, idx);
  return n == 2 || n == 3;
}

namespace {

// {x, y[, z]} at idx into v; on failure the reason is pushed and false returned.
bool read_vec3(lua_State* L, int idx, Vec3& v) {
  idx = lua_absindex(L, idx);
  if (!lua_istable(L, idx)) {
    lua_pushfstring(L, "vector {x, y, z} expected, got %s", luaL_typename(L, idx));
    return false;
  }
  const lua_Integer n = luaL_len(L, idx);
  if (n != 2 && n != 3) {
    lua_pushfstring(L, "vector {x, y, z} expected, got a table of %d values", static_cast<int>(n));
    return false;
  }
  v = {};
  for (int i = 0; i < n; ++i) {
    if (lua_geti(L, idx, i + 1) != LUA_TNUMBER) {
      const char* type = luaL_typename(L, -1);
      lua_pop(L, 1);
      lua_pushfstring(L, "vector component %d must be a number, got %s", i + 1, type);
      return false;
    }
    v[i] = lua_tonumber(L, -1);
    lua_pop(L, 1);
  }
  return true;
}

}  // namespace

std::string call_site(lua_State* L) {
  lua_Debug ar;
  for (int level = 0; lua_getstack(L, level, &ar); ++level) {
    if (lua_getinfo(L, "Sl", &ar) && ar.currentline > 0)
      return std::string(ar.short_src) + ":" + std::to_string(ar.currentline);
  }
  return {};
}

// Pushes "file.lua:12: <what> has no field or method 'key' (did you mean ...?)".
void push_no_field(lua_State* L, const std::string& what, const std::vector<std::string>& names) {
  const char* key = luaL_tolstring(L, 2, nullptr);
  luaL_where(L, 1);
  const std::string message = std::string(lua_tostring(L, -1)) + what +
                              " has no field or method '" + key + "'" + did_you_mean(key, names);
  lua_pop(L, 2);
  lua_pushlstring(L, message.data(), message.size());
}

int no_field(lua_State* L, const std::string& what, const std::vector<std::string>& names) {
  push_no_field(L, what, names);
  return lua_error(L);  // (push_no_field's strings are gone: nothing to unwind)
}

namespace {

// Optimal string alignment distance (Levenshtein plus swapping two
// neighbours), case-insensitive: "cirlce" is 1 from "circle".
std::size_t edit_distance(std::string_view a, std::string_view b) {
  auto low = [](char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); };
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = low(a[i - 1]) == low(b[j - 1]) ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && low(a[i - 1]) == low(b[j - 2]) && low(a[i - 2]) == low(b[j - 1]))
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[a.size()][b.size()];
}

}  // namespace

std::string did_you_mean(std::string_view word, const std::vector<std::string>& names) {
  if (word.empty() || word.size() > 64) return {};
  // Up to a third of the word may be wrong (at least 1, at most 3 edits).
  const std::size_t allowed = std::clamp<std::size_t>(word.size() / 3, 1, 3);
  std::size_t best = allowed + 1;
  std::vector<std::string> found;
  for (const std::string& name : names) {
    if (name == word || name.size() > word.size() + allowed + 1) continue;
    const std::size_t d = edit_distance(word, name);
    if (d < best) {
      best = d;
      found.clear();
    }
    if (d == best && std::find(found.begin(), found.end(), name) == found.end())
      found.push_back(name);
  }
  if (found.empty()) return {};
  std::sort(found.begin(), found.end());
  if (found.size() > 3) found.resize(3);
  std::string out = " (did you mean ";
  for (std::size_t i = 0; i < found.size(); ++i)
    out += (i ? i + 1 == found.size() ? " or '" : ", '" : "'") + found[i] + "'";
  return out + "?)";
}

std::vector<std::string> string_keys(lua_State* L, int idx) {
  idx = lua_absindex(L, idx);
  std::vector<std::string> names;
  if (!lua_istable(L, idx)) return names;
  lua_pushnil(L);
  while (lua_next(L, idx) != 0) {
    if (lua_type(L, -2) == LUA_TSTRING) names.emplace_back(lua_tostring(L, -2));
    lua_pop(L, 1);
  }
  return names;
}

int method_of(lua_State* L, const std::string& what) {
  if (lua_type(L, 2) == LUA_TSTRING &&
      lua_getfield(L, lua_upvalueindex(1), lua_tostring(L, 2)) != LUA_TNIL)
    return 1;
  {
    const std::vector<std::string> names = string_keys(L, lua_upvalueindex(1));
    push_no_field(L, what, names);
  }  // the names are freed before Lua unwinds
  return lua_error(L);
}

void push(lua_State* L, Shape s) {
  if (s.site().empty()) s = s.with_site(call_site(L));
  push<Shape>(L, std::move(s));
}

Vec3 check_vec3(lua_State* L, int idx) {
  Vec3 v;
  if (!read_vec3(L, idx, v)) luaL_argerror(L, lua_absindex(L, idx), lua_tostring(L, -1));
  return v;
}

void push_vec3(lua_State* L, Vec3 v) {
  lua_createtable(L, 3, 0);
  for (int i = 0; i < 3; ++i) {
    lua_pushnumber(L, v[i]);
    lua_rawseti(L, -2, i + 1);
  }
}

Vec3 check_vec3_args(lua_State* L, int idx) {
  if (lua_istable(L, idx)) return check_vec3(L, idx);
  return {luaL_checknumber(L, idx), luaL_checknumber(L, idx + 1), luaL_optnumber(L, idx + 2, 0)};
}

Vec3 check_scale_args(lua_State* L, int idx) {
  if (lua_istable(L, idx)) {
    Vec3 v = check_vec3(L, idx);
    if (luaL_len(L, idx) == 2) v.z = 1;
    return v;
  }
  const double x = luaL_checknumber(L, idx);
  if (lua_isnoneornil(L, idx + 1)) return {x, x, x};
  return {x, luaL_checknumber(L, idx + 1), luaL_optnumber(L, idx + 2, 1)};
}

void check_keys(lua_State* L, int idx, std::initializer_list<const char*> known, int positional) {
  idx = lua_absindex(L, idx);
  lua_pushnil(L);
  while (lua_next(L, idx) != 0) {
    lua_pop(L, 1);  // value
    bool ok = false;
    if (lua_type(L, -1) == LUA_TSTRING) {
      const char* key = lua_tostring(L, -1);
      for (const char* k : known) ok = ok || std::string(key) == k;
      if (!ok) {
        std::string expected;
        for (const char* k : known) expected += (expected.empty() ? "" : ", ") + std::string(k);
        luaL_argerror(
            L, idx,
            lua_pushfstring(L, "unknown argument '%s'; expected %s", key, expected.c_str()));
      }
    } else if (lua_isinteger(L, -1)) {
      const lua_Integer i = lua_tointeger(L, -1);
      ok = i >= 1 && i <= positional;
      if (!ok) {
        luaL_argerror(L, idx,
                      lua_pushfstring(L, "unexpected positional value #%d", static_cast<int>(i)));
      }
    } else {
      luaL_argerror(L, idx, "argument table keys must be names");
    }
  }
}

int get_arg(lua_State* L, int idx, const char* key, int position) {
  const int t = lua_getfield(L, idx, key);
  if (t != LUA_TNIL || position <= 0) return t;
  lua_pop(L, 1);
  return lua_geti(L, idx, position);
}

ArgTable::ArgTable(lua_State* L, int idx, std::initializer_list<const char*> known, int positional)
    : L_(L), idx_(lua_absindex(L, idx)) {
  luaL_checktype(L, idx_, LUA_TTABLE);
  check_keys(L, idx_, known, positional);
}

int ArgTable::push(const char* key, int position) const {
  return get_arg(L_, idx_, key, position);
}

bool ArgTable::has(const char* key, int position) const {
  const bool present = push(key, position) != LUA_TNIL;
  lua_pop(L_, 1);
  return present;
}

std::optional<double> ArgTable::number(const char* key, int position) const {
  const int t = push(key, position);
  std::optional<double> v;
  if (t == LUA_TNUMBER) {
    v = lua_tonumber(L_, -1);
  } else if (t != LUA_TNIL) {
    luaL_argerror(L_, idx_,
                  lua_pushfstring(L_, "%s must be a number, got %s", key, luaL_typename(L_, -1)));
  }
  lua_pop(L_, 1);
  return v;
}

std::optional<int> ArgTable::integer(const char* key) const {
  const std::optional<double> v = number(key);
  if (!v) return std::nullopt;
  if (*v != std::floor(*v))
    luaL_argerror(L_, idx_, lua_pushfstring(L_, "%s must be a whole number", key));
  constexpr double lo = std::numeric_limits<int>::min(), hi = std::numeric_limits<int>::max();
  return *v <= lo   ? std::numeric_limits<int>::min()
         : *v >= hi ? std::numeric_limits<int>::max()
                    : static_cast<int>(*v);
}

std::optional<std::size_t> ArgTable::count(const char* key) const {
  const std::optional<double> v = number(key);
  if (!v) return std::nullopt;
  if (*v != std::floor(*v) || *v < 0) {
    luaL_argerror(L_, idx_, lua_pushfstring(L_, "%s must be a whole number >= 0", key));
  }
  constexpr double hi = static_cast<double>(std::numeric_limits<std::size_t>::max());
  return *v >= hi ? std::numeric_limits<std::size_t>::max() : static_cast<std::size_t>(*v);
}

std::optional<bool> ArgTable::boolean(const char* key) const {
  const int t = push(key);
  std::optional<bool> v;
  if (t == LUA_TBOOLEAN) {
    v = lua_toboolean(L_, -1);
  } else if (t != LUA_TNIL) {
    luaL_argerror(
        L_, idx_,
        lua_pushfstring(L_, "%s must be true or false, got %s", key, luaL_typename(L_, -1)));
  }
  lua_pop(L_, 1);
  return v;
}

std::optional<Vec3> ArgTable::vec3(const char* key, int position) const {
  const int t = push(key, position);
  std::optional<Vec3> v;
  if (t != LUA_TNIL) {
    Vec3 value;
    if (!read_vec3(L_, -1, value)) {
      luaL_argerror(L_, idx_, lua_pushfstring(L_, "%s: %s", key, lua_tostring(L_, -1)));
    }
    v = value;
  }
  lua_pop(L_, 1);
  return v;
}

std::optional<std::string> ArgTable::string(const char* key) const {
  const int t = push(key);
  std::optional<std::string> v;
  if (t == LUA_TSTRING) {
    v = lua_tostring(L_, -1);
  } else if (t != LUA_TNIL) {
    luaL_argerror(L_, idx_,
                  lua_pushfstring(L_, "%s must be a string, got %s", key, luaL_typename(L_, -1)));
  }
  lua_pop(L_, 1);
  return v;
}

}  // namespace versor::lua
