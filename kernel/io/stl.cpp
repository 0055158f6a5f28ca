#include <versor/io.h>

#include <array>
#include <bit>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <string>

namespace versor {
namespace {

// Little-endian byte writers, independent of the host's byte order.
void put_u32(char*& p, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) *p++ = static_cast<char>((v >> (8 * i)) & 0xff);
}
void put_f32(char*& p, float f) {
  put_u32(p, std::bit_cast<std::uint32_t>(f));
}
void put_vec(char*& p, Vec3 v) {
  put_f32(p, static_cast<float>(v.x));
  put_f32(p, static_cast<float>(v.y));
  put_f32(p, static_cast<float>(v.z));
}
Vec3 to_float(Vec3 v) {
  return round_to_float(v);
}

// The normal a reader would compute from the stored (float) corners.
Vec3 float_normal(Vec3 a, Vec3 b, Vec3 c) {
  const Vec3 n = cross(b - a, c - a);
  const double len = norm(n);
  return len > 0 ? n / len : Vec3{};
}

}  // namespace

void write_stl_ascii(std::ostream& out, const Mesh& m) {
  std::string text;
  auto vec = [&](const char* what, Vec3 v) {
    text += what;
    for (int i = 0; i < 3; ++i) {
      char buffer[32];
      // 9 significant digits read back to the same float; to_chars is
      // locale-free, unlike printf.
      const auto r = std::to_chars(buffer, buffer + sizeof buffer, static_cast<float>(v[i]),
                                   std::chars_format::general, 9);
      text += ' ';
      text.append(buffer, r.ptr);
    }
    text += '\n';
  };
  out << "solid versor\n";
  for (const Triangle& t : m.triangles) {
    const Vec3 a = to_float(m.vertices[t[0]]), b = to_float(m.vertices[t[1]]),
               c = to_float(m.vertices[t[2]]);
    vec("  facet normal", float_normal(a, b, c));
    text += "    outer loop\n";
    vec("      vertex", a);
    vec("      vertex", b);
    vec("      vertex", c);
    text += "    endloop\n  endfacet\n";
    if (text.size() > (1 << 16)) {
      out << text;
      text.clear();
    }
  }
  out << text << "endsolid versor\n";
}

void write_stl_binary(std::ostream& out, const Mesh& m) {
  std::array<char, 80> header{};
  const char text[] = "Versor binary STL";
  std::memcpy(header.data(), text, sizeof text - 1);
  out.write(header.data(), header.size());
  char count[4], *c = count;
  put_u32(c, static_cast<std::uint32_t>(m.triangles.size()));
  out.write(count, 4);
  std::array<char, 50> record{};
  for (const Triangle& t : m.triangles) {
    const Vec3 a = to_float(m.vertices[t[0]]), b = to_float(m.vertices[t[1]]),
               d = to_float(m.vertices[t[2]]);
    char* p = record.data();
    put_vec(p, float_normal(a, b, d));
    put_vec(p, a);
    put_vec(p, b);
    put_vec(p, d);
    *p++ = 0;  // attribute byte count
    *p++ = 0;
    out.write(record.data(), record.size());
  }
}

}  // namespace versor
