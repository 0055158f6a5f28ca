// quat, matrix and Transform values; the implicit matrix stack.
#include <cstring>

#include <versor/keyframes.h>

#include "bindings.h"
#include "convert.h"

namespace versor::lua {

template <>
struct Bound<Keyframes> {
  static constexpr const char* name = "versor.Keyframes";
};

namespace {

// ---- quat -------------------------------------------------------------------

int quat_axis_angle_new(lua_State* L) {  // quat.axis_angle(angle, axis)
  const double angle = luaL_checknumber(L, 1);
  push(L, Quat::from_axis_angle(check_vec3(L, 2), angle));
  return 1;
}

int quat_identity(lua_State* L) {
  push(L, Quat::identity());
  return 1;
}

int quat_slerp(lua_State* L) {
  push(L, slerp(check<Quat>(L, 1), check<Quat>(L, 2), luaL_checknumber(L, 3)));
  return 1;
}

int quat_axis_angle(lua_State* L) {  // q:axis_angle() -> degrees, {axis}
  const AxisAngle aa = check<Quat>(L, 1).axis_angle();
  lua_pushnumber(L, aa.degrees);
  push_vec3(L, aa.axis);
  return 2;
}

int quat_rotate(lua_State* L) {
  push_vec3(L, check<Quat>(L, 1).rotate(check_vec3(L, 2)));
  return 1;
}

int quat_conjugate(lua_State* L) {
  push(L, check<Quat>(L, 1).conjugate());
  return 1;
}

int quat_mul(lua_State* L) {
  push(L, compose(check<Quat>(L, 1), check<Quat>(L, 2)));
  return 1;
}

int quat_eq(lua_State* L) {
  lua_pushboolean(L, check<Quat>(L, 1) == check<Quat>(L, 2));
  return 1;
}

int quat_tostring(lua_State* L) {
  lua_pushstring(L, to_string(check<Quat>(L, 1)).c_str());
  return 1;
}

const luaL_Reg quat_methods[] = {{"axis_angle", guarded<quat_axis_angle>},
                                 {"rotate", guarded<quat_rotate>},
                                 {"conjugate", guarded<quat_conjugate>},
                                 {nullptr, nullptr}};

int quat_index(lua_State* L) {
  const Quat& q = check<Quat>(L, 1);
  const char* key = lua_type(L, 2) == LUA_TSTRING ? lua_tostring(L, 2) : "";
  const double* field = std::strcmp(key, "w") == 0   ? &q.w
                        : std::strcmp(key, "x") == 0 ? &q.x
                        : std::strcmp(key, "y") == 0 ? &q.y
                        : std::strcmp(key, "z") == 0 ? &q.z
                                                     : nullptr;
  if (field) {
    lua_pushnumber(L, *field);
    return 1;
  }
  return method_of(L, "a quat");
}

// ---- matrix -----------------------------------------------------------------

int matrix_translate(lua_State* L) {
  push(L, Affine(Step::translate(check_vec3_args(L, 1))));
  return 1;
}

int matrix_rotate(lua_State* L) {
  push(L, Affine(Step::rotate(check_rotation(L, 1))));
  return 1;
}

int matrix_scale(lua_State* L) {
  push(L, Affine(Step::scale(check_scale_args(L, 1))));
  return 1;
}

int matrix_mirror(lua_State* L) {  // matrix.mirror{nx, ny, nz}
  push(L, Affine(Step::matrix(Mat4::reflection(check_vec3_args(L, 1)))));
  return 1;
}

int matrix_new(lua_State* L) {  // matrix.new{{...}, {...}, {...}[, {0, 0, 0, 1}]}
  push(L, check_affine(L, 1));
  return 1;
}

int matrix_identity(lua_State* L) {
  push(L, Affine());
  return 1;
}

int matrix_mul(lua_State* L) {
  push(L, check<Affine>(L, 1) * check<Affine>(L, 2));
  return 1;
}

int matrix_apply(lua_State* L) {
  push_vec3(L, check<Affine>(L, 1).apply(check_vec3(L, 2)));
  return 1;
}

int matrix_inverse(lua_State* L) {
  push(L, Affine(Step::matrix(check<Affine>(L, 1).matrix().inverse())));
  return 1;
}

int matrix_tostring(lua_State* L) {
  lua_pushstring(L, to_string(check<Affine>(L, 1).matrix()).c_str());
  return 1;
}

int matrix_eq(lua_State* L) {
  lua_pushboolean(L, check<Affine>(L, 1).matrix() == check<Affine>(L, 2).matrix());
  return 1;
}

const luaL_Reg matrix_methods[] = {
    {"apply", guarded<matrix_apply>}, {"inverse", guarded<matrix_inverse>}, {nullptr, nullptr}};

int matrix_index(lua_State* L) {  // m[row] -> {a, b, c, d}; m:method
  const Mat4& m = check<Affine>(L, 1).matrix();
  if (lua_isinteger(L, 2) && lua_tointeger(L, 2) >= 1 && lua_tointeger(L, 2) <= 4) {
    const lua_Integer row = lua_tointeger(L, 2);
    lua_createtable(L, 4, 0);
    for (int j = 0; j < 4; ++j) {
      lua_pushnumber(L, m.m[row - 1][j]);
      lua_rawseti(L, -2, j + 1);
    }
    return 1;
  }
  return method_of(L, "a matrix");
}

// ---- Transform (read-only record) -------------------------------------------

int transform_matrix(lua_State* L) {
  push(L, Affine(Step::matrix(check<Transform>(L, 1).matrix())));
  return 1;
}

int transform_tostring(lua_State* L) {
  lua_pushstring(L, to_string(check<Transform>(L, 1)).c_str());
  return 1;
}

int transform_eq(lua_State* L) {
  lua_pushboolean(L, check<Transform>(L, 1) == check<Transform>(L, 2));
  return 1;
}

// A record at idx: a Transform, or a shape's record.
Transform check_record(lua_State* L, int idx) {
  if (const Shape* s = test<Shape>(L, idx)) return s->transform();
  if (const Transform* t = test<Transform>(L, idx)) return *t;
  return luaL_typeerror(L, idx, "transform record or shape"), Transform();
}

int transform_lerp(lua_State* L) {  // transform.lerp(a, b, t), a:interpolate(b, t)
  push(L, lerp(check_record(L, 1), check_record(L, 2), luaL_checknumber(L, 3)));
  return 1;
}

// transform.new{translate =, scale =, rotate =, center =}: rotate is a quat,
// {angle, {axis}} or Euler angles {x =, y =, z =}; scale a number or a vector.
int transform_new(lua_State* L) {
  if (lua_isnoneornil(L, 1)) {
    push(L, Transform());
    return 1;
  }
  const ArgTable t(L, 1, {"translate", "scale", "rotate", "center"});
  Vec3 scale{1, 1, 1};
  if (t.push("scale") != LUA_TNIL) scale = check_scale_args(L, lua_gettop(L));
  lua_pop(L, 1);
  Quat q;
  if (t.push("rotate") != LUA_TNIL) {
    const int idx = lua_gettop(L);
    if (lua_istable(L, idx) && luaL_len(L, idx) == 2) {  // {angle, {axis}}
      lua_geti(L, idx, 1);
      lua_geti(L, idx, 2);
      q = Quat::from_axis_angle(check_vec3(L, -1), luaL_checknumber(L, -2));
      lua_pop(L, 2);
    } else {
      q = check_rotation(L, idx);
    }
  }
  lua_pop(L, 1);
  push(L, Transform(t.vec3("translate").value_or(Vec3{}), scale, q,
                    t.vec3("center").value_or(Vec3{})));
  return 1;
}

// ---- keyframes ----------------------------------------------------------------

// keyframes{{t = 0, shape_or_record}, {t = 0.5, ...}, ..., smooth = false}
int keyframes_new(lua_State* L) {
  luaL_checktype(L, 1, LUA_TTABLE);
  bool smooth = false;
  lua_pushnil(L);
  while (lua_next(L, 1) != 0) {  // only the keys and smooth =
    lua_pop(L, 1);
    if (lua_type(L, -1) == LUA_TSTRING) {
      if (std::strcmp(lua_tostring(L, -1), "smooth") != 0) {
        return luaL_argerror(
            L, 1,
            lua_pushfstring(L, "unknown option '%s' (keyframes takes keys and smooth =)",
                            lua_tostring(L, -1)));
      }
    } else if (!lua_isinteger(L, -1)) {
      return luaL_argerror(L, 1, "keyframes takes a list of keys {t = ..., record} and smooth =");
    }
  }
  if (lua_getfield(L, 1, "smooth") != LUA_TNIL) {
    if (!lua_isboolean(L, -1)) return luaL_argerror(L, 1, "smooth must be true or false");
    smooth = lua_toboolean(L, -1);
  }
  lua_pop(L, 1);
  std::vector<Keyframe> keys;
  const lua_Integer n = luaL_len(L, 1);
  for (lua_Integer i = 1; i <= n; ++i) {
    if (lua_geti(L, 1, i) != LUA_TTABLE) {
      return luaL_argerror(L, 1,
                           lua_pushfstring(L, "key %d must be a table {t = time, shape or record}",
                                           static_cast<int>(i)));
    }
    const int key = lua_gettop(L);
    if (lua_getfield(L, key, "t") != LUA_TNUMBER)
      return luaL_argerror(L, 1,
                           lua_pushfstring(L, "key %d needs t = a number", static_cast<int>(i)));
    const double t = lua_tonumber(L, -1);
    lua_geti(L, key, 1);
    if (!test<Shape>(L, -1) && !test<Transform>(L, -1)) {
      return luaL_argerror(L, 1,
                           lua_pushfstring(L, "key %d needs a shape or a transform record, got %s",
                                           static_cast<int>(i), luaL_typename(L, -1)));
    }
    keys.push_back({t, check_record(L, lua_gettop(L))});
    lua_pop(L, 3);
  }
  push(L, Keyframes(std::move(keys), smooth));
  return 1;
}

int keyframes_at(lua_State* L) {
  push(L, check<Keyframes>(L, 1).at(luaL_checknumber(L, 2)));
  return 1;
}

int keyframes_tostring(lua_State* L) {
  const Keyframes& k = check<Keyframes>(L, 1);
  lua_pushfstring(L, "keyframes (%d keys%s)", static_cast<int>(k.keys().size()),
                  k.smooth() ? ", smooth" : "");
  return 1;
}

const luaL_Reg keyframes_methods[] = {{"at", guarded<keyframes_at>}, {nullptr, nullptr}};

int keyframes_index(lua_State* L) {
  return method_of(L, "keyframes");
}

int transform_index(lua_State* L) {
  const Transform& t = check<Transform>(L, 1);
  const std::string key = lua_type(L, 2) == LUA_TSTRING ? lua_tostring(L, 2) : "";
  if (key == "translate") {
    push_vec3(L, t.translation());
  } else if (key == "scale") {
    push_vec3(L, t.scale());
  } else if (key == "angle") {
    lua_pushnumber(L, t.axis_angle().degrees);
  } else if (key == "axis") {
    push_vec3(L, t.axis_angle().axis);
  } else if (key == "center") {
    push_vec3(L, t.center());
  } else if (key == "quaternion") {
    const Quat& q = t.rotation();
    lua_createtable(L, 4, 0);
    const double c[] = {q.w, q.x, q.y, q.z};
    for (int i = 0; i < 4; ++i) {
      lua_pushnumber(L, c[i]);
      lua_rawseti(L, -2, i + 1);
    }
  } else if (key == "matrix") {
    lua_pushcfunction(L, guarded<transform_matrix>);
  } else if (key == "interpolate") {
    lua_pushcfunction(L, guarded<transform_lerp>);
  } else {
    return no_field(L, "a Transform");
  }
  return 1;
}

int read_only(lua_State* L) {  // "a Transform is read-only", from the metatable's name
  const char* type = luaL_typename(L, 1);
  if (luaL_getmetafield(L, 1, "__name") == LUA_TSTRING) {
    type = lua_tostring(L, -1);
    if (std::strncmp(type, "versor.", 7) == 0) type += 7;
  }
  return luaL_error(L, "a %s is read-only ('%s' cannot be set; operations return new values)", type,
                    luaL_tolstring(L, 2, nullptr));
}

// ---- the implicit matrix stack ----------------------------------------------

int stack_push(lua_State* L) {
  Session& s = session(L);
  s.stack.push();
  luaL_where(L, 1);
  std::string where = lua_tostring(L, -1);  // "file.lua:12: "
  while (!where.empty() && where.back() == ' ') where.pop_back();
  s.push_sites.push_back(std::move(where));
  return 0;
}

int stack_pop(lua_State* L) {
  Session& s = session(L);
  if (s.stack.depth() == 0) return luaL_error(L, "pop() without a matching push()");
  s.stack.pop();
  s.push_sites.pop_back();
  return 0;
}

}  // namespace

int rotation_args(lua_State* L, int idx, Quat& q) {
  const int type = lua_type(L, idx);
  if (type == LUA_TUSERDATA) {
    q = check<Quat>(L, idx);
    return 1;
  }
  if (type == LUA_TTABLE) {  // {x =, y =, z =} or {x, y, z}: about x, then y, then z
    const ArgTable t(L, idx, {"x", "y", "z"}, 3);
    q = Quat::from_euler_xyz(
        {t.number("x", 1).value_or(0), t.number("y", 2).value_or(0), t.number("z", 3).value_or(0)});
    return 1;
  }
  const double angle = luaL_checknumber(L, idx);
  const Vec3 axis = lua_isnoneornil(L, idx + 1) ? Vec3{0, 0, 1} : check_vec3(L, idx + 1);
  q = Quat::from_axis_angle(axis, angle);
  return 2;
}

Quat check_rotation(lua_State* L, int idx) {
  Quat q;
  rotation_args(L, idx, q);
  return q;
}

Mat4 check_matrix(lua_State* L, int idx) {
  if (const Affine* a = test<Affine>(L, idx)) return a->matrix();
  if (!lua_istable(L, idx)) {
    luaL_argerror(
        L, idx, lua_pushfstring(L, "matrix or 4x4 table expected, got %s", luaL_typename(L, idx)));
  }
  const lua_Integer rows = luaL_len(L, idx);
  if (rows != 3 && rows != 4) luaL_argerror(L, idx, "a matrix table has 3 or 4 rows of 4 numbers");
  Mat4 m;
  for (int i = 0; i < rows; ++i) {
    if (lua_geti(L, idx, i + 1) != LUA_TTABLE || luaL_len(L, -1) != 4)
      luaL_argerror(L, idx, lua_pushfstring(L, "matrix row %d must hold 4 numbers", i + 1));
    for (int j = 0; j < 4; ++j) {
      if (lua_geti(L, -1, j + 1) != LUA_TNUMBER) {
        luaL_argerror(L, idx,
                      lua_pushfstring(L, "matrix entry [%d][%d] must be a number", i + 1, j + 1));
      }
      m.m[i][j] = lua_tonumber(L, -1);
      lua_pop(L, 1);
    }
    lua_pop(L, 1);
  }
  return m;
}

Affine check_affine(lua_State* L, int idx) {
  if (const Affine* a = test<Affine>(L, idx)) return *a;
  return Affine(Step::matrix(check_matrix(L, idx)));
}

void open_math(lua_State* L) {
  // quat
  const luaL_Reg quat_meta[] = {{"__mul", guarded<quat_mul>},
                                {"__newindex", guarded<read_only>},
                                {"__eq", guarded<quat_eq>},
                                {"__tostring", guarded<quat_tostring>},
                                {nullptr, nullptr}};
  new_metatable<Quat>(L, quat_meta, {quat_methods}, guarded<quat_index>);
  const luaL_Reg quat_lib[] = {{"axis_angle", guarded<quat_axis_angle_new>},
                               {"identity", guarded<quat_identity>},
                               {"slerp", guarded<quat_slerp>},
                               {nullptr, nullptr}};
  luaL_newlib(L, quat_lib);
  lua_setglobal(L, "quat");

  // matrix
  const luaL_Reg matrix_meta[] = {{"__mul", guarded<matrix_mul>},
                                  {"__newindex", guarded<read_only>},
                                  {"__eq", guarded<matrix_eq>},
                                  {"__tostring", guarded<matrix_tostring>},
                                  {nullptr, nullptr}};
  new_metatable<Affine>(L, matrix_meta, {matrix_methods}, guarded<matrix_index>);
  const luaL_Reg matrix_lib[] = {{"translate", guarded<matrix_translate>},
                                 {"rotate", guarded<matrix_rotate>},
                                 {"scale", guarded<matrix_scale>},
                                 {"identity", guarded<matrix_identity>},
                                 {"mirror", guarded<matrix_mirror>},
                                 {"new", guarded<matrix_new>},
                                 {nullptr, nullptr}};
  luaL_newlib(L, matrix_lib);
  lua_setglobal(L, "matrix");

  // Transform
  const luaL_Reg transform_meta[] = {{"__index", guarded<transform_index>},
                                     {"__newindex", guarded<read_only>},
                                     {"__eq", guarded<transform_eq>},
                                     {"__tostring", guarded<transform_tostring>},
                                     {nullptr, nullptr}};
  new_metatable<Transform>(L, transform_meta);
  const luaL_Reg transform_lib[] = {
      {"lerp", guarded<transform_lerp>}, {"new", guarded<transform_new>}, {nullptr, nullptr}};
  luaL_newlib(L, transform_lib);
  lua_setglobal(L, "transform");

  const luaL_Reg keyframes_meta[] = {{"__newindex", guarded<read_only>},
                                     {"__tostring", guarded<keyframes_tostring>},
                                     {nullptr, nullptr}};
  new_metatable<Keyframes>(L, keyframes_meta, {keyframes_methods}, guarded<keyframes_index>);
  lua_register(L, "keyframes", guarded<keyframes_new>);

  lua_register(L, "push", guarded<stack_push>);
  lua_register(L, "pop", guarded<stack_pop>);
}

}  // namespace versor::lua
