// expect(shape):volume(v, tol):...: checks inside a script, failing with the
// script's line and the measured value; tolerance{...}: the comparator's
// tolerances for this script's regression test (versor test).
#include <versor/eval.h>
#include <versor/polygon.h>
#include <versor/regress.h>

#include <cmath>
#include <optional>
#include <string>

#include "bindings.h"
#include "convert.h"

namespace versor::lua {

// The value behind expect(shape): the shape and, once asked, its measures.
struct Expectation {
  Shape shape;
  mutable std::optional<MeshMeasures> solid;  // 3D: measured on first use
};

template <>
struct Bound<Expectation> {
  static constexpr const char* name = "versor.Expectation";
};

namespace {

double tolerance_arg(lua_State* L, int idx, double expected) {
  const double tol = luaL_optnumber(L, idx, default_tolerance(expected));
  if (!(tol >= 0)) luaL_argerror(L, idx, "the tolerance must be a number >= 0");
  return tol;
}

const Expectation& self(lua_State* L) {
  return check<Expectation>(L, 1);
}

const MeshMeasures& solid(lua_State* L, const char* what) {
  const Expectation& e = self(L);
  if (e.shape.dim() == Dim::Two) {
    luaL_error(L, "expect: %s of a 2D shape (extrude it, or check its area or bounds)", what);
  }
  if (!e.solid) e.solid = measure(to_mesh(e.shape, budget(L)));
  return *e.solid;
}

// The kernel's verdict: "" (the check held: count it, and return the
// expectation for the next one) or the failure, raised at the script's line.
int verdict(lua_State* L, const std::string& failure) {
  if (!failure.empty()) return luaL_error(L, "expect: %s", failure.c_str());
  if (ScriptResult* r = session(L).result) ++r->testing.expectations;
  lua_settop(L, 1);
  return 1;
}

int expect_volume(lua_State* L) {  // :volume(v[, tol])
  const double want = luaL_checknumber(L, 2), tol = tolerance_arg(L, 3, want);
  return verdict(L, expect_near("volume", solid(L, "volume").volume, want, tol));
}

int expect_area(lua_State* L) {  // :area(a[, tol]); 2D shapes too
  const double want = luaL_checknumber(L, 2), tol = tolerance_arg(L, 3, want);
  const Shape& s = self(L).shape;
  const double got = s.dim() == Dim::Two ? area(to_polygon(s, budget(L))) : solid(L, "area").area;
  return verdict(L, expect_near("area", got, want, tol));
}

int expect_bounds(lua_State* L) {  // :bounds({x, y, z}, {x, y, z}[, tol]); 2D: z = 0
  const Vec3 lo = check_vec3(L, 2), hi = check_vec3(L, 3);
  const double tol = tolerance_arg(L, 4, std::fmax(norm(lo), norm(hi)));
  const Shape& s = self(L).shape;
  Box got;
  if (s.dim() == Dim::Two) {
    const Box2 b = bounds(to_polygon(s, budget(L)));
    got = {{b.min.x, b.min.y, 0}, {b.max.x, b.max.y, 0}, b.empty};
  } else {
    got = solid(L, "bounds").bounds;
  }
  return verdict(L, versor::expect_bounds(got, lo, hi, tol));
}

int expect_manifold(lua_State* L) {  // :manifold()
  if (solid(L, "manifold").manifold) return verdict(L, {});
  return verdict(L, versor::expect_manifold(to_mesh(self(L).shape, budget(L))));
}

int expect_genus(lua_State* L) {  // :genus(g)
  const auto want = static_cast<int>(luaL_checkinteger(L, 2));
  return verdict(L, versor::expect_genus(solid(L, "genus"), want));
}

int expect_triangles(lua_State* L) {  // :triangles(n) or :triangles(lo, hi)
  const lua_Integer lo = luaL_checkinteger(L, 2), hi = luaL_optinteger(L, 3, lo);
  if (lo < 0) luaL_argerror(L, 2, "a triangle count is >= 0");
  if (hi < lo) luaL_argerror(L, 3, "the upper bound is below the lower one");
  return verdict(
      L, versor::expect_triangles(solid(L, "triangles").triangles, static_cast<std::size_t>(lo),
                                  static_cast<std::size_t>(hi)));
}

int expect(lua_State* L) {  // expect(shape)
  push(L, Expectation{check<Shape>(L, 1), std::nullopt});
  return 1;
}

int expectation_index(lua_State* L) {
  return method_of(L, "expect(" + self(L).shape.kind() + ")");
}

int expectation_tostring(lua_State* L) {
  lua_pushfstring(L, "expect(%s)", self(L).shape.kind().c_str());
  return 1;
}

// tolerance{volume =, area =, bounds =, triangles =, hausdorff =}: the keys
// given replace the defaults (regress.h) for this script; calls accumulate.
int tolerance(lua_State* L) {
  const ArgTable t(L, 1, {"volume", "area", "bounds", "triangles", "hausdorff"});
  ScriptResult* r = session(L).result;
  Tolerance tol = r && r->testing.tolerance ? *r->testing.tolerance : Tolerance{};
  struct Key {
    const char* name;
    double Tolerance::*field;
  };
  for (const Key k : {Key{"volume", &Tolerance::volume}, Key{"area", &Tolerance::area},
                      Key{"bounds", &Tolerance::bounds}, Key{"triangles", &Tolerance::triangles},
                      Key{"hausdorff", &Tolerance::hausdorff}}) {
    if (const auto v = t.number(k.name)) tol.*k.field = *v;
  }
  validate(tol);
  if (r) r->testing.tolerance = tol;
  return 0;
}

}  // namespace

void open_testing(lua_State* L) {
  const luaL_Reg methods[] = {{"volume", guarded<expect_volume>},
                              {"area", guarded<expect_area>},
                              {"bounds", guarded<expect_bounds>},
                              {"manifold", guarded<expect_manifold>},
                              {"genus", guarded<expect_genus>},
                              {"triangles", guarded<expect_triangles>},
                              {nullptr, nullptr}};
  const luaL_Reg meta[] = {{"__tostring", guarded<expectation_tostring>}, {nullptr, nullptr}};
  new_metatable<Expectation>(L, meta, {methods}, guarded<expectation_index>);
  lua_register(L, "expect", guarded<expect>);
  lua_register(L, "tolerance", guarded<tolerance>);
}

}  // namespace versor::lua
