// The export contract: a mesh is checked before any file is written.
#pragma once

#include <filesystem>

#include <versor/mesh.h>

namespace versor {

enum class Precision { Double, Float };

// Throws Error(Geometry) saying what failed and where, unless the mesh, with
// its coordinates rounded to `precision`, is closed, 2-manifold and
// consistently oriented, has positive volume, no zero-area triangles and no
// two vertices that rounding merges. (Self-intersection checks come with the
// CGAL validity work.)
void check_printable(const Mesh& m, Precision precision);

// check_printable(Float), then an atomic binary STL write.
void export_stl(const std::filesystem::path& path, const Mesh& m);

}  // namespace versor
