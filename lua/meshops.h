// Lua bindings of the mesh operations (kernel versor/meshops.h) as shape
// methods: s:subdivide{...}, s:decimate{...}, s:smooth{...}, s:repair{...}.
#pragma once

#include <lua.hpp>

namespace versor::lua {

// subdivide, decimate, smooth, repair: each takes (shape[, options]) and
// returns a new shape; repair also returns a report table. Null-terminated,
// every entry already wrapped in guarded<>, for the Shape methods table.
extern const luaL_Reg meshops_methods[];

// Adds meshops_methods to the methods of the Shape metatable that
// open_shapes() created (the __index closure's upvalue). Call after
// open_shapes(L).
void open_meshops(lua_State* L);

}  // namespace versor::lua
