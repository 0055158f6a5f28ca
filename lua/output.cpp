#include "output.h"

#include <algorithm>
#include <cctype>
#include <sstream>

#include <versor/error.h>
#include <versor/eval.h>
#include <versor/export.h>
#include <versor/io.h>

namespace versor::lua {
namespace {

bool is_3mf(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".3mf";
}

// The shape's solid rounded to the file's precision and checked; a failure
// names the script line that made the shape.
Part prepared(const NamedShape& s, Precision precision, const Budget& budget) {
  try {
    Mesh m = round_for_export(to_mesh(s.shape, budget), precision);
    check_printable(m, precision);
    return {s.name.empty() ? s.shape.name() : s.name, s.shape.color(), std::move(m)};
  } catch (const Error& e) {
    if (!e.site().empty() || s.shape.site().empty()) throw;
    throw Error(e.code(), e.what(), s.shape.site());
  }
}

}  // namespace

bool writable_extension(const std::filesystem::path& path) {
  return is_3mf(path) || format_from_extension(path).has_value();
}

bool holds_parts(const std::filesystem::path& path) {
  return is_3mf(path);
}

std::string summary(const Mesh& m) {
  const Box b = bounds(m);
  std::ostringstream s;
  s << m.triangles.size() << " triangles, volume " << format_number(volume(m)) << ", bounds "
    << to_string(b.min) << " to " << to_string(b.max);
  return s.str();
}

std::string write_shapes(const std::filesystem::path& path, const std::vector<NamedShape>& shapes,
                         const WriteOptions& o, std::size_t& written) {
  const auto format = format_from_extension(path);
  if (!format && !is_3mf(path)) {
    fail(ErrorCode::InvalidArgument, "unsupported format '" + path.extension().string() + "' for " +
                                         path.string() + " (use .stl, .off, .obj or .3mf)");
  }
  if (shapes.empty()) fail(ErrorCode::InvalidArgument, "nothing to write to " + path.string());
  if (format && shapes.size() != 1) {
    fail(ErrorCode::InvalidArgument,
         path.string() + " holds one solid; write several shapes to .3mf, or to separate files");
  }
  // STL and 3MF hold floats (every slicer reads 3MF coordinates as floats),
  // so their meshes are rounded to float before the check; OFF and OBJ keep
  // doubles exactly.
  const Precision precision =
      (!format || *format == MeshFormat::Stl) ? Precision::Float : Precision::Double;
  std::vector<Part> parts;
  std::size_t triangles = 0;
  for (const NamedShape& s : shapes) {
    parts.push_back(prepared(s, precision, o.budget));
    triangles += parts.back().mesh.triangles.size();
  }
  if (o.triangle_limit && triangles > o.triangle_limit - std::min(written, o.triangle_limit)) {
    fail(ErrorCode::Limit, "triangle limit of " + std::to_string(o.triangle_limit) +
                               " reached: " + path.string() + " would bring the output to " +
                               std::to_string(written + triangles) +
                               " triangles (raise it with --max-triangles)");
  }
  const bool coloured = parts.front().color.has_value();
  if (!format) {
    write_3mf(path, parts);
  } else if (*format == MeshFormat::Obj && coloured) {
    write_obj(path, parts);  // with name.mtl beside it
  } else {
    const Mesh& m = parts.front().mesh;
    write_file_atomically(path, [&](std::ostream& f) {
      switch (*format) {
        case MeshFormat::Stl:
          return o.ascii_stl ? write_stl_ascii(f, m) : write_stl_binary(f, m);
        case MeshFormat::Off:
          return coloured ? write_off(f, parts) : write_off(f, m);
        case MeshFormat::Obj:
          return write_obj(f, m);
      }
    });
  }
  written += triangles;
  if (parts.size() == 1) return summary(parts.front().mesh);
  Mesh all;
  for (const Part& p : parts) append(all, p.mesh);
  return std::to_string(parts.size()) + " parts, " + summary(all);
}

}  // namespace versor::lua
