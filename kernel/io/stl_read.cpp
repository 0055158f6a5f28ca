// STL reading: binary and ASCII, told apart by content, corners welded by
// their float bit patterns.
#include <versor/error.h>
#include <versor/io.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <unordered_map>

#include "io/cursor.h"
#include "io/io_util.h"

namespace versor {
namespace {

using io_detail::byte_error;
using io_detail::line_error;
using io_detail::quote;

constexpr std::uint64_t kHeaderBytes = 84;  // 80-byte header + uint32 count
constexpr std::uint64_t kFacetBytes = 50;   // normal, 3 corners, attribute count

std::uint32_t get_u32(const char* p) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(p[i]);
  return v;
}

// Welds corners into vertices: one vertex per distinct float position, in
// the order first seen. -0 and +0 are the same position.
class Welder {
 public:
  explicit Welder(std::size_t expected_vertices) { index_.reserve(expected_vertices); }

  std::uint32_t add(const float (&p)[3]) {
    Key k{};
    for (int i = 0; i < 3; ++i) k.bits[i] = std::bit_cast<std::uint32_t>(p[i] == 0 ? 0.0f : p[i]);
    const auto [it, inserted] =
        index_.try_emplace(k, static_cast<std::uint32_t>(mesh_.vertices.size()));
    if (inserted) mesh_.vertices.push_back({p[0], p[1], p[2]});
    return it->second;
  }
  void add_triangle(const float (&a)[3], const float (&b)[3], const float (&c)[3]) {
    const std::uint32_t i = add(a), j = add(b), k = add(c);
    mesh_.triangles.push_back({i, j, k});
  }
  Mesh take() { return std::move(mesh_); }
  Mesh& mesh() { return mesh_; }

