// The last resort of the time limit in the `versor` process: a thread that
// ends the process when a run passes its deadline by a grace period, for the
// work no budget check reaches (one C call: a Lua string pattern that
// backtracks for hours, one CGAL call). The process only: never armed where
// lua::main runs inside another program (the tests), which it would end.
#pragma once

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

namespace versor::lua {

// Arms watchdogs in this process (the `versor` executable's main()).
void enable_watchdog();
bool watchdog_enabled();

// While it lives, and armed: at `deadline` + kGrace (0.2 s) it writes
// "`message`" as one line on standard error, removes the temporary files
// being written (no partial output; earlier outputs stay as they were) and
// ends the process with status 1. Disarmed by its destructor.
class Watchdog {
 public:
  static constexpr std::chrono::milliseconds kGrace{200};

  Watchdog(std::chrono::steady_clock::time_point deadline, std::string message);
  ~Watchdog();
  Watchdog(const Watchdog&) = delete;
  Watchdog& operator=(const Watchdog&) = delete;

 private:
  std::mutex mutex_;
  std::condition_variable done_;
  bool disarmed_ = false;
  std::thread thread_;
};

}  // namespace versor::lua
