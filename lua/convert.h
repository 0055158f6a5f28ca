// Conversions between Lua values and kernel values, and the one wrapper every
// lua_CFunction goes through. No geometry and no validation rules live here:
// those are the kernel's; this layer only converts types and reports caller
// mistakes in Lua's own words ("bad argument #1 to 'cube' (...)").
#pragma once

#include <lua.hpp>

#include <exception>
#include <initializer_list>
#include <new>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <versor/affine.h>
#include <versor/error.h>
#include <versor/quaternion.h>
#include <versor/shape.h>
#include <versor/vec.h>

namespace versor::lua {

// ---- the wrapper ------------------------------------------------------------

// Lua sees a shape as a few bytes, so it would collect the shapes a script
// dropped rarely, and their booleans' results with them: a step of
// collection as if the results evaluated since the last call had been
// allocated by Lua (GeometryMemory::made). `s = s - c; s:volume()` two
// hundred times kept every step's result (script.cpp).
void pace_collector(lua_State* L);

// Runs F; a C++ exception it throws (the kernel's Error, bad_alloc, ...) is
// caught, its message is moved onto the Lua stack with the caller's position,
// the C++ scope is left, and only then is the Lua error raised. Lua's own
// errors (luaL_check*) pass through untouched.
// A kernel Error is worded by located() from the calling line, so geometry
// made earlier and evaluated now also names the line that made it.
// After F, the collector is paced by the booleans F evaluated.
template <lua_CFunction F>
int guarded(lua_State* L) {
  {
    std::string message;
    std::optional<Error> error;
    try {
      const int results = F(L);
      pace_collector(L);
      return results;
    } catch (const std::bad_alloc&) {
      message = "out of memory";
    } catch (const Error& e) {
      error = e;
    } catch (const std::exception& e) {
      message = e.what();
    }
    luaL_where(L, 1);  // "file.lua:12: "
    if (error) {
      std::string where = lua_tostring(L, -1);
      lua_pop(L, 1);
      while (!where.empty() && (where.back() == ' ' || where.back() == ':')) where.pop_back();
      message = located(*error, where);
      lua_pushlstring(L, message.data(), message.size());
    } else {
      lua_pushlstring(L, message.data(), message.size());
      lua_concat(L, 2);
    }
  }  // the message strings are destroyed here, before Lua unwinds
  return lua_error(L);
}

// ---- userdata ---------------------------------------------------------------

// The metatable name of each bound kernel type.
template <class T>
struct Bound;
template <>
struct Bound<Shape> {
  static constexpr const char* name = "versor.Shape";
};
template <>
struct Bound<Transform> {
  static constexpr const char* name = "versor.Transform";
};
template <>
struct Bound<Quat> {
  static constexpr const char* name = "versor.Quat";
};
template <>
struct Bound<Affine> {
  static constexpr const char* name = "versor.Matrix";
};

// The registry key of each bound type's metatable (its address), so that the
// hot paths compare metatables without building a string key each time.
template <class T>
struct MetaKey {
  static inline const char tag = 0;
};

// A userdata holds an optional value: __close and __gc empty it, and a use
// after __close is an error rather than a crash.
template <class T>
using Slot = std::optional<T>;

// Constructs the value fully, then attaches the metatable (made once, at
// registration).
template <class T>
void push(lua_State* L, T value) {
  void* mem = lua_newuserdatauv(L, sizeof(Slot<T>), 0);
  new (mem) Slot<T>(std::move(value));
  lua_rawgetp(L, LUA_REGISTRYINDEX, &MetaKey<T>::tag);
  lua_setmetatable(L, -2);
}

// "file.lua:12" of the innermost running Lua function that has a line, or ""
// (the line a script called the current C function from).
std::string call_site(lua_State* L);

// Shapes enter Lua here: one without a site was made by the current call,
// and gets the calling line as its site (Shape::with_site), so that errors
// found later name it; a shape that has a site keeps it.
void push(lua_State* L, Shape s);

// The slot at idx when it is a userdata of type T, else nullptr (as
// luaL_testudata, without the string lookup).
template <class T>
Slot<T>* slot_of(lua_State* L, int idx) {
  void* p = lua_touserdata(L, idx);
  if (!p || !lua_getmetatable(L, idx)) return nullptr;
  lua_rawgetp(L, LUA_REGISTRYINDEX, &MetaKey<T>::tag);
  const bool same = lua_rawequal(L, -1, -2);
  lua_pop(L, 2);
  return same ? static_cast<Slot<T>*>(p) : nullptr;
}

// The one checked accessor for every typed argument.
template <class T>
const T& check(lua_State* L, int idx) {
  Slot<T>* slot = slot_of<T>(L, idx);
  if (!slot) luaL_typeerror(L, idx, Bound<T>::name);
  if (!slot->has_value()) luaL_argerror(L, idx, "value was closed");
  return **slot;
}

template <class T>
const T* test(lua_State* L, int idx) {
  Slot<T>* slot = slot_of<T>(L, idx);
  return slot && slot->has_value() ? &**slot : nullptr;
}

// __gc and __close: run the destructor once.
template <class T>
int release(lua_State* L) {
  if (Slot<T>* slot = slot_of<T>(L, 1)) slot->reset();
  return 0;
}

// The one policy for a key that a bound value does not have: raises
// "<what> has no field or method '<key>'" (the key at index 2). Every
// __index ends here after its fields and methods.
// `names` (the fields and methods there are) gives a "did you mean" hint.
int no_field(lua_State* L, const std::string& what, const std::vector<std::string>& names = {});
// " (did you mean 'circle'?)" naming the closest of `names` to `word` (up to
// three equally close), or "" when none is close.
std::string did_you_mean(std::string_view word, const std::vector<std::string>& names);
// The string keys of the table at idx (none if it is not a table).
std::vector<std::string> string_keys(lua_State* L, int idx);
// For an __index closure made by new_metatable: pushes the method named by
// the key at index 2 from the methods table (upvalue 1) and returns 1, or
// raises no_field(what).
int method_of(lua_State* L, const std::string& what);

// Creates the metatable of T once: metamethods from `meta`, __gc/__close, and,
// when `methods` is given, __index = index(self, key) as a closure whose
// upvalue 1 is the one methods table, filled from every list in `methods`
// (fields first, then methods: method_of).
template <class T>
void new_metatable(lua_State* L, const luaL_Reg* meta,
                   std::initializer_list<const luaL_Reg*> methods = {},
                   lua_CFunction index = nullptr) {
  luaL_newmetatable(L, Bound<T>::name);  // keeps __name for Lua's messages
  lua_pushvalue(L, -1);
  lua_rawsetp(L, LUA_REGISTRYINDEX, &MetaKey<T>::tag);
  luaL_setfuncs(L, meta, 0);
  // Scripts see "locked" from getmetatable(), never the metamethods to call
  // on other values.
  lua_pushliteral(L, "locked");
  lua_setfield(L, -2, "__metatable");
  lua_pushcfunction(L, release<T>);
  lua_setfield(L, -2, "__gc");
  lua_pushcfunction(L, release<T>);
  lua_setfield(L, -2, "__close");
  if (methods.size() > 0) {
    lua_newtable(L);
    for (const luaL_Reg* list : methods) luaL_setfuncs(L, list, 0);
    lua_pushcclosure(L, index, 1);
    lua_setfield(L, -2, "__index");
  }
  lua_pop(L, 1);
}

// ---- plain values -----------------------------------------------------------

// {x, y, z} (z may be omitted: 0); raises "bad argument" otherwise.
Vec3 check_vec3(lua_State* L, int idx);
bool is_vector(lua_State* L, int idx);
void push_vec3(lua_State* L, Vec3 v);
// x, y, z as numbers starting at idx, or one {x, y, z} table at idx.
Vec3 check_vec3_args(lua_State* L, int idx);
// A number k (-> {k, k, k}), numbers x, y, z, or a table {x, y, z}.
Vec3 check_scale_args(lua_State* L, int idx);

// A table of named arguments at `idx`: unknown keys are rejected when it is
// made; each read is typed and raises Lua's "bad argument" on a wrong type.
// `position` > 0 also accepts the value at that array index (cube{10}).
class ArgTable {
 public:
  ArgTable(lua_State* L, int idx, std::initializer_list<const char*> known, int positional = 0);
  bool has(const char* key, int position = 0) const;
  std::optional<double> number(const char* key, int position = 0) const;
  // A whole number: "k must be a whole number" otherwise. Its range is the
  // kernel's to check; past int's range it saturates (no kernel range
  // reaches that far). count(): a whole number >= 0.
  std::optional<int> integer(const char* key) const;
  std::optional<std::size_t> count(const char* key) const;
  std::optional<bool> boolean(const char* key) const;
  std::optional<Vec3> vec3(const char* key, int position = 0) const;  // {x, y[, z]}
  std::optional<std::string> string(const char* key) const;
  // Pushes the raw value (or nil) and returns its type, for structured values.
  int push(const char* key, int position = 0) const;
  lua_Integer length() const { return luaL_len(L_, idx_); }
  int index() const { return idx_; }

 private:
  lua_State* L_;
  int idx_;
};

// Named arguments: raises "bad argument #idx to 'fn' (unknown argument 'k';
// expected a, b)" for a string key not in `known`, and for array entries past
// `positional`.
void check_keys(lua_State* L, int idx, std::initializer_list<const char*> known, int positional);
// t[key] (or t[position] when position > 0 and key is absent) pushed; returns its type.
int get_arg(lua_State* L, int idx, const char* key, int position = 0);

}  // namespace versor::lua
