// Atomic writes (versor/io.h): every file goes to a temporary beside it,
// ".NAME.tmp-XXXXXX", renamed over NAME once complete. The writer holds an
// flock on its temporary for as long as it exists, so a later write can tell
// the remains of a killed run (no lock: removed) from a concurrent writer's
// file (locked: left alone). Temporaries alive in the process are listed in
// a fixed table that the SIGINT/SIGTERM/SIGHUP handler reads: it may only
// make async-signal-safe calls, so no allocation and no locks there.
#include <versor/error.h>
#include <versor/io.h>

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <climits>
#include <cstring>
#include <fstream>
#include <mutex>

namespace versor {
namespace {

// ---- the table the signal handler reads ----------------------------------------
// A slot is free (0), being filled (1), live (2: `path` names a temporary
// that exists) or taken by the handler (3). Only the thread that moved a
// slot from 0 to 1 writes its path; the handler reads it only after moving
// it from 2 to 3, so a path is never read while it is written.
enum SlotState : int { kFree = 0, kFilling = 1, kLive = 2, kTaken = 3 };
struct Slot {
  std::atomic<int> state{kFree};
  char path[PATH_MAX];
};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs lock-free atomics");
constexpr int kSlots = 64;  // temporaries alive at once; more are not listed (see claim)
Slot slots[kSlots];

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};
struct sigaction previous[NSIG];
std::atomic<bool> installed{false};

// Removes every listed temporary (async-signal-safe).
void unlink_listed() {
  for (Slot& s : slots) {
    int live = kLive;
    if (s.state.compare_exchange_strong(live, kTaken)) ::unlink(s.path);
  }
}

extern "C" void remove_temporaries_and_reraise(int sig) {
  const int saved = errno;
  unlink_listed();
  // What was there before (the default: end the process) handles the
  // signal raised again once this handler returns.
  ::sigaction(sig, &previous[sig], nullptr);
  errno = saved;
  ::raise(sig);
}

// A slot for a temporary named after `pattern` (a mkstemp template), made
// there by mkstemp; its descriptor, or -1 with errno set. `slot` is -1 when
// the table is full: the file is then made unlisted (a signal leaves it, and
// the next write to the same output removes it).
int make_listed_temporary(std::string& pattern, int& slot) {
  slot = -1;
  if (pattern.size() < PATH_MAX) {
    for (int i = 0; i < kSlots && slot < 0; ++i) {
      int free = kFree;
      if (slots[i].state.compare_exchange_strong(free, kFilling)) slot = i;
    }
  }
  if (slot < 0) return ::mkstemp(pattern.data());
  Slot& s = slots[slot];
  std::memcpy(s.path, pattern.c_str(), pattern.size() + 1);
  const int fd = ::mkstemp(s.path);
  if (fd < 0) {
    const int e = errno;
    s.state.store(kFree);
    slot = -1;
    errno = e;
    return -1;
  }
  pattern = s.path;
  s.state.store(kLive);
  return fd;
}

// The temporary of `slot` no longer exists (renamed or removed).
void unlist(int slot) {
  if (slot < 0) return;
  int live = kLive;
  // (kTaken: the handler is ending the process; the slot stays taken.)
  slots[slot].state.compare_exchange_strong(live, kFree);
}

// Held by every commit() while it renames, and taken for good by
// abandon_atomic_writes: a set is renamed whole before, or not at all.
std::mutex renames;

// ---- stale temporaries -----------------------------------------------------------

// Removes ".NAME.tmp-XXXXXX" files beside `path` that no process holds
// locked: what a run killed while writing `path` left behind.
void remove_stale_temporaries(const std::filesystem::path& dir, const std::string& filename) {
  const std::string prefix = "." + filename + ".tmp-";
  DIR* d = ::opendir(dir.c_str());
  if (!d) return;
  while (const dirent* e = ::readdir(d)) {
    const std::string_view name = e->d_name;
    if (name.size() != prefix.size() + 6 || name.substr(0, prefix.size()) != prefix) continue;
    const std::string full = (dir / std::string(name)).string();
    const int fd = ::open(full.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) continue;
    struct stat held {
    }, named{};
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0 && ::fstat(fd, &held) == 0 && S_ISREG(held.st_mode) &&
        ::lstat(full.c_str(), &named) == 0 && held.st_dev == named.st_dev &&
        held.st_ino == named.st_ino) {
      ::unlink(full.c_str());
    }
    ::close(fd);
  }
  ::closedir(d);
}

