// Shape constructors, methods, queries; the world-frame and stack forms of
// translate/rotate/scale; place().
#include <versor/eval.h>
#include <versor/mesh.h>

#include "bindings.h"
#include "convert.h"

namespace versor::lua {
namespace {

const Shape& self(lua_State* L) {
  return check<Shape>(L, 1);
}

int ret(lua_State* L, Shape s) {
  push(L, std::move(s));
  return 1;
}

// ---- constructors -------------------------------------------------------------

Vec3 size_value(lua_State* L, int idx, int arg) {
  if (lua_type(L, idx) == LUA_TNUMBER) {
    const double k = lua_tonumber(L, idx);
    return {k, k, k};
  }
  if (!is_vector(L, idx)) {
    luaL_argerror(
        L, arg,
        lua_pushfstring(L, "size must be a number or {x, y, z}, got %s", luaL_typename(L, idx)));
  }
  return check_vec3(L, idx);
}

int cube(lua_State* L) {  // cube(10) cube(10, true) cube{10, 20, 30} cube{size = ..., center = ...}
  Vec3 size{1, 1, 1};
  bool center = false;
  if (lua_istable(L, 1)) {
    check_keys(L, 1, {"size", "center"}, 3);
    const lua_Integer n = luaL_len(L, 1);
    if (lua_getfield(L, 1, "size") != LUA_TNIL) {
      if (n > 0) luaL_argerror(L, 1, "give the size either as size= or positionally, not both");
      size = size_value(L, -1, 1);
    } else if (n == 1) {
      lua_geti(L, 1, 1);
      size = size_value(L, -1, 1);
      lua_pop(L, 1);
    } else if (n == 3) {
      size = check_vec3(L, 1);
    } else if (n != 0) {
      luaL_argerror(L, 1, "size must be a number or {x, y, z}");
    }
    lua_pop(L, 1);
    get_arg(L, 1, "center");
    center =
        lua_isnil(L, -1) ? lua_toboolean(L, 2) : lua_toboolean(L, -1);  // cube({x, y, z}, true)
    lua_pop(L, 1);
  } else {
    size = size_value(L, 1, 1);
    center = lua_toboolean(L, 2);
  }
  return ret(L, Shape::cube(size, center));
}

double opt_number_field(lua_State* L, int idx, const char* key, double fallback) {
  const int t = lua_getfield(L, idx, key);
  double v = fallback;
  if (t == LUA_TNUMBER) {
    v = lua_tonumber(L, -1);
  } else if (t != LUA_TNIL) {
    luaL_argerror(L, idx,
                  lua_pushfstring(L, "%s must be a number, got %s", key, luaL_typename(L, -1)));
  }
  lua_pop(L, 1);
  return v;
}

int circle(lua_State* L) {  // circle(5) circle{r = 5, fn = 64, center = {x, y}} circle{d = 10}
  double r = 1;
  Resolution res;
  Vec2 center{};
  if (lua_istable(L, 1)) {
    check_keys(L, 1, {"r", "d", "fn", "fa", "fs", "center"}, 1);
    const bool has_r = get_arg(L, 1, "r", 1) != LUA_TNIL;
    lua_pop(L, 1);
    const bool has_d = lua_getfield(L, 1, "d") != LUA_TNIL;
    lua_pop(L, 1);
    if (has_r && has_d) luaL_argerror(L, 1, "give r or d, not both");
    if (has_d) {
      r = opt_number_field(L, 1, "d", 2) / 2;
    } else if (has_r) {
      get_arg(L, 1, "r", 1);
      r = luaL_checknumber(L, -1);
      lua_pop(L, 1);
    }
    res.fn = opt_number_field(L, 1, "fn", res.fn);
    res.fa = opt_number_field(L, 1, "fa", res.fa);
    res.fs = opt_number_field(L, 1, "fs", res.fs);
    if (lua_getfield(L, 1, "center") != LUA_TNIL) {
      const Vec3 c = check_vec3(L, -1);
      center = {c.x, c.y};
    }
    lua_pop(L, 1);
  } else {
    r = luaL_checknumber(L, 1);
  }
  return ret(L, Shape::circle(r, res, center));
}

// ---- methods --------------------------------------------------------------------

int shape_translate(lua_State* L) {
  return ret(L, self(L).translated(check_vec3_args(L, 2)));
}
int shape_rotate(lua_State* L) {
  return ret(L, self(L).rotated(check_rotation(L, 2)));
}

int shape_rotate_about(lua_State* L) {  // (angle, axis, pivot) or (quat, pivot)
  const Quat q = check_rotation(L, 2);
  const int pivot = test<Quat>(L, 2) ? 3 : 4;
  return ret(L, self(L).rotated_about(q, check_vec3(L, pivot)));
}

int shape_scale(lua_State* L) {
  return ret(L, self(L).scaled(check_scale_args(L, 2)));
}
int shape_with_center(lua_State* L) {
  return ret(L, self(L).with_center(check_vec3_args(L, 2)));
}

int shape_linear_extrude(lua_State* L) {  // (h) or {height = h, center = false}
  LinearExtrude o;
  if (lua_istable(L, 2)) {
    check_keys(L, 2, {"height", "center"}, 1);
    get_arg(L, 2, "height", 1);
    o.height = luaL_checknumber(L, -1);
    lua_pop(L, 1);
    get_arg(L, 2, "center");
    o.center = lua_toboolean(L, -1);
    lua_pop(L, 1);
  } else {
    o.height = luaL_checknumber(L, 2);
  }
  return ret(L, self(L).linear_extrude(o));
}

int shape_volume(lua_State* L) {
  lua_pushnumber(L, volume(to_mesh(self(L))));
  return 1;
}

int shape_area(lua_State* L) {
  const Shape& s = self(L);
  lua_pushnumber(L, s.dim() == Dim::Two ? area(to_polygon(s)) : area(to_mesh(s)));
  return 1;
}

int shape_bounds(lua_State* L) {
  const Box b = bounds(to_mesh(self(L)));
  lua_createtable(L, 0, 2);
  push_vec3(L, b.min);
  lua_setfield(L, -2, "min");
  push_vec3(L, b.max);
  lua_setfield(L, -2, "max");
  return 1;
}

int shape_triangles(lua_State* L) {
  lua_pushinteger(L, static_cast<lua_Integer>(to_mesh(self(L)).triangles.size()));
  return 1;
}

int shape_is_manifold(lua_State* L) {
  lua_pushboolean(L, check_manifold(to_mesh(self(L))).ok());
  return 1;
}

int shape_genus(lua_State* L) {
  const Mesh m = to_mesh(self(L));
  const ManifoldReport r = check_manifold(m);
  if (!r.ok()) throw Error(ErrorCode::Geometry, "genus needs a closed 2-manifold: " + r.describe());
  lua_pushinteger(L, genus(m));
  return 1;
}

int shape_tostring(lua_State* L) {
  lua_pushstring(L, self(L).describe().c_str());
  return 1;
}

const luaL_Reg shape_methods[] = {{"translate", guarded<shape_translate>},
                                  {"rotate", guarded<shape_rotate>},
                                  {"rotate_about", guarded<shape_rotate_about>},
                                  {"scale", guarded<shape_scale>},
                                  {"with_center", guarded<shape_with_center>},
                                  {"linear_extrude", guarded<shape_linear_extrude>},
                                  {"volume", guarded<shape_volume>},
                                  {"area", guarded<shape_area>},
                                  {"bounds", guarded<shape_bounds>},
                                  {"triangles", guarded<shape_triangles>},
                                  {"genus", guarded<shape_genus>},
                                  {"is_manifold", guarded<shape_is_manifold>},
                                  {nullptr, nullptr}};

int shape_index(lua_State* L) {  // s.transform, s:method
  const Shape& s = self(L);
  const char* key = luaL_checkstring(L, 2);
  if (std::string_view(key) == "transform") {
    push(L, s.transform());
    return 1;
  }
  lua_getfield(L, lua_upvalueindex(1), key);
  return 1;
}

int shape_newindex(lua_State* L) {
  return luaL_error(
      L, "shapes are immutable: '%s' cannot be set (transform methods return a new shape)",
      luaL_checkstring(L, 2));
}

// ---- world-frame (OpenSCAD) and stack forms ----------------------------------

// The shape argument of translate(v, s) / rotate(a, axis, s) / scale(k, s).
const Shape* trailing_shape(lua_State* L) {
  const int top = lua_gettop(L);
  return top >= 2 ? test<Shape>(L, top) : nullptr;
}

int global_translate(lua_State* L) {
  if (const Shape* s = trailing_shape(L)) return ret(L, s->then(Step::translate(check_vec3(L, 1))));
  session(L).stack.translate(check_vec3_args(L, 1));
  return 0;
}

int global_rotate(lua_State* L) {
  if (const Shape* s = trailing_shape(L)) {
    Shape copy = *s;
    lua_settop(L, lua_gettop(L) - 1);
    return ret(L, copy.then(Step::rotate(check_rotation(L, 1))));
  }
  session(L).stack.rotate(check_rotation(L, 1));
  return 0;
}

int global_scale(lua_State* L) {
  if (const Shape* s = trailing_shape(L)) {
    Shape copy = *s;
    lua_settop(L, 1);
    return ret(L, copy.then(Step::scale(check_scale_args(L, 1))));
  }
  session(L).stack.scale(check_scale_args(L, 1));
  return 0;
}

int global_place(lua_State* L) {
  return ret(L, check<Shape>(L, 1).placed(session(L).stack.current()));
}

}  // namespace

void open_shapes(lua_State* L) {
  const luaL_Reg meta[] = {{"__newindex", guarded<shape_newindex>},
                           {"__tostring", guarded<shape_tostring>},
                           {nullptr, nullptr}};
  new_metatable<Shape>(L, meta);
  luaL_getmetatable(L, Bound<Shape>::name);
  luaL_newlib(L, shape_methods);
  lua_pushcclosure(L, guarded<shape_index>, 1);
  lua_setfield(L, -2, "__index");
  lua_pop(L, 1);

  const luaL_Reg globals[] = {{"cube", guarded<cube>},
                              {"circle", guarded<circle>},
                              {"translate", guarded<global_translate>},
                              {"rotate", guarded<global_rotate>},
                              {"scale", guarded<global_scale>},
                              {"place", guarded<global_place>},
                              {nullptr, nullptr}};
  lua_pushglobaltable(L);
  luaL_setfuncs(L, globals, 0);
  lua_pop(L, 1);
}

}  // namespace versor::lua
