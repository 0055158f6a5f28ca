// Private helpers shared by the mesh readers and text writers (stl_read.cpp,
// off.cpp, obj.cpp, threemf.cpp): one-line error messages naming a line or a
// byte, bounded input, locale-free number parsing and printing, and polygon
// triangulation by projection (io_util.cpp). The text cursors are
// io/cursor.h. Not part of the kernel's public face.
#pragma once

#include <cstddef>
#include <cstdint>
#include <istream>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include <versor/error.h>
#include <versor/io.h>

namespace versor::io_detail {

// @name Errors: Error(code) "name: line N: what" and "name: byte N: what".
[[noreturn]] void line_error(const std::string& name, std::size_t line, const std::string& what,
                             ErrorCode code = ErrorCode::Format);
[[noreturn]] void byte_error(const std::string& name, std::uint64_t offset, const std::string& what,
                             ErrorCode code = ErrorCode::Format);
// "1 vertex", "3 vertices".
std::string count_of(std::uint64_t n, const char* one, const char* many);
// A token from a hostile file, fit for a one-line message: quoted, at most 32
// bytes, every byte outside printable ASCII written as \xNN.
std::string quote(std::string_view token);

// @name Input
// The whole stream, refusing more than limits.max_bytes (Error(Limit) as soon
// as the limit is passed, so an endless stream stops there). A seekable
// stream's size is checked before anything is read.
std::string read_all(std::istream& in, const std::string& name, const ReadLimits& limits);

// @name Numbers (std::from_chars: locale-free; a leading '+' is taken)
enum class Parsed { Ok, NotANumber, OutOfRange };
// The whole token as a double ("1", "-2.5e3", "nan", "inf" — non-finite
// values parse; callers that need coordinates check them).
Parsed parse_number(std::string_view t, double& out);
// The whole token as the nearest float (what a float-based format stores).
// Values too small for a float round to it (subnormal or zero); values too
// large are out of range.
Parsed parse_number(std::string_view t, float& out);
Parsed parse_integer(std::string_view t, std::int64_t& out);
// A finite coordinate (T: float or double), or Error(Format) naming the
// line and the token.
template <typename T>
T coordinate(std::string_view token, const std::string& name, std::size_t line);
bool equals_ignoring_case(std::string_view a, std::string_view b);

// @name Writing text
// Appends v as printf's "%.17g" would in the C locale ("0.10000000000000001",
// "-0", "1e-300"), which reads back to the same double; never depends on the
// process's locale.
void append_exact(std::string& out, double v);
void append_integer(std::string& out, std::uint64_t v);
// Appends a face line's text: `lead` ("3" for OFF, "f" for OBJ), then each
// corner's index plus `base`, space-separated.
void append_face(std::string& out, const char* lead, const Triangle& t, std::uint64_t base);
// Appends "x y z", each as append_exact.
void append_point(std::string& out, Vec3 v);

// Text built in a string and handed to the stream in large pieces.
class TextOut {
 public:
  explicit TextOut(std::ostream& out) : out_(out) { text.reserve(kChunk + 256); }
  TextOut(const TextOut&) = delete;
  TextOut& operator=(const TextOut&) = delete;
  void end_line() {
    text += '\n';
    if (text.size() >= kChunk) flush();
  }
  void flush() {
    out_.write(text.data(), static_cast<std::streamsize>(text.size()));
    text.clear();
  }
  std::string text;

 private:
  static constexpr std::size_t kChunk = 1 << 16;
  std::ostream& out_;
};

// @name 3MF
// A 3MF package (zip: content types, relationships) whose model part
// 3D/3dmodel.model holds `model`, as write_3mf packs its own: for feeding
// model XML to read_3mf (the XML fuzz target).
std::string package_3mf(const std::string& model);

// @name Polygons
// Appends the triangles of one polygonal face, given as indices into
// `vertices` (already range-checked), to `out`. A triangle is kept as it is;
// a larger polygon is projected onto the plane of its Newell normal and
// triangulated there (versor::triangulate_face, so concave faces come out
// right), its triangles winding the way the face does. Errors name `line`;
// `base` is the index base the file counts from (0 for OFF, 1 for OBJ), used
// in messages. Error(Limit) when `out` would pass limits.max_triangles.
void add_face(const std::vector<Vec3>& vertices, const std::vector<std::uint32_t>& face,
              std::vector<Triangle>& out, const ReadLimits& limits, const std::string& name,
              std::size_t line, unsigned base);

}  // namespace versor::io_detail
