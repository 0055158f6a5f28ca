// Export (versor/export.h): shapes evaluated and checked, then written in
// the format of the file's extension.
#include <versor/error.h>
#include <versor/eval.h>
#include <versor/export.h>
#include <versor/io.h>
#include <versor/timings.h>

#include <algorithm>
#include <optional>
#include <vector>

#include "model/site.h"

namespace versor {

namespace {

// Writes parts that passed the contract: the format's own writer, with
// parts, names and colours where the format has them.
void write_parts(const std::filesystem::path& path, MeshFormat format,
                 const std::vector<Part>& parts, bool ascii_stl) {
  const StageTimer timer(Stage::Write);
  const bool plain = parts.size() == 1 && !parts.front().color;
  if (format == MeshFormat::ThreeMf) return write_3mf(path, parts);
  if (format == MeshFormat::Obj && !plain) return write_obj(path, parts);  // and its .mtl
  write_file_atomically(path, [&](std::ostream& f) {
    const Mesh& m = parts.front().mesh;
    if (format == MeshFormat::Stl)
      return ascii_stl ? write_stl_ascii(f, m) : write_stl_binary(f, m);
    if (format == MeshFormat::Off) return plain ? write_off(f, m) : write_off(f, parts);
    write_obj(f, m);
  });
}

// The shape as the file will hold it: evaluated, rounded, checked.
Part prepared(const NamedShape& s, Precision precision, const Budget& budget) {
  return at_site(s.shape, [&] {
    RoundingRepair repair;
    Mesh m = round_for_export(to_mesh(s.shape, budget), precision, &repair);
    check_printable(m, precision, repair);
    return Part{s.name.empty() ? s.shape.name() : s.name, s.shape.color(), std::move(m)};
  });
}

}  // namespace

void export_stl(const std::filesystem::path& path, const Mesh& input) {
  RoundingRepair repair;
  Mesh m = round_for_export(input, Precision::Float, &repair);
  check_printable(m, Precision::Float, repair);
  write_parts(path, MeshFormat::Stl, {Part{{}, std::nullopt, std::move(m)}}, false);
}

Exported export_parts(const std::filesystem::path& path, const std::vector<NamedShape>& shapes,
                      const ExportOptions& o) {
  const std::optional<MeshFormat> format = format_from_extension(path);
  if (!format) {
    fail(ErrorCode::InvalidArgument, "unsupported format '" + path.extension().string() + "' for " +
                                         path.string() + " (use .stl, .off, .obj or .3mf)");
  }
  if (shapes.empty()) fail(ErrorCode::InvalidArgument, "nothing to write to " + path.string());
  if (*format == MeshFormat::Stl && shapes.size() != 1) {
    fail(ErrorCode::InvalidArgument,
         path.string() + " holds one solid; write several shapes to .3mf, or to separate files");
  }
  const Precision precision = stores_floats(*format) ? Precision::Float : Precision::Double;
  std::vector<Part> parts;
  Exported done;
  for (const NamedShape& s : shapes) {
    parts.push_back(prepared(s, precision, o.budget));
    done.triangles += parts.back().mesh.triangles.size();
  }
  if (o.triangle_limit &&
      done.triangles > o.triangle_limit - std::min(o.triangles_before, o.triangle_limit)) {
    fail(ErrorCode::Limit, "triangle limit of " + std::to_string(o.triangle_limit) +
                               " reached: " + path.string() + " would bring the output to " +
                               std::to_string(o.triangles_before + done.triangles) + " triangles" +
                               (o.limit_hint.empty() ? "" : " (" + o.limit_hint + ")"));
  }
  write_parts(path, *format, parts, o.ascii_stl);
  if (parts.size() == 1) {
    done.summary = summary(parts.front().mesh);
  } else {
    Mesh all;
    for (const Part& p : parts) append(all, p.mesh);
    done.summary = std::to_string(parts.size()) + " parts, " + summary(all);
  }
  return done;
}

}  // namespace versor
