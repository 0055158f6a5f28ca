// Mesh files. Streams first, paths on top; one explicit function per format.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>

#include <versor/mesh.h>

namespace versor {

// Binary STL: an 80-byte header that never starts with "solid", the triangle
// count, then per triangle its unit normal (from the counter-clockwise
// winding, computed in double) and three float corners. Little-endian.
void write_stl_binary(std::ostream& out, const Mesh& m);

// ASCII STL ("solid versor" ... "endsolid versor"): each coordinate is the
// float a binary STL would store, printed with 9 significant digits, which
// reads back to the same float.
void write_stl_ascii(std::ostream& out, const Mesh& m);

// Runs `write` on a temporary file beside `path`, flushes it and renames it
// over `path`. If anything fails the temporary file is removed and `path` is
// untouched. Throws Error(Io) naming the file.
void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write);

}  // namespace versor
