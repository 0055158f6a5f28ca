#include "runner.h"

#include <CLI/CLI.hpp>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mutex>
#include <new>
#include <optional>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <versor/error.h>
#include <versor/eval.h>
#include <versor/export.h>
#include <versor/io.h>
#include <versor/outline.h>
#include <versor/parallel.h>
#include <versor/render.h>
#include <versor/timings.h>

#include "bindings.h"
#include "convert.h"
#include "limit_options.h"
#include "script.h"
#include "test_command.h"
#include "watch.h"
#include "watchdog.h"

namespace versor::lua {
namespace {

namespace fs = std::filesystem;

struct Options {
  ScriptOptions script;
  std::vector<std::string> outputs;  // each -o, in order
  std::vector<std::string> defines;  // name=value
  bool list_params = false;
  // Pictures: --size, --view, --camera, --ortho, --background, --no-outline.
  std::string size, view, camera, background;
  bool ortho = false, no_outline = false;
  // The progress line: on when standard error is a terminal (or the hidden
  // --assume-terminal says so, for tests), after progress_after seconds;
  // --quiet turns it off.
  bool quiet = false, assume_terminal = false;
  double progress_after = 1;
  bool timings = false;             // print where the time went
  std::optional<long long> frames;  // --frames N: -o is a pattern with one %d
  long long frames_given = 0;
};

// One line on a terminal while booleans run: how many are done and which is
// running, redrawn in place ("\r", erase to the end of the line) once the
// run has taken progress_after seconds; erased before anything else is
// printed. Called from the kernel's threads.
class ProgressLine {
 public:
  ProgressLine(std::ostream& err, double after)
      : err_(err), after_(after), start_(std::chrono::steady_clock::now()) {}
  ~ProgressLine() { clear(); }
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  void operator()(const std::string& what, bool done) {
    const std::lock_guard lock(mutex_);
    if (!done) {
      running_.push_back(what);
    } else {
      ++done_;
      const auto it = std::find(running_.begin(), running_.end(), what);
      if (it != running_.end()) running_.erase(it);
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (seconds < after_) return;
    err_ << '\r' << done_ << (done_ == 1 ? " boolean" : " booleans") << " done"
         << (running_.empty() ? "" : ", now: " + running_.back()) << " ("
         << format_number(std::round(seconds * 10) / 10) << " s)\033[K" << std::flush;
    shown_ = true;
  }
  void clear() {
    const std::lock_guard lock(mutex_);
    if (shown_) err_ << "\r\033[K" << std::flush;
    shown_ = false;
  }

 private:
  std::ostream& err_;
  double after_;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
  std::vector<std::string> running_;
  std::size_t done_ = 0;
  bool shown_ = false;
};

bool is_directory_target(const std::string& output) {
  return !output.empty() && (output.back() == '/' || fs::is_directory(output));
}

// Whether one file of this extension holds every returned shape (3MF
// objects, one picture of them all).
bool holds_all(const std::string& output) {
  if (is_image_file(output)) return true;
  const auto format = format_from_extension(output);
  return format && holds_parts(*format);
}

// Where each returned shape goes for one -o: FILE for one shape; FILE's stem
// plus "-name" for several; DIR/name.stl (or the script's name) under -o DIR/;
// every shape into one .3mf or .png.
std::vector<ExportTarget> targets(const std::string& output, const fs::path& script,
                                  const std::vector<NamedShape>& shapes) {
  std::vector<ExportTarget> out;
  if (is_directory_target(output)) {
    for (const NamedShape& s : shapes)
      out.push_back(
          {fs::path(output) / ((s.name.empty() ? script.stem().string() : s.name) + ".stl"), {s}});
    return out;
  }
  const fs::path file(output);
  if (holds_all(output) || shapes.size() == 1) return {{file, shapes}};
  for (const NamedShape& s : shapes) {
    fs::path p = file;
    p.replace_filename(file.stem().string() + "-" + s.name + file.extension().string());
    out.push_back({p, {s}});
  }
  return out;
}

// --size WxH, --view, --camera az,el[,dist], --background into `e`; "" or a
// one-line message naming the flag.
std::string picture_options(const Options& o, ExportOptions& e) {
  RenderOptions& r = e.render;
  if (!o.size.empty()) {
    const auto x = o.size.find('x');
    std::size_t end1 = 0, end2 = 0;
    try {
      if (x == std::string::npos) throw std::invalid_argument("no x");
      r.width = std::stoi(o.size.substr(0, x), &end1);
      r.height = std::stoi(o.size.substr(x + 1), &end2);
    } catch (const std::exception&) {
      end1 = std::string::npos;
    }
    if (end1 != x || x + 1 + end2 != o.size.size())
      return "--size " + o.size + ": give the picture's size as WIDTHxHEIGHT, such as 800x600";
  }
  if (!o.view.empty()) {
    const auto view = parse_view(o.view);
    if (!view) {
      return "--view " + o.view +
             ": unknown view (use iso, front, back, left, right, top or bottom)";
    }
    r.camera = camera_for(*view);
    e.camera_set = true;
  }
  if (!o.camera.empty()) {
    std::vector<double> v;
    std::size_t at = 0;
    bool ok = true;
    while (ok && at <= o.camera.size()) {
      const auto comma = std::min(o.camera.find(',', at), o.camera.size());
      try {
        std::size_t used = 0;
        const std::string part = o.camera.substr(at, comma - at);
        v.push_back(std::stod(part, &used));
        ok = used == part.size();
      } catch (const std::exception&) {
        ok = false;
      }
      at = comma + 1;
    }
    if (!ok || v.size() < 2 || v.size() > 3)
      return "--camera " + o.camera + ": give azimuth,elevation[,distance] in degrees";
    r.camera = {v[0], v[1], v.size() == 3 ? v[2] : 0};
    e.camera_set = true;
  }
  if (!o.background.empty()) {
    const auto c = o.background == "none" || o.background == "transparent"
                       ? std::optional<Color>(Color{1, 1, 1, 0})
                       : parse_color(o.background);
    if (!c) {
      return "--background " + o.background +
             ": not a colour (a CSS name, #rrggbb, #rrggbbaa or none)";
    }
    r.background = *c;
  }
  r.ortho = o.ortho;
  r.outline = !o.no_outline;
  // The size and the camera apart, so the message names the flag at fault.
  RenderOptions size;
  size.width = r.width;
  size.height = r.height;
  RenderOptions camera;
  camera.camera = r.camera;
  try {
    check_render_options(size);
  } catch (const Error& err) {
    return "--size " + o.size + ": " + err.what();
  }
  try {
    check_render_options(camera);
  } catch (const Error& err) {
    return "--camera " + o.camera + ": " + err.what();
  }
  return {};
}

// "812.3 ms in all: booleans 540.1 ms (3), ...".
std::string timings_line(std::chrono::steady_clock::time_point start) {
  const double all =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f ms", all);
  return std::string(buf) + " in all: " + describe(stage_totals());
}

// One run of the script; `files` (when given) gets the script and the files
// it imported, for versor watch.
int run(Options& o, std::ostream& out, std::ostream& err, std::vector<fs::path>* files = nullptr) {
  o.script.out = &out;
  o.script.err = &err;
  o.script.dry_run = o.list_params;
  if (const std::string bad = picture_options(o, o.script.export_options); !bad.empty()) {
    err << "versor: " << bad << '\n';
    return 1;
  }
  std::shared_ptr<ProgressLine> progress;
  const bool terminal = o.assume_terminal || (&err == &std::cerr && isatty(STDERR_FILENO));
  if (terminal && !o.quiet && !o.list_params) {
    progress = std::make_shared<ProgressLine>(err, o.progress_after);
    o.script.progress = [progress](const std::string& what, bool done) { (*progress)(what, done); };
  }
  // Erases the progress line before anything else is printed.
  auto quiet_line = [&] {
    if (progress) progress->clear();
  };
  if (!o.outputs.empty()) {
    const std::string& first = o.outputs.front();  // export() writes in its folder
    o.script.output_dir =
        is_directory_target(first) ? fs::path(first) : fs::path(first).parent_path();
    if (o.script.output_dir.empty()) o.script.output_dir = ".";
  }
  for (const std::string& output : o.outputs) {
    if (is_directory_target(output) && !o.list_params) {
      std::error_code ec;  // made before the script runs, so export() can write there
      fs::create_directories(output, ec);
      if (ec) {
        err << "versor: cannot create the output folder " << output << ": " << ec.message() << '\n';
        return 1;
      }
    }
  }
  const ScriptResult r = run_script(o.script);
  if (files) *files = r.imported;
  quiet_line();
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
    if (o.outputs.empty()) {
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
      err << script << ": the script returned nothing, so there is nothing to write to "
          << o.outputs.front() << " (end the script with: return shape)\n";
      return 1;
    }
    // Every -o from one evaluation; nothing is written unless all are ready.
    std::vector<ExportTarget> all;
    for (const std::string& output : o.outputs) {
      for (ExportTarget& t : targets(output, o.script.script, r.shapes))
        all.push_back(std::move(t));
    }
    const std::vector<Exported> done = export_all(all, export_options(o.script, r));
    quiet_line();
    for (std::size_t i = 0; i < all.size(); ++i)
      out << "wrote " << all[i].path.string() << ": " << done[i].summary << '\n';
  } catch (const Error& e) {
    quiet_line();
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
  if (o.outputs.size() > 1) {
    err << "versor: --frames takes one -o pattern, such as out/frame_%03d.png\n";
    return 1;
  }
  const std::string pattern = o.outputs.empty() ? std::string() : o.outputs.front();
  static const std::regex conversion("%(0?[0-9]*)d");
  const auto count = std::distance(std::sregex_iterator(pattern.begin(), pattern.end(), conversion),
                                   std::sregex_iterator());
  std::smatch m;
  std::regex_search(pattern, m, conversion);
  const std::string rest = std::string(m.prefix()) + std::string(m.suffix());
  if (pattern.empty() || count != 1 || rest.find('%') != std::string::npos) {
    err << "versor: --frames needs -o with one frame number in it, such as out/frame_%03d.stl"
        << (pattern.empty() ? std::string() : " (got '" + pattern + "')") << '\n';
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
        f.outputs = {prefix + number + suffix};
        const double t = static_cast<double>(i) / static_cast<double>(n);
        std::ostringstream text;
        text.precision(17);
        text << t;
        std::erase_if(f.script.defines, [](const Define& d) { return d.name == "t"; });
        f.script.defines.push_back({"t", text.str()});
        std::error_code ec;
        const fs::path parent = fs::path(f.outputs.front()).parent_path();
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

// The command line into `o`; an exit status when the command is done
// (--help, --version: 0; a mistake: 2), nothing when it should run.
std::optional<int> parse(int argc, const char* const* argv, Options& o, std::ostream& out,
                         std::ostream& err, bool watching) {
  Limits& lim = o.script.limits;
  CLI::App app{"Versor: runs a Lua modeling script and writes the solids it returns."};
  app.name(watching ? "versor watch" : "versor");
  app.footer(
      "versor test [DIR|FILE ...] runs the script regression suite: see versor test --help.\n"
      "versor watch SCRIPT [options as above] runs the script again whenever it or a file it "
      "imports changes, one line a run, until Ctrl-C.");
  app.set_version_flag("--version", std::string("versor ") + VERSOR_VERSION);
  std::string script;
  app.add_option("script", script, "the Lua script to run")->required()->check(CLI::ExistingFile);
  app.add_option("-o,--output", o.outputs,
                 "write the returned solid here (.stl, .off, .obj, .3mf, a picture: .png, or "
                 "for a 2D shape .svg, .dxf); several returned shapes go to FILE-name.ext, all "
                 "into one .3mf or .png, or to DIR/name.stl when this ends with '/'; give -o "
                 "again for more files from the same run; export() writes in the first one's "
                 "folder");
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
  auto* pictures = app.add_option_group("pictures", "for -o FILE.png");
  pictures->add_option("--size", o.size, "picture size WIDTHxHEIGHT (default 800x600)");
  pictures->add_option("--view", o.view,
                       "iso (default), front, back, left, right, top or bottom (2D shapes alone: "
                       "top)");
  pictures->add_option("--camera", o.camera,
                       "azimuth,elevation[,distance]: degrees about the model's center (0,0 "
                       "looks from -y; 90,0 from +x) and model units from it");
  pictures->add_flag("--ortho", o.ortho, "orthographic projection instead of perspective");
  pictures->add_option("--background", o.background,
                       "background colour: a CSS name, #rrggbb, #rrggbbaa or none (default white)");
  pictures->add_flag("--no-outline", o.no_outline, "no dark lines at silhouettes and folds");
  app.add_flag("-q,--quiet", o.quiet, "no progress line on a terminal during long evaluations");
  // For tests: behave as if standard error were a terminal, and how soon
  // the progress line appears.
  app.add_flag("--assume-terminal", o.assume_terminal)->group("");
  app.add_option("--progress-after", o.progress_after)->group("");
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
    bool stl = false;
    for (const std::string& output : o.outputs) {
      if (is_directory_target(output)) {
        stl = true;
        continue;
      }
      if (!format_from_extension(output) && !is_image_file(output) &&
          !outline_format_from_extension(output)) {
        throw CLI::ValidationError(
            "--output", "unsupported format '" + fs::path(output).extension().string() + "' for " +
                            output +
                            " (use .stl, .off, .obj, .3mf or .png, .svg or .dxf for 2D, or DIR/)");
      }
      stl = stl || format_from_extension(output) == MeshFormat::Stl;
    }
    if (o.script.ascii_stl && !o.outputs.empty() && !stl)
      throw CLI::ValidationError("--ascii", "--ascii is for .stl output only");
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) {  // --help, --version
      app.exit(e, out, err);
      return 0;
    }
    err << "versor: " << e.what() << "\nRun 'versor --help' for usage.\n";
    return 2;
  }
  if (frames->count() > 0) o.frames = o.frames_given;
  return std::nullopt;
}

// What captured output of one run says, on one line: its lines joined by "; ".
std::string one_line(const std::string& text) {
  std::string line;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) {
    if (l.empty()) continue;
    line += (line.empty() ? "" : "; ") + l;
  }
  return line;
}

int watch_main(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  Options o;
  if (const auto status = parse(argc - 1, argv + 1, o, out, err, true)) return *status;
  const fs::path script = o.script.script;
  return watch(
      script,
      [&] {
        std::ostringstream run_out, run_err;
        WatchedRun w;
        Options each = o;
        w.ok = run(each, run_out, run_err, &w.files) == 0;
        w.files.insert(w.files.begin(), script);
        if (w.ok) {
          w.line = one_line(run_out.str());
          if (w.line.empty()) w.line = "ran " + script.string();
        } else {
          // The message, without the traceback after it.
          std::istringstream e(run_err.str());
          std::getline(e, w.line);
          w.line = "error: " + w.line;
        }
        return w;
      },
      out, err);
}

}  // namespace

int main(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  if (argc > 1 && std::string_view(argv[1]) == "test") return test_main(argc, argv, out, err);
  if (argc > 1 && std::string_view(argv[1]) == "watch") return watch_main(argc, argv, out, err);
  Options o;
  if (const auto status = parse(argc, argv, o, out, err, false)) return *status;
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
  auto run_caught = [&] {
    // The time limit's last resort in the versor process, for one call no
    // budget check reaches (lua/watchdog.h).
    const Watchdog watchdog(Budget::seconds_from_now(o.script.limits.seconds).deadline,
                            o.script.script.string() + ": time limit of " +
                                format_number(o.script.limits.seconds) +
                                " s reached (raise it with --max-seconds); ended at the limit " +
                                "while inside one call that cannot stop on its own");
    return caught([&] { return run(o, out, err); });
  };
  if (o.frames) {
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
