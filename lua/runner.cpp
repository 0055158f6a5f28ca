#include "runner.h"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <versor/eval.h>
#include <versor/export.h>
#include <versor/io.h>

#include "bindings.h"
#include "convert.h"

namespace versor::lua {
namespace {

struct Options {
  std::string script;
  std::string output;
  bool ascii = false;
  std::vector<std::string> allow_import;  // extra folders import() may read
  MeshFormat format = MeshFormat::Stl;
};

// Lua's print, writing to the session's stream.
int print(lua_State* L) {
  std::ostream& out = *session(L).out;
  const int n = lua_gettop(L);
  for (int i = 1; i <= n; ++i) {
    std::size_t len;
    const char* s = luaL_tolstring(L, i, &len);
    if (i > 1) out << '\t';
    out.write(s, static_cast<std::streamsize>(len));
    lua_pop(L, 1);
  }
  out << '\n';
  return 0;
}

// As lua.c's msghandler: a message plus a traceback.
int message_handler(lua_State* L) {
  const char* msg = lua_tostring(L, 1);
  if (msg == nullptr) {
    if (luaL_callmeta(L, 1, "__tostring") && lua_type(L, -1) == LUA_TSTRING) return 1;
    msg = lua_pushfstring(L, "(error object is a %s value)", luaL_typename(L, 1));
  }
  luaL_traceback(L, L, msg, 1);
  return 1;
}

struct StateCloser {
  void operator()(lua_State* L) const { lua_close(L); }
};

std::string summary(const Mesh& m) {
  const Box b = bounds(m);
  std::ostringstream s;
  s << m.triangles.size() << " triangles, volume " << format_number(volume(m)) << ", bounds "
    << to_string(b.min) << " to " << to_string(b.max);
  return s.str();
}

int run(const Options& o, std::ostream& out, std::ostream& err) {
  std::unique_ptr<lua_State, StateCloser> state(luaL_newstate());
  lua_State* L = state.get();
  if (!L) {
    err << "versor: cannot create a Lua state (out of memory)\n";
    return 1;
  }
  open_versor(L, out);
  {
    Session& s = session(L);
    namespace fs = std::filesystem;
    s.script_dir = fs::absolute(fs::path(o.script)).parent_path();
    s.import_roots.push_back(fs::weakly_canonical(s.script_dir));
    for (const std::string& dir : o.allow_import)
      s.import_roots.push_back(fs::weakly_canonical(dir));
    s.allow_absolute_imports = !o.allow_import.empty();
  }

  lua_pushcfunction(L, message_handler);
  const int handler = lua_gettop(L);
  if (luaL_loadfilex(L, o.script.c_str(), "t") != LUA_OK ||
      lua_pcall(L, 0, LUA_MULTRET, handler) != LUA_OK) {
    err << lua_tostring(L, -1) << '\n';
    return 1;
  }
  const Session& s = session(L);
  if (!s.push_sites.empty()) {
    for (const std::string& where : s.push_sites)
      err << where << " push() without a matching pop()\n";
    return 1;
  }

  const Shape* result = lua_gettop(L) > handler ? test<Shape>(L, handler + 1) : nullptr;
  if (!result) {
    if (o.output.empty()) return 0;
    err << o.script << ": the script returned "
        << (lua_gettop(L) > handler ? luaL_typename(L, handler + 1) : "nothing")
        << ", so there is nothing to write to " << o.output
        << " (end the script with: return shape)\n";
    return 1;
  }
  try {
    const Mesh result_mesh = to_mesh(*result);
    if (o.output.empty()) {
      out << "result: " << summary(result_mesh) << " (not written: give -o FILE.stl)\n";
      return 0;
    }
    const Precision precision = o.format == MeshFormat::Stl ? Precision::Float : Precision::Double;
    const Mesh m = round_for_export(result_mesh, precision);
    check_printable(m, precision);
    write_file_atomically(o.output, [&](std::ostream& f) {
      switch (o.format) {
        case MeshFormat::Stl:
          return o.ascii ? write_stl_ascii(f, m) : write_stl_binary(f, m);
        case MeshFormat::Off:
          return write_off(f, m);
        case MeshFormat::Obj:
          return write_obj(f, m);
      }
    });
    out << "wrote " << o.output << ": " << summary(m) << '\n';
  } catch (const Error& e) {
    err << o.script << ": " << e.what() << '\n';
    return 1;
  }
  return 0;
}

}  // namespace

void open_versor(lua_State* L, std::ostream& out) {
  // Whitelisted libraries only: no io, os, package, debug, coroutine.
  const luaL_Reg libs[] = {{LUA_GNAME, luaopen_base},       {LUA_STRLIBNAME, luaopen_string},
                           {LUA_TABLIBNAME, luaopen_table}, {LUA_MATHLIBNAME, luaopen_math},
                           {LUA_UTF8LIBNAME, luaopen_utf8}, {nullptr, nullptr}};
  for (const luaL_Reg* lib = libs; lib->func; ++lib) {
    luaL_requiref(L, lib->name, lib->func, 1);
    lua_pop(L, 1);
  }
  // Base functions that reach files or compile code at run time.
  for (const char* name : {"dofile", "loadfile", "load", "require"}) {
    lua_pushnil(L);
    lua_setglobal(L, name);
  }
  open_math(L);
  session(L).out = &out;
  lua_register(L, "print", guarded<print>);
  open_shapes(L);
}

int main(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  Options o;
  CLI::App app{"Versor: runs a Lua modeling script and writes the solid it returns."};
  app.name("versor");
  app.set_version_flag("--version", std::string("versor ") + VERSOR_VERSION);
  app.add_option("script", o.script, "the Lua script to run")->required()->check(CLI::ExistingFile);
  app.add_option(
      "-o,--output", o.output,
      "write the returned solid here; the format follows the extension: .stl, .off, .obj");
  app.add_flag("--ascii", o.ascii, "write ASCII STL instead of binary");
  app.add_option("--allow-import", o.allow_import,
                 "a folder import() may also read from (absolute paths are then allowed inside it)")
      ->check(CLI::ExistingDirectory);
  try {
    app.parse(argc, argv);
    if (!o.output.empty()) {
      const auto format = format_from_extension(o.output);
      if (!format) {
        throw CLI::ValidationError(
            "--output", "unsupported format '" +
                            std::filesystem::path(o.output).extension().string() + "' for " +
                            o.output + " (use .stl, .off or .obj)");
      }
      o.format = *format;
      if (o.ascii && o.format != MeshFormat::Stl) {
        throw CLI::ValidationError("--ascii", "--ascii is for .stl output only");
      }
    }
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) {  // --help, --version
      app.exit(e, out, err);
      return 0;
    }
    err << "versor: " << e.what() << "\nRun 'versor --help' for usage.\n";
    return 2;
  }
  return run(o, out, err);
}

}  // namespace versor::lua
