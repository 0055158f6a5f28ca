// Shape constructors, methods, queries; the world-frame and stack forms of
// translate/rotate/scale; place().
#include <versor/color.h>
#include <versor/eval.h>
#include <versor/io.h>
#include <versor/mesh.h>
#include <versor/outline.h>
#include <versor/paths.h>
#include <versor/printable.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <vector>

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

}  // namespace

Resolution resolution(lua_State* L, const ArgTable* t) {
  Resolution r = session(L).defaults;
  if (t) {
    if (auto v = t->number("fn")) r.fn = *v;
    if (auto v = t->number("fa")) r.fa = *v;
    if (auto v = t->number("fs")) r.fs = *v;
    if (auto v = t->number("tol")) r.tol = *v;
  }
  return r;
}

namespace {

Vec3 size_value(lua_State* L, int idx, int arg) {
  if (lua_type(L, idx) == LUA_TNUMBER) {
    const double k = lua_tonumber(L, idx);
    return {k, k, k};
  }
  if (!is_vector(L, idx)) {
    luaL_argerror(
        L, arg,
        lua_pushfstring(L, "size must be a number or a vector, got %s", luaL_typename(L, idx)));
  }
  return check_vec3(L, idx);
}

// The size of cube/square: a number, a vector, size = either, or the array
// part of the table itself ({x, y, z}).
Vec3 size_arg(lua_State* L, const ArgTable& t, int components) {
  const lua_Integer n = t.length();
  if (t.push("size") != LUA_TNIL) {
    if (n > 0)
      luaL_argerror(L, t.index(), "give the size either as size = or positionally, not both");
    const Vec3 v = size_value(L, -1, t.index());
    lua_pop(L, 1);
    return v;
  }
  lua_pop(L, 1);
  if (n == 1) {
    lua_geti(L, t.index(), 1);
    const Vec3 v = size_value(L, -1, t.index());
    lua_pop(L, 1);
    return v;
  }
  if (n == components) return check_vec3(L, t.index());
  if (n == 0) return {1, 1, 1};
  luaL_argerror(L, t.index(), "size must be a number or a vector");
  return {};
}

int cube(lua_State* L) {  // cube(10) cube(10, true) cube{10, 20, 30} cube{size =, center =}
  if (!lua_istable(L, 1)) return ret(L, Shape::cube(size_value(L, 1, 1), lua_toboolean(L, 2)));
  const ArgTable t(L, 1, {"size", "center"}, 3);
  const Vec3 size = size_arg(L, t, 3);
  return ret(L, Shape::cube(size, t.boolean("center").value_or(lua_toboolean(L, 2))));
}

int square(lua_State* L) {  // square(10) square{20, 10} square{size = {20, 10}, center = true}
  Vec3 size;
  bool center;
  if (!lua_istable(L, 1)) {
    size = size_value(L, 1, 1);
    center = lua_toboolean(L, 2);
  } else {
    const ArgTable t(L, 1, {"size", "center"}, 2);
    size = size_arg(L, t, 2);
    center = t.boolean("center").value_or(lua_toboolean(L, 2));
  }
  return ret(L, Shape::square({size.x, size.y}, center));
}

// r from r = / d = / the first positional entry, or a plain number argument.
double radius_arg(lua_State* L, const ArgTable* t, double fallback) {
  if (!t) return luaL_checknumber(L, 1);
  const auto r = t->number("r", 1), d = t->number("d");
  if (r && d) luaL_argerror(L, t->index(), "give r or d, not both");
  return d ? *d / 2 : r.value_or(fallback);
}

int circle(lua_State* L) {  // circle(5) circle{r =, d =, fn =, fa =, fs =, tol =, center =, fit =}
  if (!lua_istable(L, 1))
    return ret(L, Shape::circle(luaL_checknumber(L, 1), resolution(L, nullptr)));
  const ArgTable t(L, 1, {"r", "d", "fn", "fa", "fs", "tol", "center", "fit"}, 1);
  Fit fit = Fit::Inner;
  if (auto f = t.string("fit")) {
    if (*f == "outer") {
      fit = Fit::Outer;
    } else if (*f != "inner") {
      luaL_argerror(
          L, 1, lua_pushfstring(L, "fit must be \"inner\" or \"outer\", got \"%s\"", f->c_str()));
    }
  }
  const Vec3 c = t.vec3("center").value_or(Vec3{});
  return ret(L, Shape::circle(radius_arg(L, &t, 1), resolution(L, &t), {c.x, c.y}, fit));
}

int sphere(lua_State* L) {  // sphere(5) sphere{r =, d =, fn =, ...}
  if (!lua_istable(L, 1))
    return ret(L, Shape::sphere(luaL_checknumber(L, 1), resolution(L, nullptr)));
  const ArgTable t(L, 1, {"r", "d", "fn", "fa", "fs", "tol"}, 1);
  return ret(L, Shape::sphere(radius_arg(L, &t, 1), resolution(L, &t)));
}

int cylinder(
    lua_State* L) {  // cylinder(h, r) cylinder{h =, r =, r1 =, r2 =, d =, d1 =, d2 =, center =}
  if (!lua_istable(L, 1)) {
    const double h = luaL_checknumber(L, 1), r1 = luaL_optnumber(L, 2, 1);
    return ret(L, Shape::cylinder(h, r1, luaL_optnumber(L, 3, r1), resolution(L, nullptr),
                                  lua_toboolean(L, 4)));
  }
  const ArgTable t(L, 1, {"h", "r", "r1", "r2", "d", "d1", "d2", "center", "fn", "fa", "fs", "tol"},
                   2);
  const double h = t.number("h", 1).value_or(1);
  const auto r = t.number("r", 2), d = t.number("d");
  if (r && d) luaL_argerror(L, 1, "give r or d, not both");
  const double both = d ? *d / 2 : r.value_or(1);
  auto end = [&](const char* rk, const char* dk) {
    const auto rv = t.number(rk), dv = t.number(dk);
    if (rv && dv) luaL_argerror(L, 1, lua_pushfstring(L, "give %s or %s, not both", rk, dk));
    return dv ? *dv / 2 : rv.value_or(both);
  };
  const double r1 = end("r1", "d1"), r2 = end("r2", "d2");
  return ret(L, Shape::cylinder(h, r1, r2, resolution(L, &t), t.boolean("center").value_or(false)));
}

int torus(lua_State* L) {  // torus(R, r) torus{R =, r =, fn =, ...}
  if (!lua_istable(L, 1)) {
    return ret(
        L, Shape::torus(luaL_checknumber(L, 1), luaL_checknumber(L, 2), resolution(L, nullptr)));
  }
  const ArgTable t(L, 1, {"R", "r", "fn", "fa", "fs", "tol"}, 2);
  const auto major = t.number("R", 1), minor = t.number("r", 2);
  if (!major || !minor)
    luaL_argerror(L, 1, "torus needs R (from the axis to the tube's center) and r (the tube)");
  return ret(L, Shape::torus(*major, *minor, resolution(L, &t)));
}

// A list of {x, y} or {x, y, z} points at the top of the stack.
template <class P>
std::vector<P> point_list(lua_State* L, int arg, const char* what) {
  if (!lua_istable(L, -1)) {
    luaL_argerror(
        L, arg,
        lua_pushfstring(L, "%s must be a list of points, got %s", what, luaL_typename(L, -1)));
  }
  std::vector<P> out;
  const lua_Integer n = luaL_len(L, -1);
  for (lua_Integer i = 1; i <= n; ++i) {
    lua_geti(L, -1, i);
    if (!is_vector(L, -1)) {
      luaL_argerror(
          L, arg,
          lua_pushfstring(L, "%s[%d] must be a point {x, y%s}, got %s", what, static_cast<int>(i),
                          sizeof(P) == sizeof(Vec3) ? ", z" : "", luaL_typename(L, -1)));
    }
    const Vec3 v = check_vec3(L, -1);
    if constexpr (sizeof(P) == sizeof(Vec3)) {
      out.push_back(v);
    } else {
      out.push_back({v.x, v.y});
    }
    lua_pop(L, 1);
  }
  return out;
}

// A list of lists of 1-based indices at the top of the stack, as 0-based.
std::vector<std::vector<std::uint32_t>> index_lists(lua_State* L, int arg, const char* what) {
  if (!lua_istable(L, -1)) {
    luaL_argerror(
        L, arg,
        lua_pushfstring(L, "%s must be a list of index lists, got %s", what, luaL_typename(L, -1)));
  }
  std::vector<std::vector<std::uint32_t>> out;
  const lua_Integer n = luaL_len(L, -1);
  for (lua_Integer i = 1; i <= n; ++i) {
    if (lua_geti(L, -1, i) != LUA_TTABLE) {
      luaL_argerror(
          L, arg,
          lua_pushfstring(L, "%s[%d] must be a list of indices", what, static_cast<int>(i)));
    }
    auto& list = out.emplace_back();
    const lua_Integer m = luaL_len(L, -1);
    for (lua_Integer j = 1; j <= m; ++j) {
      lua_geti(L, -1, j);
      int ok = 0;
      const lua_Integer k = lua_tointegerx(L, -1, &ok);
      if (!ok || k < 1 || k > 0xffffffffLL) {
        luaL_argerror(L, arg,
                      lua_pushfstring(L, "%s[%d][%d] must be an index from 1, got %s", what,
                                      static_cast<int>(i), static_cast<int>(j),
                                      luaL_tolstring(L, -1, nullptr)));
      }
      list.push_back(static_cast<std::uint32_t>(k - 1));
      lua_pop(L, 1);
    }
    lua_pop(L, 1);
  }
  return out;
}

int polygon(
    lua_State* L) {  // polygon{points = {...}, paths = {{1, 2, 3}, ...}} or polygon{{x, y}, ...}
  luaL_checktype(L, 1, LUA_TTABLE);
  lua_getfield(L, 1, "points");
  const bool named = !lua_isnil(L, -1);
  lua_pop(L, 1);
  std::vector<Vec2> points;
  Polygon2 p;
  if (named) {
    const ArgTable t(L, 1, {"points", "paths"});
    t.push("points");
    points = point_list<Vec2>(L, 1, "points");
    lua_pop(L, 1);
    if (t.push("paths") != LUA_TNIL) {
      for (const auto& path : index_lists(L, 1, "paths")) {
        auto& ring = p.rings.emplace_back();
        for (std::uint32_t i : path) {
          if (i >= points.size()) {
            luaL_argerror(
                L, 1,
                lua_pushfstring(L, "paths use point %d, but there are %d points",
                                static_cast<int>(i + 1), static_cast<int>(points.size())));
          }
          ring.push_back(points[i]);
        }
      }
      lua_pop(L, 1);
      return ret(L, Shape::polygon(p, budget(L)));
    }
    lua_pop(L, 1);
  } else {
    lua_pushvalue(L, 1);
    points = point_list<Vec2>(L, 1, "points");
    lua_pop(L, 1);
  }
  p.rings.push_back(std::move(points));
  return ret(L, Shape::polygon(p, budget(L)));
}

int polyhedron(lua_State* L) {  // polyhedron{points = {{x, y, z}, ...}, faces = {{1, 2, 3}, ...}}
  const ArgTable t(L, 1, {"points", "faces"});
  t.push("points");
  const auto points = point_list<Vec3>(L, 1, "points");
  lua_pop(L, 1);
  t.push("faces");
  const auto faces = index_lists(L, 1, "faces");
  lua_pop(L, 1);
  return ret(L, Shape::polyhedron(points, faces, budget(L)));
}

int import_mesh(lua_State* L) {  // import("part.stl"), relative to the script's folder
  const Session& s = session(L);
  if (lua_istable(L, 1) || outline_format_from_extension(luaL_checkstring(L, 1)))
    return import_outline(L);  // import("outline.svg"), import{"part.dxf", layer =} (bind_text.cpp)
  const std::string request = luaL_checkstring(L, 1);
  const std::filesystem::path file =
      resolve_confined(request, s.script_dir, s.import_roots, s.allow_absolute_imports);
  if (s.result) s.result->imported.push_back(file);
  ReadLimits limits;
  limits.budget = budget(L);  // a large file takes seconds to read
  if (format_from_extension(file) != MeshFormat::ThreeMf)
    return ret(L, Shape::from_mesh(read_mesh_file(file, limits), request));
  // A 3MF holds parts: a list of shapes in file order, named and coloured.
  std::vector<Part> parts = read_3mf(file, limits);
  lua_createtable(L, static_cast<int>(parts.size()), 0);
  for (std::size_t i = 0; i < parts.size(); ++i) {
    Part& p = parts[i];
    Shape shape = Shape::from_mesh(
        std::move(p.mesh),
        request + ": " + (p.name.empty() ? "object " + std::to_string(i + 1) : p.name));
    shape = shape.with_name(p.name);
    if (p.color) shape = shape.with_color(*p.color);
    push(L, std::move(shape));
    lua_rawseti(L, -2, static_cast<lua_Integer>(i + 1));
  }
  return 1;
}

// The shapes (and, for hull, points) of an n-ary call: union{a, b, ...} or union(a, b, ...).
void operand_list(lua_State* L, std::vector<Shape>& shapes, std::vector<Vec3>* points) {
  auto take = [&](int idx, int arg) {
    if (const Shape* s = test<Shape>(L, idx)) {
      shapes.push_back(*s);
    } else if (points && is_vector(L, idx)) {
      points->push_back(check_vec3(L, idx));
    } else {
      luaL_argerror(
          L, arg,
          lua_pushfstring(L, points ? "shape or point expected, got %s" : "shape expected, got %s",
                          luaL_typename(L, idx)));
    }
  };
  // A list inside the list is flattened (difference{plate, holes}); a point
  // {x, y, z} of hull is a vector, not a list. Depth is bounded so that a
  // table holding itself is an error, not a stack overflow.
  auto is_list = [&](int idx) {
    if (!lua_istable(L, idx) || test<Shape>(L, idx)) return false;
    if (!points || !is_vector(L, idx)) return true;
    const bool number = lua_geti(L, idx, 1) == LUA_TNUMBER;  // {x, y[, z]}: a point
    lua_pop(L, 1);
    return !number;
  };
  auto list = [&](auto&& self, int idx, int arg, int depth) -> void {
    if (depth > 64)
      luaL_argerror(L, arg, "shape lists nested deeper than 64 (a list holding itself?)");
    luaL_checkstack(L, 2, "shape list");
    const lua_Integer n = luaL_len(L, idx);
    for (lua_Integer i = 1; i <= n; ++i) {
      lua_geti(L, idx, i);
      const int top = lua_gettop(L);
      if (is_list(top)) {
        self(self, top, arg, depth + 1);
      } else {
        take(top, arg);
      }
      lua_pop(L, 1);
    }
  };
  if (lua_gettop(L) == 1 && lua_istable(L, 1) && !test<Shape>(L, 1)) {
    list(list, 1, 1, 0);
  } else {
    const int top = lua_gettop(L);
    for (int i = 1; i <= top; ++i) {
      if (is_list(i)) {
        list(list, i, i, 1);
      } else {
        take(i, i);
      }
    }
  }
  if (shapes.empty() && (!points || points->empty())) luaL_argerror(L, 1, "no shapes given");
}

template <BoolOp op>
int nary(lua_State* L) {
  std::vector<Shape> shapes;
  operand_list(L, shapes, nullptr);
  return ret(L, Shape::boolean(op, shapes, budget(L)));
}

template <BoolOp op>
int binary(lua_State* L) {  // a + b, a - b, a * b
  return ret(L, Shape::boolean(op, {check<Shape>(L, 1), check<Shape>(L, 2)}, budget(L)));
}

int minkowski(lua_State* L) {  // minkowski{a, b, ...}
  std::vector<Shape> shapes;
  operand_list(L, shapes, nullptr);
  return ret(L, Shape::minkowski(shapes, budget(L)));
}

int hull(lua_State* L) {  // hull{a, b, {x, y, z}, ...}
  std::vector<Shape> shapes;
  std::vector<Vec3> points;
  operand_list(L, shapes, &points);
  return ret(L, Shape::hull(shapes, points, budget(L)));
}

// offset{s, r = 2, fn = 32} (round), offset{s, delta = 1, chamfer = false}
// (miter; chamfer = true cuts the corners), or s:offset{r = 2}.
int offset(lua_State* L) {
  const bool method = test<Shape>(L, 1) != nullptr;
  const int t_idx = method ? 2 : 1;
  const ArgTable t(L, t_idx, {"r", "delta", "chamfer", "fn", "fa", "fs", "tol"}, method ? 0 : 1);
  Shape s = method ? check<Shape>(L, 1) : [&] {
    lua_geti(L, t_idx, 1);
    Shape found = check<Shape>(L, lua_gettop(L));
    lua_pop(L, 1);
    return found;
  }();
  const auto r = t.number("r"), delta = t.number("delta");
  if (r.has_value() == delta.has_value())
    luaL_argerror(L, t_idx, "give exactly one of r and delta");
  Offset o;
  if (r) {
    o.delta = *r;
    o.join = Join::Round;  // segments from fn/fa/fs/tol: Shape::offset
  } else {
    o.delta = *delta;
    o.join = t.boolean("chamfer").value_or(false) ? Join::Square : Join::Miter;
  }
  return ret(L, s.offset(o, resolution(L, &t), budget(L)));
}

// auto = true / false / {bx, by, bz} at idx (nil: all false).
std::array<bool, 3> autosize_arg(lua_State* L, int idx, int arg) {
  std::array<bool, 3> a{false, false, false};
  if (lua_isnoneornil(L, idx)) return a;
  if (lua_isboolean(L, idx)) {
    a.fill(lua_toboolean(L, idx));
    return a;
  }
  if (!lua_istable(L, idx) || luaL_len(L, idx) < 2 || luaL_len(L, idx) > 3)
    luaL_argerror(L, arg, "auto must be true, false or {x, y, z} of booleans");
  for (int i = 0; i < luaL_len(L, idx); ++i) {
    if (lua_geti(L, idx, i + 1) != LUA_TBOOLEAN)
      luaL_argerror(L, arg, "auto must be true, false or {x, y, z} of booleans");
    a[static_cast<std::size_t>(i)] = lua_toboolean(L, -1);
    lua_pop(L, 1);
  }
  return a;
}

// resize{s, {x, y, z}, auto =}, resize{s, newsize =, auto =}, s:resize({x, y, z}[, auto]),
// s:resize{newsize =, auto =}: OpenSCAD's resize (Shape::resized).
int resize(lua_State* L) {
  const Shape* method = test<Shape>(L, 1);
  const int t_idx = method ? 2 : 1;
  auto has = [&](const char* key) {
    const bool found = lua_istable(L, t_idx) && lua_getfield(L, t_idx, key) != LUA_TNIL;
    if (lua_istable(L, t_idx)) lua_pop(L, 1);
    return found;
  };
  if (method && !has("newsize") && !has("auto")) {  // s:resize({x, y, z}[, auto])
    const Vec3 size = check_vec3(L, 2);
    return ret(L, method->resized(size, autosize_arg(L, 3, 3), budget(L)));
  }
  luaL_checktype(L, t_idx, LUA_TTABLE);
  const ArgTable t(L, t_idx, {"newsize", "auto"}, method ? 0 : 2);
  Shape s = method ? *method : [&] {
    lua_geti(L, t_idx, 1);
    Shape found = check<Shape>(L, lua_gettop(L));
    lua_pop(L, 1);
    return found;
  }();
  if (t.push("newsize", method ? 0 : 2) == LUA_TNIL)
    luaL_argerror(L, t_idx, "resize needs the new size {x, y, z} (0 keeps an extent)");
  const Vec3 size = check_vec3(L, -1);
  lua_pop(L, 1);
  t.push("auto");
  const std::array<bool, 3> autosize = autosize_arg(L, lua_gettop(L), t_idx);
  lua_pop(L, 1);
  return ret(L, s.resized(size, autosize, budget(L)));
}

int defaults(lua_State* L) {  // defaults{fn =, fa =, fs =, tol =}
  const ArgTable t(L, 1, {"fn", "fa", "fs", "tol"});
  Session& s = session(L);
  const Resolution r = resolution(L, &t);
  circle_segments(1, r);  // validates now, at the line that set it
  s.defaults = r;
  return 0;
}

// ---- methods --------------------------------------------------------------------

int shape_translate(lua_State* L) {
  return ret(L, self(L).translated(check_vec3_args(L, 2)));
}
int shape_rotate(lua_State* L) {
  return ret(L, self(L).rotated(check_rotation(L, 2)));
}

int shape_rotate_about(lua_State* L) {  // (angle, axis, pivot), (quat, pivot), ({x=,y=,z=}, pivot)
  Quat q;
  const int pivot = 2 + rotation_args(L, 2, q);
  return ret(L, self(L).rotated_about(q, check_vec3(L, pivot)));
}

int shape_mirror(lua_State* L) {  // s:mirror{nx, ny, nz} or s:mirror(nx, ny, nz)
  return ret(L, self(L).mirrored(check_vec3_args(L, 2)));
}

// The shape under a matrix value (its steps replayed, as place() does) or a
// nested table (one general step).
Shape multiplied(lua_State* L, const Shape& s, int idx) {
  return s.multmatrix(check_affine(L, idx));
}

int shape_place(lua_State* L) {  // s:place(record): a Transform, or another shape's record
  if (const Shape* other = test<Shape>(L, 2)) return ret(L, self(L).placed(other->transform()));
  return ret(L, self(L).placed(check<Transform>(L, 2)));
}

int shape_multmatrix(lua_State* L) {
  return ret(L, multiplied(L, self(L), 2));
}

// A colour at idx: a name or "#hex" (optionally followed by an alpha number)
// or {r, g, b[, a]} in 0..1.
Color check_color(lua_State* L, int idx) {
  if (lua_type(L, idx) == LUA_TSTRING) {
    const char* text = lua_tostring(L, idx);
    auto c = parse_color(text);
    if (!c) {
      luaL_argerror(L, idx,
                    lua_pushfstring(L,
                                    "unknown colour '%s' (use a CSS name such as \"tomato\", "
                                    "\"#ff6347\" or {r, g, b[, a]} in 0..1)",
                                    text));
    }
    if (lua_type(L, idx + 1) == LUA_TNUMBER) c->a = lua_tonumber(L, idx + 1);
    return checked_color(c->r, c->g, c->b, c->a);
  }
  if (!lua_istable(L, idx) || (luaL_len(L, idx) != 3 && luaL_len(L, idx) != 4)) {
    luaL_argerror(L, idx,
                  lua_pushfstring(L, "colour name or {r, g, b[, a]} expected, got %s",
                                  luaL_typename(L, idx)));
  }
  double c[4] = {1, 1, 1, 1};
  const lua_Integer n = luaL_len(L, idx);
  for (int i = 0; i < n; ++i) {
    if (lua_geti(L, idx, i + 1) != LUA_TNUMBER)
      luaL_argerror(L, idx, lua_pushfstring(L, "colour component %d must be a number", i + 1));
    c[i] = lua_tonumber(L, -1);
    lua_pop(L, 1);
  }
  return checked_color(c[0], c[1], c[2], c[3]);
}

void push_color(lua_State* L, const Color& c) {
  lua_createtable(L, 4, 0);
  const double v[] = {c.r, c.g, c.b, c.a};
  for (int i = 0; i < 4; ++i) {
    lua_pushnumber(L, v[i]);
    lua_rawseti(L, -2, i + 1);
  }
}

int shape_color(lua_State* L) {  // s:color("tomato"), s:color{r, g, b[, a]}; s:color() reads it
  const Shape& s = self(L);
  if (lua_isnoneornil(L, 2)) {
    if (s.color()) {
      push_color(L, *s.color());
    } else {
      lua_pushnil(L);
    }
    return 1;
  }
  return ret(L, s.with_color(check_color(L, 2)));
}

int shape_name(lua_State* L) {  // s:name("lid"); s:name() reads it
  const Shape& s = self(L);
  if (lua_isnoneornil(L, 2)) {
    lua_pushstring(L, s.name().c_str());
    return 1;
  }
  return ret(L, s.with_name(luaL_checkstring(L, 2)));
}

int shape_scale(lua_State* L) {
  return ret(L, self(L).scaled(check_scale_args(L, 2)));
}
int shape_with_center(lua_State* L) {
  return ret(L, self(L).with_center(check_vec3_args(L, 2)));
}

// scale = k or {kx, ky} of an extrusion or sweep; 1 when absent.
Vec2 scale2_arg(lua_State* L, const ArgTable& t) {
  Vec2 r{1, 1};
  if (t.push("scale") == LUA_TNUMBER) {
    const double k = lua_tonumber(L, -1);
    r = {k, k};
  } else if (!lua_isnil(L, -1)) {
    const Vec3 k = check_scale_args(L, lua_gettop(L));
    r = {k.x, k.y};
  }
  lua_pop(L, 1);
  return r;
}

int shape_linear_extrude(lua_State* L) {  // (h) or {height =, twist =, slices =, scale =, center =}
  LinearExtrude o;
  o.resolution = resolution(L, nullptr);
  if (!lua_istable(L, 2)) {
    o.height = luaL_checknumber(L, 2);
    return ret(L, self(L).linear_extrude(o, budget(L)));
  }
  const ArgTable t(L, 2, {"height", "center", "twist", "slices", "scale", "fn", "fa", "fs", "tol"},
                   1);
  const auto h = t.number("height", 1);
  if (!h) luaL_argerror(L, 2, "linear_extrude needs height");
  o.height = *h;
  o.center = t.boolean("center").value_or(false);
  o.twist = t.number("twist").value_or(0);
  o.slices = t.integer("slices");
  o.scale = scale2_arg(L, t);
  o.resolution = resolution(L, &t);
  return ret(L, self(L).linear_extrude(o, budget(L)));
}

int shape_rotate_extrude(lua_State* L) {  // () or {angle = 360, fn =, fa =, fs =, tol =}
  RotateExtrude o;
  o.resolution = resolution(L, nullptr);
  if (lua_istable(L, 2)) {
    const ArgTable t(L, 2, {"angle", "fn", "fa", "fs", "tol"});
    o.angle = t.number("angle").value_or(360);
    o.resolution = resolution(L, &t);
  } else if (!lua_isnoneornil(L, 2)) {
    o.angle = luaL_checknumber(L, 2);
  }
  return ret(L, self(L).rotate_extrude(o, budget(L)));
}

// sweep{profile = shape2d, path = {{x, y, z}, ...}, frames = "rmf" | "frenet" | "fixed",
//       twist = degrees, scale = k | {kx, ky}, closed = false}
int sweep(lua_State* L) {
  const ArgTable t(L, 1, {"profile", "path", "frames", "twist", "scale", "closed"});
  if (t.push("profile") == LUA_TNIL) luaL_argerror(L, 1, "sweep needs profile = a 2D shape");
  const Shape profile = check<Shape>(L, lua_gettop(L));
  lua_pop(L, 1);
  if (t.push("path") == LUA_TNIL)
    luaL_argerror(L, 1, "sweep needs path = a list of points or helix{...}");
  const auto path = point_list<Vec3>(L, 1, "path");
  lua_pop(L, 1);
  Sweep o;
  if (auto f = t.string("frames")) {
    if (*f == "rmf") {
      o.frames = FrameKind::Rmf;
    } else if (*f == "frenet") {
      o.frames = FrameKind::Frenet;
    } else if (*f == "fixed") {
      o.frames = FrameKind::Fixed;
    } else {
      luaL_argerror(
          L, 1,
          lua_pushfstring(L, "frames must be \"rmf\", \"frenet\" or \"fixed\", got \"%s\"",
                          f->c_str()));
    }
  }
  o.twist = t.number("twist").value_or(0);
  o.closed = t.boolean("closed").value_or(false);
  o.scale = scale2_arg(L, t);
  return ret(L, profile.sweep(path, o, budget(L)));
}

// helix{r =, pitch =, turns = | height =, left = false, fn =, fa =, fs =, tol =}: a list of points
int helix(lua_State* L) {
  const ArgTable t(L, 1, {"r", "d", "pitch", "turns", "height", "left", "fn", "fa", "fs", "tol"});
  Helix h;
  h.r = radius_arg(L, &t, 1);
  const auto pitch = t.number("pitch"), turns = t.number("turns"), height = t.number("height");
  if (!pitch) luaL_argerror(L, 1, "helix needs pitch = the rise per turn");
  if (turns.has_value() == height.has_value())
    luaL_argerror(L, 1, "helix needs turns = or height =, one of them");
  h.pitch = *pitch;
  h.turns = turns ? *turns : *height / *pitch;
  h.left = t.boolean("left").value_or(false);
  h.resolution = resolution(L, &t);
  const std::vector<Vec3> p = helix_points(h);
  lua_createtable(L, static_cast<int>(p.size()), 0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    push_vec3(L, p[i]);
    lua_rawseti(L, -2, static_cast<lua_Integer>(i + 1));
  }
  return 1;
}

int shape_volume(lua_State* L) {
  lua_pushnumber(L, volume_of(self(L), budget(L)));
  return 1;
}

int shape_area(lua_State* L) {
  const Shape& s = self(L);
  lua_pushnumber(
      L, s.dim() == Dim::Two ? area(to_polygon(s, budget(L))) : area(to_mesh(s, budget(L))));
  return 1;
}

int shape_bounds(lua_State* L) {
  const Shape& s = self(L);
  Box b;
  if (s.dim() == Dim::Two) {
    const Box2 p = bounds(to_polygon(s, budget(L)));
    b = {{p.min.x, p.min.y, 0}, {p.max.x, p.max.y, 0}, p.empty};
  } else {
    b = bounds(to_mesh(s, budget(L)));
  }
  lua_createtable(L, 0, 2);
  push_vec3(L, b.min);
  lua_setfield(L, -2, "min");
  push_vec3(L, b.max);
  lua_setfield(L, -2, "max");
  return 1;
}

int shape_triangles(lua_State* L) {
  lua_pushinteger(L, static_cast<lua_Integer>(to_mesh(self(L), budget(L)).triangles.size()));
  return 1;
}

int shape_is_manifold(lua_State* L) {
  lua_pushboolean(L, check_manifold_as_written(to_mesh(self(L), budget(L))).two_manifold());
  return 1;
}

int shape_genus(lua_State* L) {
  lua_pushinteger(L, genus(to_mesh(self(L), budget(L))));
  return 1;
}

int shape_eq(lua_State* L) {
  lua_pushboolean(L, check<Shape>(L, 1) == check<Shape>(L, 2));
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
                                  {"mirror", guarded<shape_mirror>},
                                  {"multmatrix", guarded<shape_multmatrix>},
                                  {"place", guarded<shape_place>},
                                  {"color", guarded<shape_color>},
                                  {"name", guarded<shape_name>},
                                  {"linear_extrude", guarded<shape_linear_extrude>},
                                  {"rotate_extrude", guarded<shape_rotate_extrude>},
                                  {"offset", guarded<offset>},
                                  {"resize", guarded<resize>},
                                  {"volume", guarded<shape_volume>},
                                  {"area", guarded<shape_area>},
                                  {"bounds", guarded<shape_bounds>},
                                  {"triangles", guarded<shape_triangles>},
                                  {"genus", guarded<shape_genus>},
                                  {"is_manifold", guarded<shape_is_manifold>},
                                  {nullptr, nullptr}};

int shape_index(lua_State* L) {  // s.transform, s:method
  const Shape& s = self(L);
  if (lua_type(L, 2) == LUA_TSTRING && std::string_view(lua_tostring(L, 2)) == "transform") {
    push(L, s.transform());
    return 1;
  }
  return method_of(L, s.kind());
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

int global_mirror(lua_State* L) {  // mirror({nx, ny, nz}, s), or the stack form mirror{...}
  if (const Shape* s = trailing_shape(L)) return ret(L, s->mirrored(check_vec3(L, 1)));
  session(L).stack.multiply(Affine(Step::matrix(Mat4::reflection(check_vec3_args(L, 1)))));
  return 0;
}

int global_multmatrix(lua_State* L) {  // multmatrix(m, s), or the stack form multmatrix(m)
  if (const Shape* s = trailing_shape(L)) return ret(L, multiplied(L, *s, 1));
  session(L).stack.multiply(check_affine(L, 1));
  return 0;
}

int global_color(lua_State* L) {  // color(c, s), color("red", 0.5, s)
  const Shape* s = trailing_shape(L);
  if (!s) return luaL_error(L, "color(c, shape) needs the shape as its last argument");
  return ret(L, s->with_color(check_color(L, 1)));
}

int global_place(lua_State* L) {
  return ret(L, check<Shape>(L, 1).placed(session(L).stack.current()));
}

}  // namespace

void open_shapes(lua_State* L) {
  const luaL_Reg meta[] = {{"__add", guarded<binary<BoolOp::Union>>},
                           {"__sub", guarded<binary<BoolOp::Difference>>},
                           {"__mul", guarded<binary<BoolOp::Intersection>>},
                           {"__newindex", guarded<shape_newindex>},
                           {"__tostring", guarded<shape_tostring>},
                           {"__eq", guarded<shape_eq>},
                           {nullptr, nullptr}};
  // One methods table: the shape's own methods and the mesh operations.
  new_metatable<Shape>(L, meta, {shape_methods, meshops_methods, text_methods},
                       guarded<shape_index>);

  const luaL_Reg globals[] = {{"cube", guarded<cube>},
                              {"sphere", guarded<sphere>},
                              {"cylinder", guarded<cylinder>},
                              {"torus", guarded<torus>},
                              {"polyhedron", guarded<polyhedron>},
                              {"import", guarded<import_mesh>},
                              {"circle", guarded<circle>},
                              {"square", guarded<square>},
                              {"polygon", guarded<polygon>},
                              {"defaults", guarded<defaults>},
                              {"union", guarded<nary<BoolOp::Union>>},
                              {"difference", guarded<nary<BoolOp::Difference>>},
                              {"intersection", guarded<nary<BoolOp::Intersection>>},
                              {"hull", guarded<hull>},
                              {"sweep", guarded<sweep>},
                              {"helix", guarded<helix>},
                              {"minkowski", guarded<minkowski>},
                              {"offset", guarded<offset>},
                              {"resize", guarded<resize>},
                              {"translate", guarded<global_translate>},
                              {"rotate", guarded<global_rotate>},
                              {"scale", guarded<global_scale>},
                              {"mirror", guarded<global_mirror>},
                              {"multmatrix", guarded<global_multmatrix>},
                              {"color", guarded<global_color>},
                              {"place", guarded<global_place>},
                              {nullptr, nullptr}};
  lua_pushglobaltable(L);
  luaL_setfuncs(L, globals, 0);
  luaL_setfuncs(L, meshops_functions, 0);
  lua_pop(L, 1);
}

}  // namespace versor::lua
