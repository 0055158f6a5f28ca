// Export (versor/export.h): shapes evaluated and checked, then written in
// the format of the file's extension.
#include <versor/error.h>
#include <versor/eval.h>
#include <versor/export.h>
#include <versor/io.h>
#include <versor/outline.h>
#include <versor/timings.h>

#include <algorithm>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "model/site.h"

namespace versor {

namespace {

// Stages parts that passed the contract: the format's own writer, with
// parts, names and colours where the format has them (an OBJ's colours in
// an MTL file beside it).
void stage_parts(StagedFiles& files, const std::filesystem::path& path, MeshFormat format,
                 const std::vector<Part>& parts, bool ascii_stl) {
  const bool plain = parts.size() == 1 && !parts.front().color;
  if (format == MeshFormat::ThreeMf)
    return files.stage(path, [&](std::ostream& f) { write_3mf(f, parts); });
  if (format == MeshFormat::Obj && !plain) {
    std::filesystem::path mtl_path = path;
    mtl_path.replace_extension(".mtl");
    std::ostringstream mtl;
    files.stage(path,
                [&](std::ostream& f) { write_obj(f, mtl, mtl_path.filename().string(), parts); });
    const std::string text = mtl.str();
    if (!text.empty()) {
      files.stage(mtl_path, [&](std::ostream& f) {
        f.write(text.data(), static_cast<std::streamsize>(text.size()));
      });
    }
    return;
  }
  files.stage(path, [&](std::ostream& f) {
    const Mesh& m = parts.front().mesh;
    if (format == MeshFormat::Stl)
      return ascii_stl ? write_stl_ascii(f, m) : write_stl_binary(f, m);
    if (format == MeshFormat::Off) return plain ? write_off(f, m) : write_off(f, parts);
    write_obj(f, m);
  });
}

// Each shape of a run evaluated once: its mesh as evaluated, as drawn (a
// 2D shape's region triangulated in z = 0) and as each precision's files
// hold it (rounded, checked).
class Evaluations {
 public:
  explicit Evaluations(const Budget& budget) : budget_(budget) {}

  // The solid of a 3D shape, rounded to `precision` and checked.
  const Mesh& printable(const Shape& s, Precision precision) {
    Entry& e = entry(s);
    std::optional<Mesh>& m = e.rounded[precision == Precision::Float ? 1 : 0];
    if (!m) {
      const Mesh& raw = evaluated(e);
      m = at_site(s, [&] {
        RoundingRepair repair;
        Mesh r = round_for_export(raw, precision, &repair, budget_);
        check_printable(r, precision, repair, budget_);
        return r;
      });
    }
    return *m;
  }

  // What a picture draws of the shape.
  const Mesh& drawn(const Shape& s) {
    Entry& e = entry(s);
    if (s.dim() == Dim::Three) return evaluated(e);
    if (!e.flat) {
      e.flat = at_site(s, [&] {
        const Polygon2 region = to_polygon(s, budget_);
        Mesh m;
        for (const auto& ring : region.rings)
          for (const Vec2& p : ring) m.vertices.push_back({p.x, p.y, 0});
        if (!m.vertices.empty()) m.triangles = triangulate(region);
        return m;
      });
    }
    return *e.flat;
  }

 private:
  struct Entry {
    Shape shape;
    std::optional<Mesh> raw, flat;
    std::optional<Mesh> rounded[2];  // Double, Float
  };

  Entry& entry(const Shape& s) {
    for (const auto& e : entries_)
      if (e->shape == s) return *e;
    entries_.push_back(std::make_unique<Entry>(Entry{s, {}, {}, {}}));
    return *entries_.back();
  }
  const Mesh& evaluated(Entry& e) {
    if (!e.raw) e.raw = at_site(e.shape, [&] { return to_mesh(e.shape, budget_); });
    return *e.raw;
  }

