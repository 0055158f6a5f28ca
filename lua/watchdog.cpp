#include "watchdog.h"

#include <unistd.h>

#include <atomic>

#include <versor/io.h>

namespace versor::lua {
namespace {

std::atomic<bool> enabled{false};

}  // namespace

void enable_watchdog() {
  enabled = true;
}

bool watchdog_enabled() {
  return enabled.load();
}

Watchdog::Watchdog(std::chrono::steady_clock::time_point deadline, std::string message) {
  if (!enabled || deadline == std::chrono::steady_clock::time_point::max()) return;
  thread_ = std::thread([this, deadline, line = std::move(message) + "\n"] {
    std::unique_lock lock(mutex_);
    if (done_.wait_until(lock, deadline + kGrace, [this] { return disarmed_; })) return;
    abandon_atomic_writes();
    // write(2), not a stream the stuck thread may be using.
    std::size_t at = 0;
    while (at < line.size()) {
      const ssize_t n = ::write(STDERR_FILENO, line.data() + at, line.size() - at);
      if (n <= 0) break;
      at += static_cast<std::size_t>(n);
    }
    ::_exit(1);
  });
}

Watchdog::~Watchdog() {
  if (!thread_.joinable()) return;
  {
    const std::lock_guard lock(mutex_);
    disarmed_ = true;
  }
  done_.notify_one();
  thread_.join();
}

}  // namespace versor::lua
