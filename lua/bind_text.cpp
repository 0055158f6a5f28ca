// OpenSCAD's 2D staples: text{...}, font_list(), projection{...}.
#include <versor/heightmap.h>
#include <versor/outline.h>
#include <versor/paths.h>
#include <versor/text.h>

#include <cmath>
#include <filesystem>
#include <optional>

#include <string>
#include <vector>

#include "bindings.h"
#include "convert.h"

namespace versor::lua {
namespace {

// text("Hello") or text{"Hello", size =, font =, halign =, valign =, spacing =,
// direction =, language =, script =, fn =, fa =, fs =, tol =}
int text(lua_State* L) {
  TextLayout layout;
  if (!lua_istable(L, 1)) {
    layout.text = luaL_checkstring(L, 1);
    layout.resolution = resolution(L, nullptr);
  } else {
    const ArgTable t(L, 1,
                     {"text", "size", "font", "halign", "valign", "spacing", "direction",
                      "language", "script", "fn", "fa", "fs", "tol"},
                     1);
    if (get_arg(L, 1, "text", 1) != LUA_TSTRING && !lua_isnumber(L, -1))
      luaL_argerror(L, 1, "text needs its string: text{\"Hello\", size = 10}");
    layout.text = lua_tostring(L, -1);
    lua_pop(L, 1);
    layout.size = t.number("size").value_or(layout.size);
    layout.font = t.string("font").value_or("");
    layout.halign = t.string("halign").value_or(layout.halign);
    layout.valign = t.string("valign").value_or(layout.valign);
    layout.spacing = t.number("spacing").value_or(layout.spacing);
    layout.direction = t.string("direction").value_or(layout.direction);
    layout.language = t.string("language").value_or(layout.language);
    layout.script = t.string("script").value_or("");
    layout.resolution = resolution(L, &t);
  }
  push(L, Shape::text(layout));
  return 1;
}

int font_list(lua_State* L) {  // font_list() -> {"DejaVu Sans", "Liberation Mono", ...}
  const std::vector<std::string> families = font_families();
  lua_createtable(L, static_cast<int>(families.size()), 0);
  for (std::size_t i = 0; i < families.size(); ++i) {
    lua_pushstring(L, families[i].c_str());
    lua_rawseti(L, -2, static_cast<lua_Integer>(i + 1));
  }
  return 1;
}

// projection{s, cut = false} or s:projection{cut = true} / s:projection(true)
int projection(lua_State* L) {
  const Shape* method = test<Shape>(L, 1);
  bool cut = false;
  const Shape* s = method;
  if (method) {
    if (lua_istable(L, 2)) {
      const ArgTable t(L, 2, {"cut"});
      cut = t.boolean("cut").value_or(false);
    } else if (!lua_isnoneornil(L, 2)) {
      luaL_checktype(L, 2, LUA_TBOOLEAN);
      cut = lua_toboolean(L, 2);
    }
  } else {
    const ArgTable t(L, 1, {"cut"}, 1);
    lua_geti(L, 1, 1);
    s = &check<Shape>(L, lua_gettop(L));
    lua_pop(L, 1);  // (the table keeps the shape alive)
    cut = t.boolean("cut").value_or(false);
  }
  push(L, s->projection(cut, budget(L)));
  return 1;
}

// surface{file = "h.png" | "h.dat", center =, invert =, scale = k | {sx, sy, sz}}
int surface(lua_State* L) {
  const Session& s = session(L);
  const ArgTable t(L, 1, {"file", "center", "invert", "scale"}, 1);
  const auto request = t.string("file");
  if (!request) luaL_argerror(L, 1, "surface needs file = \"heights.png\" or a .dat text matrix");
  Vec3 scale{1, 1, 1};
  if (t.push("scale") != LUA_TNIL) scale = check_scale_args(L, lua_gettop(L));
  lua_pop(L, 1);
  if (!(scale.x != 0 && scale.y != 0 && scale.z != 0) ||
      !std::isfinite(scale.x * scale.y * scale.z))
    luaL_argerror(L, 1, "surface scale must be finite and nonzero");
  const std::filesystem::path file =
      resolve_confined(*request, s.script_dir, s.import_roots, s.allow_absolute_imports);
  const Heightmap h = read_heightmap(file, t.boolean("invert").value_or(false));
  push(L, Shape::from_mesh(surface_mesh(h, t.boolean("center").value_or(false), scale),
                           "surface " + *request));
  return 1;
}

}  // namespace

int import_outline(lua_State* L) {
  const Session& s = session(L);
  const int t_idx = lua_istable(L, 1) ? 1 : lua_istable(L, 2) ? 2 : 0;
  std::optional<ArgTable> t;
  if (t_idx)
    t.emplace(L, t_idx, std::initializer_list<const char*>{"layer", "fn", "fa", "fs", "tol"},
              t_idx == 1 ? 1 : 0);
  if (t_idx == 1)
    lua_geti(L, 1, 1);
  else
    lua_pushvalue(L, 1);
  const std::string request = luaL_checkstring(L, -1);
  lua_pop(L, 1);
  const std::filesystem::path file =
      resolve_confined(request, s.script_dir, s.import_roots, s.allow_absolute_imports);
  OutlineRead o;
  o.resolution = resolution(L, t ? &*t : nullptr);
  if (t) o.layer = t->string("layer").value_or("");
  if (!outline_format_from_extension(file))
    luaL_argerror(L, 1, "named arguments (layer =, fn =) are for .svg and .dxf files");
  push(L, Shape::outline(read_outline(file, o), request));
  return 1;
}

const luaL_Reg text_methods[] = {{"projection", guarded<projection>}, {nullptr, nullptr}};

void open_text(lua_State* L) {
  const luaL_Reg globals[] = {{"text", guarded<text>},
                              {"font_list", guarded<font_list>},
                              {"projection", guarded<projection>},
                              {"surface", guarded<surface>},
                              {nullptr, nullptr}};
  lua_pushglobaltable(L);
  luaL_setfuncs(L, globals, 0);
  lua_pop(L, 1);
}

}  // namespace versor::lua
