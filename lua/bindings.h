// Registration of the Versor API into a Lua state, and the per-state session.
#pragma once

#include <lua.hpp>

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include <versor/affine.h>
#include <versor/budget.h>
#include <versor/geometry.h>

#include "script.h"

namespace versor::lua {

// What one script run keeps beside the Lua state: the implicit matrix stack
// (with where each push() happened, for the end-of-script check), where
// print() writes, and the budget kernel calls run under.
struct Session {
  MatrixStack stack;
  std::vector<std::string> push_sites;  // "file.lua:12:"
  std::ostream* out = nullptr;
  Resolution defaults;                              // defaults{fn =, fa =, fs =, tol =}
  std::filesystem::path script_dir;                 // import() resolves against it
  std::vector<std::filesystem::path> import_roots;  // the folders import() may read
  bool allow_absolute_imports = false;
  // require(): the script's folder, then --lib folders, then VERSOR_PATH's;
  // the script's folder as its path was given, for tracebacks.
  std::vector<std::filesystem::path> module_roots;
  std::filesystem::path script_shown_dir;
  // Set by run_script: its options (defines, output folder, limits), the
  // result param() and export() add to, and which -D values were used.
  const ScriptOptions* options = nullptr;
  ScriptResult* result = nullptr;
  std::vector<bool> define_used;
  Budget budget;  // the script's time limit and triangle limit (run_script); none by default
};

Session& session(lua_State* L);
// session(L).budget: what every binding passes to a kernel call that evaluates.
inline const Budget& budget(lua_State* L) {
  return session(L).budget;
}

class ArgTable;
// defaults{} with the fn =, fa =, fs =, tol = of `t` (when given) over them.
Resolution resolution(lua_State* L, const ArgTable* t);

// A rotation at idx: a quat value, Euler angles {x =, y =, z =} (or {x, y, z};
// OpenSCAD's order: about x, then y, then z), or angle[, axis] (axis
// defaults to z). rotation_args also returns how many arguments it took.
int rotation_args(lua_State* L, int idx, Quat& q);
Quat check_rotation(lua_State* L, int idx);
// A matrix value or a table of 3 or 4 rows of 4 numbers (affine).
Mat4 check_matrix(lua_State* L, int idx);
Affine check_affine(lua_State* L, int idx);

// The Shape methods of the mesh operations (bind_meshops.cpp):
// s:subdivide{...}, s:decimate{...}, s:smooth{...}, s:repair{...}; each
// entry wrapped in guarded<>, null-terminated. open_shapes puts them in the
// one Shape methods table.
extern const luaL_Reg meshops_methods[];
// Globals of bind_meshops.cpp: repair_import(path[, options]) -> shape,
// report: a mesh file import() would refuse, read as import() reads it
// and repaired.
extern const luaL_Reg meshops_functions[];
// import("outline.svg"), import("part.dxf", {layer =}), import{"part.dxf", layer =, fn =, ...}:
// a 2D shape (bind_text.cpp); import() of bind_shape.cpp hands these over.
int import_outline(lua_State* L);
// The Shape methods of bind_text.cpp: s:projection{cut =}.
extern const luaL_Reg text_methods[];

// Each open_* registers one part of the API. They run in the order
// open_versor (script.cpp) gives, after the session exists; none depends on
// another's registrations.
void open_session(lua_State* L, std::ostream& out);  // the Session, in the registry
void open_math(lua_State* L);     // quat, matrix, Transform, push/pop/translate/rotate/scale
void open_shapes(lua_State* L);   // Shape and its methods, constructors, booleans, place
void open_script(lua_State* L);   // param, export
void open_testing(lua_State* L);  // expect, tolerance (bind_testing.cpp)
void open_require(lua_State* L);  // require (bind_require.cpp)
void open_text(lua_State* L);     // text, font_list, projection (bind_text.cpp)
// string.find, match, gmatch, gsub by a matcher the time limit reaches
// (patterns.cpp), in place of Lua's.
void open_patterns(lua_State* L);
// For C functions that may loop long without running Lua: raises the time
// limit as the count hook does (so that pcall cannot catch it) once the
// run's deadline has passed; nothing in a state run_script did not make.
void poll_time_limit(lua_State* L);
// Session::module_roots for `script` (as given) and --lib `libs`, then VERSOR_PATH.
void set_module_roots(Session& s, const std::filesystem::path& script,
                      const std::vector<std::filesystem::path>& libs);
// A whitelisted state with the whole API: the one place that says in which
// order a state is set up (script.cpp).
void open_versor(lua_State* L, std::ostream& out);

}  // namespace versor::lua
