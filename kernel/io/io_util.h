// Private helpers shared by the mesh readers and text writers (stl_read.cpp,
// off.cpp, obj.cpp): bounded input, one-line error messages naming a line or
// a byte, locale-free number parsing and printing, text cursors, and polygon
// triangulation by projection. Not part of the kernel's public face.
#pragma once

#include <versor/error.h>
#include <versor/io.h>
#include <versor/polygon.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <istream>
#include <limits>
#include <ostream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace versor::io_detail {

// ---- errors -------------------------------------------------------------------

[[noreturn]] inline void line_error(const std::string& name, std::size_t line,
                                    const std::string& what, ErrorCode code = ErrorCode::Format) {
  fail(code, name + ": line " + std::to_string(line) + ": " + what);
}

[[noreturn]] inline void byte_error(const std::string& name, std::uint64_t offset,
                                    const std::string& what, ErrorCode code = ErrorCode::Format) {
  fail(code, name + ": byte " + std::to_string(offset) + ": " + what);
}

// "1 vertex", "3 vertices".
inline std::string count_of(std::uint64_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// A token from a hostile file, fit for a one-line message: quoted, at most 32
// bytes, every byte outside printable ASCII written as \xNN.
inline std::string quote(std::string_view token) {
  constexpr std::size_t kMax = 32;
  std::string s = "'";
  for (std::size_t i = 0; i < token.size() && i < kMax; ++i) {
    const auto c = static_cast<unsigned char>(token[i]);
    if (c >= 0x20 && c < 0x7f && c != '\\' && c != '\'') {
      s += static_cast<char>(c);
    } else {
      static constexpr char kHex[] = "0123456789abcdef";
      s += "\\x";
      s += kHex[c >> 4];
      s += kHex[c & 15];
    }
  }
  if (token.size() > kMax) s += "...";
  return s + "'";
}

// ---- input --------------------------------------------------------------------

// The whole stream, refusing more than limits.max_bytes (Error(Limit) as soon
// as the limit is passed, so an endless stream stops there). A seekable
// stream's size is checked before anything is read.
inline std::string read_all(std::istream& in, const std::string& name, const ReadLimits& limits) {
  auto too_large = [&]() {
    byte_error(
        name, limits.max_bytes,
        "the input is larger than the limit of " + std::to_string(limits.max_bytes) + " bytes",
        ErrorCode::Limit);
  };
  std::string data;
  const std::istream::pos_type start = in.tellg();
  if (start != std::istream::pos_type(-1) && in.seekg(0, std::ios::end)) {
    const std::istream::pos_type end = in.tellg();
    in.seekg(start);
    if (end != std::istream::pos_type(-1) && end >= start) {
      const auto size = static_cast<std::uint64_t>(end - start);
      if (size > limits.max_bytes) too_large();
      data.reserve(static_cast<std::size_t>(size));
    }
  }
  in.clear();
  char buffer[1 << 16];
  for (;;) {
    in.read(buffer, sizeof buffer);
    const auto got = static_cast<std::size_t>(in.gcount());
    if (got == 0) break;
    if (got > limits.max_bytes - data.size()) too_large();
    data.append(buffer, got);
  }
  if (in.bad()) {
    fail(ErrorCode::Io, name + ": byte " + std::to_string(data.size()) + ": read failed");
  }
  return data;
}

// ---- numbers ------------------------------------------------------------------

enum class Parsed { Ok, NotANumber, OutOfRange };

inline std::string_view without_plus(std::string_view t) {
  // from_chars takes no leading '+'; files sometimes write one ("+1.5").
  if (t.size() > 1 && t[0] == '+' && t[1] != '-' && t[1] != '+') t.remove_prefix(1);
  return t;
}

// The whole token as a double ("1", "-2.5e3", "nan", "inf" — non-finite
// values parse; callers that need coordinates check them).
// The whole token (after an optional '+') through std::from_chars.
template <class T>
Parsed parse_whole(std::string_view t, T& out) {
  t = without_plus(t);
  if (t.empty()) return Parsed::NotANumber;
  const char* end = t.data() + t.size();
  const auto r = std::from_chars(t.data(), end, out);
  if (r.ptr != end) return Parsed::NotANumber;
  return r.ec == std::errc::result_out_of_range ? Parsed::OutOfRange
         : r.ec == std::errc{}                  ? Parsed::Ok
                                                : Parsed::NotANumber;
}

inline Parsed parse_number(std::string_view t, double& out) {
  return parse_whole(t, out);
}

// The whole token as the nearest float (what a float-based format stores).
// Values too small for a float round to it (subnormal or zero); values too
// large are out of range.
inline Parsed parse_number(std::string_view t, float& out) {
  const std::string_view u = without_plus(t);
  if (u.empty()) return Parsed::NotANumber;
  const char* end = u.data() + u.size();
  const auto r = std::from_chars(u.data(), end, out);
  if (r.ptr != end) return Parsed::NotANumber;
  if (r.ec == std::errc{}) return Parsed::Ok;
  if (r.ec != std::errc::result_out_of_range) return Parsed::NotANumber;
  double d = 0;
  if (parse_number(u, d) != Parsed::Ok || !(std::fabs(d) < 1)) return Parsed::OutOfRange;
  out = static_cast<float>(d);  // underflow: |d| < 1 is always in float's range
  return Parsed::Ok;
}

inline Parsed parse_integer(std::string_view t, std::int64_t& out) {
  return parse_whole(t, out);
}

// A finite coordinate, or Error(Format) naming the line and the token.
template <typename T>
T coordinate(std::string_view token, const std::string& name, std::size_t line) {
  T v{};
  switch (parse_number(token, v)) {
    case Parsed::Ok:
      if (!std::isfinite(v)) {
        line_error(name, line, "coordinate " + quote(token) + " is not finite");
      }
      return v;
    case Parsed::OutOfRange:
      line_error(name, line, "coordinate " + quote(token) + " is out of range");
    case Parsed::NotANumber:
      break;
  }
  line_error(name, line, "expected a number, got " + quote(token));
}

inline bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

inline bool equals_ignoring_case(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c + 32) : c; };
    if (lower(a[i]) != lower(b[i])) return false;
  }
  return true;
}

