#include "runner.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <new>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <versor/error.h>
#include <versor/eval.h>
#include <versor/export.h>
#include <versor/io.h>
#include <versor/outline.h>
#include <versor/parallel.h>
#include <versor/timings.h>

#include "bindings.h"
#include "convert.h"
#include "limit_options.h"
#include "script.h"
#include "test_command.h"

namespace versor::lua {
namespace {

namespace fs = std::filesystem;

struct Options {
  ScriptOptions script;
  std::string output;
  std::vector<std::string> defines;  // name=value
  bool list_params = false;
  bool timings = false;             // print where the time went
  std::optional<long long> frames;  // --frames N: -o is a pattern with one %d
  long long frames_given = 0;
};

bool is_directory_target(const std::string& output) {
  return !output.empty() && (output.back() == '/' || fs::is_directory(output));
}

// Where each returned shape goes: -o FILE for one shape; FILE's stem plus
// "-name" for several; DIR/name.stl (or the script's name) under -o DIR/.
std::vector<fs::path> targets(const std::string& output, const fs::path& script,
                              const std::vector<NamedShape>& shapes) {
  std::vector<fs::path> out;
  if (is_directory_target(output)) {
    for (const NamedShape& s : shapes)
      out.push_back(fs::path(output) /
                    ((s.name.empty() ? script.stem().string() : s.name) + ".stl"));
    return out;
  }
  const fs::path file(output);
  for (const NamedShape& s : shapes) {
    if (shapes.size() == 1) {
      out.push_back(file);
    } else {
      fs::path p = file;
      p.replace_filename(file.stem().string() + "-" + s.name + file.extension().string());
      out.push_back(p);
    }
  }
  return out;
}

// "812.3 ms in all: booleans 540.1 ms (3), ...".
std::string timings_line(std::chrono::steady_clock::time_point start) {
  const double all =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f ms", all);
  return std::string(buf) + " in all: " + describe(stage_totals());
}

int run(Options& o, std::ostream& out, std::ostream& err) {
  o.script.out = &out;
  o.script.err = &err;
  o.script.dry_run = o.list_params;
  if (!o.output.empty()) {
    o.script.output_dir =
        is_directory_target(o.output) ? fs::path(o.output) : fs::path(o.output).parent_path();
    if (o.script.output_dir.empty()) o.script.output_dir = ".";
    if (is_directory_target(o.output) && !o.list_params) {
      std::error_code ec;  // made before the script runs, so export() can write there
      fs::create_directories(o.output, ec);
      if (ec) {
        err << "versor: cannot create the output folder " << o.output << ": " << ec.message()
            << '\n';
        return 1;
      }
    }
  }
  const ScriptResult r = run_script(o.script);
  if (!r.ok) {
    err << r.error << '\n';
    return 1;
  }
  if (o.list_params) {
    if (r.params.empty()) out << o.script.script.string() << " has no parameters\n";
    for (const Param& p : r.params) {
      out << p.name << " = " << p.default_text;
      if (p.value_text != p.default_text) out << " (now " << p.value_text << ")";
      if (!p.help.empty()) out << "  -- " << p.help;
      out << '\n';
    }
    return 0;
  }
  const std::string script = o.script.script.string();
  try {
    if (o.output.empty()) {
      for (const NamedShape& s : r.shapes) {
        out << (s.name.empty() ? "result" : s.name) << ": ";
        if (s.shape.dim() == Dim::Two) {  // a 2D result: its outline
          const Polygon2 p = to_polygon(s.shape, r.budget);
          out << p.rings.size() << " rings, area " << format_number(area(p))
              << " (not written: give -o FILE.svg or FILE.dxf)\n";
          continue;
        }
        out << summary(to_mesh(s.shape, r.budget)) << " (not written: give -o FILE.stl)\n";
      }
      return 0;
    }
    if (r.shapes.empty()) {
      if (!r.exported.empty()) return 0;
      err << script << ": the script returned nothing, so there is nothing to write to " << o.output
          << " (end the script with: return shape)\n";
      return 1;
    }
    const std::vector<fs::path> paths = targets(o.output, o.script.script, r.shapes);
    ExportOptions e = export_options(o.script, r);
    auto write = [&](const fs::path& path, const std::vector<NamedShape>& shapes) {
      if (const auto outline = outline_format_from_extension(path)) {  // .svg, .dxf: 2D
        const Shape& s = shapes.front().shape;
        if (s.dim() != Dim::Two) {
          throw Error(ErrorCode::InvalidArgument,
                      path.string() + " takes a 2D shape, and this one is 3D (" + s.kind() +
                          "; projection{s} gives its outline)",
                      s.site());
        }
        const Polygon2 p = to_polygon(s, r.budget);
        write_outline(path, p, *outline);
        out << "wrote " << path.string() << ": " << p.rings.size() << " rings, area "
            << format_number(area(p)) << '\n';
        return;
      }
      const Exported done = export_parts(path, shapes, e);
      e.triangles_before += done.triangles;
      out << "wrote " << path.string() << ": " << done.summary << '\n';
    };
    const auto format = format_from_extension(o.output);
    if (!is_directory_target(o.output) && format && holds_parts(*format)) {
      write(o.output, r.shapes);  // one 3MF, every shape
      return 0;
    }
    for (std::size_t i = 0; i < paths.size(); ++i) write(paths[i], {r.shapes[i]});
  } catch (const Error& e) {
    err << located(e, script) << '\n';
    return 1;
  }
  return 0;
}

// --frames N: the script runs N times, each in its own Lua state and in
// parallel on the shared pool, with t = i/N (as OpenSCAD's $t), and frame i
// goes through the same export as a single run to the -o pattern with %d
// (or %0Wd) replaced by i. A failing frame is reported with its t; the others
// are still written.
int run_frames(const Options& o, std::ostream& out, std::ostream& err) {
  const std::string script = o.script.script.string();
  const long long n = *o.frames;
  if (n < 1 || n > 100000) {
    err << "versor: --frames " << n << ": the number of frames must be 1 to 100000\n";
    return 1;
  }
  static const std::regex conversion("%(0?[0-9]*)d");
  const auto count = std::distance(
      std::sregex_iterator(o.output.begin(), o.output.end(), conversion), std::sregex_iterator());
  std::smatch m;
  std::regex_search(o.output, m, conversion);
  const std::string rest = std::string(m.prefix()) + std::string(m.suffix());
  if (o.output.empty() || count != 1 || rest.find('%') != std::string::npos) {
    err << "versor: --frames needs -o with one frame number in it, such as out/frame_%03d.stl"
        << (o.output.empty() ? std::string() : " (got '" + o.output + "')") << '\n';
    return 1;
  }
  const std::string flags = m[1];
  const int width = flags.empty() ? 0 : std::stoi(flags);
  const std::string prefix = m.prefix(), suffix = m.suffix();
  std::vector<std::string> outs(static_cast<std::size_t>(n)), errs(outs.size());
  std::vector<int> status(outs.size(), 0);
  parallel_for(
      outs.size(),
      [&](std::size_t i) {
        Options f = o;
        f.frames.reset();
        std::string number = std::to_string(i);
        if (static_cast<int>(number.size()) < width)
          number.insert(0, static_cast<std::size_t>(width) - number.size(), '0');
        f.output = prefix + number + suffix;
        const double t = static_cast<double>(i) / static_cast<double>(n);
        std::ostringstream text;
        text.precision(17);
        text << t;
        std::erase_if(f.script.defines, [](const Define& d) { return d.name == "t"; });
        f.script.defines.push_back({"t", text.str()});
        std::error_code ec;
        const fs::path parent = fs::path(f.output).parent_path();
        if (!parent.empty()) fs::create_directories(parent, ec);
        std::ostringstream fo, fe;
        status[i] = run(f, fo, fe);
        outs[i] = fo.str();
        if (status[i] != 0)
          errs[i] = "frame " + std::to_string(i) + " (t = " + text.str() + "): " + fe.str();
      },
      Budget{});
  int failed = 0;
  for (std::size_t i = 0; i < outs.size(); ++i) {
    out << outs[i];
    err << errs[i];
    failed += status[i] != 0;
  }
  if (failed > 0) {
    err << script << ": " << failed << " of " << n << " frames failed\n";
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  if (argc > 1 && std::string_view(argv[1]) == "test") return test_main(argc, argv, out, err);
  Options o;
  Limits& lim = o.script.limits;
  CLI::App app{"Versor: runs a Lua modeling script and writes the solids it returns."};
  app.name("versor");
  app.footer(
      "versor test [DIR|FILE ...] runs the script regression suite: see versor test --help.");
  app.set_version_flag("--version", std::string("versor ") + VERSOR_VERSION);
  std::string script;
  app.add_option("script", script, "the Lua script to run")->required()->check(CLI::ExistingFile);
  app.add_option("-o,--output", o.output,
                 "write the returned solid here (.stl, .off, .obj, .3mf; .svg, .dxf for a 2D "
                 "shape); several returned shapes "
                 "go to FILE-name.ext, all into one .3mf, or to DIR/name.stl when this ends with "
                 "'/'; export() writes in this folder");
  app.add_option("-D,--define", o.defines,
                 "set a param(): name=value (numbers, true/false, "
                 "strings, vectors as [1,2,3])");
  app.add_flag("--params", o.list_params, "list the script's parameters and exit");
  app.add_flag("--timings", o.timings,
               "print where the time went (booleans, meshes, checks, writing) on standard error");
  CLI::Option* frames =
      app.add_option("--frames", o.frames_given,
                     "animation: run the script N times with t = 0, 1/N, ... (param(\"t\") or "
                     "time()), in parallel, writing frame i to -o with its %d (or %03d) set to i");
  app.add_flag("--ascii", o.script.ascii_stl, "write ASCII STL instead of binary");
  app.add_option("--allow-import", o.script.import_roots,
                 "a folder import() may also read from (absolute paths are then allowed inside it)")
      ->check(CLI::ExistingDirectory);
  app.add_option("--lib", o.script.module_roots,
                 "a folder require() searches after the script's own (before VERSOR_PATH)")
      ->check(CLI::ExistingDirectory);
  const LimitOptions limit_options(app, lim);
  try {
    app.parse(argc, argv);
    o.script.script = script;
    limit_options.apply();
    for (const std::string& d : o.defines) {
      const auto eq = d.find('=');
      if (eq == std::string::npos || eq == 0)
        throw CLI::ValidationError("-D", "'" + d + "' is not name=value");
      o.script.defines.push_back({d.substr(0, eq), d.substr(eq + 1)});
    }
    if (!o.output.empty() && !is_directory_target(o.output) &&
        !outline_format_from_extension(o.output)) {
      if (!format_from_extension(o.output)) {
        throw CLI::ValidationError(
            "--output", "unsupported format '" + fs::path(o.output).extension().string() +
                            "' for " + o.output +
                            " (use .stl, .off, .obj or .3mf, .svg or .dxf for 2D, or DIR/)");
      }
      if (o.script.ascii_stl && format_from_extension(o.output) != MeshFormat::Stl)
        throw CLI::ValidationError("--ascii", "--ascii is for .stl output only");
    }
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) {  // --help, --version
      app.exit(e, out, err);
      return 0;
    }
    err << "versor: " << e.what() << "\nRun 'versor --help' for usage.\n";
    return 2;
  }
  // Running out of memory is a message and exit 1, never an abort.
  auto caught = [&](auto&& body) -> int {
    try {
      return body();
    } catch (const std::bad_alloc&) {
      err << o.script.script.string()
          << ": out of memory while building the model (make it smaller, or lower "
             "--max-geometry to stop such runs sooner)\n";
    } catch (const std::exception& e) {
      err << o.script.script.string() << ": " << e.what() << '\n';
    }
    return 1;
  };
  auto run_caught = [&] { return caught([&] { return run(o, out, err); }); };
  if (frames->count() > 0) {
    o.frames = o.frames_given;
    o.timings = false;  // (totals of frames run at once would mix; time a single run)
    return caught([&] { return run_frames(o, out, err); });
  }
  if (!o.timings) return run_caught();
  reset_stage_totals();  // (a process may run several: the tests do)
  const auto start = std::chrono::steady_clock::now();
  const int status = run_caught();
  err << "timings: " << timings_line(start) << '\n';
  return status;
}

}  // namespace versor::lua
