// Writing shapes to mesh files, for the runner's -o and for export(): the
// format follows the extension, the export contract is checked before a byte
// is written, and the file is replaced atomically (an earlier file survives
// any failure).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

#include <versor/shape.h>

namespace versor::lua {

struct WriteOptions {
  bool ascii_stl = false;
  std::size_t triangle_limit = 0;  // all files together; 0: no limit
};

// Writes the solid of `s` to `path` and adds its triangles to `written`;
// throws Error (Limit when `written` would pass the limit, naming
// --max-triangles). Returns a one-line summary: triangles, volume, bounds.
std::string write_shape(const std::filesystem::path& path, const Shape& s, const WriteOptions& o,
                        std::size_t& written);

// "N triangles, volume V, bounds (..) to (..)".
std::string summary(const Mesh& m);

}  // namespace versor::lua