// ---- writing ------------------------------------------------------------------

// Appends v as printf's "%.17g" would in the C locale ("0.10000000000000001",
// "-0", "1e-300"), which reads back to the same double; never depends on the
// process's locale.
inline void append_exact(std::string& out, double v) {
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::general, 17);
  out.append(buffer, r.ptr);
}
inline void append_integer(std::string& out, std::uint64_t v) {
  char buffer[24];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);
  out.append(buffer, r.ptr);
}
// Appends a face line's text: `lead` ("3" for OFF, "f" for OBJ), then each
// corner's index plus `base`, space-separated.
inline void append_face(std::string& out, const char* lead, const Triangle& t,
                        std::uint64_t base) {
  out += lead;
  for (std::uint32_t i : t) {
    out += ' ';
    append_integer(out, base + i);
  }
}
// Appends "x y z", each as append_exact.
inline void append_point(std::string& out, Vec3 v) {
  append_exact(out, v.x);
  out += ' ';
  append_exact(out, v.y);
  out += ' ';
  append_exact(out, v.z);
}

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

// ---- text ---------------------------------------------------------------------

// The lines of a text, numbered from 1, each cut at `comment` (if not '\0');
// '\r' counts as white space, so CRLF files read the same.
class Lines {
 public:
  explicit Lines(std::string_view text, char comment = '\0') : text_(text), comment_(comment) {}