 private:
  struct Key {
    std::uint32_t bits[3];
    bool operator==(const Key& o) const {
      return bits[0] == o.bits[0] && bits[1] == o.bits[1] && bits[2] == o.bits[2];
    }
  };
  struct Hash {
    std::size_t operator()(const Key& k) const {
      // splitmix64's finaliser over the 96 bits.
      std::uint64_t h = (std::uint64_t{k.bits[0]} << 32 | k.bits[1]) ^
                        (std::uint64_t{k.bits[2]} * 0x9e3779b97f4a7c15ULL);
      h ^= h >> 30;
      h *= 0xbf58476d1ce4e5b9ULL;
      h ^= h >> 27;
      h *= 0x94d049bb133111ebULL;
      h ^= h >> 31;
      return static_cast<std::size_t>(h);
    }
  };
  std::unordered_map<Key, std::uint32_t, Hash> index_;
  Mesh mesh_;
};

Mesh read_binary(std::string_view data, const std::string& name, const ReadLimits& limits) {
  const std::uint64_t size = data.size();
  if (size < kHeaderBytes) {
    byte_error(name, size,
               "the file ends after " + std::to_string(size) +
                   " bytes: not ASCII STL (it does not start with 'solid'), and too short for "
                   "binary STL (an 80-byte header and a 4-byte triangle count)");
  }
  const std::uint64_t count = get_u32(data.data() + 80);
  const std::uint64_t needed = kHeaderBytes + kFacetBytes * count;
  if (needed != size) {
    byte_error(name, 80,
               "the binary STL header claims " + std::to_string(count) + " triangles (" +
                   std::to_string(needed) + " bytes) but the file has " + std::to_string(size) +
                   " bytes" + (needed > size ? " (truncated?)" : "") +
                   "; it is not ASCII STL either (it does not start with 'solid')");
  }
  if (count == 0) byte_error(name, 80, "the binary STL has no triangles");
  if (count > limits.max_triangles) {
    byte_error(name, 80,
               std::to_string(count) + " triangles are more than the limit of " +
                   std::to_string(limits.max_triangles),
               ErrorCode::Limit);
  }
  // count is now bounded by the bytes present, so these reservations are too.
  Welder weld(static_cast<std::size_t>(count / 2 + 16));  // a closed mesh has about F/2 vertices
  weld.mesh().triangles.reserve(static_cast<std::size_t>(count));
  for (std::uint64_t t = 0; t < count; ++t) {
    if ((t & 4095) == 4095) limits.budget.check();
    const std::uint64_t facet = kHeaderBytes + kFacetBytes * t;
    float corner[3][3];
    for (int c = 0; c < 3; ++c) {
      for (int i = 0; i < 3; ++i) {
        const std::uint64_t at = facet + 12 + 12 * static_cast<std::uint64_t>(c) + 4 * i;
        const float f = std::bit_cast<float>(get_u32(data.data() + at));
        if (!std::isfinite(f)) {
          byte_error(name, at,
                     "triangle " + std::to_string(t + 1) +
                         " has a coordinate that is not finite (" +
                         (std::isnan(f) ? "nan"
                          : f < 0       ? "-inf"
                                        : "inf") +
                         ")");
        }
        corner[c][i] = f;
      }
    }
    weld.add_triangle(corner[0], corner[1], corner[2]);
  }
  return weld.take();
}

// ASCII STL: solid NAME, facets of "facet normal n n n / outer loop /
// vertex x y z (three) / endloop / endfacet", endsolid NAME. Several solids
// may follow each other. Keywords are case-insensitive; the normal is read
// and ignored.
Mesh read_ascii(std::string_view data, const std::string& name, const ReadLimits& limits) {
  io_detail::Tokens in(data);
  std::string_view tok;
  auto is = [&](std::string_view word) { return io_detail::equals_ignoring_case(tok, word); };
  auto expect = [&](std::string_view word) {
    if (!in.next(tok)) {
      line_error(name, in.line(), "the file ends where '" + std::string(word) + "' was expected");
    }
    if (!is(word)) {
      line_error(name, in.line(), "expected '" + std::string(word) + "', got " + quote(tok));
    }
  };
  auto number = [&]() {
    if (!in.next(tok)) line_error(name, in.line(), "the file ends where a number was expected");
    return io_detail::coordinate<float>(tok, name, in.line());
  };

  Welder weld(1024);
  expect("solid");
  in.skip_line();
  for (;;) {
    if (!in.next(tok)) {
      line_error(name, in.line(), "the file ends without 'endsolid' (truncated?)");
    }
    if (is("endsolid")) {
      in.skip_line();
      if (!in.next(tok)) break;
      if (!is("solid")) {
        line_error(name, in.line(), "expected 'solid' or the end of the file, got " + quote(tok));
      }
      in.skip_line();
      continue;
    }
    if (!is("facet")) {
      line_error(name, in.line(), "expected 'facet' or 'endsolid', got " + quote(tok));
    }
    if ((weld.mesh().triangles.size() & 4095) == 4095) limits.budget.check();
    const std::size_t facet_line = in.line();
    expect("normal");
    for (int i = 0; i < 3; ++i) {
      // The normal is ignored, but it must be three numbers.
      if (!in.next(tok)) line_error(name, in.line(), "the file ends inside a facet normal");
      float ignored = 0;
      if (io_detail::parse_number(tok, ignored) == io_detail::Parsed::NotANumber) {
        line_error(name, in.line(), "expected a number, got " + quote(tok));
      }
    }
    expect("outer");
    expect("loop");
    float corner[3][3];
    for (int c = 0; c < 3; ++c) {
      if (!in.next(tok)) line_error(name, in.line(), "the file ends inside a facet");
      if (is("endloop")) {
        line_error(name, in.line(),
                   "the facet has " + std::to_string(c) + " vertices, a triangle needs 3");
      }
      if (!is("vertex")) line_error(name, in.line(), "expected 'vertex', got " + quote(tok));
      for (int i = 0; i < 3; ++i) corner[c][i] = number();
    }
    if (!in.next(tok)) {
      line_error(name, in.line(), "the file ends where 'endloop' was expected");
    }
    if (is("vertex")) {
      line_error(name, in.line(), "the facet has more than 3 vertices, a triangle has 3");
    }
    if (!is("endloop")) line_error(name, in.line(), "expected 'endloop', got " + quote(tok));
    expect("endfacet");
    if (weld.mesh().triangles.size() >= limits.max_triangles) {
      line_error(name, facet_line,
                 "more than the limit of " + std::to_string(limits.max_triangles) + " triangles",
                 ErrorCode::Limit);
    }
    weld.add_triangle(corner[0], corner[1], corner[2]);
  }
  if (weld.mesh().triangles.empty()) line_error(name, in.line(), "the ASCII STL has no facets");
  return weld.take();
}

// "solid" after optional white space, then white space or the end: ASCII.
bool looks_ascii(std::string_view data) {
  std::size_t i = 0;
  while (i < data.size() && (io_detail::is_space(data[i]) || data[i] == '\n')) ++i;
  if (data.size() - i < 5 || !io_detail::equals_ignoring_case(data.substr(i, 5), "solid")) {
    return false;
  }
  return data.size() - i == 5 || io_detail::is_space(data[i + 5]) || data[i + 5] == '\n';
}

}  // namespace

Mesh read_stl(std::istream& in, const std::string& name, const ReadLimits& limits) {
  const std::string data = io_detail::read_all(in, name, limits);
  if (data.empty()) byte_error(name, 0, "the file is empty");
  // A binary file whose size matches its count is binary, even when its
  // header starts with "solid" (some exporters write one).
  if (data.size() >= kHeaderBytes &&
      kHeaderBytes + kFacetBytes * std::uint64_t{get_u32(data.data() + 80)} == data.size()) {
    return read_binary(data, name, limits);
  }
  if (looks_ascii(data)) {
    try {
      return read_ascii(data, name, limits);
    } catch (const Error& e) {
      // Text never holds NUL bytes; binary STL nearly always does.
      if (e.code() != ErrorCode::Format || data.size() < kHeaderBytes ||
          data.find('\0') == std::string::npos) {
        throw;
      }
      const std::uint64_t count = get_u32(data.data() + 80);
      fail(ErrorCode::Format, std::string(e.what()) +
                                  "; but the file holds NUL bytes, so it may be binary STL "
                                  "that starts with 'solid', whose header claims " +
                                  io_detail::count_of(count, "triangle", "triangles") + " (" +
                                  std::to_string(kHeaderBytes + kFacetBytes * count) +
                                  " bytes) in a file of " + std::to_string(data.size()));
    }
  }
  return read_binary(data, name, limits);
}

}  // namespace versor
