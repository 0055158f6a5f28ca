// The readers' and text writers' shared helpers (io/io_util.h).
#include "io/io_util.h"

#include <versor/error.h>
#include <versor/polygon.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <system_error>

namespace versor::io_detail {

void line_error(const std::string& name, std::size_t line, const std::string& what,
                ErrorCode code) {
  fail(code, name + ": line " + std::to_string(line) + ": " + what);
}

void byte_error(const std::string& name, std::uint64_t offset, const std::string& what,
                ErrorCode code) {
  fail(code, name + ": byte " + std::to_string(offset) + ": " + what);
}

std::string count_of(std::uint64_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

std::string quote(std::string_view token) {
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

std::string read_all(std::istream& in, const std::string& name, const ReadLimits& limits) {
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
  for (std::size_t chunks = 1;; ++chunks) {
    if ((chunks & 15) == 0) limits.budget.check();  // every MiB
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

namespace {

std::string_view without_plus(std::string_view t) {
  // from_chars takes no leading '+'; files sometimes write one ("+1.5").
  if (t.size() > 1 && t[0] == '+' && t[1] != '-' && t[1] != '+') t.remove_prefix(1);
  return t;
}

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

}  // namespace

Parsed parse_number(std::string_view t, double& out) {
  return parse_whole(t, out);
}

Parsed parse_number(std::string_view t, float& out) {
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

Parsed parse_integer(std::string_view t, std::int64_t& out) {
  return parse_whole(t, out);
}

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

template float coordinate<float>(std::string_view, const std::string&, std::size_t);
template double coordinate<double>(std::string_view, const std::string&, std::size_t);

bool equals_ignoring_case(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c + 32) : c; };
    if (lower(a[i]) != lower(b[i])) return false;
  }
  return true;
}

// ---- writing ------------------------------------------------------------------

void append_exact(std::string& out, double v) {
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::general, 17);
  out.append(buffer, r.ptr);
}
void append_integer(std::string& out, std::uint64_t v) {
  char buffer[24];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);
  out.append(buffer, r.ptr);
}
void append_face(std::string& out, const char* lead, const Triangle& t, std::uint64_t base) {
  out += lead;
  for (std::uint32_t i : t) {
    out += ' ';
    append_integer(out, base + i);
  }
}
void append_point(std::string& out, Vec3 v) {
  append_exact(out, v.x);
  out += ' ';
  append_exact(out, v.y);
  out += ' ';
  append_exact(out, v.z);
}

// ---- polygons -----------------------------------------------------------------

void add_face(const std::vector<Vec3>& vertices, const std::vector<std::uint32_t>& face,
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
    for (const Triangle& t : triangulate_face(vertices, face, limits.budget)) out.push_back(t);
  } catch (const Error& e) {
    if (e.code() != ErrorCode::Geometry) throw;
    line_error(name, line, e.what());
  }
}

}  // namespace versor::io_detail
