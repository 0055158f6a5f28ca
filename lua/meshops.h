// Lua bindings of the mesh operations (kernel versor/meshops.h) as shape
// methods: s:subdivide{...}, s:decimate{...}, s:smooth{...}, s:repair{...},
// and repair_import(path, {...}) for broken mesh files.
#pragma once

#include <lua.hpp>

namespace versor::lua {

// subdivide, decimate, smooth, repair: each takes (shape[, options]) and
// returns a new shape; repair also returns a report table. Null-terminated,
// every entry already wrapped in guarded<>, for the Shape methods table.
extern const luaL_Reg meshops_methods[];

// Globals: repair_import(path[, options]) -> shape, report: a mesh file
// import() would refuse, read as import() reads it and repaired.
extern const luaL_Reg meshops_functions[];

// Adds meshops_methods to the methods of the Shape metatable that
// open_shapes() created (the __index closure's upvalue) and
// meshops_functions to the globals. Call after open_shapes(L).
void open_meshops(lua_State* L);

}  // namespace versor::lua
