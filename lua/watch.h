// `versor watch`: runs a script, then again whenever it or a file it
// imports changes (inotify), one line a run, until Ctrl-C.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace versor::lua {

// One run as the watcher reports it.
struct WatchedRun {
  bool ok = false;
  std::string line;                          // what the run did, or its error (one line)
  std::vector<std::filesystem::path> files;  // the script and what it imported
};

// Calls `run`, prints "[HH:MM:SS] line (S s)" on `out`, then waits for a
// change to any of its files (or to the first file, when a run names none)
// and runs again; bursts of changes within 50 ms make one run. Returns 0
// when SIGINT or SIGTERM arrives (the first one; a second ends the process
// as usual), 1 when inotify cannot watch the files. Not reentrant: it owns
// the process's SIGINT and SIGTERM handlers while it runs.
int watch(const std::filesystem::path& script, const std::function<WatchedRun()>& run,
          std::ostream& out, std::ostream& err);

}  // namespace versor::lua
