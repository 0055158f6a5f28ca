// Export: shapes evaluated, rounded to the file's precision and checked
// (the export contract) before any byte is written, then written in the
// format of the file's extension.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <versor/budget.h>
#include <versor/mesh.h>
#include <versor/shape.h>

namespace versor {

enum class Precision { Double, Float };

// Throws Error(Geometry) saying what failed and where, unless the mesh, with
// its coordinates rounded to `precision`, is closed, 2-manifold and
// consistently oriented, has positive volume, no zero-area triangles, no two
// vertices that rounding merges, and no self-intersections.
void check_printable(const Mesh& m, Precision precision);
// The same for round_for_export's result, without testing again for what its
// repair found absent.
void check_printable(const Mesh& m, Precision precision, const struct RoundingRepair& repair);

// What round_for_export changed.
struct RoundingRepair {
  std::size_t welded = 0;   // vertices merged into another
  std::size_t dropped = 0;  // triangles removed (collapsed, a coincident opposite pair, a needle)
  std::size_t cleaned = 0;  // rounds of needle and cap removal (for flat or crossing triangles)
  // The mesh returned was found free of flat and crossing triangles as it
  // is (so check_printable need not look for crossings again).
  bool clean = false;
};

// The mesh as a file of `precision` will hold it: coordinates rounded,
// vertices that land on one point welded, and the triangles that collapse
// (a repeated corner) or become coincident opposite pairs removed — the edge
// collapses rounding already made, finished topologically. Then, only if a
// triangle is left flat with three distinct corners or the surface crosses
// itself, needles and caps smaller than 32 units in the last place of the
// largest coordinate are removed (edges collapsed onto an endpoint or
// flipped; no point is made or moved). The result still goes through
// check_printable, which reports what this cannot fix.
Mesh round_for_export(const Mesh& m, Precision precision, RoundingRepair* report = nullptr);

// round_for_export(Float), check_printable(Float), then an atomic binary STL write.
void export_stl(const std::filesystem::path& path, const Mesh& m);

// @name Shapes to files

// One object of an export: a shape and the name it is written under (""
// for the shape's own name()).
struct NamedShape {
  std::string name;
  Shape shape;
};

struct ExportOptions {
  bool ascii_stl = false;  // STL as text (write_stl_ascii), not binary
  // A limit on the triangles of all the files a run writes: this file may
  // bring the total from triangles_before up to triangle_limit (0: no
  // limit). Its Error(Limit) ends with limit_hint ("raise it with ...").
  std::size_t triangle_limit = 0;
  std::size_t triangles_before = 0;
  std::string limit_hint;
  Budget budget;  // the shapes are evaluated under it
};

// What export_parts wrote.
struct Exported {
  std::size_t triangles = 0;
  std::string summary;  // summary() of the mesh; "2 parts, ..." of all of them for several
};

// Writes the solids of `shapes` to `path` in the format of its extension
// (format_from_extension). Each shape is evaluated under options.budget,
// rounded to the format's precision (stores_floats: STL and 3MF hold
// floats, OFF and OBJ doubles) and checked (round_for_export,
// check_printable) before a byte is written; an error names the line that
// made the shape (Shape::site()). STL holds one solid; OFF and OBJ hold
// several parts one after another (a coloured part makes the OFF a COFF and
// puts an MTL file beside the OBJ); 3MF holds one named, coloured object a
// shape. The file is replaced atomically (write_file_atomically). Throws
// Error(InvalidArgument) for an unknown extension, no shapes or several
// for STL, Error(Limit) past the triangle limit.
Exported export_parts(const std::filesystem::path& path, const std::vector<NamedShape>& shapes,
                      const ExportOptions& options);

}  // namespace versor
