// Registration of the Versor API into a Lua state, and the per-state session.
#pragma once

#include <lua.hpp>

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include <versor/affine.h>
#include <versor/geometry.h>

namespace versor::lua {

// What one script run keeps beside the Lua state: the implicit matrix stack
// (with where each push() happened, for the end-of-script check) and where
// print() writes.
struct Session {
  MatrixStack stack;
  std::vector<std::string> push_sites;  // "file.lua:12:"
  std::ostream* out = nullptr;
  Resolution defaults;                              // defaults{fn =, fa =, fs =, tol =}
  std::filesystem::path script_dir;                 // import() resolves against it
  std::vector<std::filesystem::path> import_roots;  // the folders import() may read
  bool allow_absolute_imports = false;
};

Session& session(lua_State* L);

// Quat from (angle, axis) or a quat value at idx; axis defaults to z.
Quat check_rotation(lua_State* L, int idx);

void open_math(lua_State* L);    // quat, matrix, Transform, push/pop/translate/rotate/scale
void open_shapes(lua_State* L);  // cube, circle, place, shape methods
// A whitelisted state's globals: the session, print to `out`, and the API.
void open_versor(lua_State* L, std::ostream& out);

}  // namespace versor::lua