  // Advances to the next line; false (and number() stays at the last line)
  // at the end of the text.
  bool next() {
    if (pos_ > text_.size() || (pos_ == text_.size() && number_ > 0)) return false;
    const std::size_t eol = std::min(text_.find('\n', pos_), text_.size());
    line_ = text_.substr(pos_, eol - pos_);
    if (comment_ != '\0') line_ = line_.substr(0, std::min(line_.find(comment_), line_.size()));
    pos_ = eol + 1;
    ++number_;
    return true;
  }
  // Advances to the next line that holds a token; false at the end.
  bool next_nonblank() {
    while (next()) {
      if (!blank()) return true;
    }
    return false;
  }
  // The next white-space separated token of the current line; false when
  // the line has no more.
  bool token(std::string_view& out) {
    std::size_t i = 0;
    while (i < line_.size() && is_space(line_[i])) ++i;
    std::size_t j = i;
    while (j < line_.size() && !is_space(line_[j])) ++j;
    out = line_.substr(i, j - i);
    line_.remove_prefix(j);
    return !out.empty();
  }
  bool blank() const {
    return std::all_of(line_.begin(), line_.end(), [](char c) { return is_space(c); });
  }
  std::size_t number() const { return number_ == 0 ? 1 : number_; }
  // Bytes of the text after the current line.
  std::size_t remaining() const { return pos_ >= text_.size() ? 0 : text_.size() - pos_; }

 private:
  std::string_view text_;
  char comment_;
  std::string_view line_;
  std::size_t pos_ = 0;
  std::size_t number_ = 0;
};

// White-space separated tokens across lines, each with its line number.
class Tokens {
 public:
  explicit Tokens(std::string_view text) : text_(text) {}

  // The next token; false at the end of the text.
  bool next(std::string_view& out) {
    while (pos_ < text_.size() && (is_space(text_[pos_]) || text_[pos_] == '\n')) {
      if (text_[pos_] == '\n') ++current_;
      ++pos_;
    }
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_]) && text_[pos_] != '\n') ++pos_;
    out = text_.substr(start, pos_ - start);
    if (out.empty()) return false;
    line_ = current_;
    return true;
  }
  // Skips what is left of the current line (a name after "solid").
  void skip_line() {
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  }
  // The line of the last token returned (at the end of the text: of the last
  // token there was).
  std::size_t line() const { return line_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t current_ = 1;
  std::size_t line_ = 1;
};

// ---- polygons -----------------------------------------------------------------

// Appends the triangles of one polygonal face, given as indices into
// `vertices` (already range-checked), to `out`. A triangle is kept as it is;
// a larger polygon is projected onto the plane of its Newell normal and
// triangulated there (versor::triangulate_face, so concave faces come out
// right), its triangles winding the way the face does. Errors name `line`;
// `base` is the index base the file counts from (0 for OFF, 1 for OBJ), used
// in messages. Error(Limit) when `out` would pass limits.max_triangles.
inline void add_face(const std::vector<Vec3>& vertices, const std::vector<std::uint32_t>& face,
                     std::vector<Triangle>& out, const ReadLimits& limits, const std::string& name,
                     std::size_t line, unsigned base) {
  const std::size_t n = face.size();
  if (n < 3) {
    line_error(name, line, "a face needs at least 3 vertices, this one has " + std::to_string(n));
  }
  auto twice = [&](std::uint32_t index) {
    line_error(name, line, "the face uses vertex " + std::to_string(index + base) + " twice");
  };
  if (n <= 16) {
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = i + 1; j < n; ++j) {
        if (face[i] == face[j]) twice(face[i]);
      }
    }
  } else {
    std::vector<std::uint32_t> sorted = face;
    std::sort(sorted.begin(), sorted.end());
    const auto same = std::adjacent_find(sorted.begin(), sorted.end());
    if (same != sorted.end()) twice(*same);
  }
  if (n - 2 > limits.max_triangles - std::min(out.size(), limits.max_triangles)) {
    line_error(name, line,
               "more than the limit of " + std::to_string(limits.max_triangles) + " triangles",
               ErrorCode::Limit);
  }
  if (n == 3) {
    out.push_back({face[0], face[1], face[2]});
    return;
  }
  try {
    for (const Triangle& t : triangulate_face(vertices, face)) out.push_back(t);
  } catch (const Error& e) {
    if (e.code() != ErrorCode::Geometry) throw;
    line_error(name, line, e.what());
  }
}

}  // namespace versor::io_detail
