// The mesh operations: options tables to the kernel's option structs for
// Shape::subdivided & co. (methods in the one Shape methods table, see
// open_shapes), and repair_import(). No geometry here.

#include <versor/eval.h>
#include <versor/io.h>
#include <versor/meshops.h>
#include <versor/paths.h>

#include <filesystem>
#include <string>

#include "bindings.h"
#include "convert.h"

namespace versor::lua {
namespace {

// The options table at index 2, absent or nil meaning {}: pushes an empty
// table there so ArgTable always has one.
int options_index(lua_State* L) {
  if (lua_isnoneornil(L, 2)) {
    lua_settop(L, 1);
    lua_newtable(L);
  }
  return 2;
}

int shape_subdivide(lua_State* L) {  // s:subdivide{method = "loop", iterations = 1}
  const Shape& s = check<Shape>(L, 1);
  const ArgTable t(L, options_index(L), {"method", "iterations"});
  Subdivide o;
  const std::string method = t.string("method").value_or("loop");
  if (method == "loop") {
    o.method = Subdivision::Loop;
  } else if (method == "sqrt3") {
    o.method = Subdivision::Sqrt3;
  } else if (method == "catmull_clark") {
    o.method = Subdivision::CatmullClark;
  } else {
    luaL_argerror(
        L, 2,
        lua_pushfstring(L, "method must be \"loop\", \"sqrt3\" or \"catmull_clark\", got \"%s\"",
                        method.c_str()));
  }
  o.iterations = t.integer("iterations").value_or(o.iterations);
  push(L, s.subdivided(o, budget(L)));
  return 1;
}

int shape_decimate(lua_State* L) {  // s:decimate{faces = n | ratio = r, max_error = e}
  const Shape& s = check<Shape>(L, 1);
  const ArgTable t(L, options_index(L), {"faces", "ratio", "max_error", "max_normal_deviation"});
  Decimate o;
  o.faces = t.count("faces").value_or(o.faces);
  o.ratio = t.number("ratio").value_or(o.ratio);
  o.max_error = t.number("max_error").value_or(o.max_error);
  o.max_normal_deviation = t.number("max_normal_deviation").value_or(o.max_normal_deviation);
  push(L, s.decimated(o, budget(L)));
  return 1;
}

int shape_smooth(lua_State* L) {  // s:smooth{iterations = 1, lambda =, mu =, keep_volume = true}
  const Shape& s = check<Shape>(L, 1);
  const ArgTable t(L, options_index(L), {"iterations", "lambda", "mu", "keep_volume"});
  Smooth o;
  o.iterations = t.integer("iterations").value_or(o.iterations);
  o.lambda = t.number("lambda").value_or(o.lambda);
  o.mu = t.number("mu").value_or(o.mu);
  o.keep_volume = t.boolean("keep_volume").value_or(o.keep_volume);
  push(L, s.smoothed(o, budget(L)));
  return 1;
}

void set_count(lua_State* L, const char* key, std::size_t n) {
  lua_pushinteger(L, static_cast<lua_Integer>(n));
  lua_setfield(L, -2, key);
}

Repair repair_options(lua_State* L, int idx) {
  const ArgTable t(L, idx, {"weld_tolerance", "max_hole_edges"});
  Repair o;
  o.weld_tolerance = t.number("weld_tolerance").value_or(o.weld_tolerance);
  o.max_hole_edges = t.count("max_hole_edges").value_or(o.max_hole_edges);
  return o;
}

// Pushes the repaired shape and the report table; returns 2.
int push_repaired(lua_State* L, Shape repaired, const RepairReport& rep) {
  push(L, std::move(repaired));
  lua_createtable(L, 0, 9);
  set_count(L, "welded_vertices", rep.welded_vertices);
  set_count(L, "degenerate_faces", rep.degenerate_faces);
  set_count(L, "duplicate_faces", rep.duplicate_faces);
  set_count(L, "flipped_faces", rep.flipped_faces);
  set_count(L, "holes_filled", rep.holes_filled);
  set_count(L, "fill_triangles", rep.fill_triangles);
  set_count(L, "removed_vertices", rep.removed_vertices);
  lua_pushboolean(L, rep.changed());
  lua_setfield(L, -2, "changed");
  const std::string text = rep.describe();
  lua_pushlstring(L, text.data(), text.size());
  lua_setfield(L, -2, "description");
  return 2;
}

// local fixed, report = s:repair{weld_tolerance = 1e-6, max_hole_edges = 64}
int shape_repair(lua_State* L) {
  const Shape& s = check<Shape>(L, 1);
  const Repair o = repair_options(L, options_index(L));
  RepairReport report;
  Shape fixed = s.repaired(o, &report, budget(L));
  return push_repaired(L, std::move(fixed), report);
}

// local part, report = repair_import("scan.stl", {max_hole_edges = 200}):
// a mesh file that import() would refuse (open, flipped, unwelded), read
// the way import() reads it (relative to the script, confined to the
// import folders) and repaired before it becomes a shape.
int repair_import(lua_State* L) {
  const Session& s = session(L);
  const std::string request = luaL_checkstring(L, 1);
  const Repair o = repair_options(L, options_index(L));
  const std::filesystem::path file =
      resolve_confined(request, s.script_dir, s.import_roots, s.allow_absolute_imports);
  if (s.result) s.result->imported.push_back(file);
  ReadLimits limits;
  limits.budget = budget(L);
  Repaired r = repair(read_mesh_file(file, limits), o);
  return push_repaired(L, Shape::from_mesh(std::move(r.mesh), "repaired " + request), r.report);
}

}  // namespace

const luaL_Reg meshops_functions[] = {{"repair_import", guarded<repair_import>},
                                      {nullptr, nullptr}};

const luaL_Reg meshops_methods[] = {{"subdivide", guarded<shape_subdivide>},
                                    {"decimate", guarded<shape_decimate>},
                                    {"smooth", guarded<shape_smooth>},
                                    {"repair", guarded<shape_repair>},
                                    {nullptr, nullptr}};

}  // namespace versor::lua
