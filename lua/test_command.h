// `versor test`: the script regression suite. Runs every *.lua under the
// given folders, each in a fresh Lua state (run_script), in parallel, and
// compares what each returns with its reference mesh (regress.h).
#pragma once

#include <filesystem>
#include <ostream>

namespace versor::lua {

// Where the reference of `script` lives: its path relative to the project
// folder `root`, a leading "scripts/" dropped, under `models`, as .off:
//   scripts/regression/gear.lua -> models/regression/gear.off
//   tests/parts/bracket.lua     -> models/tests/parts/bracket.off
// Error(InvalidArgument) when the script is not inside `root`.
std::filesystem::path reference_path(const std::filesystem::path& script,
                                     const std::filesystem::path& root,
                                     const std::filesystem::path& models);

// argv[1] is "test". Exit status: 0 when every script passed; 1 when one
// failed or had an error; 2 for bad command-line use.
int test_main(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace versor::lua
