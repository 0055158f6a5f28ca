// OFF writing and reading (OFF and COFF).
#include <versor/error.h>
#include <versor/io.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "io/cursor.h"
#include "io/io_util.h"

namespace versor {

void write_off(std::ostream& out, const Mesh& m) {
  io_detail::TextOut o(out);
  o.text += "OFF";
  o.end_line();
  io_detail::append_integer(o.text, m.vertices.size());
  o.text += ' ';
  io_detail::append_integer(o.text, m.triangles.size());
  o.text += " 0";
  o.end_line();
  for (const Vec3& v : m.vertices) {
    io_detail::append_point(o.text, v);
    o.end_line();
  }
  for (const Triangle& t : m.triangles) {
    io_detail::append_face(o.text, "3", t, 0);
    o.end_line();
  }
  o.flush();
}

void write_off(std::ostream& out, const std::vector<Part>& parts) {
  const bool coloured =
      std::any_of(parts.begin(), parts.end(), [](const Part& p) { return p.color.has_value(); });
  std::size_t nv = 0, nt = 0;
  for (const Part& p : parts) {
    nv += p.mesh.vertices.size();
    nt += p.mesh.triangles.size();
  }
  io_detail::TextOut o(out);
  o.text += coloured ? "COFF" : "OFF";
  o.end_line();
  io_detail::append_integer(o.text, nv);
  o.text += ' ';
  io_detail::append_integer(o.text, nt);
  o.text += " 0";
  o.end_line();
  for (const Part& p : parts) {
    const Color c = p.color.value_or(Color{1, 1, 1, 1});
    for (const Vec3& v : p.mesh.vertices) {
      io_detail::append_point(o.text, v);
      if (coloured) {
        for (double k : {c.r, c.g, c.b, c.a}) {
          o.text += ' ';
          io_detail::append_exact(o.text, k);
        }
      }
      o.end_line();
    }
  }
  std::uint64_t base = 0;
  for (const Part& p : parts) {
    for (const Triangle& t : p.mesh.triangles) {
      io_detail::append_face(o.text, "3", t, base);
      o.end_line();
    }
    base += p.mesh.vertices.size();
  }
  o.flush();
}

namespace {

using io_detail::line_error;
using io_detail::Parsed;
using io_detail::quote;

// Each vertex line holds at least "0 0 0" and a line break, each face line at
// least "3 0 1 2" and a line break (the last line may lack its break).
constexpr std::uint64_t kMinVertexBytes = 6;
constexpr std::uint64_t kMinFaceBytes = 8;

std::uint64_t count(std::string_view tok, const char* what, const std::string& name,
                    std::size_t line) {
  std::int64_t v = 0;
  const Parsed p = io_detail::parse_integer(tok, v);
  if (p == Parsed::NotANumber || v < 0) {
    line_error(
        name, line,
        std::string("the ") + what + " count must be a whole number >= 0, got " + quote(tok));
  }
  if (p == Parsed::OutOfRange) {
    line_error(name, line, std::string("the ") + what + " count " + quote(tok) + " is too large");
  }
  return static_cast<std::uint64_t>(v);
}

// Extra numbers after the ones a line needs (COFF colours) are ignored, but
// they must be numbers.
void skip_numbers(io_detail::Lines& lines, const std::string& name, const char* what) {
  std::string_view tok;
  while (lines.token(tok)) {
    double ignored = 0;
    if (io_detail::parse_number(tok, ignored) == Parsed::NotANumber) {
      line_error(name, lines.number(),
                 std::string("expected a number (") + what + "), got " + quote(tok));
    }
  }
}

}  // namespace

Mesh read_off(std::istream& in, const std::string& name, const ReadLimits& limits) {
  const std::string data = io_detail::read_all(in, name, limits);
  io_detail::Lines lines(data, '#');
  std::string_view tok;
  if (!lines.next_nonblank()) {
    line_error(name, lines.number(),
               data.empty() ? "the file is empty" : "the file has only blank lines and comments");
  }
  lines.token(tok);
  if (tok != "OFF" && tok != "COFF") {
    line_error(name, lines.number(), "expected the header 'OFF' or 'COFF', got " + quote(tok));
  }
  // The counts follow on the header line or on the next line.
  if (lines.blank() && !lines.next_nonblank()) {
    line_error(name, lines.number(), "the file ends before the vertex and face counts");
  }
  const std::size_t counts_line = lines.number();
  std::uint64_t counts[3] = {0, 0, 0};
  int n = 0;
  static const char* const kWhat[] = {"vertex", "face", "edge"};
  while (lines.token(tok)) {
    if (n == 3) {
      line_error(name, counts_line,
                 "expected 2 or 3 counts (vertices, faces, edges), got more: " + quote(tok));
    }
    counts[n] = count(tok, kWhat[n], name, counts_line);
    ++n;
  }
  if (n < 2) {
    line_error(name, counts_line, "expected the vertex and face counts (and optionally edges)");
  }
  const std::uint64_t nv = counts[0], nf = counts[1];
  const std::uint64_t room = lines.remaining() + 1;
  if (nv > room / kMinVertexBytes || nf > room / kMinFaceBytes ||
      nv * kMinVertexBytes + nf * kMinFaceBytes > room) {
    line_error(name, counts_line,
               "the header claims " + io_detail::count_of(nv, "vertex", "vertices") + " and " +
                   io_detail::count_of(nf, "face", "faces") + ", more than the remaining " +
                   std::to_string(lines.remaining()) + " bytes of the file can hold");
  }
  if (nv > std::numeric_limits<std::uint32_t>::max()) {
    line_error(name, counts_line, "more than 2^32 - 1 vertices");
  }
  if (nf == 0) line_error(name, counts_line, "the file has no faces");
  if (nf > limits.max_triangles) {
    line_error(name, counts_line,
               std::to_string(nf) + " faces are more than the limit of " +
                   std::to_string(limits.max_triangles) + " triangles",
               ErrorCode::Limit);
  }

  Mesh m;
  m.vertices.reserve(static_cast<std::size_t>(nv));
  for (std::uint64_t i = 0; i < nv; ++i) {
    if ((i & 4095) == 4095) limits.budget.check();
    if (!lines.next_nonblank()) {
      line_error(
          name, lines.number(),
          "the file ends after " + std::to_string(i) + " of " + std::to_string(nv) + " vertices");
    }
    Vec3 v;
    for (int k = 0; k < 3; ++k) {
      if (!lines.token(tok)) {
        line_error(name, lines.number(),
                   "a vertex needs 3 coordinates, this one has " + std::to_string(k));
      }
      v[k] = io_detail::coordinate<double>(tok, name, lines.number());
    }
    skip_numbers(lines, name, "a colour");
    m.vertices.push_back(v);
  }

  m.triangles.reserve(static_cast<std::size_t>(nf));
  std::vector<std::uint32_t> face;
  for (std::uint64_t f = 0; f < nf; ++f) {
    if ((f & 4095) == 4095) limits.budget.check();
    if (!lines.next_nonblank()) {
      line_error(
          name, lines.number(),
          "the file ends after " + std::to_string(f) + " of " + std::to_string(nf) + " faces");
    }
    const std::size_t line = lines.number();
    lines.token(tok);
    std::int64_t size = 0;
    if (io_detail::parse_integer(tok, size) != Parsed::Ok || size < 0) {
      line_error(name, line, "expected the face's vertex count, got " + quote(tok));
    }
    if (size < 3) {
      line_error(name, line,
                 "a face needs at least 3 vertices, this one has " + std::to_string(size));
    }
    face.clear();
    for (std::int64_t k = 0; k < size; ++k) {
      if (!lines.token(tok)) {
        line_error(
            name, line,
            "the face claims " + std::to_string(size) + " vertices but lists " + std::to_string(k));
      }
      std::int64_t index = 0;
      const Parsed p = io_detail::parse_integer(tok, index);
      if (p == Parsed::NotANumber) {
        line_error(name, line, "expected a vertex index, got " + quote(tok));
      }
      if (p == Parsed::OutOfRange || index < 0 || static_cast<std::uint64_t>(index) >= nv) {
        line_error(name, line,
                   "vertex index " + quote(tok) + " is out of range (the file has " +
                       io_detail::count_of(nv, "vertex", "vertices") + ", numbered from 0)");
      }
      face.push_back(static_cast<std::uint32_t>(index));
    }
    skip_numbers(lines, name, "a colour");
    io_detail::add_face(m.vertices, face, m.triangles, limits, name, line, 0);
  }
  if (lines.next_nonblank()) {
    lines.token(tok);
    line_error(name, lines.number(), "unexpected " + quote(tok) + " after the last face");
  }
  return m;
}

}  // namespace versor
