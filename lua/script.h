// Running one modeling script: a fresh, whitelisted and limited Lua state,
// its parameters, and the shapes it returns. `versor SCRIPT` and `versor test`
// are both built on run_script(); each call is independent, so several may
// run at once on different threads.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <versor/budget.h>
#include <versor/export.h>
#include <versor/regress.h>
#include <versor/shape.h>

namespace versor::lua {

// Limits for untrusted scripts. The defaults are far above what a normal
// model needs; each has a command-line flag (named in the message when hit).
struct Limits {
  std::uint64_t instructions = 500'000'000;     // Lua VM instructions: --max-instructions
  std::size_t memory = std::size_t{512} << 20;  // Lua heap bytes: --max-memory (MiB)
  double seconds = 120;                         // wall time, kernel work included: --max-seconds
  std::size_t triangles = 50'000'000;           // all written meshes together: --max-triangles
  int depth = 10'000;                           // Lua call depth: --max-depth
  std::size_t printed = std::size_t{16} << 20;  // bytes print() writes: --max-print (MiB)
  // Bytes the script's shapes hold (meshes, tree nodes): --max-geometry (MiB).
  std::size_t geometry = std::size_t{3} << 30;
  // Not a limit, but set the same way for both commands: the exact boolean
  // engine (--engine plane|cgal).
  Budget::Engine engine = Budget::Engine::Plane;
};

// -D name=value. The value is converted to the type of the parameter's
// default: number, boolean (true/false), string, or vector ([1,2,3] or {1,2,3}).
struct Define {
  std::string name;
  std::string value;
};

struct ScriptOptions {
  std::filesystem::path script;
  std::vector<Define> defines;
  // Where export() writes (names confined to this folder); empty: export()
  // only reports what it would write.
  std::filesystem::path output_dir;
  bool dry_run = false;  // export() does nothing (listing parameters)
  // Folders import() may read besides the script's own (absolute paths are
  // then allowed inside them).
  std::vector<std::filesystem::path> import_roots;
  // Folders require() searches after the script's own (--lib), before VERSOR_PATH's.
  std::vector<std::filesystem::path> module_roots;
  Limits limits;
  bool ascii_stl = false;  // export() of .stl files
  // How files are written beyond the above (pictures: size, camera, ...);
  // export_options() fills in the rest.
  ExportOptions export_options;
  std::ostream* out = nullptr;  // print(); nullptr: discarded
  // Told as each exact boolean starts and ends (Budget::progress).
  std::function<void(const std::string& what, bool done)> progress;
  std::ostream* err = nullptr;  // notes (an engine's fallback), each once; nullptr: std::cerr
};

// One param() the script called.
struct Param {
  std::string name;
  std::string default_text;  // as Lua's tostring shows it
  std::string value_text;    // after -D
  std::string help;
};

// What expect() and tolerance{} leave for `versor test` (bind_testing.cpp).
struct ScriptTesting {
  // Set by tolerance{...}: the defaults with those keys changed.
  std::optional<Tolerance> tolerance;
  std::size_t expectations = 0;  // expect() checks that held
};

struct ScriptResult {
  bool ok = false;
  // "file.lua:LINE: message" and a traceback, or the limit hit and where.
  std::string error;
  // What the script returned, in order; names from a table key, :name(),
  // or "part1", "part2", ...
  std::vector<NamedShape> shapes;
  std::vector<Param> params;                    // in the order of their first call
  std::vector<std::filesystem::path> exported;  // files export() wrote
  // Files import() and repair_import() read, even when the run failed
  // later (versor watch re-runs when one changes).
  std::vector<std::filesystem::path> imported;
  std::size_t triangles_written = 0;  // by export(), for the triangle limit
  // What the run was limited by (its deadline, --max-triangles): the returned
  // shapes are evaluated and written under it, so the time limit covers them.
  Budget budget;
  ScriptTesting testing;  // what expect() and tolerance{} leave, for versor test
};

ScriptResult run_script(const ScriptOptions& options);

// How export() and the runner write files for this run (export_parts):
// --ascii, the triangle limit on all files with what `result` has written
// so far, and the run's budget.
ExportOptions export_options(const ScriptOptions& options, const ScriptResult& result);

}  // namespace versor::lua
