#include <versor/error.h>
#include <versor/io.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <mutex>
#include <set>
#include <string>

namespace versor {
namespace {

// The temporary files being written, and the lock a rename holds.
std::mutex writes_lock;
std::set<std::string> writes_in_progress;

// Keeps `temp` in writes_in_progress while it lives.
struct InProgress {
  explicit InProgress(const std::string& temp) : temp_(temp) {
    const std::lock_guard lock(writes_lock);
    writes_in_progress.insert(temp_);
  }
  ~InProgress() {
    const std::lock_guard lock(writes_lock);
    writes_in_progress.erase(temp_);
  }
  InProgress(const InProgress&) = delete;
  InProgress& operator=(const InProgress&) = delete;

 private:
  std::string temp_;
};

mode_t new_file_mode(const std::filesystem::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) return st.st_mode & 07777;  // keep an existing file's mode
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return 0666 & ~mask;
}

}  // namespace

void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write) {
  const std::string name = path.string();
  if (path.filename().empty()) fail(ErrorCode::Io, "cannot write " + name + ": not a file name");
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    fail(ErrorCode::Io, "cannot write " + name + ": it is a folder");
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  std::string temp = (dir / ("." + path.filename().string() + ".tmp-XXXXXX")).string();
  const int fd = ::mkstemp(temp.data());
  if (fd < 0) fail(ErrorCode::Io, "cannot write " + name + ": " + std::strerror(errno));
  ::fchmod(fd, new_file_mode(path));
  ::close(fd);
  const InProgress in_progress(temp);
  try {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) fail(ErrorCode::Io, "cannot write " + name + ": " + std::strerror(errno));
    write(out);
    out.flush();
    if (!out) fail(ErrorCode::Io, "cannot write " + name + ": write failed (disk full?)");
    out.close();
    int renamed = 0;
    {
      const std::lock_guard lock(writes_lock);
      renamed = std::rename(temp.c_str(), name.c_str());
    }
    if (renamed != 0) fail(ErrorCode::Io, "cannot write " + name + ": " + std::strerror(errno));
  } catch (...) {
    std::remove(temp.c_str());
    throw;
  }
}

void abandon_atomic_writes() noexcept {
  writes_lock.lock();  // never unlocked: no rename after this
  for (const std::string& temp : writes_in_progress) ::unlink(temp.c_str());
}

}  // namespace versor
