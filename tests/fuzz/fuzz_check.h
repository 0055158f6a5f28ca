// What every reader fuzz target checks, beyond "no crash": a mesh that comes
// back is well formed, and an error is one line that names the input.
#pragma once

#include <versor/error.h>
#include <versor/io.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

namespace versor::fuzz {

inline void check(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "fuzz check failed: %s\n", what);
    std::abort();
  }
}

// Runs `read(stream, name)` on the bytes; only versor::Error may escape it.
template <typename Read>
int run(const std::uint8_t* data, std::size_t size, const char* name, Read read) {
  std::istringstream in(size == 0 ? std::string()
                                  : std::string(reinterpret_cast<const char*>(data), size));
  ReadLimits limits;
  limits.max_triangles = 1'000'000;
  try {
    const Mesh m = read(in, name, limits);
    check(!m.triangles.empty(), "a mesh without triangles was returned");
    check(m.triangles.size() <= limits.max_triangles, "max_triangles exceeded");
    for (const Vec3& v : m.vertices) check(is_finite(v), "a vertex is not finite");
    for (const Triangle& t : m.triangles) {
      for (std::uint32_t i : t) check(i < m.vertices.size(), "a vertex index is out of range");
    }
  } catch (const Error& e) {
    const std::string message = e.what();
    check(message.find('\n') == std::string::npos, "the message has more than one line");
    check(message.rfind(std::string(name) + ": ", 0) == 0,
          "the message does not start with the name");
    check(e.code() == ErrorCode::Format || e.code() == ErrorCode::Limit, "unexpected error code");
  }
  return 0;
}

// Runs `parse(text)` (an outline reader, versor/outline.h): the polygons that
// come back have rings of 3 or more finite points; only a one-line
// versor::Error naming the input may escape.
template <typename Parse>
int run_outline(const std::uint8_t* data, std::size_t size, const char* name, Parse parse) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    for (const auto& p : parse(text)) {
      for (const auto& ring : p.rings) {
        check(ring.size() >= 3, "a ring of fewer than 3 points");
        for (const auto& v : ring) check(std::isfinite(v.x) && std::isfinite(v.y), "not finite");
      }
    }
  } catch (const Error& e) {
    const std::string message = e.what();
    check(message.find('\n') == std::string::npos, "the message has more than one line");
    check(message.rfind(std::string(name) + ": ", 0) == 0,
          "the message does not start with the name");
  }
  return 0;
}

}  // namespace versor::fuzz
