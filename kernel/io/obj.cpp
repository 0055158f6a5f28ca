// OBJ writing and reading (geometry only: "v" and "f").
#include <versor/error.h>
#include <versor/io.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "io/cursor.h"
#include "io/io_util.h"

namespace versor {

void write_obj(std::ostream& out, const Mesh& m) {
  io_detail::TextOut o(out);
  for (const Vec3& v : m.vertices) {
    o.text += "v ";
    io_detail::append_point(o.text, v);
    o.end_line();
  }
  for (const Triangle& t : m.triangles) {
    io_detail::append_face(o.text, "f", t, 1);
    o.end_line();
  }
  o.flush();
}

namespace {

// The part's object and material name: its own, or part<N>; white space and
// '#' (which OBJ and MTL would split or cut at) become '_'.
std::string part_label(const Part& p, std::size_t i) {
  std::string s = p.name.empty() ? "part" + std::to_string(i + 1) : p.name;
  for (char& c : s) {
    if (io_detail::is_space(c) || c == '\n' || c == '#') c = '_';
  }
  return s;
}

}  // namespace

void write_obj(std::ostream& obj, std::ostream& mtl, const std::string& mtl_name,
               const std::vector<Part>& parts) {
  const bool coloured =
      std::any_of(parts.begin(), parts.end(), [](const Part& p) { return p.color.has_value(); });
  io_detail::TextOut o(obj);
  if (coloured) {
    o.text += "mtllib " + mtl_name;
    o.end_line();
  }
  std::uint64_t base = 1;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const Part& p = parts[i];
    const std::string label = part_label(p, i);
    o.text += "o " + label;
    o.end_line();
    for (const Vec3& v : p.mesh.vertices) {
      o.text += "v ";
      io_detail::append_point(o.text, v);
      o.end_line();
    }
    if (p.color) {
      o.text += "usemtl " + label;
      o.end_line();
    }
    for (const Triangle& t : p.mesh.triangles) {
      io_detail::append_face(o.text, "f", t, base);
      o.end_line();
    }
    base += p.mesh.vertices.size();
  }
  o.flush();
  io_detail::TextOut m(mtl);
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (!parts[i].color) continue;
    const Color c = *parts[i].color;
    m.text += "newmtl " + part_label(parts[i], i);
    m.end_line();
    m.text += "Kd ";
    io_detail::append_point(m.text, {c.r, c.g, c.b});
    m.end_line();
    m.text += "d ";
    io_detail::append_exact(m.text, c.a);
    m.end_line();
  }
  m.flush();
}

void write_obj(const std::filesystem::path& path, const std::vector<Part>& parts) {
  std::filesystem::path mtl_path = path;
  mtl_path.replace_extension(".mtl");
  std::ostringstream mtl;
  write_file_atomically(
      path, [&](std::ostream& out) { write_obj(out, mtl, mtl_path.filename().string(), parts); });
  const std::string text = mtl.str();
  if (!text.empty()) {
    write_file_atomically(mtl_path, [&](std::ostream& out) {
      out.write(text.data(), static_cast<std::streamsize>(text.size()));
    });
  }
}

namespace {

using io_detail::line_error;
using io_detail::Parsed;
using io_detail::quote;

// An optional texture or normal index in an "f" corner: empty or an integer
// (its value is not used: "vt" and "vn" are ignored).
void check_optional_index(std::string_view part, std::string_view corner, const std::string& name,
                          std::size_t line) {
  std::int64_t ignored = 0;
  if (!part.empty() && io_detail::parse_integer(part, ignored) == Parsed::NotANumber) {
    line_error(name, line, "bad face corner " + quote(corner) + ": expected i, i/t, i//n or i/t/n");
  }
}

// The 0-based vertex of one "f" corner: i, i/t, i//n or i/t/n, with i from 1
// or negative (-1 is the last vertex so far).
std::uint32_t corner_vertex(std::string_view corner, std::size_t vertex_count,
                            const std::string& name, std::size_t line) {
  const std::size_t slash = std::min(corner.find('/'), corner.size());
  const std::string_view index_text = corner.substr(0, slash);
  if (slash < corner.size()) {
    const std::string_view rest = corner.substr(slash + 1);
    const std::size_t second = std::min(rest.find('/'), rest.size());
    check_optional_index(rest.substr(0, second), corner, name, line);
    if (second < rest.size()) {
      const std::string_view normal = rest.substr(second + 1);
      if (normal.find('/') != std::string_view::npos) {
        line_error(name, line,
                   "bad face corner " + quote(corner) + ": expected i, i/t, i//n or i/t/n");
      }
      check_optional_index(normal, corner, name, line);
    }
  }
  std::int64_t i = 0;
  const Parsed p = io_detail::parse_integer(index_text, i);
  if (p == Parsed::NotANumber) {
    line_error(name, line,
               "bad face corner " + quote(corner) +
                   ": expected a vertex index (i, i/t, i//n or "
                   "i/t/n)");
  }
  if (p == Parsed::Ok && i == 0) {
    line_error(name, line, "vertex index 0 in " + quote(corner) + ": OBJ counts vertices from 1");
  }
  const auto n = static_cast<std::int64_t>(vertex_count);
  if (p == Parsed::OutOfRange || i > n || i < -n) {
    line_error(name, line,
               "vertex index " + quote(index_text) + " is out of range: " +
                   io_detail::count_of(vertex_count, "vertex", "vertices") + " defined so far");
  }
  return static_cast<std::uint32_t>(i > 0 ? i - 1 : n + i);
}

}  // namespace

Mesh read_obj(std::istream& in, const std::string& name, const ReadLimits& limits) {
  const std::string data = io_detail::read_all(in, name, limits);
  io_detail::Lines lines(data, '#');
  Mesh m;
  std::vector<std::uint32_t> face;
  std::string_view tok;
  bool any = false;
  for (std::size_t read = 1; lines.next(); ++read) {
    if ((read & 4095) == 0) limits.budget.check();
    if (!lines.token(tok)) continue;
    any = true;
    const std::size_t line = lines.number();
    if (tok == "v") {
      Vec3 v;
      for (int k = 0; k < 3; ++k) {
        if (!lines.token(tok)) {
          line_error(name, line, "a vertex needs 3 coordinates, this one has " + std::to_string(k));
        }
        v[k] = io_detail::coordinate<double>(tok, name, line);
      }
      // An optional w, or colours some writers add: numbers, ignored.
      while (lines.token(tok)) {
        double ignored = 0;
        if (io_detail::parse_number(tok, ignored) == Parsed::NotANumber) {
          line_error(name, line, "expected a number after the vertex, got " + quote(tok));
        }
      }
      if (m.vertices.size() == std::numeric_limits<std::uint32_t>::max()) {
        line_error(name, line, "more than 2^32 - 1 vertices");
      }
      m.vertices.push_back(v);
    } else if (tok == "f") {
      face.clear();
      while (lines.token(tok)) face.push_back(corner_vertex(tok, m.vertices.size(), name, line));
      io_detail::add_face(m.vertices, face, m.triangles, limits, name, line, 1);
    }
    // Everything else (vt, vn, o, g, s, usemtl, mtllib, l, p, unknown
    // statements) carries nothing a solid needs and is skipped.
  }
  if (!any) {
    line_error(name, lines.number(),
               data.empty() ? "the file is empty" : "the file has only blank lines and comments");
  }
  if (m.triangles.empty()) line_error(name, lines.number(), "the file has no faces ('f' lines)");
  return m;
}

}  // namespace versor
