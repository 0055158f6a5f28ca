#include <versor/error.h>
#include <versor/io.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>

namespace versor {
namespace {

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
  try {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) fail(ErrorCode::Io, "cannot write " + name + ": " + std::strerror(errno));
    write(out);
    out.flush();
    if (!out) fail(ErrorCode::Io, "cannot write " + name + ": write failed (disk full?)");
    out.close();
    if (std::rename(temp.c_str(), name.c_str()) != 0) {
      fail(ErrorCode::Io, "cannot write " + name + ": " + std::strerror(errno));
    }
  } catch (...) {
    std::remove(temp.c_str());
    throw;
  }
}

}  // namespace versor
