// Export: shapes evaluated, rounded to the file's precision and checked
// (the export contract, versor/printable.h) before any byte is written, then
// written in the format of the file's extension.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <versor/budget.h>
#include <versor/mesh.h>
#include <versor/printable.h>
#include <versor/render.h>
#include <versor/shape.h>

namespace versor {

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
  // Pictures (.png): size, camera, background, outline. Unless camera_set,
  // a picture of 2D shapes only looks from the top (View::Top) and any
  // other from render.camera.
  RenderOptions render;
  bool camera_set = false;
};

// What export_parts wrote.
struct Exported {
  std::size_t triangles = 0;
  std::string summary;  // summary() of the mesh; "2 parts, ..." of all of them for several
};

// Writes the solids of `shapes` to `path` in the format of its extension
// (format_from_extension), or draws them into a PNG (is_image_file: every
// shape, each in its colour or RenderItem's default, 2D shapes as flat
// regions in z = 0; no rounding and no contract, as no mesh is written;
// Error(InvalidArgument) when there is nothing to draw). Each shape is evaluated under
// options.budget, rounded to the format's precision (stores_floats: STL and 3MF hold floats, OFF
// and OBJ doubles) and checked (round_for_export, check_printable) before a byte is written; an
// error names the line that made the shape (Shape::site()). STL holds one solid; OFF and OBJ hold
// several parts one after another (a coloured part makes the OFF a COFF and
// puts an MTL file beside the OBJ); 3MF holds one named, coloured object a
// shape. The file is replaced atomically (write_file_atomically). Throws
// Error(InvalidArgument) for an unknown extension, no shapes or several
// for STL, Error(Limit) past the triangle limit.
Exported export_parts(const std::filesystem::path& path, const std::vector<NamedShape>& shapes,
                      const ExportOptions& options);

// One file of a run and the shapes it holds.
struct ExportTarget {
  std::filesystem::path path;
  std::vector<NamedShape> shapes;
};
// Several files from one evaluation (-o part.stl -o part.png): each shape
// (by ==) is evaluated once, and rounded and checked once for each
// precision, however many files hold it. Every file is made ready first
// (evaluated, checked, drawn); only when all are ready are they written, in
// order, each as export_parts writes it. So an error in any file leaves all
// of them untouched. The triangle limit counts the mesh files in order.
std::vector<Exported> export_all(const std::vector<ExportTarget>& targets,
                                 const ExportOptions& options);

}  // namespace versor
