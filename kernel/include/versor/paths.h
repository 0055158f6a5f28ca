// Confinement of the files a script may read and write.
#pragma once

#include <filesystem>
#include <span>
#include <string>

namespace versor {

// Resolves `request`, as a script wrote it, against the folder `base`, and
// returns the canonical path of the existing file it names — only if that
// lies inside one of `roots` (folders; symbolic links are resolved first, so
// a link cannot lead out). An absolute request is refused unless
// `allow_absolute`. Throws Error(Io) saying which rule refused it.
std::filesystem::path resolve_confined(const std::string& request,
                                       const std::filesystem::path& base,
                                       std::span<const std::filesystem::path> roots,
                                       bool allow_absolute);

// Resolves the name a script gives export() against the output folder `dir`
// and returns where to write, only if that lies inside `dir` once symbolic
// links and ".." are resolved; an absolute name is taken only when it is
// inside `dir` too. Throws Error(Io) saying which rule refused it.
std::filesystem::path resolve_output(const std::string& request, const std::filesystem::path& dir);

}  // namespace versor
