// The `versor` command, shaped like lua.c: the script runs under lua_pcall with
// a message handler that appends a traceback; the exit status says how it went.
#pragma once

#include <ostream>

namespace versor::lua {

// 0: success; 1: the script or the model is wrong (message on `err`);
// 2: bad command-line use. print() in scripts writes to `out`.
int main(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace versor::lua
