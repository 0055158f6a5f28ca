#include <versor/error.h>
#include <versor/paths.h>

#include <algorithm>

namespace versor {
namespace fs = std::filesystem;

namespace {

bool inside(const fs::path& p, const fs::path& root) {
  const auto [r, q] = std::mismatch(root.begin(), root.end(), p.begin(), p.end());
  return r == root.end();
}

}  // namespace

fs::path resolve_confined(const std::string& request, const fs::path& base,
                          std::span<const fs::path> roots, bool allow_absolute) {
  if (request.empty()) fail(ErrorCode::Io, "import needs a file name");
  if (request.find('\0') != std::string::npos)
    fail(ErrorCode::Io, "import: the file name has a NUL byte");
  const fs::path asked(request);
  if (asked.is_absolute() && !allow_absolute) {
    fail(ErrorCode::Io, "import: '" + request +
                            "' is an absolute path; scripts import relative to their folder "
                            "(allow other folders with --allow-import DIR)");
  }
  std::error_code ec;
  const fs::path full = fs::canonical(asked.is_absolute() ? asked : base / asked, ec);
  if (ec) fail(ErrorCode::Io, "import: cannot open '" + request + "': " + ec.message());
  for (const fs::path& root : roots) {
    const fs::path r = fs::weakly_canonical(root, ec);
    if (!ec && inside(full, r)) {
      if (!fs::is_regular_file(full, ec))
        fail(ErrorCode::Io, "import: '" + request + "' is not a file");
      return full;
    }
  }
  fail(ErrorCode::Io, "import: '" + request + "' is outside the folders a script may read (" +
                          (roots.empty() ? std::string("none") : roots.front().string()) +
                          (roots.size() > 1 ? ", ..." : "") +
                          "; allow more with --allow-import DIR)");
}

fs::path resolve_output(const std::string& request, const fs::path& dir) {
  if (request.empty()) fail(ErrorCode::Io, "export needs a file name");
  if (request.find('\0') != std::string::npos)
    fail(ErrorCode::Io, "export: the file name has a NUL byte");
  std::error_code ec;
  fs::path root = fs::weakly_canonical(fs::absolute(dir), ec);
  if (ec) fail(ErrorCode::Io, "export: the output folder " + dir.string() + ": " + ec.message());
  if (!root.has_filename()) root = root.parent_path();  // "out/" names the folder "out"
  const fs::path asked(request);
  const fs::path full = fs::weakly_canonical(asked.is_absolute() ? asked : root / asked, ec);
  if (ec || !inside(full, root) || full == root) {
    fail(ErrorCode::Io, "export: '" + request + "' is outside the output folder " + root.string() +
                            " (export writes only inside the folder of -o)");
  }
  return full;
}

}  // namespace versor
