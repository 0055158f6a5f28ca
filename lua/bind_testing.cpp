// expect(shape):volume(v, tol):...: checks inside a script, failing with the
// script's line and the measured value; tolerance{...}: the comparator's
// tolerances for this script's regression test (versor test).
#include <versor/eval.h>
#include <versor/polygon.h>
#include <versor/regress.h>

#include <charconv>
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

// Shortest text that reads back to the same double: 999.5, 1000.0000001.
std::string exact(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string exact(Vec3 v) {
  return "(" + exact(v.x) + ", " + exact(v.y) + ", " + exact(v.z) + ")";
}

// Without a tolerance: one part in 10^9 of the expected value (at least 1e-9).
double tolerance_arg(lua_State* L, int idx, double expected) {
  const double tol = luaL_optnumber(L, idx, 1e-9 * std::fmax(1, std::fabs(expected)));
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
  if (!e.solid) e.solid = measure(to_mesh(e.shape));
  return *e.solid;
}

// A check held: count it, and return the expectation for the next one.
int held(lua_State* L) {
  if (ScriptResult* r = session(L).result) ++r->testing.expectations;
  lua_settop(L, 1);
  return 1;
}

int expect_volume(lua_State* L) {  // :volume(v[, tol])
  const double want = luaL_checknumber(L, 2), tol = tolerance_arg(L, 3, want);
  const double got = solid(L, "volume").volume;
  if (!(std::fabs(got - want) <= tol)) {
    return luaL_error(L, "expect: volume %s, expected %s ± %s", exact(got).c_str(),
                      exact(want).c_str(), format_number(tol).c_str());
  }
  return held(L);
}

int expect_area(lua_State* L) {  // :area(a[, tol]); 2D shapes too
  const double want = luaL_checknumber(L, 2), tol = tolerance_arg(L, 3, want);
  const Shape& s = self(L).shape;
  const double got = s.dim() == Dim::Two ? area(to_polygon(s)) : solid(L, "area").area;
  if (!(std::fabs(got - want) <= tol)) {
    return luaL_error(L, "expect: area %s, expected %s ± %s", exact(got).c_str(),
                      exact(want).c_str(), format_number(tol).c_str());
  }
  return held(L);
}

int expect_bounds(lua_State* L) {  // :bounds({x, y, z}, {x, y, z}[, tol]); 2D: z = 0
  const Vec3 lo = check_vec3(L, 2), hi = check_vec3(L, 3);
  const double tol = tolerance_arg(L, 4, std::fmax(std::fmax(norm(lo), norm(hi)), 1));
  const Shape& s = self(L).shape;
  Box got;
  if (s.dim() == Dim::Two) {
    const Box2 b = bounds(to_polygon(s));
    got = {{b.min.x, b.min.y, 0}, {b.max.x, b.max.y, 0}, b.empty};
  } else {
    got = solid(L, "bounds").bounds;
  }
  bool ok = !got.empty;
  for (int i = 0; i < 3 && ok; ++i)
    ok = std::fabs(got.min[i] - lo[i]) <= tol && std::fabs(got.max[i] - hi[i]) <= tol;
  if (!ok) {
    const std::string text = got.empty ? "empty" : exact(got.min) + " to " + exact(got.max);
    return luaL_error(L, "expect: bounds %s, expected %s to %s ± %s", text.c_str(),
                      exact(lo).c_str(), exact(hi).c_str(), format_number(tol).c_str());
  }
  return held(L);
}

int expect_manifold(lua_State* L) {  // :manifold()
  if (!solid(L, "manifold").manifold) {
    const std::string why = check_manifold(to_mesh(self(L).shape)).describe();
    return luaL_error(L, "expect: manifold, but the mesh is not a closed 2-manifold: %s",
                      why.c_str());
  }
  return held(L);
}

int expect_genus(lua_State* L) {  // :genus(g)
  const lua_Integer want = luaL_checkinteger(L, 2);
  const MeshMeasures& m = solid(L, "genus");
  if (!m.genus) {
    return luaL_error(L, "expect: genus %d, but the mesh is not a closed 2-manifold",
                      static_cast<int>(want));
  }
  if (*m.genus != want) {
    return luaL_error(L, "expect: genus %d, expected %d", *m.genus, static_cast<int>(want));
  }
  return held(L);
}

int expect_triangles(lua_State* L) {  // :triangles(n) or :triangles(lo, hi)
  const lua_Integer lo = luaL_checkinteger(L, 2), hi = luaL_optinteger(L, 3, lo);
  if (hi < lo) luaL_argerror(L, 3, "the upper bound is below the lower one");
  const auto got = static_cast<lua_Integer>(solid(L, "triangles").triangles);
  if (got < lo || got > hi) {
    if (lo == hi) {
      return luaL_error(L, "expect: triangles %I, expected %I", got, lo);
    }
    return luaL_error(L, "expect: triangles %I, expected %I to %I", got, lo, hi);
  }
  return held(L);
}

int expect(lua_State* L) {  // expect(shape)
  push(L, Expectation{check<Shape>(L, 1), std::nullopt});
  return 1;
}

int expectation_index(lua_State* L) {
  lua_getfield(L, lua_upvalueindex(1), luaL_checkstring(L, 2));
  return 1;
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
  new_metatable<Expectation>(L, meta, methods, expectation_index);
  lua_register(L, "expect", guarded<expect>);
  lua_register(L, "tolerance", guarded<tolerance>);
}

}  // namespace versor::lua
