// param() and export(): what ties a script to its command line.
#include <versor/error.h>
#include <versor/eval.h>
#include <versor/export.h>
#include <versor/outline.h>
#include <versor/paths.h>

#include <cmath>
#include <string>
#include <string_view>

#include "bindings.h"
#include "convert.h"

namespace versor::lua {
namespace {

std::string trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t");
  return std::string(s.substr(first, last - first + 1));
}

// Pushes the value of `text` as a number; false when it is not one.
bool push_number(lua_State* L, const std::string& text) {
  return !text.empty() && lua_stringtonumber(L, text.c_str()) == text.size() + 1;
}

// Pushes -D's text converted to the type of the default at `def`; on a
// mismatch, raises an error naming the parameter, its type and the text.
void push_override(lua_State* L, const std::string& name, int def, const std::string& text) {
  auto refuse = [&](const char* expected) {
    luaL_error(L, "-D %s=%s: %s is %s (its default is %s)", name.c_str(), text.c_str(),
               name.c_str(), expected, luaL_tolstring(L, def, nullptr));
  };
  switch (lua_type(L, def)) {
    case LUA_TNUMBER:
      if (!push_number(L, trim(text))) refuse("a number");
      if (lua_isinteger(L, def) && !lua_isinteger(L, -1)) {
        // An integer default stays an integer when the value is whole.
        lua_Integer i;
        const lua_Number v = lua_tonumber(L, -1);
        if (v == std::floor(v) && lua_numbertointeger(v, &i)) {  // (it only checks the range)
          lua_pop(L, 1);
          lua_pushinteger(L, i);
        }
      }
      return;
    case LUA_TBOOLEAN: {
      const std::string t = trim(text);
      if (t != "true" && t != "false") refuse("a boolean (true or false)");
      lua_pushboolean(L, t == "true");
      return;
    }
    case LUA_TSTRING: {
      std::string t = text;
      if (t.size() >= 2 && (t.front() == '"' || t.front() == '\'') && t.back() == t.front())
        t = t.substr(1, t.size() - 2);
      lua_pushlstring(L, t.data(), t.size());
      return;
    }
    case LUA_TTABLE: {
      // [1,2,3], {1,2,3} or 1,2,3: as many numbers as the default has.
      std::string t = trim(text);
      if (t.size() >= 2 &&
          ((t.front() == '[' && t.back() == ']') || (t.front() == '{' && t.back() == '}')))
        t = t.substr(1, t.size() - 2);
      const lua_Integer want = luaL_len(L, def);
      lua_createtable(L, static_cast<int>(want), 0);
      lua_Integer n = 0;
      std::size_t start = 0;
      while (start <= t.size()) {
        const std::size_t comma = t.find(',', start);
        const std::string item = trim(std::string_view(t).substr(
            start, comma == std::string::npos ? std::string::npos : comma - start));
        if (!push_number(L, item)) refuse("a vector of numbers like [1,2,3]");
        lua_rawseti(L, -2, ++n);
        if (comma == std::string::npos) break;
        start = comma + 1;
      }
      if (n != want) {
        luaL_error(L, "-D %s=%s: %s is a vector of %d numbers, got %d", name.c_str(), text.c_str(),
                   name.c_str(), static_cast<int>(want), static_cast<int>(n));
      }
      return;
    }
    default:
      refuse("of a type -D cannot set");
  }
}

std::string shown(lua_State* L, int idx) {
  if (lua_type(L, idx) != LUA_TTABLE) return luaL_tolstring(L, idx, nullptr);
  std::string s = "[";
  const lua_Integer n = luaL_len(L, idx);
  for (lua_Integer i = 1; i <= n; ++i) {
    lua_geti(L, idx, i);
    s += (i > 1 ? "," : "") + std::string(luaL_tolstring(L, -1, nullptr));
    lua_pop(L, 2);
  }
  return s + "]";
}

// param(name, default, help): the default, or the -D value of that name.
int param(lua_State* L) {
  const std::string name = luaL_checkstring(L, 1);
  if (name.empty() || name.find_first_of("= \t") != std::string::npos)
    luaL_argerror(L, 1, "a parameter name is one word, without '=' or spaces");
  luaL_checkany(L, 2);
  const int type = lua_type(L, 2);
  if (type != LUA_TNUMBER && type != LUA_TBOOLEAN && type != LUA_TSTRING && type != LUA_TTABLE) {
    luaL_argerror(
        L, 2,
        lua_pushfstring(L, "the default must be a number, boolean, string or vector, got %s",
                        luaL_typename(L, 2)));
  }
  if (type == LUA_TTABLE && !is_vector(L, 2)) check_vec3(L, 2);  // names the problem
  const char* help = luaL_optstring(L, 3, "");

  Session& s = session(L);
  lua_settop(L, 3);
  bool overridden = false;
  if (s.options) {
    // The last -D of a name wins, as with compilers.
    for (std::size_t i = s.options->defines.size(); i-- > 0;) {
      const Define& d = s.options->defines[i];
      if (d.name != name) continue;
      for (std::size_t j = 0; j < s.options->defines.size(); ++j)
        if (s.options->defines[j].name == name) s.define_used[j] = true;
      push_override(L, name, 2, d.value);
      overridden = true;
      break;
    }
  }
  if (!overridden) lua_pushvalue(L, 2);
  if (s.result) {
    bool known = false;
    for (const Param& p : s.result->params) known = known || p.name == name;
    if (!known) s.result->params.push_back({name, shown(L, 2), shown(L, 4), help});
    lua_settop(L, 4);
  }
  return 1;
}

// time(): the animation time, param("t", 0): versor --frames N sets t to
// 0, 1/N, ..., (N - 1)/N in the frames' runs (as OpenSCAD's $t).
int time_param(lua_State* L) {
  lua_settop(L, 0);
  lua_pushliteral(L, "t");
  lua_pushinteger(L, 0);
  lua_pushliteral(L, "animation time in [0, 1): versor --frames N sets it");
  return param(L);
}

// export(shape, "name.stl"): written now, inside the output folder.
int export_shape(lua_State* L) {
  const Shape& shape = check<Shape>(L, 1);
  const std::string request = luaL_checkstring(L, 2);
  Session& s = session(L);
  if (!s.options || s.options->dry_run) return 0;
  if (const auto outline = outline_format_from_extension(request)) {  // .svg, .dxf: a 2D shape
    if (shape.dim() != Dim::Two)
      luaL_argerror(
          L, 1, "an .svg or .dxf file takes a 2D shape (projection{s} gives a solid's outline)");
    const Polygon2 p = to_polygon(shape, budget(L));
    if (s.options->output_dir.empty()) {
      if (s.out)
        *s.out << "export " << request << ": area " << format_number(area(p))
               << " (not written: give -o FILE or -o DIR/)\n";
      return 0;
    }
    const auto path = resolve_output(request, s.options->output_dir);
    std::error_code ec;
    std::filesystem::create_directories(path.parent_path(), ec);  // inside the output folder
    write_outline(path, p, *outline);
    s.result->exported.push_back(path);
    if (s.out)
      *s.out << "wrote " << path.string() << ": " << p.rings.size() << " rings, area "
             << format_number(area(p)) << '\n';
    return 0;
  }
  if (s.options->output_dir.empty()) {
    if (s.out) {
      *s.out << "export " << request << ": " << summary(to_mesh(shape, budget(L)))
             << " (not written: give -o FILE or -o DIR/)\n";
    }
    return 0;
  }
  const auto path = resolve_output(request, s.options->output_dir);
  std::error_code ec;
  std::filesystem::create_directories(path.parent_path(), ec);  // inside the output folder
  const Exported done = export_parts(path, {{"", shape}}, export_options(*s.options, *s.result));
  s.result->triangles_written += done.triangles;
  s.result->exported.push_back(path);
  if (s.out) *s.out << "wrote " << path.string() << ": " << done.summary << '\n';
  return 0;
}

}  // namespace

void open_script(lua_State* L) {
  lua_register(L, "param", guarded<param>);
  lua_register(L, "time", guarded<time_param>);
  lua_register(L, "export", guarded<export_shape>);
}

}  // namespace versor::lua
