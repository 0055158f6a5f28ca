// Writing shapes to mesh files, for the runner's -o and for export(): the
// format follows the extension, the export contract is checked before a byte
// is written, and files are replaced atomically (an earlier file survives any
// failure).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <versor/budget.h>
#include <versor/shape.h>

#include "script.h"

namespace versor::lua {

struct WriteOptions {
  bool ascii_stl = false;
  std::size_t triangle_limit = 0;  // all files together; 0: no limit
  Budget budget;                   // the shapes are evaluated under it
};

// True for the extensions write_shapes takes: .stl .off .obj .3mf.
bool writable_extension(const std::filesystem::path& path);
// True when one file of this format holds several named parts (3MF).
bool holds_parts(const std::filesystem::path& path);

// Writes the solids of `shapes` to `path` and adds their triangles to
// `written`. 3MF takes any number of shapes, each an object with its name
// and colour; STL, OFF and OBJ take one (OFF becomes COFF and OBJ gets an
// MTL file beside it when the shape has a colour). Throws Error (Limit when
// `written` would pass the limit, naming --max-triangles; a failure of the
// export contract names the line that made the shape). Returns a summary:
// triangles, volume, bounds.
std::string write_shapes(const std::filesystem::path& path, const std::vector<NamedShape>& shapes,
                         const WriteOptions& o, std::size_t& written);

// "N triangles, volume V, bounds (..) to (..)".
std::string summary(const Mesh& m);

}  // namespace versor::lua