  Budget budget_;
  std::vector<std::unique_ptr<Entry>> entries_;
};

// A file ready to be written: every check passed.
struct Ready {
  std::filesystem::path path;
  std::optional<MeshFormat> format;  // none: a picture or an outline
  std::optional<OutlineFormat> outline;
  std::vector<Part> parts;
  Image image;
  Polygon2 region;  // an outline's
  Exported done;
};

std::string picture_summary(const Image& image, const std::vector<const Mesh*>& meshes) {
  Box box;
  std::size_t triangles = 0;
  for (const Mesh* m : meshes) {
    box.add(bounds(*m));
    triangles += m->triangles.size();
  }
  return std::to_string(image.width) + "x" + std::to_string(image.height) + " picture of " +
         std::to_string(triangles) + " triangles, bounds " + to_string(box.min) + " to " +
         to_string(box.max);
}

Ready picture(const std::filesystem::path& path, const std::vector<NamedShape>& shapes,
              const ExportOptions& o, Evaluations& evaluations) {
  Ready r;
  r.path = path;
  std::vector<RenderItem> items;
  std::vector<const Mesh*> meshes;
  bool flat = true;
  for (const NamedShape& s : shapes) {
    const Mesh& m = evaluations.drawn(s.shape);
    flat = flat && s.shape.dim() == Dim::Two;
    meshes.push_back(&m);
    RenderItem item{&m};
    if (s.shape.color()) item.color = *s.shape.color();
    items.push_back(item);
  }
  RenderOptions ro = o.render;
  if (flat && !o.camera_set) ro.camera = camera_for(View::Top);
  // Nothing to draw names the line that made the (first) shape.
  if (std::all_of(meshes.begin(), meshes.end(),
                  [](const Mesh* m) { return m->triangles.empty(); })) {
    throw Error(ErrorCode::InvalidArgument,
                path.string() + ": nothing to draw (the shapes are empty)",
                shapes.front().shape.site());
  }
  try {
    r.image = render(items, ro);
  } catch (const Error& e) {
    throw Error(e.code(), path.string() + ": " + e.what(), e.site());
  }
  r.done.summary = picture_summary(r.image, meshes);
  return r;
}

Ready prepared(const std::filesystem::path& path, const std::vector<NamedShape>& shapes,
               const ExportOptions& o, Evaluations& evaluations, std::size_t& triangles_before) {
  const std::optional<MeshFormat> format = format_from_extension(path);
  const std::optional<OutlineFormat> outline = outline_format_from_extension(path);
  if (!format && !outline && !is_image_file(path)) {
    fail(ErrorCode::InvalidArgument,
         "unsupported format '" + path.extension().string() + "' for " + path.string() +
             " (use .stl, .off, .obj, .3mf or .png, .svg or .dxf for 2D)");
  }
  if (shapes.empty()) fail(ErrorCode::InvalidArgument, "nothing to write to " + path.string());
  if (outline) {  // .svg, .dxf: a 2D shape's outline
    const Shape& s = shapes.front().shape;
    if (s.dim() != Dim::Two) {
      throw Error(ErrorCode::InvalidArgument,
                  path.string() + " takes a 2D shape, and this one is 3D (" + s.kind() +
                      "; projection{s} gives its outline)",
                  s.site());
    }
    Ready r;
    r.path = path;
    r.outline = outline;
    r.region = at_site(s, [&] { return to_polygon(s, o.budget); });
    r.done.summary =
        std::to_string(r.region.rings.size()) + " rings, area " + format_number(area(r.region));
    return r;
  }
  if (!format) return picture(path, shapes, o, evaluations);
  if (*format == MeshFormat::Stl && shapes.size() != 1) {
    fail(ErrorCode::InvalidArgument,
         path.string() + " holds one solid; write several shapes to .3mf, or to separate files");
  }
  const Precision precision = stores_floats(*format) ? Precision::Float : Precision::Double;
  Ready r;
  r.path = path;
  r.format = format;
  for (const NamedShape& s : shapes) {
    r.parts.push_back(Part{s.name.empty() ? s.shape.name() : s.name, s.shape.color(),
                           evaluations.printable(s.shape, precision)});
    r.done.triangles += r.parts.back().mesh.triangles.size();
  }
  if (o.triangle_limit &&
      r.done.triangles > o.triangle_limit - std::min(triangles_before, o.triangle_limit)) {
    fail(ErrorCode::Limit, "triangle limit of " + std::to_string(o.triangle_limit) +
                               " reached: " + path.string() + " would bring the output to " +
                               std::to_string(triangles_before + r.done.triangles) + " triangles" +
                               (o.limit_hint.empty() ? "" : " (" + o.limit_hint + ")"));
  }
  triangles_before += r.done.triangles;
  if (r.parts.size() == 1) {
    r.done.summary = summary(r.parts.front().mesh);
  } else {
    Mesh all;
    for (const Part& p : r.parts) append(all, p.mesh);
    r.done.summary = std::to_string(r.parts.size()) + " parts, " + summary(all);
  }
  return r;
}

}  // namespace

void export_stl(const std::filesystem::path& path, const Mesh& input) {
  RoundingRepair repair;
  Mesh m = round_for_export(input, Precision::Float, &repair);
  check_printable(m, Precision::Float, repair);
  const StageTimer timer(Stage::Write);
  StagedFiles files;
  stage_parts(files, path, MeshFormat::Stl, {Part{{}, std::nullopt, std::move(m)}}, false);
  files.commit();
}

Exported export_parts(const std::filesystem::path& path, const std::vector<NamedShape>& shapes,
                      const ExportOptions& o) {
  return export_all({ExportTarget{path, shapes}}, o).front();
}

std::vector<Exported> export_all(const std::vector<ExportTarget>& targets, const ExportOptions& o) {
  Evaluations evaluations(o.budget);
  std::size_t triangles = o.triangles_before;
  std::vector<Ready> ready;
  for (const ExportTarget& t : targets)
    ready.push_back(prepared(t.path, t.shapes, o, evaluations, triangles));
  // Every file to a temporary first, then all renamed: a file that cannot
  // be written leaves the others as they were too.
  const StageTimer timer(Stage::Write);
  StagedFiles files;
  std::vector<Exported> done;
  for (const Ready& r : ready) {
    if (r.format) {
      stage_parts(files, r.path, *r.format, r.parts, o.ascii_stl);
    } else if (r.outline) {
      const std::string text =
          *r.outline == OutlineFormat::Svg ? svg_text(r.region) : dxf_text(r.region);
      files.stage(r.path, [&](std::ostream& f) {
        f.write(text.data(), static_cast<std::streamsize>(text.size()));
      });
    } else {
      files.stage(r.path, [&](std::ostream& f) { write_png(f, r.image); });
    }
    done.push_back(r.done);
  }
  files.commit();
  return done;
}

}  // namespace versor