mode_t new_file_mode(const std::filesystem::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) return st.st_mode & 07777;  // keep an existing file's mode
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return 0666 & ~mask;
}

[[noreturn]] void cannot_write(const std::string& name, const std::string& why) {
  fail(ErrorCode::Io, "cannot write " + name + ": " + why);
}

}  // namespace

void remove_temporaries_on_signal() {
  if (installed.exchange(true)) return;
  for (const int sig : kSignals) {
    struct sigaction sa {};
    sa.sa_handler = remove_temporaries_and_reraise;
    sigemptyset(&sa.sa_mask);
    for (const int other : kSignals) sigaddset(&sa.sa_mask, other);
    ::sigaction(sig, &sa, &previous[sig]);
    // A signal the process ignored stays ignored.
    if (previous[sig].sa_handler == SIG_IGN) ::sigaction(sig, &previous[sig], nullptr);
  }
}

StagedFiles::~StagedFiles() {
  for (Staged& s : staged_) {
    if (s.fd < 0) continue;  // renamed
    ::unlink(s.temp.c_str());
    unlist(s.slot);
    ::close(s.fd);
  }
}

void StagedFiles::stage(const std::filesystem::path& path,
                        const std::function<void(std::ostream&)>& write) {
  const std::string name = path.string();
  if (path.filename().empty()) cannot_write(name, "not a file name");
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) cannot_write(name, "it is a folder");
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  const std::string filename = path.filename().string();
  remove_stale_temporaries(dir, filename);
  Staged s;
  s.path = path;
  // mkstemp, then the lock; a stale-file sweep of another run may have
  // locked and removed the new file in between (it was not locked yet), so
  // the name is checked to still be this file, and a new one made if not.
  for (int attempt = 0; s.fd < 0; ++attempt) {
    s.temp = (dir / ("." + filename + ".tmp-XXXXXX")).string();
    const int fd = make_listed_temporary(s.temp, s.slot);
    if (fd < 0) cannot_write(name, std::strerror(errno));
    struct stat held {
    }, named{};
    const bool ours = ::flock(fd, LOCK_EX | LOCK_NB) == 0 && ::fstat(fd, &held) == 0 &&
                      ::lstat(s.temp.c_str(), &named) == 0 && held.st_dev == named.st_dev &&
                      held.st_ino == named.st_ino;
    if (ours) {
      s.fd = fd;
      break;
    }
    unlist(s.slot);
    ::close(fd);
    if (attempt == 8) cannot_write(name, "its temporary file was removed while being made");
  }
  try {
    ::fchmod(s.fd, new_file_mode(path));
    std::ofstream out(s.temp, std::ios::binary | std::ios::trunc);
    if (!out) cannot_write(name, std::strerror(errno));
    write(out);
    out.flush();
    if (!out) cannot_write(name, "write failed (disk full?)");
    out.close();
    if (out.fail()) cannot_write(name, "write failed (disk full?)");
  } catch (...) {
    ::unlink(s.temp.c_str());
    unlist(s.slot);
    ::close(s.fd);
    throw;
  }
  staged_.push_back(s);
}

void abandon_atomic_writes() noexcept {
  renames.lock();  // never unlocked: no rename after this
  unlink_listed();
}

void StagedFiles::commit() {
  for (Staged& s : staged_) {
    std::error_code ec;
    if (std::filesystem::is_directory(s.path, ec)) cannot_write(s.path.string(), "it is a folder");
  }
  const std::lock_guard lock(renames);
  for (Staged& s : staged_) {
    if (std::rename(s.temp.c_str(), s.path.c_str()) != 0)
      cannot_write(s.path.string(), std::strerror(errno));
    unlist(s.slot);
    ::close(s.fd);
    s.fd = -1;
  }
  staged_.clear();
}

void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write) {
  StagedFiles files;
  files.stage(path, write);
  files.commit();
}

}  // namespace versor
