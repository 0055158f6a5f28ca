#include "watch.h"

#include <poll.h>
#include <signal.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>

#include <versor/vec.h>

namespace versor::lua {
namespace {

namespace fs = std::filesystem;

int stop_pipe[2] = {-1, -1};
struct sigaction old_int {};
struct sigaction old_term {};

void on_signal(int) {
  const char byte = 1;
  [[maybe_unused]] const ssize_t n = write(stop_pipe[1], &byte, 1);
  // A second Ctrl-C goes to the handlers from before (the command's removes
  // the temporary files of a write in progress, then ends the process).
  sigaction(SIGINT, &old_int, nullptr);
  sigaction(SIGTERM, &old_term, nullptr);
}

// The process's SIGINT/SIGTERM handlers while a watch runs, put back after.
class Signals {
 public:
  Signals() {
    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int);
    sigaction(SIGTERM, &sa, &old_term);
  }
  ~Signals() {
    sigaction(SIGINT, &old_int, nullptr);
    sigaction(SIGTERM, &old_term, nullptr);
  }
  Signals(const Signals&) = delete;
  Signals& operator=(const Signals&) = delete;
};

class Fd {
 public:
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() {
    if (fd_ >= 0) close(fd_);
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

std::string clock_time() {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  std::ostringstream t;
  t << std::put_time(&local, "%H:%M:%S");
  return t.str();
}

// Folders watched, and the names in each that make a run.
struct Watches {
  std::map<int, fs::path> folder_of;  // watch descriptor -> folder
  std::set<fs::path> files;           // absolute, normalised
};

}  // namespace

int watch(const fs::path& script, const std::function<WatchedRun()>& run, std::ostream& out,
          std::ostream& err) {
  if (pipe(stop_pipe) != 0) {
    err << "versor watch: cannot make a pipe: " << std::strerror(errno) << '\n';
    return 1;
  }
  const Fd stop_read(stop_pipe[0]), stop_write(stop_pipe[1]);
  const Fd inotify(inotify_init1(IN_NONBLOCK | IN_CLOEXEC));
  if (inotify.get() < 0) {
    err << "versor watch: inotify: " << std::strerror(errno) << '\n';
    return 1;
  }
  const Signals signals;
  Watches w;
  auto add = [&](const fs::path& file) -> bool {
    const fs::path abs = fs::absolute(file).lexically_normal();
    if (!w.files.insert(abs).second) return true;
    // The folder, not the file: editors save by writing a new file and
    // renaming it over the old one.
    const int wd = inotify_add_watch(inotify.get(), abs.parent_path().c_str(),
                                     IN_CLOSE_WRITE | IN_MOVED_TO | IN_CREATE | IN_DELETE);
    if (wd < 0) {
      err << "versor watch: cannot watch " << abs.parent_path().string() << ": "
          << std::strerror(errno) << '\n';
      return false;
    }
    w.folder_of[wd] = abs.parent_path();
    return true;
  };
  if (!add(script)) return 1;
  for (;;) {
    const auto start = std::chrono::steady_clock::now();
    const WatchedRun r = run();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    out << '[' << clock_time() << "] " << r.line << " (" << format_number(seconds) << " s)"
        << std::endl;
    for (const fs::path& f : r.files)
      if (!add(f)) return 1;
    // Wait for a change to a watched file (events queued during the run
    // count), then for 50 ms of quiet.
    bool changed = false;
    for (;;) {
      pollfd fds[2] = {{stop_read.get(), POLLIN, 0}, {inotify.get(), POLLIN, 0}};
      const int n = poll(fds, 2, changed ? 50 : -1);
      if (n < 0 && errno == EINTR) continue;
      if (fds[0].revents & POLLIN) {
        out << '[' << clock_time() << "] stopped" << std::endl;
        return 0;
      }
      if (n == 0) break;  // quiet after a change
      alignas(inotify_event) char buffer[16384];
      const ssize_t got = read(inotify.get(), buffer, sizeof buffer);
      for (ssize_t at = 0; got > 0 && at < got;) {
        const auto* e = reinterpret_cast<const inotify_event*>(buffer + at);
        at += static_cast<ssize_t>(sizeof(inotify_event) + e->len);
        const auto folder = w.folder_of.find(e->wd);
        if (folder == w.folder_of.end() || e->len == 0) continue;
        if (w.files.count((folder->second / e->name).lexically_normal())) changed = true;
      }
    }
  }
}

}  // namespace versor::lua
