#include "output.h"

#include <sstream>

#include <versor/error.h>
#include <versor/eval.h>
#include <versor/export.h>
#include <versor/io.h>

namespace versor::lua {

std::string summary(const Mesh& m) {
  const Box b = bounds(m);
  std::ostringstream s;
  s << m.triangles.size() << " triangles, volume " << format_number(volume(m)) << ", bounds "
    << to_string(b.min) << " to " << to_string(b.max);
  return s.str();
}

namespace {

std::string write_checked(const std::filesystem::path& path, const Shape& s, const WriteOptions& o,
                          std::size_t& written) {
  const auto format = format_from_extension(path);
  if (!format) {
    fail(ErrorCode::InvalidArgument, "unsupported format '" + path.extension().string() + "' for " +
                                         path.string() + " (use .stl, .off or .obj)");
  }
  const Precision precision = *format == MeshFormat::Stl ? Precision::Float : Precision::Double;
  const Mesh m = round_for_export(to_mesh(s), precision);
  if (o.triangle_limit &&
      m.triangles.size() > o.triangle_limit - std::min(written, o.triangle_limit)) {
    fail(ErrorCode::Limit, "triangle limit of " + std::to_string(o.triangle_limit) +
                               " reached: " + path.string() + " would bring the output to " +
                               std::to_string(written + m.triangles.size()) +
                               " triangles (raise it with --max-triangles)");
  }
  check_printable(m, precision);
  write_file_atomically(path, [&](std::ostream& f) {
    switch (*format) {
      case MeshFormat::Stl:
        return o.ascii_stl ? write_stl_ascii(f, m) : write_stl_binary(f, m);
      case MeshFormat::Off:
        return write_off(f, m);
      case MeshFormat::Obj:
        return write_obj(f, m);
    }
  });
  written += m.triangles.size();
  return summary(m);
}

}  // namespace

std::string write_shape(const std::filesystem::path& path, const Shape& s, const WriteOptions& o,
                        std::size_t& written) {
  try {
    return write_checked(path, s, o, written);
  } catch (const Error& e) {
    // The export contract failed on this shape: name the line that made it.
    if (!e.site().empty() || s.site().empty() || e.code() == ErrorCode::Limit) throw;
    throw Error(e.code(), e.what(), s.site());
  }
}

}  // namespace versor::lua
